//! A stop request for long optimizations: a cluster scheduler warns a job with a signal
//! before its time limit (sbatch `--signal`) or before preemption and `scancel` (SIGTERM).
//! The protocol checks the request between generations, right after a checkpoint, so a
//! stopped run loses no finished generation and resumes exactly where it stopped.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, LazyLock};

static REQUESTED: LazyLock<Arc<AtomicBool>> = LazyLock::new(|| Arc::new(AtomicBool::new(false)));

/// True once a stop was requested (by a signal or `request`).
pub(crate) fn requested() -> bool {
    REQUESTED.load(Ordering::Relaxed)
}

/// Ask the running optimization to stop after the generation in progress.
pub fn request() {
    REQUESTED.store(true, Ordering::Relaxed);
}

/// Withdraw a stop request (a library caller, such as the Python package, that asked one
/// optimization to stop and starts another in the same process).
pub fn clear() {
    REQUESTED.store(false, Ordering::Relaxed);
}

/// SIGTERM, SIGUSR1 and SIGINT request a stop instead of killing the process. A second
/// SIGINT (Ctrl-C pressed twice) still ends it at once. A process that started with SIGINT
/// ignored keeps ignoring it: a shell without job control starts `cmd &` so, to keep a
/// Ctrl-C meant for the script in the foreground from reaching its background jobs (the
/// convention sh, make and Python follow too).
/// Installs once per process: a second call would read our own SIGINT handler as the
/// inherited disposition, and a doubled conditional shutdown would end at the first Ctrl-C.
pub(crate) fn on_signals() -> std::io::Result<()> {
    use signal_hook::consts::{SIGINT, SIGTERM, SIGUSR1};
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    if INSTALLED.swap(true, Ordering::SeqCst) {
        return Ok(());
    }
    let flag = Arc::clone(&REQUESTED);
    let mut signals = vec![SIGTERM, SIGUSR1];
    if !ignored_at_start(SIGINT) {
        signal_hook::flag::register_conditional_shutdown(SIGINT, 130, Arc::clone(&flag))?;
        signals.push(SIGINT);
    }
    for sig in signals {
        signal_hook::flag::register(sig, Arc::clone(&flag))?;
    }
    Ok(())
}

/// Whether `signal`'s disposition is SIG_IGN (read before any handler of ours is installed).
fn ignored_at_start(signal: libc::c_int) -> bool {
    // SAFETY: sigaction with a null new action only reads the current disposition into `old`.
    unsafe {
        let mut old: libc::sigaction = std::mem::zeroed();
        libc::sigaction(signal, std::ptr::null(), &mut old) == 0 && old.sa_sigaction == libc::SIG_IGN
    }
}

/// A run stopped on request after its last checkpoint (an optimization, or a sweep's case):
/// not a failure, and running it again continues it exactly. The command exits with
/// `EXIT_CODE`, so a batch script can tell it from a failure.
#[derive(Debug)]
pub struct Stopped {
    /// What stopped: "the optimization", "case NAME".
    pub(crate) what: String,
    pub(crate) set: u64,
    pub(crate) generation: u64,
    /// How to continue it.
    pub(crate) resume: String,
}

impl Stopped {
    /// BSD's EX_TEMPFAIL: try again later.
    pub const EXIT_CODE: i32 = 75;
}

impl std::fmt::Display for Stopped {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} stopped on request after the checkpoint of set {} generation {}; {}", self.what, self.set, self.generation, self.resume)
    }
}

impl std::error::Error for Stopped {}
