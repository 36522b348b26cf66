//! The end of a firmware run under QEMU: the exit status over semihosting, and a panic
//! handler that reports a failure.

use cortex_m_semihosting::{debug, hprintln};

/// Ends the run with success if `ok`.
pub fn exit(ok: bool) -> ! {
    debug::exit(if ok {
        debug::EXIT_SUCCESS
    } else {
        debug::EXIT_FAILURE
    });
    loop {
        cortex_m::asm::wfi();
    }
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    hprintln!("panic");
    exit(false)
}
