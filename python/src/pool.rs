//! The thread pool the parallel sweeps run on, one per process.
//!
//! rayon's global pool does not survive `fork`: a child process (a `multiprocessing` or
//! `ProcessPoolExecutor` worker started by fork, the default on Linux before Python 3.14)
//! inherits the pool's state but not its threads, and its first parallel sweep waits for
//! them forever. The extension therefore runs its library calls inside a pool of its own,
//! built anew in each process (an inherited one is left alone: its threads are gone).

use std::sync::atomic::{AtomicPtr, Ordering};

/// A pool and the process that built it.
struct Entry {
    pid: u32,
    pool: rayon::ThreadPool,
}

static POOL: AtomicPtr<Entry> = AtomicPtr::new(std::ptr::null_mut());

/// This process' pool (rayon's default size: `RAYON_NUM_THREADS` or one thread per core,
/// as the command line has), or `None` if no thread can be started.
fn pool() -> Option<&'static rayon::ThreadPool> {
    let pid = std::process::id();
    let p = POOL.load(Ordering::Acquire);
    // SAFETY: entries are leaked, never freed, so a non-null pointer stays valid.
    if let Some(e) = unsafe { p.as_ref() } {
        if e.pid == pid {
            return Some(&e.pool);
        }
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .thread_name(|i| format!("gyrobeam-{i}"))
        .build()
        .ok()?;
    let entry: &'static Entry = Box::leak(Box::new(Entry { pid, pool }));
    // Two threads racing here each leak a pool; either is good for this process.
    POOL.store(entry as *const Entry as *mut Entry, Ordering::Release);
    Some(&entry.pool)
}

/// Runs `job` with this process' pool as the one its parallel iterators use.
pub fn install<T: Send>(job: impl FnOnce() -> T + Send) -> T {
    match pool() {
        Some(p) => p.install(job),
        None => job(),
    }
}
