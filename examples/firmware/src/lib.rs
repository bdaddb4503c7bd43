//! transflex on a Cortex-M4F: the chains the firmware solves, and what it measures them with.
//!
//! Everything here runs on the target. `-icount shift=0` under QEMU makes one instruction one
//! nanosecond of virtual time and QEMU's MPS2 SysTick runs at 25 MHz, so a SysTick tick is 40
//! instructions; the stack high-water mark of a call is found by painting the stack below it.
#![no_std]

use core::sync::atomic::{AtomicU32, Ordering};

use cortex_m::peripheral::SYST;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m_rt::exception;

include!("chains.rs");

/// SysTick reloads after this many ticks.
const RELOAD: u32 = 0x00FF_FFFF;
/// Instructions per SysTick tick: 1 ns each under `-icount shift=0`, 25 MHz SysTick clock.
const INSTRUCTIONS_PER_TICK: u64 = 40;

static WRAPS: AtomicU32 = AtomicU32::new(0);

#[exception]
fn SysTick() {
    WRAPS.fetch_add(1, Ordering::Relaxed);
}

/// Starts SysTick on the core clock, counting down from [`RELOAD`] and counting its wraps.
pub fn start_clock(mut syst: SYST) {
    syst.set_clock_source(SystClkSource::Core);
    syst.set_reload(RELOAD);
    syst.clear_current();
    syst.enable_interrupt();
    syst.enable_counter();
}

/// Ticks since [`start_clock`].
fn ticks() -> u64 {
    loop {
        let before = WRAPS.load(Ordering::Relaxed);
        let current = SYST::get_current();
        if WRAPS.load(Ordering::Relaxed) == before {
            return u64::from(before) * (u64::from(RELOAD) + 1) + u64::from(RELOAD - current);
        }
    }
}

/// How far below the stack pointer the paint reaches, bytes.
const PAINT: usize = 64 * 1024;
const PATTERN: u32 = 0xA5A5_5A5A;

/// What one call cost: instructions executed and stack bytes used below the caller.
pub struct Cost {
    /// Instructions, to a SysTick tick (40).
    pub instructions: u64,
    /// Stack high-water mark of the call, bytes.
    pub stack: usize,
}

/// Runs `f` once, measuring it.
#[inline(never)]
pub fn measure<R>(f: impl FnOnce() -> R) -> (R, Cost) {
    let top = cortex_m::register::msp::read() as usize - 64;
    let bottom = top - PAINT;
    for word in (bottom..top).step_by(4) {
        // SAFETY: the words below the stack pointer are unused until `f` runs; RAM is 4 MiB.
        unsafe { core::ptr::write_volatile(word as *mut u32, PATTERN) };
    }
    let start = ticks();
    let result = core::hint::black_box(f());
    let elapsed = ticks() - start;
    let lowest = (bottom..top)
        .step_by(4)
        // SAFETY: the same words, read back.
        .find(|&word| unsafe { core::ptr::read_volatile(word as *const u32) } != PATTERN)
        .unwrap_or(top);
    (result, Cost { instructions: elapsed * INSTRUCTIONS_PER_TICK, stack: top - lowest })
}

/// A panic (none is expected: the solvers return errors) ends the run with a failure status.
#[cfg(not(feature = "prove-no-panic"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    cortex_m_semihosting::debug::exit(cortex_m_semihosting::debug::EXIT_FAILURE);
    loop {
        cortex_m::asm::wfi();
    }
}

/// With `--features prove-no-panic` the panic handler calls a function that exists nowhere: the
/// program links only if the optimiser has removed every path to a panic, which proves that no
/// input reaches one (every bounds check and `unwrap` left in the code is unreachable).
#[cfg(feature = "prove-no-panic")]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    unsafe extern "C" {
        fn transflex_firmware_reaches_a_panic() -> !;
    }
    // SAFETY: never called in a program that links; the link fails where it could be.
    unsafe { transflex_firmware_reaches_a_panic() }
}

/// A program that runs one solver and prints one number from it: the flash (`.text`) it takes is
/// that program's less the baseline's (`flash_baseline`, which computes nothing).
#[macro_export]
macro_rules! flash_probe {
    ($solve:expr) => {
        #[cortex_m_rt::entry]
        fn main() -> ! {
            let solve: fn() -> Result<f64, transflex::Error> = $solve;
            match solve() {
                Ok(x) => cortex_m_semihosting::hprintln!("{:e}", x),
                Err(e) => cortex_m_semihosting::hprintln!("error {}", e),
            }
            cortex_m_semihosting::debug::exit(cortex_m_semihosting::debug::EXIT_SUCCESS);
            loop {
                cortex_m::asm::wfi();
            }
        }
    };
}
