//! What an ensemble run returns, per system, in structure-of-arrays form.

use crate::backend::Precision;

/// Outcome of an ensemble run: one entry per system in every vector.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EnsembleResult {
    /// Peak |θ| (rad).
    pub peak: Vec<f64>,
    /// Time of the peak (s).
    pub peak_time: Vec<f64>,
    /// Whether the block overturned.
    pub overturned: Vec<bool>,
    /// Time of overturning (s), meaningful where `overturned`.
    pub overturn_time: Vec<f64>,
    /// Number of impacts (θ = 0 crossings with the impact law applied).
    pub impacts: Vec<u32>,
    /// Final rotation θ (rad): at the end time, or at overturning.
    pub final_theta: Vec<f64>,
    /// Final angular velocity θ' (rad/s).
    pub final_omega: Vec<f64>,
    /// Whether the block is at rest at the end.
    pub final_at_rest: Vec<bool>,
    /// Slenderness α of each system, to normalise the peak.
    pub alpha: Vec<f64>,
    /// Histories of the systems named in [`crate::HistorySpec`], in that order.
    pub histories: Vec<History>,
    /// Which backend produced it.
    pub backend: String,
    /// Floating-point precision of the arithmetic.
    pub precision: Precision,
}

/// A decimated history θ(t), θ'(t) of one system.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct History {
    /// The system index.
    pub system: usize,
    /// Sample times `i every dt` (s).
    pub t: Vec<f64>,
    /// Rotation θ (rad); after overturning it holds the state at the overturning instant.
    pub theta: Vec<f64>,
    /// Angular velocity θ' (rad/s).
    pub omega: Vec<f64>,
}

impl EnsembleResult {
    /// Number of systems.
    pub fn len(&self) -> usize {
        self.peak.len()
    }

    /// Whether the result holds no system.
    pub fn is_empty(&self) -> bool {
        self.peak.is_empty()
    }

    /// Peak |θ| / α of system `i` (the normalised rocking response).
    pub fn peak_over_alpha(&self, i: usize) -> f64 {
        self.peak[i] / self.alpha[i]
    }

    /// Time of overturning of system `i`, if it overturned.
    pub fn overturn_time_of(&self, i: usize) -> Option<f64> {
        self.overturned[i].then(|| self.overturn_time[i])
    }
}

impl EnsembleResult {
    /// Writes one CSV row per system (header `system,peak,peak_over_alpha,peak_time,
    /// overturned,overturn_time,impacts,final_theta,final_omega,final_at_rest`), reals in
    /// shortest round-trip form, so the peaks can be read back exactly, e.g. as the demands
    /// of [`seisfe_rocking::psdm::fit_demand_model`].
    pub fn write_csv(&self, mut w: impl std::io::Write) -> std::io::Result<()> {
        writeln!(
            w,
            "system,peak,peak_over_alpha,peak_time,overturned,overturn_time,impacts,final_theta,final_omega,final_at_rest"
        )?;
        for i in 0..self.len() {
            writeln!(
                w,
                "{i},{:e},{:e},{:e},{},{:e},{},{:e},{:e},{}",
                self.peak[i],
                self.peak_over_alpha(i),
                self.peak_time[i],
                self.overturned[i],
                self.overturn_time[i],
                self.impacts[i],
                self.final_theta[i],
                self.final_omega[i],
                self.final_at_rest[i]
            )?;
        }
        Ok(())
    }

    /// Writes the whole result (every per-system vector, the histories, backend and
    /// precision) as one JSON object with the field names of this struct; reals in
    /// shortest round-trip form (a non-finite value, e.g. the `overturn_time` of a block
    /// that did not overturn, is written as `null`).
    pub fn write_json(&self, w: impl std::io::Write) -> std::io::Result<()> {
        serde_json::to_writer(w, self).map_err(std::io::Error::other)
    }
}

#[cfg(test)]
mod tests {
    use crate::{BlockSpec, Cpu, Ensemble, EnsembleBackend, EnsembleOptions, MotionSet};
    use seisfe_motions::pulses::TypeA;

    #[test]
    fn csv_and_json_read_back_exactly() {
        let mut motions = MotionSet::new(0.005).unwrap();
        motions
            .add_pulse(&TypeA::new(0.3 * 9.81, 0.6).unwrap(), 0.6, 2.0)
            .unwrap();
        let blocks: Vec<_> = (0..5)
            .map(|i| BlockSpec::new(2.0, 0.12 + 0.02 * i as f64, 0))
            .collect();
        let e = Ensemble::new(&blocks, motions, EnsembleOptions::default()).unwrap();
        let r = Cpu::new().run(&e).unwrap();
        let mut out = Vec::new();
        r.write_csv(&mut out).unwrap();
        let text = String::from_utf8(out).unwrap();
        let rows: Vec<Vec<&str>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect())
            .collect();
        assert_eq!(rows.len(), 5);
        for (i, row) in rows.iter().enumerate() {
            assert_eq!(row[1].parse::<f64>().unwrap(), r.peak[i]);
            assert_eq!(row[4].parse::<bool>().unwrap(), r.overturned[i]);
            assert_eq!(row[6].parse::<u32>().unwrap(), r.impacts[i]);
        }
        assert!(r.peak.iter().any(|&p| p > 0.0));
        let mut json = Vec::new();
        r.write_json(&mut json).unwrap();
        let v: serde_json::Value = serde_json::from_slice(&json).unwrap();
        for i in 0..5 {
            assert_eq!(v["peak"][i].as_f64().unwrap(), r.peak[i]);
            assert_eq!(v["impacts"][i].as_u64().unwrap(), u64::from(r.impacts[i]));
            assert_eq!(v["overturned"][i].as_bool().unwrap(), r.overturned[i]);
        }
        assert_eq!(v["backend"].as_str().unwrap(), r.backend);
    }
}
