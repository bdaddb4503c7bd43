//! Prints, over semihosting, every value of [`transflex_firmware::values`] (receptances at several
//! frequencies and poses, the first three natural frequencies, the steady state of the two- and
//! three-link arms), then what one call of each solver costs on the target. The host's
//! `tests/firmware.rs` compares every value with its own.
#![no_std]
#![no_main]

use cortex_m_rt::entry;
use cortex_m_semihosting::{debug, hprintln};
use transflex::{Error, Link};
use transflex_firmware::{
    Cost, FREQUENCIES, THREE_POSES, TWO_POSES, ThreeLink, TwoLink, measure, start_clock, values,
};

fn cost(solver: &str, (result, c): (Result<impl Sized, Error>, Cost)) -> Result<(), Error> {
    result?;
    hprintln!("cost {} instructions {} stack {}", solver, c.instructions, c.stack);
    Ok(())
}

fn run() -> Result<(), Error> {
    values(&mut |name, x| hprintln!("f64 {} {:.17e}", name, x))?;
    let (two, three) = (TwoLink::new(), ThreeLink::new());
    let (p2, p3, w) = (&TWO_POSES[0], &THREE_POSES[0], FREQUENCIES[1]);
    cost("two.receptance", measure(|| two.receptance(p2, w)))?;
    cost("three.receptance", measure(|| three.receptance(p3, w)))?;
    cost("two.link_receptance", measure(|| two.link_receptance(p2, Link(1), w)))?;
    cost("two.natural_frequencies_3", measure(|| two.natural_frequencies::<3>(p2)))?;
    cost("three.natural_frequencies_3", measure(|| three.natural_frequencies::<3>(p3)))?;
    let (m2, m3) = (&TWO_POSES[1], &THREE_POSES[1]);
    cost("two.natural_frequencies_3.moving", measure(|| two.natural_frequencies::<3>(m2)))?;
    cost("three.natural_frequencies_3.moving", measure(|| three.natural_frequencies::<3>(m3)))?;
    cost("two.link_natural_frequencies_3", measure(|| two.link_natural_frequencies::<3>(p2, Link(1))))?;
    cost("two.modes_3", measure(|| two.modes::<3>(p2)))?;
    let modes = two.modes::<3>(p2)?;
    cost("two.modes_3.shape", measure(|| modes.shape(2, TwoLink::FORE.at(0.3))))?;
    cost("two.steady_state", measure(|| two.steady_state(p2)))?;
    cost("three.steady_state", measure(|| three.steady_state(p3)))?;
    Ok(())
}

#[entry]
fn main() -> ! {
    if let Some(p) = cortex_m::Peripherals::take() {
        start_clock(p.SYST);
    }
    match run() {
        Ok(()) => {
            hprintln!("done");
            debug::exit(debug::EXIT_SUCCESS);
        }
        Err(e) => {
            hprintln!("error {}", e);
            debug::exit(debug::EXIT_FAILURE);
        }
    }
    loop {
        cortex_m::asm::wfi();
    }
}
