//! The substitute for the benchmark highway bridge of Chapter 3 (the 91/5 overcrossing
//! model is not available): a two-span isolated bridge in plan (ndm 2, ndf 3: x
//! longitudinal, y transverse), both horizontal directions in one analysis.
//!
//! * deck: two elastic beams of span [`SPAN`] (in-plan bending for the transverse
//!   direction, axial for the longitudinal), mass lumped at the west end, the bridge center
//!   (over the pier) and the east end;
//! * isolation (Section 3.3.2): elastic-perfectly-plastic bearings of `k = 5 MN/m`, yield
//!   `0.06 m` per bearing, 4 at each abutment and 2 on the pier top (10 bearings, lumped
//!   per location: the bearings of one location move together in this model);
//! * pier: the column pair as a bilinear lateral spring per direction (the bilinear
//!   moment-curvature of Section 3.2.3 condensed to a force-drift law), pier-cap mass;
//! * foundation: a pile-cap mass on frequency-independent SSI springs and dashpots
//!   ([`seisfe_elements::SsiFoundation`]);
//! * input (Eq. 3.1-3.2): multi-support excitation in absolute coordinates, the free-field
//!   record at the pier foundation and the embankment-amplified record at both abutments
//!   (prescribed displacement, velocity, acceleration from baseline-corrected integration);
//!   the embankment is its first shear-wedge mode, a damped oscillator of
//!   [`EMBANKMENT_FREQ`] (`2.4 V_s / H` with `V_s = 150 m/s`, `H = 9 m`) and
//!   [`EMBANKMENT_DAMPING`] (substitute values: the text gives none);
//! * devices: nonlinear fluid dampers `C_d = 1.09 MN (s/m)^0.35`, `alpha_d = 0.35`, one per
//!   bearing and direction (initial passive design); actuators at each location in both
//!   directions (LQR, SMC); linear bearings and dampers of the optimal passive design.
//! * controllers: the LQR on the support-relative state, the SMC on the absolute state (see
//!   [`Active`]), both designed on the bearings linearised at
//!   [`DESIGN_BEARING_DISPLACEMENT`] ([`design_case`]), weights from [`tune`].
//!
//! Units kN, m, s, t.
//!
//! The bridge's parameters are a [`Geometry`] (its defaults are the constants of
//! [`geometry`]), carried by each [`Case`]. By concern: [`geometry`] (dimensions, devices,
//! records and their kinematics), [`model`] (the FE model, its supports and a run),
//! [`hybrid`] (the same bridge as the substructured hybrid model of Fig. 3.5),
//! [`control`] (design model, LQR and SMC) and [`tuning`] (optimal passive designs, the
//! six-case study, the controller tuning).

use crate::Error;
use faer::Mat;
use seisfe_control::{
    dominant_frequency, equivalent_linear, quasi_static_influence, CondensedModel, ControlForm,
    ControlledAlphaOs, Controller, Demands, LqrController, LqrDesign, OutputMap, PerformanceIndex,
    SlidingSurface, SmcController, SmcParameters, StateSpace, SupportMotion, SupportRelative,
};
use seisfe_elements::devices::BearingShear;
use seisfe_elements::{
    ElasticBeamColumn, ElasticSection2d, ElastomericBearing, GeomTransf, LineMass, SsiFoundation,
};
use seisfe_elements::{Orientation, ZeroLength};
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, NodeTag, Numberer, PathSeries, Response, TimeSeries,
    UniaxialMaterial,
};
use seisfe_materials::{Elastic, Steel01, Viscous};
use seisfe_motions::baseline::baseline_correct;
use seisfe_motions::spectrum::sdof_response;
use seisfe_motions::{data::data_path, integrate::Kinematics, read_record, GroundMotion};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{KrylovNewton, Newmark, NewtonLineSearch, NormTest};

pub mod control;
pub mod geometry;
pub mod hybrid;
pub mod model;
pub mod tuning;

pub use control::*;
pub use geometry::*;
pub use hybrid::*;
pub use model::*;
pub use tuning::*;

/// The substitute model's parameters, for the entries' `inputs`.
pub fn model_json() -> serde_json::Value {
    serde_json::json!({
        "model": "substitute: two-span isolated bridge in plan (ndm 2, ndf 3), both horizontal directions in one analysis; the 91/5 overcrossing model is not available",
        "span_m": SPAN,
        "deck_E_A_I_rho": DECK,
        "pier_cap_and_pile_cap_mass_t": PIER_MASS,
        "column_pair_k_dy_b": COLUMN,
        "ssi_k_c_per_direction": SSI,
        "bearing_k_dy_per_bearing": BEARING,
        "bearings_west_pier_east": COUNT,
        "fluid_damper_cd_alpha": DAMPER,
        "embankment_amplification": {"first_mode_hz": EMBANKMENT_FREQ, "damping": EMBANKMENT_DAMPING,
            "model": "damped oscillator (first shear-wedge mode, 2.4 Vs/H with Vs = 150 m/s, H = 9 m)"},
        "input": "multi-support (Eq. 3.1-3.2), absolute coordinates: free field at the pier foundation, amplified at both abutments; baseline correction order 4",
        "design_damping": {"stiffness_proportional": DESIGN_DAMPING, "at_hz": DESIGN_DAMPING_FREQ, "plus": "SSI dashpots"},
        "lqr": {"form": "output-weighted (Eq. 3.6-3.9): y = [deck center total accelerations; bearing deformations]", "q_a": LQR_Q.0, "q_d_per_bearing": LQR_Q.1, "R_per_actuator": LQR_R, "integration": "alpha-OS, gains folded (Eq. 2.34)"},
        "smc": {"weights": "Section 3.3.1 (1e8 longitudinal bearing displacements, 1e7 transverse abutment bearings, 750 transverse pier bearings, 100 deck center transverse displacement, 1e4 deck longitudinal displacements, 100 deck longitudinal velocities) times SMC_WEIGHT_SCALE, plus 1 on every state", "weight_scale": SMC_WEIGHT_SCALE, "delta": SMC_DELTA, "alpha_star": SMC_ALPHA, "u_max_per_actuator_kN": U_MAX, "integration": "alpha-OS, predictor form, device form Eq. 2.40 on the absolute state (the measured restoring force holds K_sg X_g, so no separate E F_e)"},
        "controller_weights": "chosen by bridge2::tune on Newhall with k = 5000 kN/m (grid in table3.1); the other stiffnesses (fig3.10) and records (fig3.11) run the same controllers out of sample",
        "design_bearing_secant_at_m": DESIGN_BEARING_DISPLACEMENT,
        "design_bearing_hysteretic_damping_kNs_m_per_location": equivalent_bearing_damping(&Geometry::default(), &design_case(&Case::uncontrolled(BEARING.0)).bearings),
        "controllers_measure": {"lqr": "the dynamic state x - R X_g (R = -K_ss^-1 K_sg), seisfe_control::SupportRelative", "smc": "the absolute state (Section 3.2: X_s absolute)"},
        "passive_integration": "Newmark average acceleration, KrylovNewton",
        "optimal_passive": "linear bearings k_eff (Eq. 3.10) and linear dampers C(Omega) (Eq. 3.11) per location and direction, Omega the dominant frequency of the free-field component's Fourier spectrum",
    })
}

#[cfg(test)]
mod tests;
