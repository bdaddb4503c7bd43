//! The scalar of a computation, `f64` or `f32`: what the pose, the frequency and every result of
//! a solver are given in.

use core::fmt;
use core::ops::{Add, Div, Mul, Neg, Sub};

use crate::results::{LinkField, LinkSteadyState, Modes, SpectralMethod, SteadyState};
use crate::simulation::{Damping, Start, State};
use crate::traits::{Coupled, DerivedChain, DerivedLink, Rod};
use crate::{Complex, Error, Link, Point, Pose};

/// `f64` or `f32` (sealed). The generated solvers are generic over it: a pose and frequency in
/// `f32` run every computation in single precision, for the FPU of a Cortex-M4F.
pub trait Real:
    Copy
    + PartialOrd
    + fmt::Debug
    + fmt::Display
    + fmt::LowerExp
    + num_traits::Num
    + Default
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + sealed::Sealed
    + 'static
{
    /// Zero.
    const ZERO: Self;
    /// The machine epsilon: the gap between 1 and the next value.
    const EPSILON: Self;
    /// `(sin x, cos x)`.
    fn sin_cos(self) -> (Self, Self);
    /// Whether the value is neither infinite nor NaN.
    fn is_finite(self) -> bool;
    /// The value in `f64` (exact).
    fn to_f64(self) -> f64;
    /// `x` rounded to this scalar.
    fn from_f64(x: f64) -> Self;

    // The solvers of this precision, called by the generated methods and the results' methods.
    #[doc(hidden)]
    fn field_value(field: &LinkField<Self>, l: Self, s: Self) -> Complex<Self>;
    #[doc(hidden)]
    fn steady_at(state: &LinkSteadyState<Self>, s: Self) -> (Self, Self);
    #[doc(hidden)]
    fn receptance<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        w: Self,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn receptance_whole_system<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        w: Self,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn point_receptance<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        w: Self,
        at: Point,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn natural_frequencies<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<[Self; M], Error>;
    #[doc(hidden)]
    fn eigenvalues<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<[Complex<Self>; M], Error>;
    #[doc(hidden)]
    fn eigenvalues_by_search<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<[Complex<Self>; M], Error>;
    #[doc(hidden)]
    fn spectral_method<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<SpectralMethod, Error>;
    #[doc(hidden)]
    fn modes<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<Modes<N, M, Self>, Error>;
    #[doc(hidden)]
    fn mode_shape<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        mode: usize,
        at: Point,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn growth_rates<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        out: &mut [Self],
    ) -> Result<usize, Error>;
    #[doc(hidden)]
    fn growth_rates_by_scan<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        out: &mut [Self],
    ) -> Result<usize, Error>;
    #[doc(hidden)]
    fn check_stable_by_scan<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<(), Error>;
    #[doc(hidden)]
    fn critical_speed<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        angles: &[Self; N],
    ) -> Result<Self, Error>;
    #[doc(hidden)]
    fn steady_state<const N: usize, const D: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<SteadyState<N, Self>, Error>;
    #[doc(hidden)]
    fn rod_receptance<const N: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
        w: Self,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn rod_point_receptance<const N: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
        w: Self,
        s: f64,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn rod_natural_frequencies<const N: usize, const M: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<[Self; M], Error>;
    #[doc(hidden)]
    fn rod_mode_shape<const N: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
        mode: usize,
        s: f64,
    ) -> Result<Complex<Self>, Error>;
    #[doc(hidden)]
    fn rod_modes<const N: usize, const M: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
        link: Link,
    ) -> Result<Modes<1, M, Self>, Error>;
    #[doc(hidden)]
    fn rod_growth_rates<const N: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
        out: &mut [Self],
    ) -> Result<usize, Error>;
    #[doc(hidden)]
    fn rod_steady_state<const N: usize, L: DerivedLink<N>>(
        pose: &Pose<N, Self>,
    ) -> Result<LinkSteadyState<Self>, Error>;
    #[doc(hidden)]
    fn simulation_start<const N: usize, const M: usize, Ch: DerivedChain<N>>(
        pose: &Pose<N, Self>,
        start: Start<N, M, Self>,
        damping: Damping<Self>,
    ) -> Result<State<N, M, Self>, Error>;
    #[doc(hidden)]
    fn simulation_step<const N: usize, const M: usize, Ch: DerivedChain<N>>(
        state: &mut State<N, M, Self>,
        dt: Self,
        pose: &Pose<N, Self>,
        forces: &[Self; N],
    ) -> Result<(), Error>;
    #[doc(hidden)]
    fn simulation_energy<const N: usize, const M: usize, Ch: DerivedChain<N>>(
        state: &State<N, M, Self>,
    ) -> Self;
    #[doc(hidden)]
    fn simulation_root_forces<const N: usize, const M: usize, Ch: DerivedChain<N>>(
        state: &State<N, M, Self>,
    ) -> [Self; N];
    #[doc(hidden)]
    fn simulation_apply<const N: usize, const M: usize, Ch: DerivedChain<N>>(
        state: &mut State<N, M, Self>,
        forces: &[Self; N],
    ) -> Result<(), Error>;
}

/// `Err(NonFinite)` where the chain's derivation in `T` left a constant out of `T`'s range.
fn representable<const N: usize, T, Ch: Coupled<N, T>>() -> Result<(), Error> {
    if Ch::REPRESENTABLE { Ok(()) } else { Err(Error::NonFinite { what: OUT_OF_RANGE }) }
}

/// [`representable`] for one link.
fn representable_link<const N: usize, T, L: Rod<N, T>>() -> Result<(), Error> {
    if L::REPRESENTABLE { Ok(()) } else { Err(Error::NonFinite { what: OUT_OF_RANGE }) }
}

/// What a chain whose constants leave `f32`'s range reports when solved in `f32`.
const OUT_OF_RANGE: &str =
    "a derived constant of the chain in this scalar (outside f32's range: solve in f64)";

/// The dispatch of [`Real`]'s solvers to one precision's module.
macro_rules! solvers {
    ($m:ident) => {
        fn field_value(field: &LinkField<Self>, l: Self, s: Self) -> Complex<Self> {
            field.value(l, s)
        }
        fn steady_at(state: &LinkSteadyState<Self>, s: Self) -> (Self, Self) {
            state.at(s)
        }
        #[inline(always)]
        fn receptance<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            w: Self,
        ) -> Result<Complex<Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::receptance::<N, D, Ch>(pose, w)
        }
        fn receptance_whole_system<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            w: Self,
        ) -> Result<Complex<Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::receptance_whole_system::<N, D, Ch>(pose, w)
        }
        fn point_receptance<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            w: Self,
            at: Point,
        ) -> Result<Complex<Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::point_receptance::<N, D, Ch>(pose, w, at)
        }
        fn natural_frequencies<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<[Self; M], Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::natural_frequencies::<N, D, M, Ch>(pose)
        }
        fn eigenvalues<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<[Complex<Self>; M], Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::eigenvalues::<N, D, M, Ch>(pose)
        }
        fn eigenvalues_by_search<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<[Complex<Self>; M], Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::eigenvalues_by_search::<N, D, M, Ch>(pose)
        }
        fn spectral_method<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<SpectralMethod, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::spectral_method::<N, D, M, Ch>(pose)
        }
        fn modes<const N: usize, const D: usize, const M: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<Modes<N, M, Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::modes::<N, D, M, Ch>(pose)
        }
        fn mode_shape<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            mode: usize,
            at: Point,
        ) -> Result<Complex<Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::mode_shape::<N, D, Ch>(pose, mode, at)
        }
        fn growth_rates<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            out: &mut [Self],
        ) -> Result<usize, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::growth_rates::<N, D, Ch>(pose, out)
        }
        fn growth_rates_by_scan<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            out: &mut [Self],
        ) -> Result<usize, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::growth_rates_by_scan::<N, D, Ch>(pose, out)
        }
        fn check_stable_by_scan<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<(), Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::check_stable_by_scan::<N, D, Ch>(pose)
        }
        fn critical_speed<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            angles: &[Self; N],
        ) -> Result<Self, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::critical_speed::<N, D, Ch>(angles)
        }
        fn steady_state<const N: usize, const D: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<SteadyState<N, Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::$m::chain::steady_state::<N, D, Ch>(pose)
        }
        fn rod_receptance<const N: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
            w: Self,
        ) -> Result<Complex<Self>, Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::receptance::<N, L>(pose, w)
        }
        fn rod_point_receptance<const N: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
            w: Self,
            s: f64,
        ) -> Result<Complex<Self>, Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::point_receptance::<N, L>(pose, w, Self::from_f64(s))
        }
        fn rod_natural_frequencies<const N: usize, const M: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<[Self; M], Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::natural_frequencies::<N, M, L>(pose)
        }
        fn rod_mode_shape<const N: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
            mode: usize,
            s: f64,
        ) -> Result<Complex<Self>, Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::mode_shape::<N, L>(pose, mode, Self::from_f64(s))
        }
        fn rod_modes<const N: usize, const M: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
            link: Link,
        ) -> Result<Modes<1, M, Self>, Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::link_modes::<N, M, L>(pose, link)
        }
        fn rod_growth_rates<const N: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
            out: &mut [Self],
        ) -> Result<usize, Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::growth_rates::<N, L>(pose, out)
        }
        fn rod_steady_state<const N: usize, L: DerivedLink<N>>(
            pose: &Pose<N, Self>,
        ) -> Result<LinkSteadyState<Self>, Error> {
            representable_link::<N, Self, L>()?;
            crate::$m::rod::steady_state::<N, L>(pose)
        }
        fn simulation_start<const N: usize, const M: usize, Ch: DerivedChain<N>>(
            pose: &Pose<N, Self>,
            start: Start<N, M, Self>,
            damping: Damping<Self>,
        ) -> Result<State<N, M, Self>, Error> {
            representable::<N, Self, Ch>()?;
            crate::simulation::start::<N, M, Self, Ch>(pose, start, damping)
        }
        fn simulation_step<const N: usize, const M: usize, Ch: DerivedChain<N>>(
            state: &mut State<N, M, Self>,
            dt: Self,
            pose: &Pose<N, Self>,
            forces: &[Self; N],
        ) -> Result<(), Error> {
            crate::simulation::step::<N, M, Self, Ch>(state, dt, pose, forces)
        }
        fn simulation_energy<const N: usize, const M: usize, Ch: DerivedChain<N>>(
            state: &State<N, M, Self>,
        ) -> Self {
            crate::simulation::energy_integral::<N, M, Self, Ch>(state)
        }
        fn simulation_root_forces<const N: usize, const M: usize, Ch: DerivedChain<N>>(
            state: &State<N, M, Self>,
        ) -> [Self; N] {
            crate::simulation::root_forces::<N, M, Self, Ch>(state)
        }
        fn simulation_apply<const N: usize, const M: usize, Ch: DerivedChain<N>>(
            state: &mut State<N, M, Self>,
            forces: &[Self; N],
        ) -> Result<(), Error> {
            crate::simulation::apply::<N, M, Self, Ch>(state, forces)
        }
        fn sin_cos(self) -> (Self, Self) {
            crate::$m::float::sin_cos(self)
        }
    };
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for f32 {}
}

impl Real for f64 {
    const ZERO: Self = 0.0;
    const EPSILON: Self = f64::EPSILON;
    #[inline]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn from_f64(x: f64) -> Self {
        x
    }
    solvers!(double);
}

impl Real for f32 {
    const ZERO: Self = 0.0;
    const EPSILON: Self = f32::EPSILON;
    #[inline]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline]
    fn from_f64(x: f64) -> Self {
        x as f32
    }
    solvers!(single);
}
