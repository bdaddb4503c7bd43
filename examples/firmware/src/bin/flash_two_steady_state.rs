//! Flash probe: the steady state of the two-link arm.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| TwoLink::new()
    .steady_state(black_box(&TWO_POSES[0]))
    .map(|s| s.root_forces()[0]));
