//! The symbolic derivation checked numerically: for random parameters, joint trajectories and
//! smooth axial fields, the derived velocity and acceleration equal finite-difference time
//! derivatives of the derived position, and the derived global-axis equations equal the axial
//! equation projected on X and Y.

use transflex_codegen::derive::Derivation;
use transflex_codegen::symbolic::{At, Expr, Field, Param, Sym};

#[path = "../../../tests/support/rng.rs"]
mod rng;
use rng::Rng;

/// `phi_j(t) = a sin(b t + c) + d t`: smooth, with every derivative in closed form.
#[derive(Clone, Copy)]
struct Trajectory {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}
impl Trajectory {
    fn at(&self, t: f64, order: u8) -> f64 {
        let x = self.b * t + self.c;
        let wave = self.a
            * self.b.powi(order as i32)
            * match order % 4 {
                0 => x.sin(),
                1 => x.cos(),
                2 => -x.sin(),
                _ => -x.cos(),
            };
        wave + match order {
            0 => self.d * t,
            1 => self.d,
            _ => 0.0,
        }
    }
}

/// `u_i(s, t) = (p s + q s^2) sin(r t + v)`: zero at the base, smooth in s and t.
#[derive(Clone, Copy)]
struct AxialField {
    p: f64,
    q: f64,
    r: f64,
    v: f64,
}
impl AxialField {
    fn at(&self, s: f64, ds: u8, dt: u8, t: f64) -> f64 {
        let shape = match ds {
            0 => self.p * s + self.q * s * s,
            1 => self.p + 2.0 * self.q * s,
            2 => 2.0 * self.q,
            _ => 0.0,
        };
        let x = self.r * t + self.v;
        let time = self.r.powi(dt as i32)
            * match dt % 4 {
                0 => x.sin(),
                1 => x.cos(),
                2 => -x.sin(),
                _ => -x.cos(),
            };
        shape * time
    }
}

struct Case {
    params: Vec<[f64; 5]>,
    joints: Vec<Trajectory>,
    fields: Vec<AxialField>,
    s: f64,
}

impl Case {
    fn random(rng: &mut Rng, n: usize) -> Case {
        Case {
            params: (0..n)
                .map(|_| {
                    [
                        rng.range(5e10, 3e11),
                        rng.range(1e3, 9e3),
                        rng.range(1e-5, 1e-3),
                        rng.range(0.2, 2.0),
                        0.0,
                    ]
                })
                .collect(),
            joints: (0..n)
                .map(|_| Trajectory {
                    a: rng.range(-1.0, 1.0),
                    b: rng.range(0.5, 3.0),
                    c: rng.range(0.0, 6.0),
                    d: rng.range(-2.0, 2.0),
                })
                .collect(),
            fields: (0..n)
                .map(|_| AxialField {
                    p: rng.range(-0.05, 0.05),
                    q: rng.range(-0.05, 0.05),
                    r: rng.range(1.0, 4.0),
                    v: rng.range(0.0, 6.0),
                })
                .collect(),
            s: rng.range(0.0, 0.2),
        }
    }

    /// A random case of the chain of `params` and a time to evaluate it at.
    fn at_random_time(rng: &mut Rng, params: &[[f64; 5]]) -> (Case, f64) {
        let mut case = Case::random(rng, params.len());
        case.params = params.to_vec();
        (case, rng.range(0.0, 3.0))
    }

    /// The value of every symbol at time `t`; fields of link `link` at `s`.
    fn value(&self, sym: &Sym, t: f64, s_link: usize) -> f64 {
        match sym {
            Sym::Param(p, i) => self.params[i - 1][*p as usize],
            Sym::Joint { joint, order } => self.joints[joint - 1].at(t, *order),
            Sym::Absolute { link, order } => (0..*link).map(|j| self.joints[j].at(t, *order)).sum(),
            Sym::Coord => self.s,
            Sym::Field { field, link, ds, dt, at } => {
                let s = match at {
                    At::S => {
                        assert_eq!(*link, s_link, "running field of another link");
                        self.s
                    }
                    At::Base => 0.0,
                    At::Tip => self.params[link - 1][Param::L as usize],
                };
                let u = self.fields[link - 1];
                let theta = |order: u8| -> f64 { (0..*link).map(|j| self.joints[j].at(t, order)).sum() };
                // Time derivatives of the projection factor cos(theta) (X) or sin(theta) (Y).
                let (th, th1, th2) = (theta(0), theta(1), theta(2));
                let (c, sn) = (th.cos(), th.sin());
                let factor = match field {
                    Field::Axial => [1.0, 0.0, 0.0],
                    Field::GlobalX => [c, -sn * th1, -c * th1 * th1 - sn * th2],
                    Field::GlobalY => [sn, c * th1, -sn * th1 * th1 + c * th2],
                    Field::Transverse => panic!("the chains here are rigid in bending"),
                };
                // Leibniz: d^k/dt^k (u f) = sum_m C(k, m) u^(m) f^(k - m).
                let binomial = [[1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 2.0, 1.0]];
                (0..=*dt as usize)
                    .map(|m| binomial[*dt as usize][m] * u.at(s, *ds, m as u8, t) * factor[*dt as usize - m])
                    .sum()
            }
            other => panic!("no value for {other:?}"),
        }
    }
}

fn theta_at(c: &Case, link: usize, t: f64) -> f64 {
    (0..link).map(|j| c.joints[j].at(t, 0)).sum()
}

/// The sum of the absolute values of the terms of `lhs - rhs`: the scale of its roundoff.
fn magnitude(eq: &transflex_codegen::symbols::Equation, value: &impl Fn(&Sym) -> f64) -> f64 {
    (&eq.lhs - &eq.rhs).expand().terms().iter().map(|t| t.eval(value).abs()).sum()
}

/// Central finite differences of order 0, 1 or 2.
fn derivative(f: &impl Fn(f64) -> f64, t: f64, order: u8) -> f64 {
    let h = 1e-4;
    match order {
        0 => f(t),
        1 => (f(t + h) - f(t - h)) / (2.0 * h),
        2 => (f(t + h) - 2.0 * f(t) + f(t - h)) / (h * h),
        _ => panic!("order {order}"),
    }
}

fn declaration(n: usize, rng: &mut Rng) -> (String, Derivation, Vec<[f64; 5]>) {
    let mut src = String::from("struct Random { base: fixed,");
    let mut params = Vec::new();
    for _ in 0..n {
        let p = [rng.range(5e10, 3e11), rng.range(1e3, 9e3), rng.range(1e-5, 1e-3), rng.range(0.2, 2.0), 0.0];
        src += &format!("link(E = {:e}, rho = {}, A = {:e}, l = {}),", p[0], p[1], p[2], p[3]);
        params.push(p);
    }
    src += "}";
    let (_, d) = transflex_codegen::derive_source(&src).expect("derives");
    (src, d, params)
}

#[test]
fn derived_velocity_and_acceleration_are_the_time_derivatives_of_the_position() {
    let mut rng = Rng(7);
    let (mut worst_v, mut worst_a) = (0.0f64, 0.0f64);
    for n in 1..=4 {
        let (_, d, params) = declaration(n, &mut rng);
        for _ in 0..5 {
            let (case, t0) = Case::at_random_time(&mut rng, &params);
            for link in &d.links {
                let i = link.index;
                for row in 0..2 {
                    let r = |t: f64| link.position.at(row, 0).eval(&|s| case.value(s, t, i));
                    let v = link.velocity.at(row, 0).eval(&|s| case.value(s, t0, i));
                    let a = link.acceleration.at(row, 0).eval(&|s| case.value(s, t0, i));
                    let (fd_v, fd_a) = (derivative(&r, t0, 1), derivative(&r, t0, 2));
                    let scale = 1.0 + a.abs().max(v.abs());
                    worst_v = worst_v.max((v - fd_v).abs() / scale);
                    worst_a = worst_a.max((a - fd_a).abs() / scale);
                    assert!((v - fd_v).abs() < 1e-7 * scale, "n {n} link {i} row {row}: v {v} vs {fd_v}");
                    assert!((a - fd_a).abs() < 5e-7 * scale, "n {n} link {i} row {row}: a {a} vs {fd_a}");
                }
                // r_i at s = 0 of link i > 1 is the deformed tip of link i - 1.
                if i > 1 {
                    let prev = &d.links[i - 2];
                    let mut at_tip = Case { s: params[i - 2][3], ..Case::random(&mut Rng(1), n) };
                    at_tip.params = params.clone();
                    at_tip.joints = case.joints.clone();
                    at_tip.fields = case.fields.clone();
                    let mut at_base = Case { s: 0.0, ..Case::random(&mut Rng(1), n) };
                    at_base.params = params.clone();
                    at_base.joints = case.joints.clone();
                    at_base.fields = case.fields.clone();
                    for row in 0..2 {
                        let tip = prev.position.at(row, 0).eval(&|s| at_tip.value(s, t0, i - 1));
                        let base = link.position.at(row, 0).eval(&|s| at_base.value(s, t0, i));
                        assert!((tip - base).abs() < 1e-12, "joint {i}: {tip} vs {base}");
                    }
                }
            }
        }
    }
    eprintln!("finite differences (h = 1e-4): velocity {worst_v:.1e}, acceleration {worst_a:.1e} relative");
}

#[test]
fn a_missing_term_would_be_caught() {
    // The check above is sensitive: dropping the Coriolis term of the acceleration breaks it.
    let mut rng = Rng(11);
    let (_, d, params) = declaration(1, &mut rng);
    let mut case = Case::random(&mut rng, 1);
    case.params = params;
    let link = &d.links[0];
    let coriolis_free = link.acceleration.at(0, 0).substitute(&|s| match s {
        Sym::Field { dt: 1, .. } => Some(Expr::zero()),
        _ => None,
    });
    let r = |t: f64| link.position.at(0, 0).eval(&|s| case.value(s, t, 1));
    let a = coriolis_free.eval(&|s| case.value(s, 1.0, 1));
    let fd = derivative(&r, 1.0, 2);
    // Far beyond the 5e-7 tolerance of the exact check.
    assert!((a - fd).abs() > 1e-3 * (1.0 + fd.abs()), "{a} vs {fd}");
}

#[test]
fn global_axis_equations_are_the_axial_equation_projected() {
    let mut rng = Rng(3);
    for n in 1..=3 {
        let (_, d, params) = declaration(n, &mut rng);
        for _ in 0..5 {
            let mut case = Case::random(&mut rng, n);
            case.params = params.clone();
            // Fast rotation, so that the rotation terms stand well above the elastic ones' roundoff.
            case.joints.iter_mut().for_each(|j| j.d *= 40.0);
            let t0 = rng.range(0.0, 3.0);
            for link in &d.links {
                let i = link.index;
                let value = |s: &Sym| if matches!(s, Sym::Load(_)) { 0.3 } else { case.value(s, t0, i) };
                let residual =
                    |eq: &transflex_codegen::symbols::Equation| eq.lhs.eval(&value) - eq.rhs.eval(&value);
                let axial = residual(&link.axial_decoupled);
                let theta = theta_at(&case, i, t0);
                let tol = 1e-13 * magnitude(&link.global_x, &value).max(magnitude(&link.global_y, &value));
                let (x, y) = (residual(&link.global_x), residual(&link.global_y));
                assert!((x - axial * theta.cos()).abs() < tol, "link {i}: X {x} vs {}", axial * theta.cos());
                assert!((y - axial * theta.sin()).abs() < tol, "link {i}: Y {y} vs {}", axial * theta.sin());

                // The paper's printed form (one Omega^2 u_X instead of two) fails the same check
                // by far more than the tolerance: the check can tell them apart.
                let omega_sq_ux = param(Param::Rho, i)
                    * param(Param::A, i)
                    * Expr::sym(Sym::Absolute { link: i, order: 1 }).pow(2)
                    * Expr::sym(Sym::Field { field: Field::GlobalX, link: i, ds: 0, dt: 0, at: At::S });
                let papers_form = omega_sq_ux.eval(&value);
                assert!(
                    papers_form.abs() > 100.0 * tol,
                    "link {i}: the Omega^2 u_X term {papers_form} is below {tol}"
                );
            }
        }
    }
}

fn param(p: Param, i: usize) -> Expr {
    Expr::sym(Sym::Param(p, i))
}

/// `Case` at another running coordinate `s`.
fn at_s(case: &Case, s: f64) -> Case {
    Case { params: case.params.clone(), joints: case.joints.clone(), fields: case.fields.clone(), s }
}

/// `int_0^l f(s) ds` by three-point Gauss quadrature: exact for the polynomials of degree five
/// that the integrands here are (the fields are quadratic in `s`).
fn integral(l: f64, f: impl Fn(f64) -> f64) -> f64 {
    let (x, w) = ((0.6f64).sqrt(), [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0]);
    [-x, 0.0, x].iter().zip(w).map(|(p, w)| w * f(0.5 * l * (1.0 + p))).sum::<f64>() * 0.5 * l
}

#[test]
fn the_kinetic_energy_in_the_base_velocity_is_that_of_the_velocity() {
    // T_i's density is written in the velocity of the link's base, carried from link to link:
    // with those velocities evaluated in turn it is 1/2 rho A |dr_i/dt|^2 of the derived velocity.
    let mut rng = Rng(5);
    for n in 1..=4 {
        let (_, d, params) = declaration(n, &mut rng);
        for _ in 0..5 {
            let (case, t0) = Case::at_random_time(&mut rng, &params);
            // [along, across] of each link's base velocity, link by link.
            let mut base: Vec<[f64; 2]> = Vec::new();
            for link in &d.links {
                let i = link.index;
                let value = |s: &Sym| match s {
                    Sym::BaseVelocity { link, across, dt: 0 } => base[link - 1][usize::from(*across)],
                    other => case.value(other, t0, i),
                };
                let own = [link.base_velocity[0].eval(&value), link.base_velocity[1].eval(&value)];
                base.push(own);
                let value = |s: &Sym| match s {
                    Sym::BaseVelocity { link, across, dt: 0 } => base[link - 1][usize::from(*across)],
                    other => case.value(other, t0, i),
                };
                let density = link.kinetic_density.eval(&value);
                let v = [link.velocity.at(0, 0).eval(&value), link.velocity.at(1, 0).eval(&value)];
                let rho_a = params[i - 1][1] * params[i - 1][2];
                let expected = 0.5 * rho_a * (v[0] * v[0] + v[1] * v[1]);
                assert!(
                    (density - expected).abs() <= 1e-12 * expected.abs(),
                    "n {n} link {i}: {density} vs {expected}"
                );
            }
        }
    }
}

#[test]
fn each_joint_balance_is_the_outer_links_inertia() {
    // The balance at tip j, written with the outer masses M and each link's own motion, equals
    // E_j A_j u_j'(l_j) = F e_j.e_N - sum_(k>j) int rho_k A_k e_j . d2r_k/dt2 ds with the derived
    // accelerations d2r_k/dt2 of the whole chain, integrated over each outer link.
    let mut rng = Rng(9);
    for n in 1..=4 {
        let (_, d, params) = declaration(n, &mut rng);
        let mass = |k: usize| params[k - 1][1] * params[k - 1][2] * params[k - 1][3];
        for _ in 0..4 {
            let (case, t0) = Case::at_random_time(&mut rng, &params);
            let value = |case: &Case, link: usize, s: &Sym| match s {
                Sym::OuterMass(j) => (j + 1..=n).map(mass).sum(),
                Sym::TipForce(_) => 0.7,
                other => case.value(other, t0, link),
            };
            for b in &d.joint_balance {
                let j = b.link;
                let e_j = [theta_at(&case, j, t0).cos(), theta_at(&case, j, t0).sin()];
                let whole: f64 = (j + 1..=n)
                    .map(|k| {
                        let a = &d.links[k - 1].acceleration;
                        integral(params[k - 1][3], |s| {
                            let c = at_s(&case, s);
                            let rho_a = params[k - 1][1] * params[k - 1][2];
                            rho_a
                                * (e_j[0] * a.at(0, 0).eval(&|x| value(&c, k, x))
                                    + e_j[1] * a.at(1, 0).eval(&|x| value(&c, k, x)))
                        })
                    })
                    .sum();
                let split: f64 =
                    b.translation.iter().map(|(m, p)| (m * p).eval(&|x| value(&case, j, x))).sum::<f64>()
                        + b.own
                            .iter()
                            .map(|(k, integrand)| {
                                let rho_a = params[k - 1][1] * params[k - 1][2];
                                integral(params[k - 1][3], |s| {
                                    rho_a * integrand.eval(&|x| value(&at_s(&case, s), *k, x))
                                })
                            })
                            .sum::<f64>();
                let scale = 1.0 + whole.abs();
                assert!((whole - split).abs() < 1e-12 * scale, "n {n} tip {j}: {split} vs {whole}");
                let external = b.external.eval(&|x| value(&case, j, x));
                let e_n = [theta_at(&case, n, t0).cos(), theta_at(&case, n, t0).sin()];
                assert!((external - 0.7 * (e_j[0] * e_n[0] + e_j[1] * e_n[1])).abs() < 1e-14);
            }
            // The outer masses as the derivation defines them: M_j = rho A l of j + 1 plus M_(j+1).
            for m in &d.outer_mass {
                let v = |x: &Sym| value(&case, 1, x);
                assert!((m.lhs.eval(&v) - m.rhs.eval(&v)).abs() <= 1e-14 * m.lhs.eval(&v));
            }
        }
    }
}
