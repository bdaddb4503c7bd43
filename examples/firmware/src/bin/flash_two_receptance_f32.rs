//! Flash probe (f32): the two-link coupled receptance.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| TwoLink::<f32>::new()
    .receptance(
        black_box(&transflex_firmware::scalar_pose::<2, f32>(&TWO_POSES[0])),
        black_box(FREQUENCIES[1] as f32)
    )
    .map(|a| f64::from(a.re)));
