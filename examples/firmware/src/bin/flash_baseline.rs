//! Flash probe: nothing but printing a number.
#![no_std]
#![no_main]

#[allow(unused_imports)]
use core::hint::black_box;
#[allow(unused_imports)]
use transflex_firmware::{FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink};

transflex_firmware::flash_probe!(|| Ok(black_box(1.0)));
