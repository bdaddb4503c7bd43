//! Flash probe: the first three natural frequencies of the three-link arm.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| ThreeLink::new()
    .natural_frequencies::<3>(black_box(&THREE_POSES[0]))
    .map(|w| w[2]));
