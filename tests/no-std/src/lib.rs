//! A chain built and solved with the runtime's `std` feature off; generated items are documented.
#![no_std]
#![deny(missing_docs)]

use transflex::prelude::*;

transflex::chain! {
    /// A two-link arm.
    pub struct Arm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.01),
        link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

/// The first natural frequency of link 1 at 100 rad/s, rad/s.
pub fn first_frequency() -> Result<f64, Error> {
    let [w] = Arm::new().link_natural_frequencies(&Pose::new([0.0, 0.5], [100.0, 0.0]), Arm::UPPER)?;
    Ok(w)
}

/// Modulus and phase of the coupled receptance at 2000 rad/s: the complex type's own methods,
/// without `std`.
pub fn receptance_polar() -> Result<(f64, f64), Error> {
    let alpha: Complex<f64> = Arm::new().receptance(&Pose::new([0.0, 0.5], [100.0, 0.0]), 2000.0)?;
    Ok((alpha.norm(), alpha.arg()))
}
