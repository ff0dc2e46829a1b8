//! The automatic choice of backend: a hardware adapter, else software Vulkan, else CPU.

use super::{Cpu, EnsembleBackend, Precision};
use crate::column::{ColumnBackend, ColumnEnsemble, ColumnResult};
use crate::ensemble::Ensemble;
use crate::error::EnsembleError;
use crate::podium::{PodiumBackend, PodiumEnsemble, PodiumResult};
use crate::result::EnsembleResult;
#[cfg(feature = "wgpu")]
use crate::wgpu::Wgpu;

/// One of the backends, chosen by hand or by [`Backend::auto`].
#[derive(Debug)]
pub enum Backend {
    /// The rayon backend.
    Cpu(Cpu),
    /// The wgpu backend (feature `wgpu`).
    #[cfg(feature = "wgpu")]
    Wgpu(Box<Wgpu>),
}

/// What [`Backend::auto`] chose and why.
#[derive(Debug)]
pub struct Selection {
    /// The chosen backend.
    pub backend: Backend,
    /// One line per adapter tried (accepted or rejected, with the reason) and the choice.
    pub log: Vec<String>,
}

impl Backend {
    /// Picks a hardware adapter that passes the self-test, else a software one (llvmpipe),
    /// else the CPU backend, and says which in [`Selection::log`]. Without the `wgpu`
    /// feature: the CPU backend.
    pub fn auto() -> Selection {
        #[allow(unused_mut)]
        let mut log = Vec::new();
        #[cfg(feature = "wgpu")]
        for adapter in Wgpu::adapters() {
            let info = adapter.get_info();
            match Wgpu::from_adapter(&adapter, Default::default()) {
                Ok(w) => {
                    log.push(format!("chose {}", w.describe()));
                    return Selection {
                        backend: Backend::Wgpu(Box::new(w)),
                        log,
                    };
                }
                Err(e) => log.push(format!("skipped {} ({:?}): {e}", info.name, info.backend)),
            }
        }
        let cpu = Cpu::new();
        let reason = if cfg!(feature = "wgpu") {
            "no usable GPU adapter"
        } else {
            "built without the wgpu feature"
        };
        log.push(format!("{reason}; chose {}", cpu.describe()));
        Selection {
            backend: Backend::Cpu(cpu),
            log,
        }
    }

    fn inner(&self) -> &dyn EnsembleBackend {
        match self {
            Backend::Cpu(c) => c,
            #[cfg(feature = "wgpu")]
            Backend::Wgpu(w) => w.as_ref(),
        }
    }
}

impl EnsembleBackend for Backend {
    fn describe(&self) -> String {
        self.inner().describe()
    }
    fn precision(&self) -> Precision {
        self.inner().precision()
    }
    fn run(&self, ensemble: &Ensemble) -> Result<EnsembleResult, EnsembleError> {
        self.inner().run(ensemble)
    }
}

impl ColumnBackend for Backend {
    fn run_columns(&self, ensemble: &ColumnEnsemble) -> Result<ColumnResult, EnsembleError> {
        match self {
            Backend::Cpu(c) => c.run_columns(ensemble),
            #[cfg(feature = "wgpu")]
            Backend::Wgpu(w) => w.run_columns(ensemble),
        }
    }
}

impl PodiumBackend for Backend {
    fn run_podiums(&self, ensemble: &PodiumEnsemble) -> Result<Vec<PodiumResult>, EnsembleError> {
        match self {
            Backend::Cpu(c) => c.run_podiums(ensemble),
            #[cfg(feature = "wgpu")]
            Backend::Wgpu(w) => w.run_podiums(ensemble),
        }
    }
}
