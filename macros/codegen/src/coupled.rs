//! The coupled chain in the frequency domain, read off the derived equations.
//!
//! For `u = U e^{iwt}` every time derivative becomes a factor `i w`. Link `k` then obeys
//! `U_k'' + k_k^2 U_k = G_k`, with the uniform load `G_k` of its base acceleration linear in the
//! tip values `T_m = U_m(l_m)` of the inner links; its base condition is the chain's (link 1) or
//! `U_k(0) = 0` (the compatibility at its joint), and the force balance at the tip of every link
//! `j` is linear in `U_j'(l_j)`, the integrals `int_0^{l_k} U_k ds` of the outer links and the tip
//! values. This module collects those coefficients; they are complex polynomials in `i w` whose
//! real and imaginary parts the emitter writes out.

use crate::derived::{JointBalance, LinkDerivation};
use crate::symbolic::{At, Expr, ExprMap, Node, Param, Sym, simplify};
use crate::symbols::{Equation, factor_common, field, field_free, param};

/// How a coefficient or a serial factor is laid out, named as the runtime's types
/// (`transflex_runtime::derived::PolyVector`, ...): an entry per link, per pair of links or per
/// link and plane component, each a polynomial `c0 + c1 (i w) + c2 (i w)^2` or a real number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// A polynomial in `i w` per link.
    PolyVector,
    /// A polynomial in `i w` per pair of links.
    PolySquare,
    /// A plane vector of polynomials in `i w` per link.
    PolyPair,
    /// A number per link.
    RealVector,
    /// A number per pair of links.
    RealSquare,
    /// A plane vector per link.
    RealPair,
}

impl Layout {
    /// Whether each entry is a polynomial in `i w` (three real coefficients).
    pub fn polynomial(self) -> bool {
        matches!(self, Layout::PolyVector | Layout::PolySquare | Layout::PolyPair)
    }

    /// How many entries one link's row holds where it is a row: `n` for a square, 2 for a plane
    /// vector (`None`: one entry per link).
    pub fn row(self, n: usize) -> Option<usize> {
        match self {
            Layout::PolyVector | Layout::RealVector => None,
            Layout::PolySquare | Layout::RealSquare => Some(n),
            Layout::PolyPair | Layout::RealPair => Some(2),
        }
    }
}

/// One named field of [`Coefficients`] or [`SerialFactors`]: its entries row-major.
pub struct NamedEntries {
    /// The runtime's field name.
    pub name: &'static str,
    /// What it is, for diagnostics.
    pub what: &'static str,
    /// Its layout.
    pub layout: Layout,
    /// Its entries, link by link (and row by row).
    pub entries: Vec<Expr>,
}

/// The entries of a field, row-major.
trait Entries {
    fn flat(&self) -> Vec<Expr>;
}

impl Entries for Vec<Expr> {
    fn flat(&self) -> Vec<Expr> {
        self.clone()
    }
}

impl Entries for Vec<Vec<Expr>> {
    fn flat(&self) -> Vec<Expr> {
        self.iter().flatten().cloned().collect()
    }
}

impl Entries for Vec<[Expr; 2]> {
    fn flat(&self) -> Vec<Expr> {
        self.iter().flatten().cloned().collect()
    }
}

/// The type holding the expressions of a layout.
macro_rules! entries {
    (PolyVector) => { Vec<Expr> };
    (RealVector) => { Vec<Expr> };
    (PolySquare) => { Vec<Vec<Expr>> };
    (RealSquare) => { Vec<Vec<Expr>> };
    (PolyPair) => { Vec<[Expr; 2]> };
    (RealPair) => { Vec<[Expr; 2]> };
}

/// A struct of the expressions of one of the runtime's lists, a field per entry of the list.
macro_rules! named_fields {
    ($(#[$struct_doc:meta])* $name:ident; $($(#[$doc:meta])* $field:ident: $layout:ident, $what:literal;)*) => {
        $(#[$struct_doc])*
        #[derive(Clone, Debug)]
        pub struct $name {
            $($(#[$doc])* pub $field: entries!($layout),)*
        }

        impl $name {
            /// Every field, in the list's order.
            pub fn fields(&self) -> Vec<NamedEntries> {
                vec![$(NamedEntries {
                    name: stringify!($field),
                    what: $what,
                    layout: Layout::$layout,
                    entries: Entries::flat(&self.$field),
                }),*]
            }
        }
    };
}

macro_rules! coefficients_struct {
    ($($list:tt)*) => {
        named_fields! {
            /// The coefficients of the coupled frequency-domain system as derived (indices from
            /// 0): the runtime's `Coefficients`, field by field, from the one list both are made
            /// of (`transflex_runtime::coupled_coefficients!`).
            Coefficients; $($list)*
        }
    };
}
transflex_runtime::coupled_coefficients!(coefficients_struct);

macro_rules! serial_struct {
    ($($list:tt)*) => {
        named_fields! {
            /// Per link `k`, the vectors every coupling coefficient of a serial chain is a product
            /// of, in the first link's frame, and its wave number: the runtime's `Serial`, from
            /// `transflex_runtime::serial_factors!`. The base load of link `k` is
            /// `rho_k / E_k e_k . sum_{m<k} a_m T_m`; the force balance at tip `j` projects the outer
            /// links' inertia `sum_{k>j} rho_k A_k (a_k int U_k + l_k sum_{m<k} a_m T_m)` on `e_j`;
            /// displacements project `e_m` on `e_k`. The emitter checks these identities against
            /// the coefficients as derived before it lets a solver rely on them.
            SerialFactors; $($list)*
        }
    };
}
transflex_runtime::serial_factors!(serial_struct);

/// The coupled frequency-domain system.
#[derive(Clone, Debug)]
pub struct CoupledSystem {
    /// Its coefficients.
    pub coefficients: Coefficients,
    /// The base condition of link `k` on `[U_k(0), U_k'(0)]`.
    pub base_functionals: Vec<[Expr; 2]>,
    /// Its equations, for the report.
    pub equations: CoupledEquations,
    /// The chain's kinematics per link, whose products the coefficients are.
    pub serial: SerialFactors,
    /// The turn of each link's frame from the one before, `[cos phi_k, sin phi_k]`, the first
    /// column of `Q_(0,k-1)^T Q_0k` (`[1, 0]` for the first link): what a joint turns the
    /// displacement and the force across it by in a chain of bending links.
    pub frame_turns: Vec<[Expr; 2]>,
}

/// The coupled system's equations, each kind by name.
#[derive(Clone, Debug)]
pub struct CoupledEquations {
    /// Link `k`'s field equation `U_k'' + k_k^2 U_k = G_k`.
    pub field: Vec<Equation>,
    /// The force balance at the tip of link `j`.
    pub balance: Vec<Equation>,
    /// The chain's tip displacement along its last link.
    pub tip_displacement: Equation,
}

/// The [`SerialFactors`] read off the derived kinematics: the rotation `Q_0k e_x` and the
/// acceleration `d2r_k/dt2`.
fn serial_factors(links: &[LinkDerivation], wave_number: &[Expr]) -> Result<SerialFactors, String> {
    let mut axis = Vec::with_capacity(links.len());
    let mut motion = Vec::with_capacity(links.len());
    // In the first link's frame: every coupling is a dot product, the same in any frame, and
    // there the first axis is `e_x` (one angle fewer to take the sine and cosine of).
    let to_first = links.first().ok_or("a chain has links")?.q_absolute.transpose();
    for l in links {
        let k = l.index;
        let e = to_first.mul(&l.q_absolute).mul(&crate::symbolic::Matrix::e_x());
        axis.push([simplify(e.at(0, 0)), simplify(e.at(1, 0))]);
        let acceleration = to_first.mul_simplified(&l.acceleration);
        let component = |i: usize| -> Result<Expr, String> {
            let a = to_frequency(&dynamic(acceleration.at(i, 0)), &mut ExprMap::default());
            let (c, _) = a.collect_linear(&field(k, 0, 0, At::S));
            let c = simplify(&c);
            if c.contains(&|s| matches!(s, Sym::Coord | Sym::Field { .. })) {
                return Err(format!(
                    "link {k}: the acceleration per unit displacement is not uniform: {c:?}"
                ));
            }
            Ok(c)
        };
        motion.push([component(0)?, component(1)?]);
    }
    Ok(SerialFactors { wave_number: wave_number.to_vec(), motion, axis })
}

fn tip(m: usize) -> Expr {
    field(m, 0, 0, At::Tip)
}

fn imag_freq() -> Expr {
    Expr::sym(Sym::ImagFreq)
}

/// The field-dependent part of an expression: its terms with a field (those `e - field_free(e)`
/// leaves).
fn dynamic(e: &Expr) -> Expr {
    Expr::add(e.expand().terms().into_iter().filter(|t| t.contains(&|s| matches!(s, Sym::Field { .. }))))
}

/// `u^(d)` (any point) becomes `(i w)^d U`; `memo` keeps the substituted subtrees of every
/// expression it is given.
fn to_frequency(e: &Expr, memo: &mut ExprMap<Expr>) -> Expr {
    e.substitute_with(
        &|s| match s {
            Sym::Field { field, link, ds, dt, at } if *dt > 0 => Some(
                imag_freq().pow(*dt as i32)
                    * Expr::sym(Sym::Field { field: *field, link: *link, ds: *ds, dt: 0, at: *at }),
            ),
            _ => None,
        },
        memo,
    )
    .expand()
}

/// Coefficients of `e` (linear in `symbols`) on each symbol; an error if anything is left over.
fn coefficients(e: &Expr, symbols: &[Expr], what: &str) -> Result<Vec<Expr>, String> {
    let (collected, rest) = e.collect_linear_many(symbols);
    let out: Vec<Expr> = collected.iter().map(simplify).collect();
    if !simplify(&rest).is_zero() {
        return Err(format!("{what}: terms left over after collecting: {rest:?}"));
    }
    Ok(out)
}

/// [`coefficients`] of `e` on each group of symbols, group by group.
fn coefficient_groups<const G: usize>(
    e: &Expr,
    groups: [&[Expr]; G],
    what: &str,
) -> Result<[Vec<Expr>; G], String> {
    let symbols: Vec<Expr> = groups.iter().flat_map(|g| g.iter().cloned()).collect();
    let mut all = coefficients(e, &symbols, what)?.into_iter();
    Ok(groups.map(|g| all.by_ref().take(g.len()).collect()))
}

/// `factor int_0^{l_k} (...) ds` of an integrand linear in `U_k(s)` and in tip values, free of
/// `s`, multiplied out.
fn integrate_over(factor: &Expr, e: &Expr, k: usize) -> Result<Expr, String> {
    let running = field(k, 0, 0, At::S);
    let l = param(Param::L, k);
    let mut out = Vec::new();
    for t in e.expand().terms() {
        if t.contains(&|s| matches!(s, Sym::Coord)) {
            return Err(format!("link {k}: inertia integrand depends on s: {t:?}"));
        }
        let factors = match t.node() {
            Node::Mul(f) => f.as_slice(),
            _ => std::slice::from_ref(&t),
        };
        // The term's coefficient of `U_k(s)` times the integral, or the term times the length.
        out.push(match factors.iter().position(|f| *f == running) {
            Some(i) => {
                let mut others = factors.to_vec();
                others[i] = Expr::sym(Sym::Integral(k));
                others.push(factor.clone());
                Expr::mul(others)
            }
            None => Expr::mul([factor.clone(), t.clone(), l.clone()]),
        });
    }
    Ok(Expr::add(out))
}

/// `e` at rest in time: every time derivative of a field, and the distributed load, set to zero.
fn at_rest(e: &Expr) -> Expr {
    e.substitute(&|s| match s {
        Sym::Field { dt, .. } if *dt > 0 => Some(Expr::zero()),
        Sym::Load(_) => Some(Expr::zero()),
        _ => None,
    })
    .expand()
}

/// `int_0^l (...) ds` of a polynomial in `s`: `s^p -> l^(p+1) / (p+1)`; an error for a term in
/// which `s` is not a plain power (inside `sin`, a negative power of a sum, ...).
fn integrate_polynomial(e: &Expr, l: &Expr) -> Result<Expr, String> {
    let mut out = Vec::new();
    for t in e.expand().terms() {
        let (p, c) = t.split_power(&Sym::Coord).ok_or_else(|| format!("{t:?} is no polynomial in s"))?;
        if p < 0 {
            return Err(format!("{t:?} is singular at s = 0"));
        }
        out.push(c * l.pow(p + 1) / Expr::num(f64::from(p + 1)));
    }
    Ok(Expr::add(out))
}

/// Reads the coupled frequency-domain system off the derived link equations and joint balances.
pub fn coupled_system(
    links: &[LinkDerivation],
    joint_balance: &[JointBalance],
) -> Result<CoupledSystem, String> {
    let n = links.len();
    let tips: Vec<Expr> = (1..=n).map(tip).collect();
    let mut frequency = ExprMap::default();
    let mut base_load = Vec::with_capacity(n);
    let mut wave_number = Vec::with_capacity(n);
    let (mut static_uniform, mut static_linear) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let mut field_equations = Vec::with_capacity(n);
    for l in links {
        let k = l.index;
        // Steady state: c_s u'' + c_u u + sum c_m T_m + r0 + r1 s = 0 with the fields at rest.
        let resting = at_rest(&(&l.axial_coupled.lhs - &l.axial_coupled.rhs));
        let rigid = field_free(&resting);
        let (r1, r0) = rigid.collect_linear(&Expr::sym(Sym::Coord));
        if r0.contains(&|s| matches!(s, Sym::Coord)) || r1.contains(&|s| matches!(s, Sym::Coord)) {
            return Err(format!("link {k}: the static load is not linear in s"));
        }
        let (_, rest) = dynamic(&resting).collect_linear(&field(k, 0, 0, At::S));
        let (curvature_static, _) = rest.collect_linear(&field(k, 2, 0, At::S));
        static_uniform.push(factor_common(&simplify(&(-(r0 / &curvature_static)))));
        static_linear.push(factor_common(&simplify(&(-(r1 / &curvature_static)))));
        let residual = to_frequency(&dynamic(&(&l.axial_coupled.lhs - &l.axial_coupled.rhs)), &mut frequency);
        let (own, rest) = residual.collect_linear(&field(k, 0, 0, At::S));
        let (curvature, rest) = rest.collect_linear(&field(k, 2, 0, At::S));
        let coupling = coefficients(&rest, &tips, &format!("link {k} axial equation"))?;
        // c_s U'' + c_u U + sum c_m T_m = 0  =>  U'' + (c_u / c_s) U = -sum (c_m / c_s) T_m
        let z = simplify(&(&own / &curvature));
        let expected =
            l.wave_number_sq.substitute(&|s| matches!(s, Sym::FreqSq).then(|| -imag_freq().pow(2)));
        if simplify(&(&z - expected)) != Expr::zero() {
            return Err(format!("link {k}: coupled wave number {z:?} differs from the decoupled one"));
        }
        let g: Vec<Expr> = coupling.iter().map(|c| factor_common(&simplify(&(-(c / &curvature))))).collect();
        let load = Expr::add(g.iter().zip(&tips).map(|(c, t)| c * t));
        field_equations.push(Equation {
            lhs: field(k, 2, 0, At::S) + Expr::sym(Sym::WaveNumberSq(k)) * field(k, 0, 0, At::S),
            rhs: load,
        });
        base_load.push(g);
        wave_number.push(z);
    }

    let mut balance_own = Vec::with_capacity(n);
    let mut balance_integral = Vec::with_capacity(n);
    let mut balance_tip = Vec::with_capacity(n);
    let mut balance_load = Vec::with_capacity(n);
    let mut static_balance = Vec::with_capacity(n);
    let mut balance_equations = Vec::with_capacity(n);
    let integrals: Vec<Expr> = (1..=n).map(|k| Expr::sym(Sym::Integral(k))).collect();
    for b in joint_balance {
        let j = b.link;
        // The rigid motion's inertia (the fields at rest): the steady state's load at this tip.
        let mut rigid_inertia = Vec::new();
        for (mass, projection) in &b.translation {
            rigid_inertia.push(mass * field_free(projection));
        }
        for (k, integrand) in &b.own {
            let rho_a = param(Param::Rho, *k) * param(Param::A, *k);
            rigid_inertia.push(rho_a * integrate_polynomial(&field_free(integrand), &param(Param::L, *k))?);
        }
        static_balance.push(factor_common(&simplify(&-Expr::add(rigid_inertia))));
        let mut parts = vec![b.axial_force.clone()];
        for (mass, projection) in &b.translation {
            parts.push(mass * to_frequency(&dynamic(projection), &mut frequency));
        }
        for (k, integrand) in &b.own {
            let rho_a = param(Param::Rho, *k) * param(Param::A, *k);
            parts.push(integrate_over(&rho_a, &to_frequency(&dynamic(integrand), &mut frequency), *k)?);
        }
        // One sum of all the parts: the same as adding them one by one, without re-merging the
        // growing sum at each.
        let lhs = Expr::add(parts);
        let [own, integral, tip_values] = coefficient_groups(
            &lhs,
            [std::slice::from_ref(&field(j, 1, 0, At::Tip)), &integrals, &tips],
            &format!("force balance at the tip of link {j}"),
        )?;
        let (load, rest) = b.external.collect_linear(&Expr::sym(Sym::TipForce(n)));
        if !rest.is_zero() {
            return Err(format!("link {j}: external load is not proportional to the tip force"));
        }
        balance_equations.push(Equation { lhs: simplify(&lhs), rhs: simplify(&b.external) });
        balance_own.extend(own);
        balance_integral.push(integral);
        balance_tip.push(tip_values);
        balance_load.push(simplify(&load));
    }

    // Displacements along a link's own axis, read off the derived positions.
    let along = |k: usize| -> Expr {
        let l = &links[k - 1];
        let axis = l.q_absolute.mul(&crate::symbolic::Matrix::e_x());
        simplify(&dynamic(&axis.dot_simplified(&l.position)))
    };
    let tip_disp = along(n).substitute(&|s| match s {
        Sym::Field { link, at: At::S, ds: 0, dt: 0, .. } if *link == n => Some(tip(n)),
        _ => None,
    });
    let tip_projection = coefficients(&tip_disp, &tips, "tip displacement")?;
    let tip_displacement = Equation { lhs: Expr::sym(Sym::Named("δ".into())), rhs: tip_disp };
    let mut point_projection = Vec::with_capacity(n);
    for k in 1..=n {
        let [own, projection] = coefficient_groups(
            &along(k),
            [std::slice::from_ref(&field(k, 0, 0, At::S)), &tips],
            &format!("displacement along link {k}"),
        )?;
        if own != [Expr::one()] {
            return Err(format!("link {k}: own displacement enters with {own:?}"));
        }
        point_projection.push(projection);
    }
    let base_functionals =
        links.iter().map(|l| [l.functionals[0][0].clone(), l.functionals[0][1].clone()]).collect();
    let serial = serial_factors(links, &wave_number)?;
    Ok(CoupledSystem {
        coefficients: Coefficients {
            wave_number,
            base_load,
            balance_own,
            balance_integral,
            balance_tip,
            balance_load,
            tip_projection,
            static_uniform,
            static_linear,
            static_balance,
            point_projection,
        },
        base_functionals,
        equations: CoupledEquations { field: field_equations, balance: balance_equations, tip_displacement },
        serial,
        frame_turns: frame_turns(links),
    })
}

/// [`CoupledSystem::frame_turns`], from the links' rotations as derived.
fn frame_turns(links: &[LinkDerivation]) -> Vec<[Expr; 2]> {
    let mut before: Option<&crate::symbolic::Matrix> = None;
    links
        .iter()
        .map(|l| {
            let turn = match before {
                Some(q) => {
                    let relative = q.transpose().mul_simplified(&l.q_absolute);
                    [simplify(relative.at(0, 0)), simplify(relative.at(1, 0))]
                }
                None => [Expr::one(), Expr::zero()],
            };
            before = Some(&l.q_absolute);
            turn
        })
        .collect()
}

/// The coefficients `[c0, c1, c2]` of `c0 + c1 (i w) + c2 (i w)^2`: every coefficient of the
/// coupled system is such a polynomial (accelerations carry at most two time derivatives).
pub fn powers_of_iw(e: &Expr) -> Result<[Expr; 3], String> {
    let mut out: [Vec<Expr>; 3] = Default::default();
    for t in e.expand().terms() {
        let (p, c) = t.split_power(&Sym::ImagFreq).ok_or_else(|| format!("{t:?} is no polynomial in i w"))?;
        if !(0..=2).contains(&p) {
            return Err(format!("coefficient {e:?} has a power {p} of i w"));
        }
        out[p as usize].push(c);
    }
    Ok(out.map(Expr::add))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_split_by_powers_of_i_w() {
        let x = Expr::named("x");
        let e = imag_freq().pow(2) * &x + Expr::num(2.0) * imag_freq() * &x + Expr::one();
        let [c0, c1, c2] = powers_of_iw(&e).unwrap();
        assert_eq!((c0, c1, c2), (Expr::one(), Expr::num(2.0) * &x, x.clone()));
        assert!(powers_of_iw(&imag_freq().pow(3)).is_err());
        // i w inside a factor is no polynomial: an error rather than a wrong split.
        assert!(powers_of_iw(&(Expr::one() + imag_freq() * &x).pow(-1)).is_err());
        let s = Expr::sym(Sym::Coord);
        let l = Expr::named("l");
        let cubic = integrate_polynomial(&(Expr::num(3.0) * s.pow(2) + &x), &l).unwrap();
        assert_eq!(simplify(&(cubic - (l.pow(3) + &x * &l))), Expr::zero());
        assert!(integrate_polynomial(&(s.clone() * (Expr::one() + s.clone()).pow(-1)), &l).is_err());
    }

    #[test]
    fn the_two_link_coupling_is_the_tip_acceleration_of_link_one() {
        let src = "struct T { link(E = 70e9, rho = 2700.0, A = 1e-4, l = 1.0), link(E = 70e9, rho = 2700.0, A = 1e-4, l = 0.6) }";
        let (_, d) = crate::derive_source(src).unwrap();
        let c = &d.coupled.coefficients;
        // G_2 = rho_2 / E_2 (e_2 . d2p_2/dt2): ((i w)^2 - Omega_1^2) cos(theta_1 - theta_2) - ...
        let [_, _, c2] = powers_of_iw(&c.base_load[1][0]).unwrap();
        assert!(format!("{c2:?}").contains("cos(θ₁ − θ₂)"), "{c2:?}");
        assert!(c.base_load[0].iter().all(Expr::is_zero), "link 1 has a fixed base point");
        assert_eq!(c.tip_projection[1], Expr::one());
        assert_eq!(c.balance_load[1], Expr::one());
    }
}
