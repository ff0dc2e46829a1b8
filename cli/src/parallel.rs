//! The processes of an `mpirun` job, as OpenSeesMP's commands see them (`getPID`, `getNP`,
//! `barrier`, `send`, `recv`, `Bcast`) and as `seisfe ensemble` distributes its cases.
//!
//! With the cargo feature `mpi` and the process started by a launcher (`mpirun`/`mpiexec`,
//! recognised by the variables it sets: `OMPI_COMM_WORLD_SIZE`, `PMI_SIZE`, `PMIX_RANK`),
//! [`Mpi::start`] initialises MPI and this thread talks to the other ranks of
//! `MPI_COMM_WORLD`. Otherwise (no launcher, or a build without the feature) the process is
//! alone: rank 0 of 1, `barrier` and a broadcast do nothing, and a point-to-point message has
//! no peer (an error naming the rank). MPI is never initialised outside a launcher: Open
//! MPI's singleton start is slow and needs its daemon.

/// Whether a launcher started this process (the variables Open MPI, MPICH/Hydra and PMIx set
/// in each rank's environment).
pub fn under_launcher() -> bool {
    ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"]
        .iter()
        .any(|v| std::env::var_os(v).is_some())
}

/// The number of processes the launcher started, from its variables (`None` outside one).
pub fn launcher_size() -> Option<usize> {
    ["OMPI_COMM_WORLD_SIZE", "PMI_SIZE"]
        .iter()
        .find_map(|v| std::env::var(v).ok()?.parse().ok())
}

/// Where a received message may come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// This rank.
    Rank(usize),
    /// Any rank (`recv -pid ANY`).
    Any,
}

fn no_peer(rank: usize) -> String {
    format!("there is no process {rank}: this run has 1 process (start it under mpirun -n N)")
}

#[cfg(feature = "mpi")]
mod world {
    use super::Source;
    use mpi::environment::Universe;
    use mpi::topology::SimpleCommunicator;
    use mpi::traits::{Communicator, CommunicatorCollectives, Destination, Root, Source as _};
    use std::cell::RefCell;

    /// Tag of the point-to-point messages of `send`/`recv` (the ensemble uses others).
    const TCL_TAG: i32 = 7;

    thread_local! {
        /// The world communicator of the thread that started MPI (the main thread).
        static WORLD: RefCell<Option<SimpleCommunicator>> = const { RefCell::new(None) };
    }

    /// MPI while it lives: initialised by [`Mpi::start`], finalised when dropped.
    pub struct Mpi {
        universe: Option<Universe>,
    }

    impl Mpi {
        /// Initialises MPI when a launcher started the process (else nothing) and makes the
        /// world communicator this thread's.
        pub fn start() -> Self {
            let universe = super::under_launcher().then(mpi::initialize).flatten();
            if let Some(u) = &universe {
                WORLD.with(|w| *w.borrow_mut() = Some(u.world()));
            }
            Self { universe }
        }

        /// Whether MPI runs (a launcher started the process).
        pub fn active(&self) -> bool {
            self.universe.is_some()
        }
    }

    impl Drop for Mpi {
        fn drop(&mut self) {
            WORLD.with(|w| w.borrow_mut().take());
            // dropping the universe calls MPI_Finalize
            self.universe.take();
        }
    }

    /// Runs `f` with this thread's world communicator, if MPI runs on this thread.
    pub fn with_world<R>(f: impl FnOnce(Option<&SimpleCommunicator>) -> R) -> R {
        WORLD.with(|w| f(w.borrow().as_ref()))
    }

    /// Takes the world communicator away from the Tcl commands of this thread (the
    /// ensemble owns it: its case scripts run as one process each) and gives it back when
    /// the returned guard is dropped.
    pub fn lend_world() -> Lent {
        Lent(WORLD.with(|w| w.borrow_mut().take()))
    }

    /// The world communicator lent by [`lend_world`].
    pub struct Lent(Option<SimpleCommunicator>);

    impl Lent {
        /// The communicator, if MPI runs.
        pub fn comm(&self) -> Option<&SimpleCommunicator> {
            self.0.as_ref()
        }
    }

    impl Drop for Lent {
        fn drop(&mut self) {
            if let Some(c) = self.0.take() {
                WORLD.with(|w| *w.borrow_mut() = Some(c));
            }
        }
    }

    pub fn rank() -> usize {
        with_world(|w| w.map_or(0, |w| w.rank() as usize))
    }

    pub fn size() -> usize {
        with_world(|w| w.map_or(1, |w| w.size() as usize))
    }

    pub fn barrier() {
        with_world(|w| {
            if let Some(w) = w {
                w.barrier();
            }
        })
    }

    pub fn send(to: usize, data: &str) -> Result<(), String> {
        with_world(|w| match w {
            Some(w) if to < w.size() as usize => {
                w.process_at_rank(to as i32)
                    .send_with_tag(data.as_bytes(), TCL_TAG);
                Ok(())
            }
            _ => Err(super::no_peer(to)),
        })
    }

    pub fn recv(from: Source) -> Result<String, String> {
        with_world(|w| {
            let w = w.ok_or_else(|| match from {
                Source::Rank(r) => super::no_peer(r),
                Source::Any => "no other process to receive from: this run has 1 process \
                                (start it under mpirun -n N)"
                    .to_string(),
            })?;
            let (bytes, _) = match from {
                Source::Rank(r) if r < w.size() as usize => w
                    .process_at_rank(r as i32)
                    .receive_vec_with_tag::<u8>(TCL_TAG),
                Source::Rank(r) => return Err(super::no_peer(r)),
                Source::Any => w.any_process().receive_vec_with_tag::<u8>(TCL_TAG),
            };
            String::from_utf8(bytes).map_err(|_| "the message received is not UTF-8".to_string())
        })
    }

    pub fn broadcast(value: &str) -> String {
        with_world(|w| {
            let Some(w) = w else {
                return value.to_string();
            };
            let root = w.process_at_rank(0);
            let mut len = value.len() as u64;
            root.broadcast_into(&mut len);
            let mut bytes = if w.rank() == 0 {
                value.as_bytes().to_vec()
            } else {
                vec![0u8; len as usize]
            };
            root.broadcast_into(&mut bytes[..]);
            String::from_utf8_lossy(&bytes).into_owned()
        })
    }
}

#[cfg(not(feature = "mpi"))]
mod world {
    use super::Source;

    /// Stands in for MPI in a build without the feature `mpi`: nothing to start.
    pub struct Mpi;

    impl Mpi {
        /// Nothing to initialise without the feature `mpi`.
        pub fn start() -> Self {
            if super::under_launcher() {
                eprintln!(
                    "warning: started by an MPI launcher, but this seisfe was built without \
                     the feature `mpi`: every rank runs alone"
                );
            }
            Mpi
        }

        /// Never: MPI is not built in.
        pub fn active(&self) -> bool {
            false
        }
    }

    pub fn rank() -> usize {
        0
    }

    pub fn size() -> usize {
        1
    }

    pub fn barrier() {}

    pub fn send(to: usize, _data: &str) -> Result<(), String> {
        Err(super::no_peer(to))
    }

    pub fn recv(from: Source) -> Result<String, String> {
        Err(match from {
            Source::Rank(r) => super::no_peer(r),
            Source::Any => "no other process to receive from: this seisfe was built without \
                            the feature `mpi`"
                .to_string(),
        })
    }

    pub fn broadcast(value: &str) -> String {
        value.to_string()
    }
}

pub use world::Mpi;
#[cfg(feature = "mpi")]
pub use world::{lend_world, with_world, Lent};

/// The rank of this process (0 without MPI).
pub fn rank() -> usize {
    world::rank()
}

/// The number of processes (1 without MPI).
pub fn size() -> usize {
    world::size()
}

/// Waits until every process has called it (`MPI_Barrier`); nothing without MPI.
pub fn barrier() {
    world::barrier()
}

/// Sends `data` to process `to` (not this one).
pub fn send(to: usize, data: &str) -> Result<(), String> {
    if to == rank() {
        return Err(format!("process {to} cannot send to itself"));
    }
    world::send(to, data)
}

/// Receives the next message of `send` from `from`.
pub fn recv(from: Source) -> Result<String, String> {
    if from == Source::Rank(rank()) {
        return Err(format!("process {} cannot receive from itself", rank()));
    }
    world::recv(from)
}

/// Process 0's `value` on every process (a collective: every process calls it).
pub fn broadcast(value: &str) -> String {
    world::broadcast(value)
}
