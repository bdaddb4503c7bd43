// The chains, poses and frequencies the firmware solves, and the values it prints: included by
// the firmware (`src/lib.rs`) and by the host's comparison (`tests/firmware.rs`), so that both
// compute the same list with the same code.

// The chains, shared with the examples, tests and benchmarks.
include!("../../support/chains.rs");

/// Excitation frequencies of the receptances, rad/s (none near a resonance).
pub const FREQUENCIES: [f64; 3] = [500.0, 3000.0, 12_000.0];

/// The two-link arm turning rigidly with its elbow at 60 degrees, and with relative rates and
/// accelerations.
pub const TWO_POSES: [transflex::Pose<2>; 2] = [
    transflex::Pose::new([0.0, core::f64::consts::FRAC_PI_3], [100.0, 0.0]),
    transflex::Pose::new([0.3, -0.7], [50.0, 30.0]).with_accelerations([200.0, -100.0]),
];

/// The three-link arm, likewise.
pub const THREE_POSES: [transflex::Pose<3>; 2] = [
    transflex::Pose::new([0.0, core::f64::consts::FRAC_PI_3, -core::f64::consts::FRAC_PI_4], [100.0, 0.0, 0.0]),
    transflex::Pose::new([0.2, 1.0, -0.7], [60.0, 20.0, -30.0]).with_accelerations([100.0, 0.0, 50.0]),
];

/// The gripper's part that a firmware sets at run time when it picks one up: 0.5 kg, a compact
/// body of radius 3 cm (`J = m r^2 / 2`).
pub const PART: transflex::Payload = transflex::Payload { mass: 0.5, inertia: 2.25e-4 };

/// The payload in the scalar `T`.
pub fn part<T: transflex::Real>() -> transflex::Payload<T> {
    transflex::Payload { mass: T::from_f64(PART.mass), inertia: T::from_f64(PART.inertia) }
}

/// The bending rod turning at 30 rad/s (`eta = 2`) and accelerating at 100 rad/s^2.
pub const BENDING_POSE: transflex::Pose<1> = transflex::Pose::new([0.0], [30.0]).with_accelerations([100.0]);

/// The arm whose links both bend, elbow at 60 degrees, turning at 8 rad/s.
pub const FLEXIBLE_POSE: transflex::Pose<2> = transflex::Pose::new([0.0, core::f64::consts::FRAC_PI_3], [8.0, 0.0]);

/// Between its first two frequencies, rad/s.
pub const FLEXIBLE_FREQUENCY: f64 = 25.0;

/// The two-link arm's move in the time domain: a cycloidal rest-to-rest move of 5 ms, simulated
/// with 4 trial functions per link in steps of 10 us (500 steps: the move and 1.25 periods of the
/// first mode after it).
pub const MOVE_STEPS: usize = 500;

/// The move in the scalar `T`.
pub fn two_link_move<T: transflex::Real>() -> Result<transflex::Cycloidal<2, T>, transflex::Error> {
    transflex::Cycloidal::new(
        [T::ZERO, T::from_f64(core::f64::consts::FRAC_PI_2)],
        [T::from_f64(1.0), T::from_f64(-0.8)],
        T::from_f64(5e-3),
    )
}

/// The simulation of [`two_link_move`] at its start.
pub fn two_link_simulation<T: transflex::Real>()
-> Result<transflex::Simulation<2, 4, TwoLink<T>>, transflex::Error> {
    let pose = transflex::Motion::pose(&two_link_move::<T>()?, T::ZERO);
    TwoLink::<T>::new().simulation::<4>(&pose, transflex::Start::AtRest, transflex::Damping::none())
}

/// A pose of the list in the scalar `T` (the poses are declared in f64).
pub fn scalar_pose<const N: usize, T: transflex::Real>(p: &transflex::Pose<N>) -> transflex::Pose<N, T> {
    p.cast()
}

/// Every value the firmware prints, in order, as `(quantity, value)`, computed in the scalar `T`:
/// receptances (real and imaginary parts) at every pose and frequency, the first three
/// eigenvalues at every pose and the steady state (tip displacement and root force of every link)
/// at the first pose.
pub fn values<T: transflex::Real>(out: &mut impl FnMut(&'static str, f64)) -> Result<(), transflex::Error> {
    let (two, three) = (TwoLink::<T>::new(), ThreeLink::<T>::new());
    for pose in &TWO_POSES {
        for w in FREQUENCIES {
            let alpha = two.receptance(&scalar_pose(pose), T::from_f64(w))?;
            out("two.receptance.re", alpha.re.to_f64());
            out("two.receptance.im", alpha.im.to_f64());
        }
    }
    for pose in &THREE_POSES {
        for w in FREQUENCIES {
            let alpha = three.receptance(&scalar_pose(pose), T::from_f64(w))?;
            out("three.receptance.re", alpha.re.to_f64());
            out("three.receptance.im", alpha.im.to_f64());
        }
    }
    // The first pose turns rigidly (the spectrum is counted), the second has joint rates and
    // accelerations (followed from the first kind and certified).
    for pose in &TWO_POSES {
        for lambda in two.eigenvalues::<3>(&scalar_pose(pose))? {
            out("two.eigenvalue.re", lambda.re.to_f64());
            out("two.eigenvalue.im", lambda.im.to_f64());
        }
    }
    for pose in &THREE_POSES {
        for lambda in three.eigenvalues::<3>(&scalar_pose(pose))? {
            out("three.eigenvalue.re", lambda.re.to_f64());
            out("three.eigenvalue.im", lambda.im.to_f64());
        }
    }
    let statics = two.steady_state(&scalar_pose(&TWO_POSES[0]))?;
    for (u, f) in statics.tip_displacements().into_iter().zip(statics.root_forces()) {
        out("two.steady_state.tip_displacement", u.to_f64());
        out("two.steady_state.root_force", f.to_f64());
    }
    let statics = three.steady_state(&scalar_pose(&THREE_POSES[0]))?;
    for (u, f) in statics.tip_displacements().into_iter().zip(statics.root_forces()) {
        out("three.steady_state.tip_displacement", u.to_f64());
        out("three.steady_state.root_force", f.to_f64());
    }
    // The bending rod accelerating at 30 rad/s: its static bending at the root and the tip.
    let statics = BendingRod::<T>::new().steady_state(&scalar_pose(&BENDING_POSE))?.links()[0];
    out("bend.steady_state.root_bending_moment", statics.root_bending_moment()?.to_f64());
    out("bend.steady_state.root_shear_force", statics.root_shear_force()?.to_f64());
    out("bend.steady_state.tip_deflection", statics.transverse_displacement(1.0)?.to_f64());
    // The part picked up, set at run time: the loaded bending rod's first three frequencies at 30
    // rad/s, and the gripper arm's (coupled, its elbow motor and the part lumped) at the first pose.
    let loaded = LoadedBendingRod::<T>::new().with_payload(part())?;
    let turning = transflex::Pose::of([T::ZERO], [T::from_f64(30.0)]);
    for w in loaded.natural_frequencies::<3>(&turning)? {
        out("payload.bend.frequency", w.to_f64());
    }
    let gripper = GripperArm::<T>::new().with_payload(part())?;
    for w in gripper.natural_frequencies::<3>(&scalar_pose(&TWO_POSES[0]))? {
        out("payload.gripper.frequency", w.to_f64());
    }
    // The arm whose links both bend, one coupled chain, with the part: its first three frequencies
    // and its tip receptance matrix between the first two.
    let flexible = FlexibleArm::<T>::new().with_payload(part())?;
    let bent = scalar_pose(&FLEXIBLE_POSE);
    for w in flexible.natural_frequencies::<3>(&bent)? {
        out("flex.frequency", w.to_f64());
    }
    for row in flexible.receptance_matrix(&bent, T::from_f64(FLEXIBLE_FREQUENCY))? {
        for z in row {
            out("flex.receptance_matrix.re", z.re.to_f64());
        }
    }
    // Along the move: the largest tip displacement, and the tip at the move's middle.
    let mut sim = two_link_simulation::<T>()?;
    let (mut largest, mut middle, mut step) = (0.0f64, 0.0, 0);
    sim.run(&two_link_move::<T>()?, |_, _| [T::ZERO; 2], T::from_f64(1e-5), MOVE_STEPS, |s| {
        let u = s.tip_displacement().to_f64();
        largest = largest.max(u.abs());
        if step == MOVE_STEPS / 4 {
            middle = u;
        }
        step += 1;
    })?;
    out("two.move.largest_tip_displacement", largest);
    out("two.move.tip_displacement_at_half", middle);
    Ok(())
}
