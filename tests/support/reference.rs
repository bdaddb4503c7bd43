//! The independent reference paths of the solvers (the runtime's `reference` feature, which the
//! tests and benchmarks enable): for a chain `C` of `N` links and `D = 3 N` unknowns.

use core::marker::PhantomData;

use transflex::{Chain, Complex, Error, Pose};
use transflex_runtime::solvers::chain::reference;

/// The reference paths of the chain `C`.
pub struct Reference<C, const N: usize, const D: usize>(PhantomData<C>);

#[allow(dead_code, reason = "each test binary uses some of them")]
impl<C: Chain<N>, const N: usize, const D: usize> Reference<C, N, D> {
    /// `receptance` from the whole `3N x 3N` system, without the transfer solve.
    pub fn receptance_whole_system(
        pose: &Pose<N, C::Scalar>,
        w: C::Scalar,
    ) -> Result<Complex<C::Scalar>, Error> {
        reference::receptance_whole_system::<N, D, C::Scalar, C::Derived>(pose, w)
    }

    /// `eigenvalues` by the search of the complex plane alone.
    pub fn eigenvalues_by_search<const M: usize>(
        pose: &Pose<N, C::Scalar>,
    ) -> Result<[Complex<C::Scalar>; M], Error> {
        reference::eigenvalues_by_search::<N, D, M, C::Scalar, C::Derived>(pose)
    }

    /// How `eigenvalues::<M>` finds the free vibrations at `pose`.
    pub fn spectral_method<const M: usize>(
        pose: &Pose<N, C::Scalar>,
    ) -> Result<reference::SpectralMethod, Error> {
        reference::spectral_method::<N, D, M, C::Scalar, C::Derived>(pose)
    }

    /// `growth_rates` by the sign scan of the imaginary axis alone.
    pub fn growth_rates_by_scan(pose: &Pose<N, C::Scalar>, out: &mut [C::Scalar]) -> Result<usize, Error> {
        reference::growth_rates_by_scan::<N, D, C::Scalar, C::Derived>(pose, out)
    }

    /// The stability verdict with the scan in rate for a non-conservative pose.
    pub fn check_stable_by_scan(pose: &Pose<N, C::Scalar>) -> Result<(), Error> {
        reference::check_stable_by_scan::<N, D, C::Scalar, C::Derived>(pose)
    }

    /// Whether the macro found the chain's coefficients the products of its serial factors (the
    /// solvers then take the transfer solve).
    pub const SERIAL: bool = <C::Derived as transflex::__private::Coupled<N>>::SERIAL;
}
