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

    /// Writes one CSV row per system (header `system,peak_theta,peak_over_alpha,
    /// peak_theta_time,peak_drift,drift_ratio,peak_drift_time,overturned,overturn_time,
    /// impacts,final_theta,final_theta_dot,final_u,final_u_dot,final_in_contact`), reals in
    /// shortest round-trip form, so that the peaks read back exactly (e.g. as the demands
    /// of [`seisfe_rocking::psdm::fit_demand_model`]).
    pub fn write_csv(&self, mut w: impl std::io::Write) -> std::io::Result<()> {
        writeln!(
            w,
            "system,peak_theta,peak_over_alpha,peak_theta_time,peak_drift,drift_ratio,peak_drift_time,overturned,overturn_time,impacts,final_theta,final_theta_dot,final_u,final_u_dot,final_in_contact"
        )?;
        for i in 0..self.len() {
            let [th, w_th, u, v] = self.final_state[i];
            writeln!(
                w,
                "{i},{:e},{:e},{:e},{:e},{:e},{:e},{},{:e},{},{th:e},{w_th:e},{u:e},{v:e},{}",
                self.peak_theta[i],
                self.peak_over_alpha(i),
                self.peak_theta_time[i],
                self.peak_drift[i],
                self.drift_ratio(i),
                self.peak_drift_time[i],
                self.overturned[i],
                self.overturn_time[i],
                self.impacts[i],
                self.final_in_contact[i]
            )?;
        }
        Ok(())
    }

    /// Writes the whole result as one JSON object with the field names of this struct
    /// (reals in shortest round-trip form, non-finite ones as `null`).
    pub fn write_json(&self, w: impl std::io::Write) -> std::io::Result<()> {
        serde_json::to_writer(w, self).map_err(std::io::Error::other)
    }
}
