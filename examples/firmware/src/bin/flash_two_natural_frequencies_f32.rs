//! Flash probe (f32): the first three natural frequencies of the two-link arm.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| TwoLink::<f32>::new()
    .natural_frequencies::<3>(black_box(&transflex_firmware::scalar_pose::<2, f32>(&TWO_POSES[0])))
    .map(|w| f64::from(w[2])));
