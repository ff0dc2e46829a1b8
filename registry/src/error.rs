//! Errors of carrying out a command or building a component: every bad input names the
//! command and the problem.

use seisfe_kernel::{AnalysisError, EleTag, ElementError, MaterialError, ModelError};
use seisfe_motions::MotionError;

/// An OpenSees command that could not be carried out.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Wrong, missing or unsupported arguments.
    #[error("{command}: {message}")]
    Input {
        /// The command (e.g. `element zeroLength`).
        command: String,
        /// What is wrong.
        message: String,
    },
    /// The model rejected the command (missing node, duplicate tag, ...).
    #[error("{command}: {source}")]
    Model {
        /// The command.
        command: String,
        /// The model's error.
        source: ModelError,
    },
    /// A material or section rejected its parameters.
    #[error("{command}: {source}")]
    Material {
        /// The command.
        command: String,
        /// The material's error.
        source: MaterialError,
    },
    /// An analysis object rejected its parameters (an integrator, a test, ...).
    #[error("{command}: {source}")]
    Setup {
        /// The command.
        command: String,
        /// The error.
        source: AnalysisError,
    },
    /// A file could not be read or written.
    #[error("{command}: file '{path}': {message}")]
    File {
        /// The command.
        command: String,
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
    /// A ground-motion file could not be read.
    #[error("{command}: {source}")]
    Motion {
        /// The command.
        command: String,
        /// The reader's error.
        source: MotionError,
    },
}

impl Error {
    /// An input error of `command`.
    pub fn input(command: &str, message: impl Into<String>) -> Self {
        Error::Input {
            command: command.to_string(),
            message: message.into(),
        }
    }

    /// Element `tag` rejected its input (`command` names it, e.g. `element truss 3`).
    pub fn element(command: &str, tag: u32, source: ElementError) -> Self {
        Error::Model {
            command: command.to_string(),
            source: ModelError::Element {
                element: EleTag(tag),
                source,
            },
        }
    }
}

/// Adds the command name to library errors.
pub trait ErrorContext<T> {
    /// Maps the error into an [`Error`] naming `command`.
    fn ctx(self, command: &str) -> Result<T, Error>;
}

impl<T> ErrorContext<T> for Result<T, ModelError> {
    fn ctx(self, command: &str) -> Result<T, Error> {
        self.map_err(|source| Error::Model {
            command: command.to_string(),
            source,
        })
    }
}

impl<T> ErrorContext<T> for Result<T, MaterialError> {
    fn ctx(self, command: &str) -> Result<T, Error> {
        self.map_err(|source| Error::Material {
            command: command.to_string(),
            source,
        })
    }
}

impl<T> ErrorContext<T> for Result<T, AnalysisError> {
    fn ctx(self, command: &str) -> Result<T, Error> {
        self.map_err(|source| Error::Setup {
            command: command.to_string(),
            source,
        })
    }
}

impl<T> ErrorContext<T> for Result<T, MotionError> {
    fn ctx(self, command: &str) -> Result<T, Error> {
        self.map_err(|source| Error::Motion {
            command: command.to_string(),
            source,
        })
    }
}
