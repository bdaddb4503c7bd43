//! The chains of bending links that the tests of the coupled chain (`tests/bending_chain.rs`)
//! check against the finite elements and its benchmarks (`benches/bending.rs`) time, with their
//! constants as the finite elements take them.

#![allow(dead_code, reason = "each test or bench that includes the chains uses part of them")]

transflex::chain! {
    /// A bending arm with a motor hub at its elbow and a gripper's payload.
    pub struct BendingGripper {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8, I = 1.2e-9),
        hub(m = 0.4, J = 2e-4),
        link fore(E = 200e9, rho = 7800.0, A = 4e-5, l = 0.6, I = 2.5e-10),
        payload(m = 0.3, J = 1e-4),
    }
}

transflex::chain! {
    /// Three unlike links, two hubs.
    pub struct ThreeUnlike {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1.2e-4, l = 0.7, I = 2e-9),
        hub(m = 0.5, J = 3e-4),
        link(E = 110e9, rho = 4400.0, A = 6e-5, l = 0.5, I = 6e-10),
        hub(m = 0.2),
        link(E = 70e9, rho = 2700.0, A = 4e-5, l = 0.35, I = 2e-10),
    }
}

/// One link's constants: `[E, rho, A, l, I]`.
pub type Constants = [f64; 5];

/// [`BendingGripper`]'s links.
pub const GRIPPER: [Constants; 2] = [[70e9, 2700.0, 1e-4, 0.8, 1.2e-9], [200e9, 7800.0, 4e-5, 0.6, 2.5e-10]];
/// Its hub, `[m, J]`.
pub const GRIPPER_HUB: [f64; 2] = [0.4, 2e-4];
/// [`ThreeUnlike`]'s links.
pub const THREE: [Constants; 3] =
    [[70e9, 2700.0, 1.2e-4, 0.7, 2e-9], [110e9, 4400.0, 6e-5, 0.5, 6e-10], [70e9, 2700.0, 4e-5, 0.35, 2e-10]];
/// Its hubs.
pub const THREE_HUBS: [[f64; 2]; 2] = [[0.5, 3e-4], [0.2, 0.0]];
