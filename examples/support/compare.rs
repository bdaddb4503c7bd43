//! The coupled model beside the decoupled one, as a printed table.

use transflex::{Complex, Error, Pose};

/// A receptance of a two-link chain at a pose and frequency.
pub type Receptance<'a> = &'a dyn Fn(&Pose<2>, f64) -> Result<Complex<f64>, Error>;

/// Prints `|alpha|` of the chain's tip in both models, and their ratio, for each elbow angle
/// (degrees), rigid rotation rate (rad/s) and excitation frequency (rad/s).
pub fn elbow_table(
    coupled: Receptance,
    decoupled: Receptance,
    elbows: &[f64],
    rates: &[f64],
    ws: &[f64],
) -> Result<(), Error> {
    println!(
        "{:>10} {:>10} {:>10} {:>14} {:>14} {:>8}",
        "elbow deg", "rate", "w rad/s", "coupled m/N", "decoupled m/N", "ratio"
    );
    for &deg in elbows {
        for &rate in rates {
            for &w in ws {
                let pose = Pose::rigid([0.0, deg.to_radians()], rate);
                let (c, d) = (coupled(&pose, w)?.norm(), decoupled(&pose, w)?.norm());
                println!("{deg:>10} {rate:>10} {w:>10} {c:>14.4e} {d:>14.4e} {:>8.3}", c / d);
            }
        }
    }
    Ok(())
}
