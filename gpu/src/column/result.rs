//! What a column-foundation ensemble run returns, per system.

use crate::backend::Precision;

/// Outcome of a [`crate::ColumnEnsemble`] run: one entry per system in every vector.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ColumnResult {
    /// Peak |θ| (rad), up to overturning.
    pub peak_theta: Vec<f64>,
    /// Time of the peak |θ| (s).
    pub peak_theta_time: Vec<f64>,
    /// Peak column drift |u| (m, Figure 4.3: deck displacement relative to the rotated
    /// foundation).
    pub peak_drift: Vec<f64>,
    /// Time of the peak |u| (s).
    pub peak_drift_time: Vec<f64>,
    /// Whether the system overturned (`s θ` reached the overturning angle).
    pub overturned: Vec<bool>,
    /// Time of overturning (s), meaningful where `overturned`.
    pub overturn_time: Vec<f64>,
    /// Number of impacts (returns to θ = 0 with the full-contact law Eq. 4.22 / 4.25).
    pub impacts: Vec<u32>,
    /// Final state `[θ, θ', u, u']`: at the end time, or at overturning.
    pub final_state: Vec<[f64; 4]>,
    /// Whether the system is in full contact at the end.
    pub final_in_contact: Vec<bool>,
    /// Slenderness `atan(b / H)` of each system, to normalise the peak.
    pub alpha: Vec<f64>,
    /// Column height H of each system, to normalise the drift.
    pub height: Vec<f64>,
    /// Which backend produced it.
    pub backend: String,
    /// Floating-point precision of the arithmetic.
    pub precision: Precision,
}

impl ColumnResult {
    /// Number of systems.
    pub fn len(&self) -> usize {
        self.peak_theta.len()
    }

    /// Whether the result holds no system.
    pub fn is_empty(&self) -> bool {
        self.peak_theta.is_empty()
    }

    /// Peak |θ| / α of system `i`.
    pub fn peak_over_alpha(&self, i: usize) -> f64 {
        self.peak_theta[i] / self.alpha[i]
    }

    /// Peak drift ratio |u| / H of system `i`.
    pub fn drift_ratio(&self, i: usize) -> f64 {
        self.peak_drift[i] / self.height[i]
    }

    /// Writes the whole result as one JSON object with the field names of this struct
    /// (reals in shortest round-trip form, non-finite ones as `null`).
    pub fn write_json(&self, w: impl std::io::Write) -> std::io::Result<()> {
        serde_json::to_writer(w, self).map_err(std::io::Error::other)
    }
}
