//! Impact laws of the deformable rocking column-foundation (Section 4.2.2 (3)).

use super::column::FlexibleColumn;
use super::physics::{contact_kinetic_energy, rocking_kinetic_energy, uplift_margin};

/// Which impact mechanism to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ImpactMechanism {
    /// Full contact follows every impact (Eq. 4.21-4.25).
    FullContact,
    /// Full contact or immediate rocking on the new pivot, by the uplift condition
    /// (Eq. 4.19, 4.22, 4.26, 4.27).
    CheckUplift,
}

/// What follows an impact.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ImpactOutcome {
    /// `None`: full contact; `Some(s2)`: rocking on the new pivot side `s2`.
    pub rocking_side: Option<f64>,
    /// Post-impact angular velocity θ'2 (0 in full contact).
    pub theta_dot: f64,
    /// Post-impact column velocity u'2.
    pub u_dot: f64,
    /// Kinetic energy just before.
    pub energy_before: f64,
    /// Kinetic energy just after.
    pub energy_after: f64,
    /// Whether momentum conservation would have created energy and the vertical-velocity
    /// energy-lost rule (Eq. 4.25 / 4.27) was used instead.
    pub vvel: bool,
}

fn angular_momentum_numerator(c: &FlexibleColumn, u: f64) -> f64 {
    c.i_bc - 2.0 * c.m_b * c.b * c.b + c.m * (c.height * c.height + u * u - c.b * c.b)
}

/// The deck keeps its horizontal velocity and the system comes to full contact:
/// `u'2 = H θ'1 + u'1`, `θ'2 = 0` (Eq. 4.25): the kinetic energy of the vertical velocity
/// components is lost (Chopra & Yim 1985; Truniger et al. 2015).
fn deck_keeps_velocity(c: &FlexibleColumn, w1: f64, v1: f64, e1: f64) -> ImpactOutcome {
    let v2 = c.height * w1 + v1;
    ImpactOutcome {
        rocking_side: None,
        theta_dot: 0.0,
        u_dot: v2,
        energy_before: e1,
        energy_after: contact_kinetic_energy(c, v2),
        vvel: true,
    }
}

/// Full-contact outcome from momentum about the new pivot (Eq. 4.22), or the VVEL rule
/// `u'2 = H θ'1 + u'1` (Eq. 4.25) when Eq. 4.22 would increase the kinetic energy.
fn full_contact(c: &FlexibleColumn, w1: f64, u: f64, v1: f64, e1: f64) -> ImpactOutcome {
    let v2 = angular_momentum_numerator(c, u) / (c.m * c.height) * w1 + v1;
    let e2 = contact_kinetic_energy(c, v2);
    if e2 > e1 {
        return deck_keeps_velocity(c, w1, v1, e1);
    }
    ImpactOutcome {
        rocking_side: None,
        theta_dot: 0.0,
        u_dot: v2,
        energy_before: e1,
        energy_after: e2,
        vvel: false,
    }
}

/// The post-impact state when the system, rocking on side `s1` with `θ'1` and column
/// state `(u, u'1)`, returns to θ = 0.
///
/// * [`ImpactMechanism::FullContact`]: θ2 = θ'2 = 0, `u'2` from Eq. 4.22; Eq. 4.25 if
///   that would create energy.
/// * [`ImpactMechanism::CheckUplift`]: if the uplift condition (Eq. 4.19) holds on the new
///   side `s2 = -s1` with `u'2 = u'1`, rocking continues with θ'2 of Eq. 4.26, else full
///   contact by Eq. 4.22; Eq. 4.27 if the outcome would create energy.
pub fn impact(
    c: &FlexibleColumn,
    mechanism: ImpactMechanism,
    s1: f64,
    w1: f64,
    u: f64,
    v1: f64,
) -> ImpactOutcome {
    let e1 = rocking_kinetic_energy(c, s1, w1, u, v1);
    let s2 = -s1;
    if mechanism == ImpactMechanism::CheckUplift && uplift_margin(c, s2, u, v1) > 0.0 {
        let hh = c.height;
        let den = c.i_bc + c.m * (hh * hh + u * u + c.b * c.b - 2.0 * s2 * c.b * u);
        let w2 = angular_momentum_numerator(c, u) / den * w1;
        let e2 = rocking_kinetic_energy(c, s2, w2, u, v1);
        if e2 <= e1 {
            return ImpactOutcome {
                rocking_side: Some(s2),
                theta_dot: w2,
                u_dot: v1,
                energy_before: e1,
                energy_after: e2,
                vvel: false,
            };
        }
        return deck_keeps_velocity(c, w1, v1, e1);
    }
    full_contact(c, w1, u, v1, e1)
}

/// The impact rule of a run: one of the dissertation's mechanisms, or the rule of Truniger
/// et al. (2015) quoted in Section 4.2.2(3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ImpactLaw {
    /// [`impact`] with this mechanism (Eq. 4.21-4.27).
    Mechanism(ImpactMechanism),
    /// Full contact after every impact with the kinetic energy of the vertical velocity
    /// components lost (Truniger et al. 2015): Eq. 4.25, `u'2 = H θ'1 + u'1`, at every
    /// impact. The deck keeps its velocity's horizontal component, as it does when the
    /// column is too flexible to carry an impulsive shear; Eq. 4.22 instead lowers it to
    /// `(I_bc - 2 m_b b² + m (H² + u² - b²)) / (m H) θ'1 + u'1`.
    VerticalEnergyLost,
}

/// The post-impact state by `law` (see [`impact`] for the arguments).
pub fn impact_by(
    c: &FlexibleColumn,
    law: ImpactLaw,
    s1: f64,
    w1: f64,
    u: f64,
    v1: f64,
) -> ImpactOutcome {
    match law {
        ImpactLaw::Mechanism(mechanism) => impact(c, mechanism, s1, w1, u, v1),
        ImpactLaw::VerticalEnergyLost => {
            deck_keeps_velocity(c, w1, v1, rocking_kinetic_energy(c, s1, w1, u, v1))
        }
    }
}
