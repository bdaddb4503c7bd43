//! A chain built and solved with the runtime's `std` feature off; generated items are documented.
#![no_std]
#![deny(missing_docs)]

transflex::chain! {
    /// A two-link arm.
    pub struct Arm {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.01),
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

/// The first natural frequency of link 1 at 100 rad/s, rad/s.
pub fn first_frequency() -> Result<f64, transflex::Error> {
    let mut w = [0.0; 1];
    Arm::new().link_natural_frequencies(0, &transflex::Pose::new([0.0, 0.5], [100.0, 0.0]), &mut w)?;
    Ok(w[0])
}
