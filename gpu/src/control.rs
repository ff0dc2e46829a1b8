//! Progress and cancellation of long runs, shared between the run and its caller.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// A handle a caller keeps while a backend runs: it counts the systems done and asks the
/// run to stop. Clones share the same state (pass one to [`crate::Cpu::with_control`] or
/// [`crate::Wgpu::with_control`], keep one to watch, e.g. from a thread that draws a
/// progress bar, see [`Control::progress_bar`]). Every model (blocks, columns,
/// podiums) honours it on both backends.
#[derive(Debug, Clone, Default)]
pub struct Control {
    done: Arc<AtomicUsize>,
    total: Arc<AtomicUsize>,
    cancelled: Arc<AtomicBool>,
}

impl Control {
    /// A fresh handle: nothing done, not cancelled.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks the run to stop; it returns [`crate::EnsembleError::Cancelled`] soon after
    /// (on the CPU checked once per motion step of every system or chunk of systems, on
    /// a GPU before every dispatch).
    pub fn cancel(&self) {
        self.cancelled.store(true, Ordering::Relaxed);
    }

    /// Whether [`Control::cancel`] was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancelled.load(Ordering::Relaxed)
    }

    /// `(systems finished, systems in the run)` of the current run. On a GPU, where all
    /// systems advance together, "finished" counts every system in proportion to the
    /// motion steps dispatched so far.
    pub fn progress(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }

    pub(crate) fn start(&self, total: usize) {
        self.done.store(0, Ordering::Relaxed);
        self.total.store(total, Ordering::Relaxed);
    }

    pub(crate) fn finished(&self, systems: usize) {
        self.done.fetch_add(systems, Ordering::Relaxed);
    }

    /// Sets the progress to `systems` (the wgpu backend reports per dispatch).
    #[cfg(feature = "wgpu")]
    pub(crate) fn set_done(&self, systems: usize) {
        self.done.store(systems, Ordering::Relaxed);
    }
}
