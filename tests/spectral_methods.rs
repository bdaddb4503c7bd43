//! The counting and following methods of the free vibrations against the search of the complex
//! plane (the independent reference): 1008 random poses of twelve chains
//! (1 to 6 links, both bases, four materials), at rest, turning rigidly, with relative joint rates
//! and with angular accelerations. Zero missed, zero spurious: the lowest six eigenvalues agree
//! one by one to 1e-9, and where one method refuses a pose the other refuses it alike.
//!
//! The growth rates (followed from the system without gyroscopic terms and certified by their
//! number, or counted by the argument principle) against the sign scan of the imaginary axis
//! (in `w`) on the same chains, at poses from half to ten times the critical speed.

#[path = "support/figures.rs"]
mod figures;
#[path = "support/rng.rs"]
mod rng;

#[path = "support/reference.rs"]
mod reference;

use figures::figure;
use reference::Reference;
use transflex::{Complex, Error, Pose};
use transflex_runtime::solvers::chain::reference::SpectralMethod;

macro_rules! chains {
    ($($name:ident: $base:ident [$(($e:expr, $rho:expr, $a:expr, $l:expr)),+]),+ $(,)?) => {
        $(transflex::chain! {
            pub struct $name {
                base: $base,
                $(link(E = $e, rho = $rho, A = $a, l = $l),)+
            }
        })+
    };
}

// Aluminium, steel, titanium and a carbon-fibre composite.
chains! {
    Fixed1: fixed [(70e9, 2700.0, 1e-4, 0.9)],
    Free1: free [(210e9, 7850.0, 4e-5, 0.7)],
    Fixed2: fixed [(70e9, 2700.0, 1e-4, 1.0), (70e9, 2700.0, 1e-4, 0.6)],
    Free2: free [(110e9, 4430.0, 8e-5, 0.5), (135e9, 1600.0, 3e-5, 0.4)],
    Fixed3: fixed [(70e9, 2700.0, 1e-4, 0.7), (210e9, 7850.0, 2e-4, 0.5), (70e9, 2700.0, 5e-5, 0.4)],
    Free3: free [(135e9, 1600.0, 1e-4, 0.6), (70e9, 2700.0, 6e-5, 0.45), (210e9, 7850.0, 2e-5, 0.3)],
    Fixed4: fixed [(70e9, 2700.0, 1e-4, 0.5), (110e9, 4430.0, 9e-5, 0.45), (70e9, 2700.0, 7e-5, 0.4),
        (210e9, 7850.0, 3e-5, 0.3)],
    Free4: free [(210e9, 7850.0, 1e-4, 0.4), (70e9, 2700.0, 8e-5, 0.4), (135e9, 1600.0, 6e-5, 0.35),
        (70e9, 2700.0, 4e-5, 0.3)],
    Fixed5: fixed [(70e9, 2700.0, 1e-4, 0.45), (70e9, 2700.0, 9e-5, 0.4), (110e9, 4430.0, 8e-5, 0.35),
        (135e9, 1600.0, 6e-5, 0.3), (210e9, 7850.0, 3e-5, 0.25)],
    Free5: free [(110e9, 4430.0, 1e-4, 0.4), (70e9, 2700.0, 9e-5, 0.35), (70e9, 2700.0, 8e-5, 0.35),
        (210e9, 7850.0, 4e-5, 0.3), (135e9, 1600.0, 2e-5, 0.2)],
    Fixed6: fixed [(70e9, 2700.0, 1e-4, 0.5), (70e9, 2700.0, 9e-5, 0.45), (70e9, 2700.0, 8e-5, 0.4),
        (70e9, 2700.0, 7e-5, 0.35), (210e9, 7850.0, 3e-5, 0.3), (210e9, 7850.0, 2e-5, 0.25)],
    Free6: free [(135e9, 1600.0, 1e-4, 0.35), (110e9, 4430.0, 9e-5, 0.35), (70e9, 2700.0, 8e-5, 0.3),
        (70e9, 2700.0, 7e-5, 0.3), (210e9, 7850.0, 3e-5, 0.25), (70e9, 2700.0, 2e-5, 0.2)],
}

const MODES: usize = 6;
const POSES_PER_CHAIN: usize = 84;
const TOLERANCE: f64 = 1e-9;

/// What one chain's comparison saw.
#[derive(Default)]
struct Tally {
    compared: usize,
    refused: usize,
    worst: f64,
    /// Poses counted, followed in 1, 4 or 16 steps, searched.
    methods: [usize; 5],
}

/// A random pose of an `N`-link chain whose rigid critical speed at the pose's angles is
/// `critical`: kind 0 at rest, 1 turning rigidly, 2 with relative joint rates, 3 with angular
/// accelerations too; rates up to 0.9 of the critical speed (a few poses land past it).
fn random_pose<const N: usize>(rng: &mut rng::Rng, kind: usize, angles: [f64; N], critical: f64) -> Pose<N> {
    let mut rates = [0.0; N];
    if kind >= 1 {
        rates[0] = rng.range(-0.9, 0.9) * critical;
    }
    if kind >= 2 {
        for r in rates.iter_mut().skip(1) {
            *r = rng.range(-0.15, 0.15) * critical;
        }
    }
    let mut pose = Pose::new(angles, rates);
    if kind == 3 {
        pose =
            pose.with_accelerations(core::array::from_fn(|_| rng.range(-0.02, 0.02) * critical * critical));
    }
    pose
}

fn compare(
    chain: &str,
    pose: &str,
    got: Result<[Complex<f64>; MODES], Error>,
    want: Result<[Complex<f64>; MODES], Error>,
    tally: &mut Tally,
) {
    match (got, want) {
        (Ok(got), Ok(want)) => {
            for (m, (g, w)) in got.iter().zip(&want).enumerate() {
                let error = (g - w).norm() / w.norm();
                assert!(error <= TOLERANCE, "{chain} at {pose}, mode {m}: {g} vs {w} (search)");
                tally.worst = tally.worst.max(error);
            }
            tally.compared += 1;
        }
        (Err(got), Err(want)) => {
            assert_eq!(
                core::mem::discriminant(&got),
                core::mem::discriminant(&want),
                "{chain} at {pose}: {got:?} vs {want:?}"
            );
            tally.refused += 1;
        }
        (got, want) => panic!("{chain} at {pose}: {got:?} vs {want:?} (search)"),
    }
}

macro_rules! check_chain {
    ($chain:ident, $n:literal, $rng:expr, $total:expr) => {{
        let mut tally = Tally::default();
        for case in 0..POSES_PER_CHAIN {
            let angles: [f64; $n] = core::array::from_fn(|_| $rng.range(-3.1, 3.1));
            let critical = $chain::new().critical_speed(&angles).unwrap();
            let pose = random_pose($rng, case % 4, angles, critical);
            let got = $chain::new().eigenvalues::<MODES>(&pose);
            if let Ok(method) = Reference::<$chain, $n, { 3 * $n }>::spectral_method::<MODES>(&pose) {
                tally.methods[match method {
                    SpectralMethod::Counted => 0,
                    SpectralMethod::Followed(1) => 1,
                    SpectralMethod::Followed(4) => 2,
                    SpectralMethod::Followed(_) => 3,
                    SpectralMethod::Searched => 4,
                }] += 1;
            }
            let want = Reference::<$chain, $n, { 3 * $n }>::eigenvalues_by_search::<MODES>(&pose);
            compare(stringify!($chain), &format!("{pose:?}"), got, want, &mut tally);
        }
        eprintln!(
            "{}: {} poses compared, {} refused alike, worst {:.1e}; counted, followed in 1/4/16, searched: {:?}",
            stringify!($chain),
            tally.compared,
            tally.refused,
            tally.worst,
            tally.methods
        );
        for (t, m) in $total.methods.iter_mut().zip(tally.methods) {
            *t += m;
        }
        $total.compared += tally.compared;
        $total.refused += tally.refused;
        $total.worst = $total.worst.max(tally.worst);
    }};
}

#[test]
fn counting_and_following_agree_with_the_search_on_1008_random_poses() {
    let mut rng = rng::Rng(20261213);
    let rng = &mut rng;
    let mut total = Tally::default();
    check_chain!(Fixed1, 1, rng, total);
    check_chain!(Free1, 1, rng, total);
    check_chain!(Fixed2, 2, rng, total);
    check_chain!(Free2, 2, rng, total);
    check_chain!(Fixed3, 3, rng, total);
    check_chain!(Free3, 3, rng, total);
    check_chain!(Fixed4, 4, rng, total);
    check_chain!(Free4, 4, rng, total);
    check_chain!(Fixed5, 5, rng, total);
    check_chain!(Free5, 5, rng, total);
    check_chain!(Fixed6, 6, rng, total);
    check_chain!(Free6, 6, rng, total);
    eprintln!(
        "all: {} compared, {} refused alike, worst {:.1e}; counted, followed in 1/4/16, searched: {:?}",
        total.compared, total.refused, total.worst, total.methods
    );
    figure("spectral_methods.eigenvalues.compared", total.compared);
    figure("spectral_methods.eigenvalues.refused", total.refused);
    figure("spectral_methods.eigenvalues.worst", format!("{:.1e}", total.worst));
    figure("spectral_methods.eigenvalues.counted", total.methods[0]);
    figure("spectral_methods.eigenvalues.followed_in_one_step", total.methods[1]);
    figure("spectral_methods.eigenvalues.followed_in_more", total.methods[2] + total.methods[3]);
    figure("spectral_methods.eigenvalues.searched", total.methods[4]);
    assert_eq!(total.compared + total.refused, 12 * POSES_PER_CHAIN);
    // Most poses are answered: the comparison is of spectra, not of refusals.
    assert!(total.compared > 900, "{}", total.compared);
}

/// What the comparison of the growth rates saw: poses, poses with rates, rates, the worst
/// relative difference, rates the count found that the scan missed.
#[derive(Default, Debug)]
struct GrowthTally {
    poses: usize,
    unstable: usize,
    rates: usize,
    worst: f64,
    unseen_by_scan: usize,
}

/// The growth rates of a pose by the count and by the scan: every rate the scan finds is one
/// the count finds (to 1e-9 relative); the count may find more only where the scan cannot see
/// them (two rates closer than its step, or a double one: each seen by the count twice).
fn compare_growth(chain: &str, pose: &str, got: &[f64], want: &[f64], tally: &mut GrowthTally) {
    let mut unmatched: Vec<f64> = got.to_vec();
    for w in want {
        let best = unmatched
            .iter()
            .enumerate()
            .map(|(i, g)| (i, (g - w).abs() / w.abs().max(1e-300)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let Some((i, error)) = best else {
            panic!("{chain} at {pose}: the scan's rate {w} not counted ({got:?})")
        };
        assert!(error <= TOLERANCE, "{chain} at {pose}: {got:?} vs {want:?} (scan)");
        tally.worst = tally.worst.max(error);
        unmatched.swap_remove(i);
    }
    // Rates unseen by the scan come in pairs closer than its step (or a double rate).
    assert!(unmatched.len().is_multiple_of(2), "{chain} at {pose}: {got:?} vs {want:?} (scan)");
    tally.unseen_by_scan += unmatched.len();
    tally.poses += 1;
    tally.unstable += usize::from(!got.is_empty());
    tally.rates += got.len();
}

macro_rules! check_growth {
    ($chain:ident, $n:literal, $rng:expr, $total:expr) => {{
        for case in 0..GROWTH_POSES_PER_CHAIN {
            let angles: [f64; $n] = core::array::from_fn(|_| $rng.range(-3.1, 3.1));
            let critical = $chain::new().critical_speed(&angles).unwrap();
            let mut pose = random_pose($rng, case % 4, angles, critical);
            // From half to ten times the critical speed, log-uniform: most poses past it, some
            // far past.
            let boost = 0.5 * 20.0f64.powf($rng.next());
            pose.rates = pose.rates.map(|r| r * boost);
            let (mut got, mut want) = ([0.0; 64], [0.0; 64]);
            let n_got =
                $chain::new().growth_rates(&pose, &mut got).unwrap_or_else(|e| panic!("{pose:?}: {e}"));
            let n_want = Reference::<$chain, $n, { 3 * $n }>::growth_rates_by_scan(&pose, &mut want).unwrap();
            assert!(n_got <= 64 && n_want <= 64);
            compare_growth(
                stringify!($chain),
                &format!("{pose:?}"),
                &got[..n_got],
                &want[..n_want],
                &mut $total,
            );
        }
    }};
}

const GROWTH_POSES_PER_CHAIN: usize = 40;

#[test]
fn growth_rates_by_the_count_agree_with_the_scan_on_480_random_poses() {
    let mut rng = rng::Rng(20261214);
    let rng = &mut rng;
    let mut total = GrowthTally::default();
    check_growth!(Fixed2, 2, rng, total);
    check_growth!(Free2, 2, rng, total);
    check_growth!(Fixed3, 3, rng, total);
    check_growth!(Free3, 3, rng, total);
    check_growth!(Fixed4, 4, rng, total);
    check_growth!(Free4, 4, rng, total);
    check_growth!(Fixed5, 5, rng, total);
    check_growth!(Free5, 5, rng, total);
    check_growth!(Fixed6, 6, rng, total);
    check_growth!(Free6, 6, rng, total);
    check_growth!(Fixed1, 1, rng, total);
    check_growth!(Free1, 1, rng, total);
    eprintln!("growth rates: {total:?}");
    figure("spectral_methods.growth_rates.poses", total.poses);
    figure("spectral_methods.growth_rates.unstable", total.unstable);
    figure("spectral_methods.growth_rates.rates", total.rates);
    figure("spectral_methods.growth_rates.worst", format!("{:.1e}", total.worst));
    figure("spectral_methods.growth_rates.unseen_by_scan", total.unseen_by_scan);
    assert_eq!(total.poses, 12 * GROWTH_POSES_PER_CHAIN);
    // The comparison is of rates, not of stable poses.
    assert!(total.unstable > 100, "{total:?}");
}

/// What the comparison of the stability verdicts saw: poses above the divergence bound, refused
/// by both, answered by both.
#[derive(Default, Debug)]
struct VerdictTally {
    poses: usize,
    refused: usize,
    answered: usize,
}

macro_rules! check_verdicts {
    ($chain:ident, $n:literal, $rng:expr, $total:expr) => {{
        for case in 0..VERDICT_POSES_PER_CHAIN {
            let angles: [f64; $n] = core::array::from_fn(|_| $rng.range(-3.1, 3.1));
            let critical = $chain::new().critical_speed(&angles).unwrap();
            // Relative rates, and accelerations in every other pose; across the critical speed.
            let mut pose = random_pose($rng, 2 + case % 2, angles, critical);
            let boost = $rng.range(0.9, 2.2);
            pose.rates = pose.rates.map(|r| r * boost);
            let counted = $chain::new().receptance(&pose, 1.0).err();
            let scanned = Reference::<$chain, $n, { 3 * $n }>::check_stable_by_scan(&pose).err();
            assert!(
                matches!(counted, None | Some(Error::PastCriticalSpeed { .. })),
                "{} at {pose:?}: {counted:?}",
                stringify!($chain)
            );
            assert_eq!(
                counted.is_some(),
                scanned.is_some(),
                "{} at {pose:?}: {counted:?} vs {scanned:?}",
                stringify!($chain)
            );
            $total.poses += 1;
            if counted.is_some() {
                $total.refused += 1;
            } else {
                $total.answered += 1;
            }
        }
    }};
}

const VERDICT_POSES_PER_CHAIN: usize = 40;

/// The stability test of a non-conservative pose (relative rates, accelerations) by the count
/// of the static characteristic function's real zeros in the square rate against the scan in
/// rate (the reference), at 400 random poses of the chains of two links and more across their
/// critical speeds: the same verdict at every pose.
#[test]
fn stability_by_the_count_agrees_with_the_scan_on_400_random_poses() {
    let mut rng = rng::Rng(20261215);
    let rng = &mut rng;
    let mut total = VerdictTally::default();
    check_verdicts!(Fixed2, 2, rng, total);
    check_verdicts!(Free2, 2, rng, total);
    check_verdicts!(Fixed3, 3, rng, total);
    check_verdicts!(Free3, 3, rng, total);
    check_verdicts!(Fixed4, 4, rng, total);
    check_verdicts!(Free4, 4, rng, total);
    check_verdicts!(Fixed5, 5, rng, total);
    check_verdicts!(Free5, 5, rng, total);
    check_verdicts!(Fixed6, 6, rng, total);
    check_verdicts!(Free6, 6, rng, total);
    eprintln!("stability verdicts: {total:?}");
    figure("spectral_methods.stability.poses", total.poses);
    figure("spectral_methods.stability.refused", total.refused);
    figure("spectral_methods.stability.answered", total.answered);
    assert_eq!(total.poses, 10 * VERDICT_POSES_PER_CHAIN);
    assert!(total.refused > 50 && total.answered > 50, "{total:?}");
}
