//! Step 3: the symbolic derivation of a chain's kinematics and equations.
//!
//! Everything the solvers compute is read off what is derived here: the wave number of each
//! link's field equation, its static (centrifugal) load, and its boundary conditions as linear
//! functionals on the end values. Nothing numeric is assumed; the numbers enter only when
//! [`crate::emit`] substitutes the declared parameters.

use crate::coupled::{CoupledSystem, coupled_system};
pub use crate::derived::{
    AccelerationTerm, BendingDerivation, JointBalance, LinkDerivation, PayloadDerivation,
};
use crate::model::{Base, Chain};
use crate::symbolic::{At, Expr, Field, Matrix, Node, Param, Sym, dt, simplify};
use crate::symbols::{
    Equation, absolute, absolute_definition, equation, factor_common, field, field_free, global_field,
    has_field_of, joint, param, s,
};

/// The derivation for a whole chain.
#[derive(Clone, Debug)]
pub struct Derivation {
    /// `(theta_i, Omega_i, dOmega_i/dt)` and their definitions as joint sums, per link.
    pub absolutes: Vec<[Equation; 3]>,
    /// Per link.
    pub links: Vec<LinkDerivation>,
    /// `M_j = rho_(j+1) A_(j+1) l_(j+1) + M_(j+1)`, the mass outside link `j`, for `j < N`.
    pub outer_mass: Vec<Equation>,
    /// Force balance at the tip of every link of the coupled chain.
    pub joint_balance: Vec<JointBalance>,
    /// The coupled chain's frequency-domain system, read off the equations above.
    pub coupled: CoupledSystem,
}

/// Rewrites every `sin`/`cos` argument that is a combination `sum c_j phi_j` of joint angles in
/// the absolute angles: `phi_j = theta_j - theta_(j-1)`, so the argument is
/// `sum_j (c_j - c_(j+1)) theta_j`.
fn in_absolute_angles(e: &Expr, links: usize) -> Expr {
    let rewrite = |arg: &Expr| -> Option<Expr> {
        let mut c = vec![0.0; links + 2];
        for t in arg.expand().terms() {
            let (k, m) = t.split_coefficient();
            match m.node() {
                Node::Sym(Sym::Joint { joint, order: 0 }) if *joint <= links => c[*joint] += k,
                _ => return None,
            }
        }
        Some(Expr::add((1..=links).map(|j| Expr::num(c[j] - c[j + 1]) * absolute(j, 0))))
    };
    e.map_bottom_up(&mut |node| match node.node() {
        Node::Sin(x) => rewrite(x).map_or(node.clone(), |a| a.sin()),
        Node::Cos(x) => rewrite(x).map_or(node.clone(), |a| a.cos()),
        _ => node,
    })
}

/// The kind of one term of the link-frame acceleration from the link's own motion.
fn kind_of(term: &Expr) -> &'static str {
    let is = |order: u8| term.contains(&|s: &Sym| matches!(s, Sym::Absolute { order: o, .. } if *o == order));
    if has_field_of(term, |_, dt| dt == 2) {
        "relative"
    } else if has_field_of(term, |_, dt| dt == 1) {
        "Coriolis"
    } else if is(2) {
        "Euler"
    } else if is(1) {
        "centrifugal"
    } else {
        "other"
    }
}

fn split_by_kind(axial: &Expr, transverse: &Expr) -> Vec<AccelerationTerm> {
    let mut out: Vec<AccelerationTerm> = Vec::new();
    for name in ["relative", "centrifugal", "Coriolis", "Euler", "other"] {
        let pick = |e: &Expr| Expr::add(e.terms().into_iter().filter(|t| kind_of(t) == name));
        let (a, t) = (pick(axial), pick(transverse));
        if !a.is_zero() || !t.is_zero() {
            out.push(AccelerationTerm { name, axial: a, transverse: t });
        }
    }
    out
}

/// Eliminates the axial field of link `i` in favour of its global projections: each
/// `u^(k) cos(theta)` is replaced through `d^k/dt^k (u cos theta) = u_X^(k)` (and likewise
/// `sin -> u_Y`), highest time derivative first, until no axial field is left.
fn to_global(e: &Expr, i: usize) -> Result<Expr, String> {
    let theta = absolute(i, 0);
    let (cos, sin) = (theta.cos(), theta.sin());
    let mut current = simplify(e);
    for _ in 0..64 {
        let terms = current.terms();
        // The term with the highest-order axial field of link i.
        let pick = terms.iter().filter_map(|t| {
            let factors = match t.node() {
                Node::Mul(f) => f.clone(),
                _ => vec![t.clone()],
            };
            factors.iter().find_map(|f| match f.node() {
                Node::Sym(Sym::Field { field: Field::Axial, link, ds, dt, at: At::S }) if *link == i => {
                    Some((t.clone(), f.clone(), *ds, *dt))
                }
                _ => None,
            })
        });
        let Some((term, u, ds, k)) = pick.max_by_key(|(_, _, _, k)| *k) else {
            return Ok(current);
        };
        let (trig, global) = if term.collect_linear(&cos).0.is_zero() {
            (sin.clone(), Field::GlobalY)
        } else {
            (cos.clone(), Field::GlobalX)
        };
        let (cofactor, _) = term.collect_linear(&u).0.collect_linear(&trig);
        if cofactor.is_zero() {
            return Err(format!("cannot project the term {term:?} on the global axes"));
        }
        // d^k/dt^k (u^(ds) trig) = u^(ds, k) trig + lower-order terms.
        let mut identity = field(i, ds, 0, At::S) * &trig;
        for _ in 0..k {
            identity = dt(&identity);
        }
        let lower = identity.expand() - &u * &trig;
        let replacement = global_field(global, i, ds, k) - lower;
        current = simplify(&(&current - &term + &cofactor * replacement));
    }
    Err("global projection did not terminate".into())
}

/// The field `field` of link `i` at `s`, `d^ds/ds^ds d^dt/dt^dt`.
fn field_of(field: Field, i: usize, ds: u8, dt: u8) -> Expr {
    Expr::sym(Sym::Field { field, link: i, ds, dt, at: At::S })
}

/// The bending of link `i` in the decoupled model, its frame `q` turning at `Omega_i`: the
/// acceleration of `r = q ((s + u) e_x + v e_y)` in that frame, the balances of a slice along and
/// across it, and their frequency-domain coefficients, read off term by term.
fn bending_of(i: usize, q: &Matrix) -> Result<BendingDerivation, String> {
    let (u, v) = (field_of(Field::Axial, i, 0, 0), field_of(Field::Transverse, i, 0, 0));
    let e_y = Matrix::column(vec![Expr::zero(), Expr::one(), Expr::zero()]);
    let own = q.mul(&Matrix::e_x()).scale(&(s() + &u)).add(&q.mul(&e_y).scale(&v));
    let local = q.transpose().mul_simplified(&own.map(|e| dt(&dt(e))));
    let acceleration = [local.at(0, 0).clone(), local.at(1, 0).clone()];
    let rho_a = param(Param::Rho, i) * param(Param::A, i);
    let ea = param(Param::E, i) * param(Param::A, i);
    let ei = param(Param::E, i) * param(Param::I, i);
    let steady = |ds: u8| Expr::sym(Sym::SteadyForce { link: i, ds });
    let axial = equation(
        simplify(&(&rho_a * &acceleration[0] - &ea * field_of(Field::Axial, i, 2, 0))),
        Expr::zero(),
    );
    // (N0 v')' = N0' v' + N0 v''
    let geometric =
        steady(1) * field_of(Field::Transverse, i, 1, 0) + steady(0) * field_of(Field::Transverse, i, 2, 0);
    let transverse = equation(
        simplify(&(&rho_a * &acceleration[1] + &ei * field_of(Field::Transverse, i, 4, 0) - &geometric)),
        Expr::zero(),
    );
    // Each component's coefficients on a field and its rates: u^(k) -> (i w)^k U. What is left
    // must be free of the fields (the rigid motion's static load).
    let poly = |component: &Expr, f: Field| -> (Expr, [Expr; 3]) {
        let mut rest = component.expand();
        let mut out: [Expr; 3] = Default::default();
        for (k, slot) in out.iter_mut().enumerate() {
            let (c, r) = rest.collect_linear(&field_of(f, i, 0, k as u8));
            *slot = simplify(&c);
            rest = r;
        }
        (rest, out)
    };
    let mut field: [[Expr; 3]; 4] = Default::default();
    let mut rigid = Vec::with_capacity(2);
    // N' = rho A a_x and Q' = -rho A a_y (a slice's balances): a_uu = -rho A (a_x on U),
    // a_uv = -rho A (a_x on V), a_vu = rho A (a_y on U), a_vv = -rho A (a_y on V).
    for (component, (along, across), (on_u, on_v)) in
        [(&acceleration[0], (0, 1), (-1.0, -1.0)), (&acceleration[1], (2, 3), (1.0, -1.0))]
    {
        let (rest, of_u) = poly(component, Field::Axial);
        let (rest, of_v) = poly(&rest, Field::Transverse);
        if has_field_of(&rest, |_, _| true) {
            return Err(format!("link {i}: the bending kinematics have a term not linear in the fields"));
        }
        field[along] = of_u.map(|c| simplify(&(Expr::num(on_u) * &rho_a * c)));
        field[across] = of_v.map(|c| simplify(&(Expr::num(on_v) * &rho_a * c)));
        rigid.push(rest);
    }
    // The rigid motion's acceleration across the link, c0 + c1 s: the static bending's load.
    let (c1, c0) = rigid[1].collect_linear(&s());
    let (c0, c1) = (simplify(&c0), simplify(&c1));
    if c0.contains(&|x| matches!(x, Sym::Coord)) || c1.contains(&|x| matches!(x, Sym::Coord)) {
        return Err(format!("link {i}: the rigid acceleration across the link is not linear in s"));
    }
    Ok(BendingDerivation {
        terms: split_by_kind(&acceleration[0], &acceleration[1]),
        acceleration,
        geometric_stiffness: geometric,
        axial,
        transverse,
        flexural_rigidity: ei,
        field,
        rigid_transverse: [c0, c1],
    })
}

/// The payload at the tip of link `i` (the last), the link turning about its joint (the
/// decoupled model): its energy from the velocity of the tip in the link's frame (`q`, its base
/// moving at `base_velocity`), its
/// acceleration from the link's own `own_local` (or, for a bending link, its bending
/// kinematics'), the tip's conditions with its inertia, and the frequency-domain coefficients of
/// its acceleration along the link, read off term by term.
fn payload_of(
    i: usize,
    q: &Matrix,
    own_local: &Matrix,
    base_velocity: &[Expr; 2],
    bending: Option<&BendingDerivation>,
) -> Result<PayloadDerivation, String> {
    let (mass, inertia) =
        (Expr::sym(Sym::Payload { inertia: false }), Expr::sym(Sym::Payload { inertia: true }));
    let tip_slope_rate =
        Expr::sym(Sym::Field { field: Field::Transverse, link: i, ds: 1, dt: 1, at: At::Tip });
    let frame_rate = match bending {
        Some(_) => absolute(i, 1) + &tip_slope_rate,
        None => absolute(i, 1),
    };
    // The tip's velocity in the link's frame: its base's and its own, `(s + u) e_x + v e_y` turned
    // by `q` (`v` = 0 for a link rigid in bending).
    let across = match bending {
        Some(_) => field_of(Field::Transverse, i, 0, 0),
        None => Expr::zero(),
    };
    let e_y = Matrix::column(vec![Expr::zero(), Expr::one(), Expr::zero()]);
    let own = q.mul(&Matrix::e_x()).scale(&(s() + field(i, 0, 0, At::S))).add(&q.mul(&e_y).scale(&across));
    let own_velocity = q.transpose().mul_simplified(&own.map(dt));
    let speed_sq = (0..2)
        .fold(Expr::zero(), |acc, k| acc + at_tip(&(&base_velocity[k] + own_velocity.at(k, 0)), i).pow(2));
    let kinetic_energy =
        simplify(&(Expr::num(0.5) * &mass * speed_sq + Expr::num(0.5) * &inertia * frame_rate.pow(2)));
    let acceleration = match bending {
        Some(b) => b.acceleration.clone().map(|a| simplify(&at_tip(&a, i))),
        None => [simplify(&at_tip(own_local.at(0, 0), i)), Expr::zero()],
    };
    let ea = param(Param::E, i) * param(Param::A, i);
    let mut conditions =
        vec![equation(&ea * field(i, 1, 0, At::Tip), Expr::sym(Sym::TipForce(i)) - &mass * &acceleration[0])];
    if let Some(b) = bending {
        let v = |ds: u8| Expr::sym(Sym::Field { field: Field::Transverse, link: i, ds, dt: 0, at: At::Tip });
        let steady = Expr::sym(Sym::SteadyForce { link: i, ds: 0 });
        conditions.push(equation(
            simplify(&(&b.flexural_rigidity * v(3) - steady * v(1))),
            &mass * &acceleration[1],
        ));
        let slope_acceleration =
            Expr::sym(Sym::Field { field: Field::Transverse, link: i, ds: 1, dt: 2, at: At::Tip });
        conditions.push(equation(
            &b.flexural_rigidity * v(2),
            simplify(&-(&inertia * (absolute(i, 2) + slope_acceleration))),
        ));
    }
    // Along the link, of the axial kinematics: u(l)'' -> -w^2 U(l), no rate of u(l) (no Coriolis
    // term along a link rigid in bending), the rest the rigid motion's.
    let along = simplify(&at_tip(own_local.at(0, 0), i)).expand();
    let (of_acceleration, rest) = along.collect_linear(&field(i, 0, 2, At::Tip));
    let (of_displacement, rigid) = rest.collect_linear(&field(i, 0, 0, At::Tip));
    if has_field_of(&rigid, |_, _| true) {
        return Err(format!(
            "link {i}: the payload's acceleration along the link has a term of another kind"
        ));
    }
    let w_sq = Expr::sym(Sym::FreqSq);
    let c_u = factor_common(&simplify(&(&of_acceleration * &w_sq - &of_displacement)));
    let c_0 = factor_common(&simplify(&-rigid));
    Ok(PayloadDerivation { kinetic_energy, acceleration, conditions, along: [c_u, c_0] })
}

/// The acceleration along link `i` (its frame `q` turning at `Omega_i`) of its point `s` turned by
/// a small angle `psi` about the joint, per unit `s`: the point at `r = q (s e_x + s psi e_y)`
/// (the turn's displacement across, `v = s psi`), its link-frame acceleration along the link read
/// off on `v` and its rates, `u^(k) -> (i w)^k`.
fn joint_rotation_of(i: usize, q: &Matrix) -> Result<[Expr; 3], String> {
    let v = field_of(Field::Transverse, i, 0, 0);
    let e_y = Matrix::column(vec![Expr::zero(), Expr::one(), Expr::zero()]);
    let point = q.mul(&Matrix::e_x()).scale(&s()).add(&q.mul(&e_y).scale(&v));
    let along = q.transpose().mul_simplified(&point.map(|e| dt(&dt(e)))).at(0, 0).expand();
    let mut rest = along;
    let mut out: [Expr; 3] = Default::default();
    for (k, slot) in out.iter_mut().enumerate() {
        let (c, r) = rest.collect_linear(&field_of(Field::Transverse, i, 0, k as u8));
        *slot = simplify(&c);
        rest = r;
    }
    if has_field_of(&rest, |_, _| true) {
        return Err(format!("link {i}: the turn's acceleration along the link is not linear in it"));
    }
    Ok(out)
}

/// `e` at the tip of link `i`: `s -> l_i` and its field at `s` -> its tip value.
fn at_tip(e: &Expr, i: usize) -> Expr {
    e.substitute(&|x| match x {
        Sym::Coord => Some(param(Param::L, i)),
        Sym::Field { field, link, ds, dt, at: At::S } if *link == i => {
            Some(Expr::sym(Sym::Field { field: *field, link: i, ds: *ds, dt: *dt, at: At::Tip }))
        }
        _ => None,
    })
}

/// `[dp_i/dt along, across]`: the velocity of link `i`'s base in its own frame, as symbols.
fn base_velocity(i: usize) -> [Expr; 2] {
    [false, true].map(|across| Expr::sym(Sym::BaseVelocity { link: i, across, dt: 0 }))
}

/// Splits `residual = 0` into field terms on the left and the rest, negated, on the right.
fn as_balance(residual: &Expr) -> Equation {
    let free = field_free(residual);
    equation(simplify(&(residual - &free)), simplify(&-free))
}

/// Derives everything for `chain`.
pub fn derive(chain: &Chain) -> Result<Derivation, String> {
    let n = chain.links.len();
    let e_x = Matrix::e_x();
    let absolutes = (1..=n)
        .map(|i| [0u8, 1, 2].map(|order| equation(absolute(i, order), absolute_definition(i, order))))
        .collect();

    let mut links = Vec::with_capacity(n);
    let mut q_prev: Option<Matrix> = None;
    let mut base_point = Matrix::column(vec![Expr::zero(), Expr::zero(), Expr::zero()]);
    // Of the link before: its absolute rotation and its tip's velocity in its own frame.
    let mut inner_tip: Option<(Matrix, [Expr; 2])> = None;
    // Per link, the acceleration of its own motion about its base, `d2/dt2 (Q_0i (s + u_i) e_x)`,
    // and that at its tip.
    let mut own_accelerations = Vec::with_capacity(n);
    let mut own_tip_accelerations = Vec::with_capacity(n);
    for i in 1..=n {
        let q_relative = Matrix::rot_z(&joint(i, 0));
        let q_product = match &q_prev {
            Some(q) => q.mul(&q_relative),
            None => q_relative.clone(),
        };
        let q_joint = q_product.simplified();
        let q_absolute = q_joint.map(|e| in_absolute_angles(e, n));
        if q_absolute != Matrix::rot_z(&absolute(i, 0)) {
            return Err(format!("Q_0{i} did not simplify to Rz(theta_{i})"));
        }
        q_prev = Some(q_joint);

        let own = q_absolute.mul(&e_x).scale(&(s() + field(i, 0, 0, At::S)));
        let position = base_point.add(&own);
        let velocity = position.map(dt).simplified();
        let acceleration = velocity.map(dt).simplified();
        let q_t = q_absolute.transpose();
        let local = |m: &Matrix| q_t.mul_simplified(&m.map(|e| dt(&dt(e))));
        let own_local = local(&own);
        let base_local = local(&base_point);
        let mut local_terms = split_by_kind(own_local.at(0, 0), own_local.at(1, 0));
        if !base_local.at(0, 0).is_zero() || !base_local.at(1, 0).is_zero() {
            local_terms.push(AccelerationTerm {
                name: "base (transport)",
                axial: base_local.at(0, 0).clone(),
                transverse: base_local.at(1, 0).clone(),
            });
        }

        let rho_a = param(Param::Rho, i) * param(Param::A, i);
        let ea = param(Param::E, i) * param(Param::A, i);
        // In the link's frame the velocity is its base's, dp_i/dt (the inner link's tip velocity
        // turned into this frame), plus its own, [du/dt, Omega_i (s + u)]: a kinetic energy of a
        // few terms per link, where multiplied out |dr_i/dt|^2 has O(i^2).
        let own_velocity = q_t.mul_simplified(&own.map(dt));
        let base_velocity_definition = match &inner_tip {
            Some((q_inner, tip)) => {
                let turned = q_t.mul_simplified(q_inner);
                let tip = Matrix::column(vec![tip[0].clone(), tip[1].clone(), Expr::zero()]);
                let v = turned.mul(&tip).simplified();
                [v.at(0, 0).clone(), v.at(1, 0).clone()]
            }
            None => [Expr::zero(), Expr::zero()],
        };
        let v_base = if inner_tip.is_some() { base_velocity(i) } else { [Expr::zero(), Expr::zero()] };
        let frame_velocity = [&v_base[0] + own_velocity.at(0, 0), &v_base[1] + own_velocity.at(1, 0)];
        let kinetic_density =
            simplify(&(Expr::num(0.5) * &rho_a * (frame_velocity[0].pow(2) + frame_velocity[1].pow(2))));
        inner_tip = Some((q_absolute.clone(), frame_velocity.clone().map(|e| simplify(&at_tip(&e, i)))));
        let own_acceleration = own.map(|e| dt(&dt(e))).simplified();
        own_tip_accelerations.push(own_acceleration.map(|e| simplify(&at_tip(e, i))));
        own_accelerations.push(own_acceleration);
        let strain_density = Expr::num(0.5) * &ea * field(i, 1, 0, At::S).pow(2);

        let load = Expr::sym(Sym::Load(i));
        let elastic = &ea * field(i, 2, 0, At::S);
        let own_axial = own_local.at(0, 0).clone();
        let rigid = field_free(&own_axial); // -Omega^2 s: the load of the undeformed point
        let coupled_lhs = simplify(&(&rho_a * (&own_axial - &rigid + base_local.at(0, 0)) - &elastic));
        let rhs = simplify(&(-(&rho_a * &rigid) + &load));
        let axial_coupled = equation(coupled_lhs, rhs.clone());
        let decoupled_lhs = simplify(&(&rho_a * (&own_axial - &rigid) - &elastic));
        let axial_decoupled = equation(decoupled_lhs.clone(), rhs.clone());
        let residual = &decoupled_lhs - &rhs;

        let theta = absolute(i, 0);
        let global_x = as_balance(&to_global(&(&residual * theta.cos()), i)?);
        let global_y = as_balance(&to_global(&(&residual * theta.sin()), i)?);

        // Frequency domain: u = U e^{iwt}, u_tt -> -w^2 U, no distributed load.
        let (mass, rest) = residual.collect_linear(&field(i, 0, 2, At::S));
        let (stiffness, rest) = rest.collect_linear(&field(i, 2, 0, At::S));
        let (shift, rest) = rest.collect_linear(&field(i, 0, 0, At::S));
        if has_field_of(&rest, |_, _| true) {
            return Err(format!("link {i}: the decoupled axial equation has unexpected field terms"));
        }
        let w_sq = Expr::sym(Sym::FreqSq);
        let wave_number_sq = factor_common(&simplify(&((&mass * &w_sq - &shift) / -&stiffness)));
        let static_rest = rest.substitute(&|s| matches!(s, Sym::Load(_)).then(Expr::zero));
        let (static_load, remainder) = simplify(&(static_rest / &stiffness)).collect_linear(&s());
        if !remainder.is_zero() {
            return Err(format!("link {i}: the centrifugal load is not linear in s"));
        }
        let static_load = factor_common(&simplify(&static_load));

        let base = if i == 1 { chain.base } else { Base::Fixed };
        let base_condition = base.condition(i);
        let tip_force = Expr::sym(Sym::TipForce(i));
        let tip_condition = equation(&ea * field(i, 1, 0, At::Tip), tip_force.clone());
        let ends = [
            field(i, 0, 0, At::Base),
            field(i, 1, 0, At::Base),
            field(i, 0, 0, At::Tip),
            field(i, 1, 0, At::Tip),
        ];
        let mut functionals: [[Expr; 4]; 2] = Default::default();
        let mut tip_load: [Expr; 2] = Default::default();
        for (row, bc) in [&base_condition, &tip_condition].into_iter().enumerate() {
            let mut rest = &bc.lhs - &bc.rhs;
            for (k, end) in ends.iter().enumerate() {
                let (c, r) = rest.collect_linear(end);
                functionals[row][k] = c;
                rest = r;
            }
            let (per_force, r) = (-rest).collect_linear(&tip_force);
            if !r.is_zero() {
                return Err(format!("link {i}: boundary condition is not linear in the end values"));
            }
            tip_load[row] = per_force;
        }

        let bending =
            if chain.links[i - 1].params.i > 0.0 { Some(bending_of(i, &q_absolute)?) } else { None };
        let joint_rotation = joint_rotation_of(i, &q_absolute)?;
        let payload = match chain.payload {
            Some(_) if i == n => Some(payload_of(i, &q_absolute, &own_local, &v_base, bending.as_ref())?),
            _ => None,
        };
        links.push(LinkDerivation {
            index: i,
            q_relative,
            q_product,
            q_absolute: q_absolute.clone(),
            position,
            velocity,
            acceleration,
            local_terms,
            base_velocity: base_velocity_definition,
            kinetic_density,
            strain_density,
            axial_coupled,
            axial_decoupled,
            global_x,
            global_y,
            boundary: [base_condition, tip_condition],
            base,
            wave_number_sq,
            static_load,
            functionals,
            tip_load,
            bending,
            joint_rotation,
            payload,
        });
        let tip = q_absolute.mul(&e_x).scale(&(param(Param::L, i) + field(i, 0, 0, At::Tip)));
        base_point = base_point.add(&tip);
    }

    // Coupled force balance at the tip of link j: the axial force equals the e_j-component of
    // what the outer part exerts, the external tip load minus the inertia of links j+1..N. Link
    // k's acceleration is the sum of the inner links' own tip accelerations and its own, so the
    // outer links' inertia is the mass outside j moving with j's tip, that outside each m > j
    // moving with m's own tip motion, and each outer link's own motion: O(N) terms per joint,
    // where the accelerations multiplied out would give O(N^2).
    let outer_mass = |j: usize| Expr::sym(Sym::OuterMass(j));
    // The mass outside link j is the outer links', the hubs' at the joints from j's tip on and
    // the payload's: M_j, down to M_N = m_p where the chain carries one.
    let carries = chain.payload.is_some();
    let last_outer = if carries { n + 1 } else { n };
    let e_n = Matrix::rot_z(&absolute(n, 0)).mul(&e_x);
    // The acceleration of each link's tip: the own tip accelerations summed from the base.
    let tip_accelerations: Vec<Matrix> = own_tip_accelerations
        .iter()
        .scan(None::<Matrix>, |sum, a| {
            let next = sum.as_ref().map_or_else(|| a.clone(), |s| s.add(a));
            *sum = Some(next.clone());
            Some(next)
        })
        .collect();
    let joint_balance: Vec<JointBalance> = (1..=n)
        .map(|j| {
            let e_j = Matrix::rot_z(&absolute(j, 0)).mul(&e_x);
            // The mass outside j moves with the tip of j; that outside m > j with the tip of m.
            // A payload is mass outside the last link, at its tip: M_N.
            let translation = if j < n || carries {
                std::iter::once((outer_mass(j), e_j.dot_simplified(&tip_accelerations[j - 1])))
                    .chain(
                        (j + 1..last_outer)
                            .map(|m| (outer_mass(m), e_j.dot_simplified(&own_tip_accelerations[m - 1]))),
                    )
                    .collect()
            } else {
                Vec::new()
            };
            JointBalance {
                link: j,
                axial_force: param(Param::E, j) * param(Param::A, j) * field(j, 1, 0, At::Tip),
                external: simplify(&(Expr::sym(Sym::TipForce(n)) * e_j.dot(&e_n))),
                translation,
                own: (j + 1..=n).map(|k| (k, e_j.dot_simplified(&own_accelerations[k - 1]))).collect(),
            }
        })
        .collect();
    let outer_mass = (1..last_outer)
        .map(|j| {
            if j == n {
                return equation(outer_mass(j), Expr::sym(Sym::Payload { inertia: false }));
            }
            let hub = match chain.hub(j) {
                Some(_) => Expr::sym(Sym::Hub { joint: j, inertia: false }),
                None => Expr::zero(),
            };
            let link = param(Param::Rho, j + 1) * param(Param::A, j + 1) * param(Param::L, j + 1);
            let rest = if j + 1 < last_outer { outer_mass(j + 1) } else { Expr::zero() };
            equation(outer_mass(j), hub + link + rest)
        })
        .collect();

    let coupled = coupled_system(&links, &joint_balance)?;
    Ok(Derivation { absolutes, links, outer_mass, joint_balance, coupled })
}
