//! A terminal progress bar (indicatif) that follows a [`Control`] while a run goes on.

use crate::control::Control;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

/// Redraw interval of the bar.
const TICK: Duration = Duration::from_millis(100);

/// An indicatif bar on stderr, redrawn from a [`Control`]'s progress by a small thread
/// until [`ProgressBar::finish`] (or drop). indicatif draws nothing where stderr is not a
/// terminal, so a bar costs nothing in logs and tests.
///
/// ```
/// use seisfe_gpu::{Control, Cpu};
/// let control = Control::new();
/// let bar = control.progress_bar("blocks");
/// let _cpu = Cpu::new().with_control(control.clone());
/// // ... run an ensemble on _cpu ...
/// bar.finish();
/// ```
#[derive(Debug)]
pub struct ProgressBar {
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
}

impl Control {
    /// Starts a progress bar on stderr labelled `label` that follows this control: its
    /// length is the run's number of systems, its position the systems finished.
    pub fn progress_bar(&self, label: &str) -> ProgressBar {
        let control = self.clone();
        let stop = Arc::new(AtomicBool::new(false));
        let flag = stop.clone();
        let bar = indicatif::ProgressBar::new(0).with_message(label.to_owned());
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{msg} [{elapsed_precise}] {wide_bar} {pos}/{len} systems (eta {eta})",
        ) {
            bar.set_style(style);
        }
        let thread = std::thread::spawn(move || loop {
            let (done, total) = control.progress();
            bar.set_length(total as u64);
            bar.set_position(done as u64);
            if flag.load(Ordering::Relaxed) {
                bar.finish();
                return;
            }
            std::thread::sleep(TICK);
        });
        ProgressBar {
            stop,
            thread: Some(thread),
        }
    }
}

impl ProgressBar {
    /// Draws the final state and stops the bar's thread.
    pub fn finish(mut self) {
        self.stop_thread();
    }

    fn stop_thread(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(t) = self.thread.take() {
            // the drawing thread only sleeps and draws; a panic there loses only the bar
            let _ = t.join();
        }
    }
}

impl Drop for ProgressBar {
    fn drop(&mut self) {
        self.stop_thread();
    }
}
