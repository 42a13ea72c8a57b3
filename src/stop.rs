//! Stopping cleanly on SIGINT (Ctrl-C) and SIGTERM (what a batch scheduler sends at the time
//! limit, and `kill`'s default).
//!
//! LIGGGHTS dies at once on either signal, in the middle of whatever it was writing. wetdem,
//! once [`install`]ed (the `wetdem` command does so for a run, not for `--check`), only
//! records the signal: the run loop finishes the step it is in, writes the output due at a
//! run's last step (the thermo line, and a restart snapshot of the step if `restart N FILE`
//! is on), and stops with an error naming the signal and the step ([`stopped`]); between
//! commands the deck stops before the next one. Every output is then
//! closed as after any deck error, so each file holds complete records: a dump's frames, the
//! HDF5 file's index, the log's lines. The exit status is 128 + the signal's number (130,
//! 143), as a shell reports a process killed by it.
//!
//! A second SIGINT or SIGTERM ends the process at once with the same status, for a stop that
//! takes too long (a long command between steps).

use crate::deck::diagnostic::Diagnostic;
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::flag;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// The number of the first signal received, 0 before any.
static RECEIVED: AtomicUsize = AtomicUsize::new(0);

/// Set by the first signal: the next one ends the process at once.
static ARMED: AtomicBool = AtomicBool::new(false);

/// A signal that asked the run to stop.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signal(i32);

impl Signal {
    /// `SIGINT` or `SIGTERM`.
    pub fn name(self) -> &'static str {
        match self.0 {
            SIGINT => "SIGINT",
            SIGTERM => "SIGTERM",
            _ => "a signal",
        }
    }

    /// The exit status: 128 + the signal's number, as shells report a process the signal
    /// killed.
    pub fn exit_status(self) -> i32 {
        128 + self.0
    }
}

/// Handles SIGINT and SIGTERM as described in the module documentation, for the rest of the
/// process's life.
pub fn install() -> std::io::Result<()> {
    for signal in [SIGINT, SIGTERM] {
        // Registered first, so that it sees the flag as the previous signal left it.
        flag::register_conditional_shutdown(signal, 128 + signal, &ARMED)?;
        flag::register_usize(signal, &RECEIVED, signal as usize)?;
        flag::register(signal, &ARMED)?;
    }
    Ok(())
}

/// The signal received, if any (always `None` unless [`install`]ed).
pub fn requested() -> Option<Signal> {
    match RECEIVED.load(Ordering::Relaxed) {
        0 => None,
        n => Some(Signal(n as i32)),
    }
}

/// The error that ends a run stopped by `signal` after step `step`, `done` steps into a run
/// of `steps`.
pub fn stopped(signal: Signal, step: i64, done: u64, steps: u64) -> Diagnostic {
    Diagnostic::error(format!(
        "run stopped by {} at step {step} ({done} of its {steps} steps done)",
        signal.name()
    ))
    .hint(
        "every output written so far is complete; to go on, continue from the last restart \
         file (with `restart N FILE`, wetdem writes one of this step too)",
    )
}

/// The error for a command not run because `signal` arrived before it.
pub fn before_command(signal: Signal) -> Diagnostic {
    Diagnostic::error(format!("stopped by {} before this command", signal.name()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statuses_are_those_a_shell_reports() {
        assert_eq!(Signal(SIGINT).exit_status(), 130);
        assert_eq!(Signal(SIGTERM).exit_status(), 143);
        assert_eq!(Signal(SIGTERM).name(), "SIGTERM");
    }
}
