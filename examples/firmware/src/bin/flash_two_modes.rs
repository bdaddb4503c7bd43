//! Flash probe: three modes of the two-link arm, and one shape value.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| TwoLink::new()
    .modes::<3>(black_box(&TWO_POSES[0]))
    .and_then(|m| m.shape(2, TwoLink::FORE.at(0.3)))
    .map(|u| u.re));
