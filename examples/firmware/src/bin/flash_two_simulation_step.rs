//! Flash probe (f64): one time step of the two-link arm in motion (4 trial functions per link).
#![no_std]
#![no_main]

use core::hint::black_box;
use transflex::Motion;
use transflex_firmware::{two_link_move, two_link_simulation};

transflex_firmware::flash_probe!(|| {
    let mut sim = two_link_simulation::<f64>()?;
    let pose = two_link_move::<f64>()?.pose(black_box(1e-3));
    sim.step(black_box(1e-5), &pose, &black_box([0.0; 2]))?;
    Ok(sim.tip_displacement())
});
