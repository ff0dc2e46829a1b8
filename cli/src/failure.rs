//! The report of a step the analysis gave up on: which step, at what time, every attempt at
//! it (a script's fallback `analyze` calls at the same step included) with its iterations and
//! last norm, and the cause: the element (with its materials) carrying the largest
//! unbalance, or the node and DOF of a singular tangent.

use crate::provenance::element_parts;
use crate::session::Session;
use seisfe::kernel::AnalysisError;
use std::fmt;

/// A step that failed, with every attempt at it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FailureReport {
    /// The step (1-based count of committed steps of the whole run, plus one).
    pub step: usize,
    /// Target time of the step.
    pub time: f64,
    /// Every attempt at the step, in order (e.g. `Newton: 10 iterations, last NormDispIncr
    /// norm 3.1e-4`), over the `analyze` calls that tried it.
    pub attempts: Vec<String>,
    /// Why the last attempt failed: where the unbalance is, the singular DOF, or the error.
    pub cause: String,
}

impl fmt::Display for FailureReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "step {} (t = {}): tried {}; {}",
            self.step,
            self.time,
            self.attempts.join(", then "),
            self.cause
        )
    }
}

/// The attempt and cause `e` describes, with the target time of the step.
fn attempt_and_cause(s: &Session, e: &AnalysisError, algorithm: &str) -> (f64, String, String) {
    let now = s.domain.as_ref().map_or(0.0, |d| d.time());
    match e {
        AnalysisError::NotConverged {
            time,
            attempts,
            unbalance,
        } => {
            let cause = match unbalance {
                Some(u) => {
                    let parts = element_parts(s, u.element.0);
                    let parts = if parts.is_empty() {
                        String::new()
                    } else {
                        format!(", built from {parts}")
                    };
                    format!(
                        "largest unbalance {:.3e} at {} DOF {}; element with the largest unbalance: {} ({}{parts}), norm {:.3e}",
                        u.value, u.node, u.dof, u.element, u.element_type, u.element_norm
                    )
                }
                None => "no unbalance could be evaluated".to_string(),
            };
            (*time, attempts.clone(), cause)
        }
        AnalysisError::Singular {
            node,
            dof,
            time,
            source,
        } => (
            *time,
            format!("{algorithm}: stopped"),
            format!("singular tangent at {node} DOF {dof} ({source})"),
        ),
        other => (now, format!("{algorithm}: stopped"), other.to_string()),
    }
}

/// Records the failure `e` of step `step` (tried with `algorithm`) in the session: a second
/// failure of the same step adds its attempt to the report. Returns the report.
pub fn record_failure(
    s: &mut Session,
    step: usize,
    algorithm: &str,
    e: &AnalysisError,
) -> FailureReport {
    let (time, attempt, cause) = attempt_and_cause(s, e, algorithm);
    let report = match s.stats.failure.take() {
        Some(mut r) if r.step == step => {
            r.attempts.push(attempt);
            r.time = time;
            r.cause = cause;
            r
        }
        _ => FailureReport {
            step,
            time,
            attempts: vec![attempt],
            cause,
        },
    };
    s.stats.failure = Some(report.clone());
    report
}
