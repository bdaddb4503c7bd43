//! The trial functions of one link and their integrals over `[0, l]`, in closed form.
//!
//! A link pinned at its base (`U(0) = 0`) takes `s / l` and the fixed-free rod's modes
//! `sin(kappa_j s)`, `kappa_j = (2j - 1) pi / (2l)`; a link sliding at its base (`U'(0) = 0`)
//! takes `1`, `(s / l)^2` and the free-free rod's modes `cos(mu_n s)`, `mu_n = n pi / l`. The
//! modes alone all have `U'(l) = 0`, so a tip force would enter only through the weak form's
//! boundary term and the tip's response would converge like `1 / M`; the first non-modal
//! function (`s / l`, `(s / l)^2`) has a slope at the tip and carries the quasi-static part of
//! the tip force exactly. A link held at its base by a spring (`E A U'(0) = k U(0)`, natural
//! too) takes the sliding family with `s / l` after `1`: the only function with a slope at the
//! base, which the spring's force needs (without it the base's displacement converges like
//! `1 / M` as well).

use crate::Real;

/// Which end conditions a link's trial functions satisfy.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Family {
    /// `U(0) = 0`: `s / l`, then `sin(kappa_j s)`.
    Pinned,
    /// `U'(0) = 0` (natural): `1`, `(s / l)^2`, then `cos(mu_n s)`.
    Sliding,
    /// `E A U'(0) = k U(0)` (natural, a base spring): `1`, `s / l`, `(s / l)^2`, then
    /// `cos(mu_n s)`: `s / l` carries the base's slope, which every other function lacks.
    Spring,
}

/// What a trial function is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind<T> {
    /// `(s / l)^p`.
    Power(u8),
    /// `sin(k s)`.
    Sine(T),
    /// `cos(k s)`.
    Cosine(T),
}

/// One link's `M` trial functions `phi_j` and the integrals the discretised equations take.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LinkBasis<const M: usize, T> {
    length: T,
    kinds: [Kind<T>; M],
    /// `phi_j(0)`.
    pub(crate) base: [T; M],
    /// `phi_j(l)`.
    pub(crate) tip: [T; M],
    /// `int phi_j ds`.
    pub(crate) integral: [T; M],
    /// `int s phi_j ds`.
    pub(crate) moment: [T; M],
    /// `int phi_i phi_j ds`.
    pub(crate) mass: [[T; M]; M],
    /// `int phi_i' phi_j' ds`, and a base spring's `sigma phi_i(0) phi_j(0)`: the elastic energy's
    /// form over `E A`.
    pub(crate) stiffness: [[T; M]; M],
}

/// `(-1)^n`.
fn alternating<T: Real>(n: usize) -> T {
    if n.is_multiple_of(2) { T::one() } else { -T::one() }
}

impl<const M: usize, T: Real> LinkBasis<M, T> {
    pub(crate) fn new(family: Family, length: T) -> Self {
        let l = length;
        let f = T::from_f64;
        let pi = f(core::f64::consts::PI);
        // j-th function: its kind, and for the trigonometric ones their index n (from 1).
        let kinds: [Kind<T>; M] = core::array::from_fn(|j| match family {
            Family::Pinned if j == 0 => Kind::Power(1),
            Family::Pinned => Kind::Sine(f((2 * j - 1) as f64) * pi / (f(2.0) * l)),
            Family::Sliding if j < 2 => Kind::Power(2 * j as u8),
            Family::Sliding => Kind::Cosine(f((j - 1) as f64) * pi / l),
            Family::Spring if j < 3 => Kind::Power(j as u8),
            Family::Spring => Kind::Cosine(f((j - 2) as f64) * pi / l),
        });
        // The index n of sin((2n-1) pi s / 2l) or cos(n pi s / l).
        let n = |j: usize| match family {
            Family::Pinned => j,
            Family::Sliding => j - 1,
            Family::Spring => j - 2,
        };
        let sign = |j: usize| -> T {
            match family {
                Family::Pinned => alternating(n(j) + 1),
                Family::Sliding | Family::Spring => alternating(n(j)),
            }
        };
        let base = core::array::from_fn(|j| match kinds[j] {
            Kind::Power(0) | Kind::Cosine(_) => T::one(),
            Kind::Power(_) | Kind::Sine(_) => T::ZERO,
        });
        let tip = core::array::from_fn(|j| match kinds[j] {
            Kind::Power(_) => T::one(),
            _ => sign(j),
        });
        let integral = core::array::from_fn(|j| match kinds[j] {
            Kind::Power(p) => l / f(f64::from(p) + 1.0),
            Kind::Sine(k) => T::one() / k,
            Kind::Cosine(_) => T::ZERO,
        });
        let moment = core::array::from_fn(|j| match kinds[j] {
            Kind::Power(p) => l * l / f(f64::from(p) + 2.0),
            Kind::Sine(k) => sign(j) / (k * k),
            Kind::Cosine(k) => (sign(j) - T::one()) / (k * k),
        });
        let half = f(0.5);
        let pair = |i: usize, j: usize| -> (T, T) {
            match (kinds[i], kinds[j]) {
                (Kind::Power(p), Kind::Power(q)) => {
                    let (p, q) = (f64::from(p), f64::from(q));
                    let slope = if p == 0.0 || q == 0.0 { T::ZERO } else { f(p * q / (p + q - 1.0)) / l };
                    (l / f(p + q + 1.0), slope)
                }
                (Kind::Power(p), Kind::Sine(k)) | (Kind::Sine(k), Kind::Power(p)) => {
                    // s / l against sin(k s): int s sin = sign / k^2; slopes (1/l) sin(k l).
                    debug_assert!(p == 1);
                    let s = sign(if let Kind::Sine(_) = kinds[i] { i } else { j });
                    (s / (l * k * k), s / l)
                }
                (Kind::Power(p), Kind::Cosine(k)) | (Kind::Cosine(k), Kind::Power(p)) => {
                    let s = sign(if let Kind::Cosine(_) = kinds[i] { i } else { j });
                    if p == 0 {
                        (T::ZERO, T::ZERO)
                    } else if p == 1 {
                        // s / l against cos(k s): int s cos = (sign - 1) / k^2; the slopes'
                        // (1 / l)(-k sin(k s)) integrate to (sign - 1) / l.
                        ((s - T::one()) / (l * k * k), (s - T::one()) / l)
                    } else {
                        // (s / l)^2 against cos(k s): int s^2 cos = 2 l sign / k^2; the slopes'
                        // (2 s / l^2)(-k sin(k s)) integrate to 2 sign / l.
                        (f(2.0) * s / (l * k * k), f(2.0) * s / l)
                    }
                }
                (Kind::Sine(k), Kind::Sine(_)) | (Kind::Cosine(k), Kind::Cosine(_)) => {
                    if i == j {
                        (half * l, half * l * k * k)
                    } else {
                        (T::ZERO, T::ZERO)
                    }
                }
                _ => unreachable_pair(),
            }
        };
        let mass = core::array::from_fn(|i| core::array::from_fn(|j| pair(i, j).0));
        let stiffness = core::array::from_fn(|i| core::array::from_fn(|j| pair(i, j).1));
        LinkBasis { length, kinds, base, tip, integral, moment, mass, stiffness }
    }

    /// The basis of a link whose base a spring holds, `E A U'(0) = k U(0)`, `sigma = k / (E A)`:
    /// the spring's energy `k U(0)^2 / 2` joins the stiffness form (the weak form's base term
    /// `E A phi_i(0) U'(0)`).
    pub(crate) fn held_by_spring(mut self, sigma: T) -> Self {
        for i in 0..M {
            for j in 0..M {
                self.stiffness[i][j] += sigma * self.base[i] * self.base[j];
            }
        }
        self
    }

    /// `(phi_j(s), phi_j'(s))` at `0 <= s <= l`.
    pub(crate) fn at(&self, s: T) -> [(T, T); M] {
        let l = self.length;
        core::array::from_fn(|j| match self.kinds[j] {
            Kind::Power(0) => (T::one(), T::ZERO),
            Kind::Power(1) => (s / l, T::one() / l),
            Kind::Power(_) => (s * s / (l * l), T::from_f64(2.0) * s / (l * l)),
            Kind::Sine(k) => {
                let (sin, cos) = (k * s).sin_cos();
                (sin, k * cos)
            }
            Kind::Cosine(k) => {
                let (sin, cos) = (k * s).sin_cos();
                (cos, -(k * sin))
            }
        })
    }
}

/// A sine and a cosine family never meet in one link.
#[cold]
fn unreachable_pair<T: Real>() -> (T, T) {
    (T::ZERO, T::ZERO)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every closed-form integral against composite Simpson's rule on the functions themselves.
    #[test]
    fn integrals_match_quadrature() {
        for family in [Family::Pinned, Family::Sliding, Family::Spring] {
            let l = 0.7;
            let b = LinkBasis::<6, f64>::new(family, l);
            let n = 4000;
            let h = l / n as f64;
            let weight = |i: usize| {
                if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                }
            };
            let mut integral = [0.0; 6];
            let mut moment = [0.0; 6];
            let mut mass = [[0.0; 6]; 6];
            let mut stiffness = [[0.0; 6]; 6];
            for i in 0..=n {
                let s = i as f64 * h;
                let w = weight(i) * h / 3.0;
                let v = b.at(s);
                for a in 0..6 {
                    integral[a] += w * v[a].0;
                    moment[a] += w * s * v[a].0;
                    for c in 0..6 {
                        mass[a][c] += w * v[a].0 * v[c].0;
                        stiffness[a][c] += w * v[a].1 * v[c].1;
                    }
                }
            }
            let (root, tip) = (b.at(0.0), b.at(l));
            for a in 0..6 {
                assert!((tip[a].0 - b.tip[a]).abs() < 1e-12, "{family:?} tip {a}");
                assert_eq!(root[a].0, b.base[a], "{family:?} base {a}");
                assert!((integral[a] - b.integral[a]).abs() < 1e-10, "{family:?} integral {a}");
                assert!((moment[a] - b.moment[a]).abs() < 1e-10, "{family:?} moment {a}");
                for c in 0..6 {
                    assert!((mass[a][c] - b.mass[a][c]).abs() < 1e-10, "{family:?} mass {a} {c}");
                    assert!(
                        (stiffness[a][c] - b.stiffness[a][c]).abs() < 1e-8,
                        "{family:?} stiffness {a} {c}"
                    );
                }
            }
            // The base condition of the family: a spring's is natural, one function has a slope.
            for (value, slope) in root {
                match family {
                    Family::Pinned => assert_eq!(value, 0.0),
                    Family::Sliding => assert_eq!(slope, 0.0),
                    Family::Spring => {}
                }
            }
            if family == Family::Spring {
                assert_eq!(root.iter().filter(|(_, slope)| *slope != 0.0).count(), 1);
            }
        }
    }
}
