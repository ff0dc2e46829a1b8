//! Time and load stepping schemes (OpenSees names and parameter conventions).

mod adaptive;
mod alpha_os;
mod central_difference;
mod displacement_control;
mod generalized_alpha;
mod load_control;
mod newmark;

pub use alpha_os::AlphaOs;
pub(crate) use alpha_os::{carry_unbalance, corrector, predictor, right_hand_side};
pub use central_difference::CentralDifference;
pub use displacement_control::DisplacementControl;
pub use generalized_alpha::{GeneralizedAlpha, Hht};
pub use load_control::LoadControl;
pub use newmark::Newmark;

use seisfe_kernel::AnalysisError;

pub(crate) fn invalid(object: &str, reason: String) -> AnalysisError {
    AnalysisError::InvalidParameter {
        object: object.to_string(),
        reason,
    }
}

/// Newmark's displacement-form predictor shared by the implicit Newmark family: the
/// displacement stays at the committed value, velocity and acceleration follow
/// from `u_{n+1} = u_n` through the Newmark relations.
pub(crate) fn newmark_predict(st: &mut seisfe_kernel::StepState, gamma: f64, beta: f64, dt: f64) {
    let c_v = 1.0 - gamma / beta;
    let c_a = dt * (1.0 - gamma / (2.0 * beta));
    let d_v = -1.0 / (beta * dt);
    let d_a = 1.0 - 1.0 / (2.0 * beta);
    for i in 0..st.u.len() {
        let (v, a) = (st.v_c[i], st.a_c[i]);
        st.u[i] = st.u_c[i];
        st.v[i] = c_v * v + c_a * a;
        st.a[i] = d_v * v + d_a * a;
    }
    st.time = st.time_c + dt;
}

/// Newmark's corrector for a displacement increment.
pub(crate) fn newmark_correct(
    st: &mut seisfe_kernel::StepState,
    gamma: f64,
    beta: f64,
    delta: &[f64],
) {
    let dt = st.dt;
    let cv = gamma / (beta * dt);
    let ca = 1.0 / (beta * dt * dt);
    for (i, &d) in delta.iter().enumerate() {
        st.u[i] += d;
        st.v[i] += cv * d;
        st.a[i] += ca * d;
    }
}
