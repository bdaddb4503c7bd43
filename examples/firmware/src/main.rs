//! Prints, over semihosting, every value of [`transflex_firmware::values`] in f64 and in f32
//! (receptances at several frequencies and poses, the first three eigenvalues, the steady state of
//! the two- and three-link arms, the two-link arm along a move), then what one call of each solver costs on the target in each. The host's
//! `tests/firmware.rs` compares every value with its own.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use transflex::{Error, Link, Motion, Real};
use transflex_firmware::{
    BENDING_POSE, BendingRod, Cost, FLEXIBLE_FREQUENCY, FLEXIBLE_POSE, FREQUENCIES, FlexibleArm, GripperArm,
    LoadedBendingRod, MOVE_STEPS, THREE_POSES, TWO_POSES, ThreeLink, TwoLink, measure, part, scalar_pose,
    start_clock, two_link_move, two_link_simulation, values,
};

/// Prints one solver's cost (its result kept by `measure`, its error reported).
fn cost(scalar: &str, solver: &str, (result, c): (Result<impl Sized, Error>, Cost)) -> Result<(), Error> {
    result?;
    hprintln!("cost {} {} instructions {} stack {}", scalar, solver, c.instructions, c.stack);
    Ok(())
}

/// What one call of each solver costs in the scalar `T`, printed as `cost <T> <solver> ...`.
fn costs<T: Real>(scalar: &str) -> Result<(), Error> {
    let (two, three) = (TwoLink::<T>::new(), ThreeLink::<T>::new());
    let (p2, p3) = (&scalar_pose::<2, T>(&TWO_POSES[0]), &scalar_pose::<3, T>(&THREE_POSES[0]));
    let (m2, m3) = (&scalar_pose::<2, T>(&TWO_POSES[1]), &scalar_pose::<3, T>(&THREE_POSES[1]));
    let w = T::from_f64(FREQUENCIES[1]);
    cost(scalar, "two.receptance", measure(|| two.receptance(p2, w)))?;
    cost(scalar, "three.receptance", measure(|| three.receptance(p3, w)))?;
    cost(scalar, "two.link_receptance", measure(|| two.link_receptance(p2, Link(1), w)))?;
    cost(scalar, "two.natural_frequencies_3", measure(|| two.natural_frequencies::<3>(p2)))?;
    cost(scalar, "three.natural_frequencies_3", measure(|| three.natural_frequencies::<3>(p3)))?;
    cost(scalar, "two.natural_frequencies_3.moving", measure(|| two.natural_frequencies::<3>(m2)))?;
    cost(scalar, "three.natural_frequencies_3.moving", measure(|| three.natural_frequencies::<3>(m3)))?;
    cost(
        scalar,
        "two.link_natural_frequencies_3",
        measure(|| two.link_natural_frequencies::<3>(p2, Link(1))),
    )?;
    cost(scalar, "two.modes_3", measure(|| two.modes::<3>(p2)))?;
    let modes = two.modes::<3>(p2)?;
    cost(scalar, "two.modes_3.shape", measure(|| modes.shape(2, TwoLink::FORE.at(0.3))))?;
    cost(scalar, "two.steady_state", measure(|| two.steady_state(p2)))?;
    cost(scalar, "three.steady_state", measure(|| three.steady_state(p3)))?;
    // One time step of the moving arm (4 trial functions per link), mid-move.
    let motion = two_link_move::<T>()?;
    let mut sim = two_link_simulation::<T>()?;
    let dt = T::from_f64(1e-5);
    for n in 1..=MOVE_STEPS / 4 {
        sim.step(dt, &motion.pose(dt * T::from_f64(n as f64)), &[T::ZERO; 2])?;
    }
    let next = motion.pose(sim.time() + dt);
    cost(scalar, "two.simulation.step", measure(|| sim.step(dt, &next, &[T::ZERO; 2])))?;
    // A bending link turning at 30 rad/s (eta = 2): its first three frequencies (counted) and its
    // receptance along it at 200 rad/s.
    let bending = BendingRod::<T>::new();
    let p1 = &transflex::Pose::of([T::ZERO], [T::from_f64(30.0)]);
    cost(scalar, "bend.natural_frequencies_3", measure(|| bending.natural_frequencies::<3>(p1)))?;
    cost(scalar, "bend.receptance", measure(|| bending.receptance(p1, T::from_f64(200.0))))?;
    let accelerating = &scalar_pose(&BENDING_POSE);
    cost(scalar, "bend.steady_state", measure(|| bending.steady_state(accelerating)))?;
    // Its joint transmissibility at 200 rad/s, and its second mode with one shape value.
    let w = T::from_f64(200.0);
    cost(scalar, "bend.transmissibility", measure(|| bending.link_transmissibility(p1, Link(0), w)))?;
    let mode = || bending.link_bending_mode(p1, Link(0), 1).and_then(|m| m.at(0.5));
    cost(scalar, "bend.mode", measure(mode))?;
    // A part picked up (set at run time, nothing rebuilt): the loaded rod's frequencies with it, and
    // the gripper arm's (the coupled chain with its elbow motor and the part).
    let loaded = LoadedBendingRod::<T>::new().with_payload(part())?;
    cost(scalar, "bend.payload.natural_frequencies_3", measure(|| loaded.natural_frequencies::<3>(p1)))?;
    let gripper = GripperArm::<T>::new().with_payload(part())?;
    cost(scalar, "gripper.natural_frequencies_3", measure(|| gripper.natural_frequencies::<3>(p2)))?;
    // The arm whose links both bend, as one coupled chain, with the part.
    let flexible = FlexibleArm::<T>::new().with_payload(part())?;
    let bent = &scalar_pose(&FLEXIBLE_POSE);
    cost(scalar, "flex.natural_frequencies_3", measure(|| flexible.natural_frequencies::<3>(bent)))?;
    let w = T::from_f64(FLEXIBLE_FREQUENCY);
    cost(scalar, "flex.receptance_matrix", measure(|| flexible.receptance_matrix(bent, w)))?;
    Ok(())
}

fn run() -> Result<(), Error> {
    values::<f64>(&mut |name, x| hprintln!("f64 {} {:.17e}", name, x))?;
    values::<f32>(&mut |name, x| hprintln!("f32 {} {:.9e}", name, x))?;
    costs::<f64>("f64")?;
    costs::<f32>("f32")?;
    Ok(())
}

#[entry]
fn main() -> ! {
    if let Some(p) = cortex_m::Peripherals::take() {
        start_clock(p.SYST);
    }
    match run() {
        Ok(()) => {
            hprintln!("done");
            debug::exit(debug::EXIT_SUCCESS);
        }
        Err(e) => {
            hprintln!("error {}", e);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
    loop {
        cortex_m::asm::wfi();
    }
}
