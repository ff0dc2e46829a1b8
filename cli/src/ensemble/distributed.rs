//! The cases over the ranks of an `mpirun` job (feature `mpi`): rank 0 hands out one case
//! at a time to whichever worker asks (rank 1 .. N-1, each running its case in its own
//! session), receives the row back, gives that worker its next case and writes the row.
//! Every message of a worker gets one reply, a case index (< 0: none left); a worker starts
//! with [`AHEAD`] requests, so it always has its next case before it finishes one and never
//! waits for the round trip to rank 0.
//!
//! A worker that dies takes the job down (Open MPI aborts the others and names the rank);
//! the rows written up to then are whole, and `--resume` runs the cases left.

use super::case::{self, Context};
use super::plan::{Case, Plan};
use super::results::{has_collapse, Row};
use mpi::topology::SimpleCommunicator;
use mpi::traits::{Communicator, Destination, Source};

/// Tag of the case indices rank 0 sends.
const WORK: i32 = 21;
/// Tag of the rows (and the first, empty, requests) a worker sends.
const ROW: i32 = 22;
/// Rank 0's sleep between two polls for a worker's message.
const POLL: std::time::Duration = std::time::Duration::from_micros(200);
/// Requests a worker keeps in flight: the case it runs and the next one.
pub const AHEAD: usize = 2;

/// Rank 0: hands out `order` (indices into the plan's cases) to the workers and calls
/// `sink` with each row (and whether more rows are already waiting, so that the file is
/// synced once per batch); returns once every worker is dismissed. A worker gets its next
/// case before its row is written, so the write is off its path.
pub fn coordinate(
    comm: &SimpleCommunicator,
    plan: &Plan,
    order: &[usize],
    sink: &mut dyn FnMut(Row, bool),
) -> Result<(), String> {
    // each worker is answered "none left" AHEAD times before it stops sending
    let mut active = (comm.size() as usize - 1) * AHEAD;
    let mut next = 0;
    let mut failure = None;
    while active > 0 {
        let (bytes, status) = next_message(comm);
        let from = status.source_rank();
        let parsed = (!bytes.is_empty()).then(|| {
            String::from_utf8(bytes)
                .map_err(|_| "not UTF-8".to_string())
                .and_then(|l| Row::parse(l.trim_end(), plan))
        });
        if let Some(Err(e)) = &parsed {
            failure = Some(format!("rank {from} sent a bad row: {e}"));
        }
        let index = match order.get(next) {
            Some(&i) if failure.is_none() => {
                next += 1;
                i as i64
            }
            _ => {
                active -= 1;
                -1
            }
        };
        comm.process_at_rank(from).send_with_tag(&index, WORK);
        if let Some(Ok(row)) = parsed {
            let more = comm.any_process().immediate_probe_with_tag(ROW).is_some();
            sink(row, more);
        }
    }
    failure.map_or(Ok(()), Err)
}

/// The next message of any worker. Rank 0 polls and sleeps [`POLL`] between polls instead
/// of blocking in `MPI_Recv`, whose busy wait would take a core from the workers when rank 0
/// shares a node with them; the latency it adds is hidden by the case a worker has ahead.
fn next_message(comm: &SimpleCommunicator) -> (Vec<u8>, mpi::point_to_point::Status) {
    loop {
        if let Some(status) = comm.any_process().immediate_probe_with_tag(ROW) {
            return comm
                .process_at_rank(status.source_rank())
                .receive_vec_with_tag::<u8>(ROW);
        }
        std::thread::sleep(POLL);
    }
}

/// A worker rank: asks rank 0 for cases and runs them until dismissed.
pub fn work(comm: &SimpleCommunicator, plan: &Plan, cases: &[Case], cx: &Context) {
    let root = comm.process_at_rank(0);
    let collapse_column = has_collapse(plan);
    let ask: [u8; 0] = [];
    for _ in 0..AHEAD {
        root.send_with_tag(&ask[..], ROW);
    }
    // replies owed to this worker; after the first "none left" only dismissals follow
    let mut owed = AHEAD;
    while owed > 0 {
        let (index, _) = root.receive_with_tag::<i64>(WORK);
        owed -= 1;
        if let Some(c) = usize::try_from(index).ok().and_then(|i| cases.get(i)) {
            let row = case::run(plan, c, cx);
            root.send_with_tag(row.line(collapse_column).as_bytes(), ROW);
            owed += 1;
        }
    }
}
