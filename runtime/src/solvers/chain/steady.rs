//! The steady state: the static deformation under the steady motion.

use super::*;

/// The static deformation of every link under the chain's steady motion (centrifugal loads, the
/// rigid acceleration of each link's base, the outer links' inertia at every joint), no tip load:
/// `U_k(s) = a_k C(s) + b_k S(s) + (G_k + h0_k) D(s) + h1_k E(s)`.
///
/// An error where no steady state exists: a free base drifts while any link turns or accelerates
/// (`Error::FreeBaseDrift`, naming the first such link); past a critical speed an elastic mode
/// diverges (`Error::PastCriticalSpeed`).
pub fn steady_state<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<SteadyState<N, T>, Error> {
    if N > 1 && Ch::BENDS {
        return bending_steady_state::<N, D, T, Ch>(pose, payload);
    }
    if let Route::Rod = route::<N, T, Ch>(pose)? {
        let link = rod::steady_state::<N, T, Ch::FirstLink>(pose, payload)?;
        return Ok(SteadyState { links: [link; N], chain: Ch::CHAIN });
    }
    axial_steady_state::<N, D, T, Ch>(pose, payload)
}

/// [`steady_state`] of a chain of two links or more (the scalar and the pose checked), every link
/// rigid in bending: today's axial steady state, and for a chain with bending links the first of
/// the two stages of BENDING §3 (its axial force `N0` is the geometric stiffness of their bending).
pub(super) fn axial_steady_state<const N: usize, const D: usize, T: Real, Ch: Coupled<N>>(
    pose: &Pose<N, T>,
    payload: Payload<T>,
) -> Result<SteadyState<N, T>, Error> {
    let slides = base_slides::<N, Ch>();
    if slides {
        // The outer links' centrifugal and tangential inertia pushes the base along its guide.
        let (rates, accelerations) = (absolute(&pose.rates), absolute(&pose.accelerations));
        if let Some(link) = (0..N).find(|&k| rates[k] != T::ZERO || accelerations[k] != T::ZERO) {
            return Err(Error::FreeBaseDrift { link, rate: rates[link].to_f64() });
        }
    }
    let frozen = Frozen::<N, D, T, Ch>::at(pose, payload.mass);
    frozen.check_stable()?;
    let co = &frozen.co;
    let zero = Complex::new(T::ZERO, T::ZERO);
    let mut sys = assemble::<N, D, T, Ch>(co, zero, false);
    // The static loads h0 + h1 s enter through D and E: move their terms to the right side.
    let constants = Constants::<N, T>::of::<Ch>();
    let cubics: [(Complex<T>, Complex<T>); N] = core::array::from_fn(|k| {
        let l = constants.length[k];
        cubic(sys.z[k], l, l, sys.tip[k].1, sys.d_tip[k])
    });
    for k in 0..N {
        let (h0, h1) = (co.static_uniform[k], co.static_linear[k]);
        let l = constants.length[k];
        sys.rhs[k] = zero;
        sys.rhs[N + k] = sys.d_tip[k] * h0 + cubics[k].0 * h1;
        let mut rhs = Complex::new(co.static_balance[k] / co.balance_own[k], T::ZERO);
        rhs -= sys.tip[k].1 * (l * h0) + sys.d_tip[k] * h1;
        for q in 0..N {
            let beta = eval(&co.balance_integral[k][q], zero) / co.balance_own[k];
            rhs -= beta * (sys.int_d[q] * co.static_uniform[q] + cubics[q].1 * co.static_linear[q]);
        }
        sys.rhs[2 * N + k] = rhs;
    }
    // No load, no deformation (also where the system is singular: a free base at rest).
    let x = if sys.rhs.iter().all(|r| *r == zero) {
        [zero; D]
    } else {
        match solve(sys.m, sys.rhs) {
            Some(x) => x,
            // Singular at rest with a load along the guide: the free base is pushed along it.
            None if slides => return Err(Error::FreeBaseDrift { link: 0, rate: 0.0 }),
            None => return Err(past_critical::<N, D, T, Ch>(pose, payload.mass)),
        }
    };
    // Coefficients that overflow (rates or accelerations beyond the scalar's range) leave the
    // solution non-finite.
    let loads = co.static_uniform.iter().chain(&co.static_linear);
    if !x.iter().all(|x| x.re.is_finite()) || !loads.into_iter().all(|x| x.is_finite()) {
        return Err(overflow());
    }
    let fields = Fields::from_solution(&sys, &x);
    let derived: &'static [LinkConstants; N] = const { &Ch::LINKS };
    let links = core::array::from_fn(|k| {
        let f = &fields.links[k];
        LinkSteadyState {
            z: f.z.re,
            a: f.a.re,
            b: f.b.re,
            uniform: f.load.re + co.static_uniform[k],
            linear: co.static_linear[k],
            // The axial stage: a bending chain's static bending is not part of it.
            bending: None,
            link: &derived[k],
        }
    });
    Ok(SteadyState { links, chain: Ch::CHAIN })
}
