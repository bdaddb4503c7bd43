// The chains the examples, tests, benchmarks and firmware share, each declared once here: a
// module of the examples, tests and benchmarks (`#[path = ".../support/chains.rs"] mod chains;`)
// and included by the firmware's `no_std` library (so no inner attributes or doc comments).

transflex::chain! {
    /// The paper's aluminium rod, pinned at the origin.
    pub struct FixedRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The paper's rod, free to slide along its rotating guide.
    pub struct FreeRod {
        base: free,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
    }
}

transflex::chain! {
    /// The paper's two-link manipulator: aluminium, 1.0 m and 0.6 m, pinned at the origin.
    pub struct TwoLink {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
    }
}

transflex::chain! {
    /// A three-link arm: aluminium upper and fore links (the upper one damped), a steel hand.
    pub struct ThreeLink {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, eta = 0.002),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
        link hand(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
    }
}

transflex::chain! {
    /// [`ThreeLink`] without its damping (the time domain's and the benchmarks' three-link arm).
    pub struct UndampedThreeLink {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7),
        link hand(E = 210e9, rho = 7850.0, A = 2e-5, l = 0.3),
    }
}

transflex::chain! {
    /// The paper's rod bending in the chain's plane (`I = A^2 / 12` of its square section): its
    /// axial and bending modes together.
    pub struct BendingRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
    }
}

transflex::chain! {
    /// The paper's rod bending, carrying a gripper at its tip whose part changes in service (set
    /// at run time: `with_payload`).
    pub struct LoadedBendingRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 1e-8 / 12.0),
        payload(m = 0.27, J = 1.2e-4),
    }
}

transflex::chain! {
    /// A two-link arm whose slender forearm bends, with a motor at its elbow and a gripper at its
    /// tip.
    pub struct BendingGripperArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        hub(m = 0.6, J = 4e-4),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7, I = 3.6e-9 / 12.0),
        payload(m = 0.2, J = 1e-4),
    }
}

transflex::chain! {
    /// The two-link arm with a motor at its elbow and a gripper at its tip.
    pub struct GripperArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0),
        hub(m = 0.6, J = 4e-4),
        link fore(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6),
        payload(m = 0.27),
    }
}

transflex::chain! {
    /// A two-link arm whose links both bend (slender aluminium tubes of solid section), with a
    /// motor at its elbow and a gripper whose part changes in service (set at run time): the
    /// coupled chain of bending links.
    pub struct FlexibleArm {
        base: fixed,
        link upper(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.8, I = 1.2e-9),
        hub(m = 0.4, J = 2e-4),
        link fore(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.6, I = 3e-10),
        payload(m = 0.3, J = 1e-4),
    }
}
