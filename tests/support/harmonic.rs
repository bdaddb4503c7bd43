//! The steady harmonic response of a simulation, fitted from its time history: what the time
//! domain is held against the receptance with.

use std::f64::consts::PI;

use transflex::{Chain, Complex, ConstantRates, Simulation};

/// The complex amplitude `alpha` of `y = Re(alpha e^{i w t})` fitted by least squares to the tip
/// displacement (less its value at `t = 0`) once a tip force `cos(w t)`, switched on by a
/// smooth ramp over 300 periods (which excites the free vibrations by a negligible amount), has
/// reached full amplitude: the steady response, `receptance(w)` (fitted as `a cos + b sin`,
/// `alpha = a - i b`).
pub fn harmonic_response<const N: usize, const M: usize, C: Chain<N, Scalar = f64>>(
    mut sim: Simulation<N, M, C>,
    w: f64,
) -> Complex<f64> {
    let pose = *sim.pose();
    let motion = ConstantRates { angles: pose.angles, rates: pose.rates };
    let u0 = sim.tip_displacement();
    let period = 2.0 * PI / w;
    let (ramp, hold) = (300.0 * period, 100.0 * period);
    let dt = period / 1000.0;
    let mut normal = [[0.0; 2]; 2];
    let mut right = [0.0; 2];
    let force = |t: f64, _: &Simulation<N, M, C>| {
        let envelope = if t < ramp { 0.5 * (1.0 - (PI * t / ramp).cos()) } else { 1.0 };
        let mut f = [0.0; N];
        f[N - 1] = envelope * (w * t).cos();
        f
    };
    sim.run(&motion, force, dt, ((ramp + hold) / dt) as usize, |s| {
        if s.time() > ramp {
            let y = s.tip_displacement() - u0;
            let basis = [(w * s.time()).cos(), (w * s.time()).sin()];
            for i in 0..2 {
                right[i] += y * basis[i];
                for j in 0..2 {
                    normal[i][j] += basis[i] * basis[j];
                }
            }
        }
    })
    .unwrap();
    let det = normal[0][0] * normal[1][1] - normal[0][1] * normal[1][0];
    let a = (right[0] * normal[1][1] - right[1] * normal[0][1]) / det;
    let b = (right[1] * normal[0][0] - right[0] * normal[1][0]) / det;
    Complex::new(a, -b)
}
