//! Runs cases in one process on all its cores: worker threads take the next case of the
//! order as they become free (each case in its own Tcl interpreter and session), and the
//! calling thread receives the rows as they end.

use super::case::{self, Context};
use super::plan::{Case, Plan};
use super::results::Row;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;

/// Runs the cases `order` (indices into `cases`) on `jobs` threads, calling `sink` with
/// each row on this thread as it ends (and whether more rows are already waiting).
pub fn run_local(
    plan: &Plan,
    cases: &[Case],
    order: &[usize],
    cx: &Context,
    jobs: usize,
    sink: &mut dyn FnMut(Row, bool),
) -> Result<(), String> {
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<Row>();
    std::thread::scope(|scope| -> Result<(), String> {
        for w in 0..jobs.clamp(1, order.len().max(1)) {
            let (tx, next) = (tx.clone(), &next);
            std::thread::Builder::new()
                .name(format!("case-{w}"))
                .stack_size(case::STACK)
                .spawn_scoped(scope, move || loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    let Some(&i) = order.get(k) else { break };
                    if tx.send(case::run(plan, &cases[i], cx)).is_err() {
                        break;
                    }
                })
                .map_err(|e| format!("cannot start a worker thread: {e}"))?;
        }
        drop(tx);
        while let Ok(row) = rx.recv() {
            // the rows already waiting go with this one, synced once
            let mut batch = vec![row];
            batch.extend(rx.try_iter());
            let n = batch.len();
            for (k, row) in batch.into_iter().enumerate() {
                sink(row, k + 1 < n);
            }
        }
        Ok(())
    })
}
