//! Flash probe: the decoupled receptance of one link of the two-link arm.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| TwoLink::new()
    .link_receptance(black_box(&TWO_POSES[0]), black_box(TwoLink::FORE), black_box(FREQUENCIES[1]))
    .map(|a| a.re));
