//! Long computations with the interpreter released, stoppable with Ctrl-C.
//!
//! Python runs signal handlers only in the main thread, between bytecodes, so a computation
//! that holds the calling thread cannot see a Ctrl-C. [`run`] moves the job to a worker
//! thread and lets the caller poll `PyErr_CheckSignals` every [`POLL`]. On an exception
//! (usually `KeyboardInterrupt`) it raises the cancel flag the job checks between spins
//! (see [`Cancel::check`]) and returns the exception once the worker has stopped.

use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::Duration;

use pyo3::prelude::*;

/// How often the waiting thread looks for signals.
pub const POLL: Duration = Duration::from_millis(50);

/// Set when the caller wants the job to stop.
#[derive(Default)]
pub struct Cancel(AtomicBool);

/// The unwinding payload that ends a cancelled job (never printed: it is raised with
/// `resume_unwind`, which skips the panic hook, and caught in [`run`]).
struct Cancelled;

impl Cancel {
    /// Ends the job (by unwinding to [`run`]) if cancellation was requested.
    pub fn check(&self) {
        if self.0.load(Ordering::Relaxed) {
            resume_unwind(Box::new(Cancelled));
        }
    }
}

/// Runs `job` without the interpreter lock on a worker thread; Ctrl-C (any exception from
/// the signal handlers) cancels it and is returned as the error.
pub fn run<T, F>(py: Python<'_>, job: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&Cancel) -> T + Send,
{
    let cancel = Cancel::default();
    let done = (Mutex::new(false), Condvar::new());
    std::thread::scope(|scope| {
        let worker = scope.spawn(|| {
            let out = catch_unwind(AssertUnwindSafe(|| job(&cancel)));
            let (flag, cv) = &done;
            *flag.lock().unwrap_or_else(|p| p.into_inner()) = true;
            cv.notify_all();
            out
        });
        let mut interrupt = None;
        loop {
            let finished = py.detach(|| {
                let (flag, cv) = &done;
                let guard = flag.lock().unwrap_or_else(|p| p.into_inner());
                let (guard, _) = cv
                    .wait_timeout_while(guard, POLL, |finished| !*finished)
                    .unwrap_or_else(|p| p.into_inner());
                *guard
            });
            if finished {
                break;
            }
            if let Err(e) = py.check_signals() {
                cancel.0.store(true, Ordering::Relaxed);
                interrupt = Some(e);
                break;
            }
        }
        let out = py.detach(|| worker.join());
        // The worker catches every unwind, so `join` itself cannot fail.
        let out = out.unwrap_or_else(|p| resume_unwind(p));
        match (interrupt, out) {
            (Some(e), _) => Err(e),
            (None, Ok(value)) => Ok(value),
            (None, Err(payload)) => resume_unwind(payload),
        }
    })
}
