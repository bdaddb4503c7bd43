//! Every generated solver and result accessor, on inputs the program cannot know (read through
//! `black_box`), with no float formatting: built with `--features prove-no-panic` it links only
//! if no path to a panic is left in the solvers (the formatting code of `core` has its own).
#![no_std]
#![no_main]

use core::hint::black_box;
use transflex::{Link, Pose, Real};
use transflex_firmware::{FlexibleArm, GripperArm, LoadedBendingRod, ThreeLink, TwoLink};

transflex::chain! {
    /// A two-link arm whose fore link bends: the bending solvers of the decoupled model.
    pub struct BendingArm {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 8.3e-10),
        link(E = 70e9, rho = 2700.0, A = 6e-5, l = 0.7, I = 3e-10, eta = 0.01),
    }
}

transflex::chain! {
    /// One bending link: the chain's solvers take its rod's bending path.
    pub struct BendingRod {
        base: fixed,
        link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0, I = 8.3e-10, eta = 0.002),
    }
}

/// Keeps `x` alive without formatting it.
fn keep<T>(x: T) {
    black_box(x);
}

/// Every solver in the scalar `T`, on inputs read through `black_box`.
fn solve_all<T: Real>() {
    let (two, three) = (TwoLink::<T>::new(), ThreeLink::<T>::new());
    let at = |x: f64| T::from_f64(x);
    let p2: Pose<2, T> =
        black_box(Pose::of([at(0.1), at(0.2)], [at(3.0), at(4.0)]).with_accelerations([at(5.0), at(6.0)]));
    let p3: Pose<3, T> = black_box(Pose::of([at(0.1), at(0.2), at(0.3)], [at(3.0), at(4.0), at(5.0)]));
    let (w, s, mode, link) = (black_box(at(3000.0)), black_box(0.3), black_box(1usize), black_box(1usize));
    keep(two.receptance(&p2, w));
    keep(three.receptance(&p3, w));
    keep(two.point_receptance(&p2, w, Link(link).at(s)));
    keep(two.link_receptance(&p2, Link(link), w));
    keep(two.natural_frequencies::<3>(&p2));
    keep(three.natural_frequencies::<3>(&p3));
    keep(two.eigenvalues::<3>(&p2));
    keep(two.link_natural_frequencies::<3>(&p2, Link(link)));
    keep(two.link_point_receptance(&p2, w, Link(link).at(s)));
    keep(two.link_modes::<3>(&p2, Link(link)).and_then(|m| m.shape(mode, Link(0).at(s))));
    keep(two.link_mode_shape(&p2, mode, Link(link).at(s)));
    keep(two.link_growth_rates(&p2, Link(link), &mut [T::ZERO; 2]));
    keep(two.modes::<3>(&p2).and_then(|m| m.shape(mode, Link(link).at(s))));
    keep(two.mode_shape(&p2, mode, Link(link).at(s)));
    keep(two.critical_speed(&p2.angles));
    let mut rates = [T::ZERO; 4];
    keep(two.growth_rates(&p2, &mut rates));
    keep(rates);
    keep(two.steady_state(&p2).and_then(|st| st.displacement(Link(link).at(s))));
    keep(two.steady_state(&p2).and_then(|st| st.axial_stress(Link(link).at(s))));
    keep(three.steady_state(&p3).map(|st| (st.root_forces(), st.tip_displacements())));
    keep(three.steady_state(&p3).and_then(|st| st.axial_force(Link(link).at(s))));
    keep(two.link_steady_state(&p2, Link(link)).map(|st| (st.root_force(), st.tip_displacement())));
    keep(two.link_steady_state(&p2, Link(link)).and_then(|st| st.axial_force(s)));
    keep(two.link_steady_state(&p2, Link(link)).and_then(|st| st.displacement(s)));
    keep(two.link_steady_state(&p2, Link(link)).and_then(|st| st.axial_stress(s)));
    // The time domain: a move, simulations from every start, stepped, run and read.
    let motion = transflex::Cycloidal::new(
        black_box([at(0.1), at(0.2)]),
        black_box([at(1.0), at(-0.8)]),
        black_box(at(5e-3)),
    );
    let displacement = black_box([[at(1e-6); 4]; 2]);
    let starts = [
        transflex::Start::<2, 4, T>::Steady,
        transflex::Start::AtRest,
        transflex::Start::State { displacement, velocity: displacement },
    ];
    for start in starts {
        let damping = transflex::Damping::rayleigh(at(1.0), at(1e-6));
        let Ok(mut sim) = two.simulation::<4>(&p2, black_box(start), black_box(damping)) else { continue };
        keep(sim.apply_forces(&black_box([at(0.5), at(0.5)])));
        keep(sim.step(black_box(at(1e-5)), &p2, &black_box([at(1.0), at(2.0)])));
        if let Ok(motion) = motion {
            keep(sim.run(
                &motion,
                |_, s| [T::ZERO, s.tip_displacement()],
                black_box(at(1e-5)),
                black_box(3),
                |s| keep(s.time()),
            ));
        }
        keep(sim.tip_displacement());
        keep(sim.displacement(Link(link).at(s)));
        keep(sim.axial_force(Link(link).at(s)));
        keep(sim.root_forces());
        keep(sim.elastic_energy());
        keep(sim.energy_integral());
    }
    keep(
        two.simulation::<4>(&p2, transflex::Start::AtRest, transflex::Damping::declared_loss_factors_at(w))
            .map(|s| s.time()),
    );
    // Bending links: the decoupled model's frequencies and receptance, and a one-link chain's.
    let (bending, rod) = (BendingArm::<T>::new(), BendingRod::<T>::new());
    let p1: Pose<1, T> = black_box(Pose::of([at(0.1)], [at(30.0)]));
    keep(bending.link_natural_frequencies::<3>(&p2, Link(link)));
    keep(bending.link_receptance(&p2, Link(link), w));
    keep(bending.link_receptance_matrix(&p2, Link(link), w));
    keep(two.link_receptance_matrix(&p2, Link(link), w));
    keep(bending.link_point_receptance(&p2, w, Link(link).at(s)));
    keep(bending.link_point_receptance_matrix(&p2, w, Link(link).at(s)));
    keep(two.link_point_receptance_matrix(&p2, w, Link(link).at(s)));
    keep(rod.point_receptance(&p1, w, Link(0).at(s)));
    keep(bending.link_growth_rates(&p2, Link(link), &mut [T::ZERO; 2]));
    keep(rod.growth_rates(&p1, &mut [T::ZERO; 2]));
    keep(bending.natural_frequencies::<3>(&p2));
    keep(rod.natural_frequencies::<3>(&p1));
    keep(rod.eigenvalues::<3>(&p1));
    keep(rod.receptance(&p1, w));
    // The static bending along a bending link, and the refusal of a link rigid in bending.
    let p1_accelerating = black_box(p1.with_accelerations([at(40.0)]));
    keep(rod.steady_state(&p1_accelerating).and_then(|st| st.bending(Link(0).at(s))));
    keep(bending.link_steady_state(&p2, Link(link)).and_then(|st| {
        Ok((st.root_bending_moment()?, st.root_shear_force()?, st.slope(s)?, st.bending_moment(s)?))
    }));
    keep(
        bending
            .link_steady_state(&p2, Link(link))
            .and_then(|st| Ok((st.transverse_displacement(s)?, st.shear_force(s)?))),
    );
    keep(two.link_steady_state(&p2, Link(link)).and_then(|st| st.root_bending_moment()));
    // A bending link's modes: shape and energy shares.
    keep(
        bending
            .link_bending_mode(&p2, Link(link), black_box(2))
            .and_then(|m| Ok((m.at(s)?, m.energy_shares()?))),
    );
    keep(bending.link_transmissibility(&p2, Link(link), w));
    keep(two.link_transmissibility(&p2, Link(link), w));
    // A payload and a hub: set at run time from what the program cannot know, the decoupled
    // last link's solvers and the coupled chain's, and the simulation carrying it.
    let part = transflex::Payload { mass: black_box(at(0.5)), inertia: black_box(at(2e-4)) };
    if let (Ok(loaded), Ok(gripper)) =
        (LoadedBendingRod::<T>::new().with_payload(part), GripperArm::<T>::new().with_payload(part))
    {
        keep(loaded.natural_frequencies::<3>(&p1));
        keep(loaded.receptance(&p1, w));
        keep(loaded.link_receptance_matrix(&p1, Link(0), w));
        keep(loaded.link_transmissibility(&p1, Link(0), w));
        keep(loaded.steady_state(&p1_accelerating).and_then(|st| st.bending(Link(0).at(s))));
        keep(loaded.link_bending_mode(&p1, Link(0), mode).and_then(|m| Ok((m.at(s)?, m.energy_shares()?))));
        keep(loaded.critical_speed(&p1.angles));
        keep(gripper.receptance(&p2, w));
        keep(gripper.natural_frequencies::<3>(&p2));
        keep(gripper.modes::<3>(&p2).and_then(|m| m.shape(mode, Link(link).at(s))));
        keep(gripper.steady_state(&p2).map(|st| st.tip_displacements()));
        keep(gripper.critical_speed(&p2.angles));
        keep(gripper.growth_rates(&p2, &mut [T::ZERO; 2]));
        keep(gripper.link_natural_frequencies::<3>(&p2, Link(link)));
        keep(gripper.link_transmissibility(&p2, Link(link), w));
        if let Ok(mut sim) =
            gripper.simulation::<4>(&p2, transflex::Start::Steady, transflex::Damping::none())
        {
            keep(sim.step(black_box(at(1e-5)), &p2, &black_box([at(1.0), at(2.0)])));
            keep(sim.tip_displacement());
        }
    }
    // The coupled chain of bending links, its part set at run time: every one of its solvers.
    if let Ok(flexible) = FlexibleArm::<T>::new().with_payload(part) {
        keep(flexible.natural_frequencies::<3>(&p2));
        keep(flexible.eigenvalues::<3>(&p2));
        keep(flexible.receptance(&p2, w));
        keep(flexible.receptance_matrix(&p2, w));
        keep(flexible.point_receptance_matrix(&p2, w, Link(link).at(s)));
        keep(flexible.transmissibility(&p2, Link(link), w));
        keep(flexible.bending_mode(&p2, mode).and_then(|m| m.at(Link(link).at(s))));
        keep(flexible.steady_state(&p2).and_then(|st| st.bending(Link(link).at(s))));
        keep(flexible.growth_rates(&p2, &mut [T::ZERO; 2]));
        keep(flexible.critical_speed(&p2.angles));
    }
}

#[cortex_m_rt::entry]
fn main() -> ! {
    solve_all::<f64>();
    solve_all::<f32>();
    cortex_m_semihosting::debug::exit(cortex_m_semihosting::debug::EXIT_SUCCESS);
    loop {
        cortex_m::asm::wfi();
    }
}
