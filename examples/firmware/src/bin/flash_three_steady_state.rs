//! Flash probe: the steady state of the three-link arm.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| ThreeLink::new()
    .steady_state(black_box(&THREE_POSES[0]))
    .map(|s| s.root_forces()[0]));
