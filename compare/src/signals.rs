//! SIGINT/SIGTERM handling for the `awd` binary without a signal crate:
//! the handler only writes one byte to a pipe (async-signal-safe); a thread
//! blocked on the pipe removes the staging directories and exits.

use std::io::Read as _;
use std::os::fd::AsRawFd as _;
use std::os::raw::c_int;
use std::sync::atomic::{AtomicI32, Ordering};

/// SIGINT on Linux and macOS.
const SIGINT: c_int = 2;
/// SIGTERM on Linux and macOS.
const SIGTERM: c_int = 15;

/// Write end of the wake-up pipe, for the handler (−1 before install).
static WAKE_FD: AtomicI32 = AtomicI32::new(-1);

unsafe extern "C" {
    fn signal(signum: c_int, handler: extern "C" fn(c_int)) -> usize;
    fn write(fd: c_int, buf: *const u8, count: usize) -> isize;
}

/// The signal handler: one `write(2)`, which POSIX lists as async-signal-safe.
extern "C" fn on_signal(_signum: c_int) {
    let fd = WAKE_FD.load(Ordering::Relaxed);
    if fd >= 0 {
        let byte = 1u8;
        // SAFETY: `fd` is the pipe's write end, kept open for the process's
        // life; the buffer is one valid byte.
        unsafe {
            write(fd, &byte, 1);
        }
    }
}

/// Install the handlers: on SIGINT or SIGTERM, run `cleanup` on a thread
/// and exit with `code`. Returns an error if the pipe cannot be made.
pub fn install(cleanup: fn(), code: i32) -> std::io::Result<()> {
    let (mut reader, writer) = std::io::pipe()?;
    WAKE_FD.store(writer.as_raw_fd(), Ordering::Relaxed);
    // The write end must stay open while the process runs.
    std::mem::forget(writer);
    std::thread::Builder::new()
        .name("awd-signals".into())
        .spawn(move || {
            let mut b = [0u8; 1];
            if reader.read_exact(&mut b).is_ok() {
                cleanup();
                std::process::exit(code);
            }
        })?;
    for sig in [SIGINT, SIGTERM] {
        // SAFETY: `on_signal` only performs an async-signal-safe write.
        unsafe {
            signal(sig, on_signal);
        }
    }
    Ok(())
}
