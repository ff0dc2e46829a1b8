//! Springs and dashpots of a rigid surface footing on an elastic half-space from
//! machine-vibration theory (Gazetas 1983, "Analysis of machine foundation vibrations: state
//! of the art"), the support of the augmented DRB (Section 4.3.2(3), Fig. 4.26).

use super::column::{add_element, GROUND};
use super::error::{positive, FeError};
use seisfe_elements::{Orientation, ZeroLength};
use seisfe_kernel::{Domain, EleTag, NodeTag, UniaxialMaterial};
use seisfe_materials::{Elastic, Viscous};

const MODEL: &str = "HalfSpace";

/// The supporting ground: an elastic half-space of density `ρ`, shear-wave velocity `V_s`
/// and Poisson ratio `ν` (shear modulus `G = ρ V_s²`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfSpace {
    /// Density `ρ` (t/m³ in kN-t-m units).
    pub rho: f64,
    /// Shear-wave velocity `V_s`.
    pub vs: f64,
    /// Poisson ratio `ν` in `[0, 0.5)`.
    pub nu: f64,
}

/// Frequency-independent springs and dashpots of a rigid footing: vertical, horizontal (in
/// the plane of rocking) and rocking (about the horizontal axis normal to that plane).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FootingImpedance {
    /// Vertical spring `K_v`.
    pub k_v: f64,
    /// Horizontal spring `K_h`.
    pub k_h: f64,
    /// Rocking spring `K_r`.
    pub k_r: f64,
    /// Vertical dashpot `C_v`.
    pub c_v: f64,
    /// Horizontal dashpot `C_h`.
    pub c_h: f64,
    /// Rocking dashpot `C_r`.
    pub c_r: f64,
}

impl HalfSpace {
    /// A half-space; `ρ, V_s > 0` and `0 <= ν < 0.5`, else [`FeError::BadParameter`].
    pub fn new(rho: f64, vs: f64, nu: f64) -> Result<Self, FeError> {
        if !(0.0..0.5).contains(&nu) {
            return Err(FeError::BadParameter {
                model: MODEL,
                name: "nu",
                value: nu,
                reason: "must lie in [0, 0.5)",
            });
        }
        Ok(Self {
            rho: positive(MODEL, "rho", rho)?,
            vs: positive(MODEL, "vs", vs)?,
            nu,
        })
    }

    /// Shear modulus `G = ρ V_s²`.
    pub fn shear_modulus(&self) -> f64 {
        self.rho * self.vs * self.vs
    }

    /// A rigid circular footing of radius `r0` (Gazetas 1983, Table 2 static stiffnesses
    /// and the Lysmer-analog dashpots): `K_v = 4 G r0 / (1 − ν)`,
    /// `K_h = 8 G r0 / (2 − ν)`, `K_r = 8 G r0³ / (3 (1 − ν))`,
    /// `C_v = 3.4 r0² ρ V_s / (1 − ν)`, `C_h = 4.6 r0² ρ V_s / (2 − ν)`,
    /// `C_r = 0.4 r0⁴ ρ V_s / (1 − ν)`.
    pub fn circular(&self, r0: f64) -> Result<FootingImpedance, FeError> {
        let r0 = positive(MODEL, "r0", r0)?;
        self.equivalent_circles(r0, r0)
    }

    /// A rigid rectangular footing of half-width `half_width` in the plane of rocking and
    /// half-length `half_length` normal to it, through Gazetas's (1983) equivalent circles:
    /// the translational radius `r_t = √(4 B L / π)` (same area) and the rocking radius
    /// `r_r = (16 B³ L / (3 π))^(1/4)` (same moment of inertia about the rocking axis).
    pub fn rectangular(
        &self,
        half_width: f64,
        half_length: f64,
    ) -> Result<FootingImpedance, FeError> {
        let b = positive(MODEL, "half_width", half_width)?;
        let l = positive(MODEL, "half_length", half_length)?;
        let pi = std::f64::consts::PI;
        self.equivalent_circles(
            (4.0 * b * l / pi).sqrt(),
            (16.0 * b.powi(3) * l / (3.0 * pi)).powf(0.25),
        )
    }

    fn equivalent_circles(&self, rt: f64, rr: f64) -> Result<FootingImpedance, FeError> {
        let (g, nu) = (self.shear_modulus(), self.nu);
        let z = self.rho * self.vs;
        Ok(FootingImpedance {
            k_v: 4.0 * g * rt / (1.0 - nu),
            k_h: 8.0 * g * rt / (2.0 - nu),
            k_r: 8.0 * g * rr.powi(3) / (3.0 * (1.0 - nu)),
            c_v: 3.4 * rt * rt * z / (1.0 - nu),
            c_h: 4.6 * rt * rt * z / (2.0 - nu),
            c_r: 0.4 * rr.powi(4) * z / (1.0 - nu),
        })
    }
}

impl FootingImpedance {
    /// Period `T_v = 2π √(m / K_v)` of a rigid body of mass `mass` bouncing on the vertical
    /// spring: the shortest mode the support adds to an augmented DRB, which the time step
    /// must resolve (the rocking pivot loads the same spring at every impact). `mass > 0`,
    /// else [`FeError::BadParameter`].
    pub fn vertical_period(&self, mass: f64) -> Result<f64, FeError> {
        let m = positive(MODEL, "mass", mass)?;
        Ok(2.0 * std::f64::consts::PI * (m / self.k_v).sqrt())
    }
}

/// Tag of the massless foundation slab node of an augmented DRB.
pub(crate) const SLAB: NodeTag = NodeTag(1000);

/// Tag of the support element between the ground node and the slab.
const SUPPORT: EleTag = EleTag(3);

/// Adds the support of an augmented DRB (Fig. 4.26): a `zeroLength` element between the
/// fixed ground node and the slab node [`SLAB`] (which must exist) with the springs
/// `Elastic(K_h, K_v, K_r)` and the dashpots `Viscous(C_h, C_v, C_r, 1)` of `soil` under a
/// rectangle `2b x 2l`, on the directions 1, 2, 3.
pub(crate) fn add_support(d: &mut Domain, soil: &HalfSpace, b: f64, l: f64) -> Result<(), FeError> {
    let f = soil.rectangular(b, l)?;
    let mut mats: Vec<Box<dyn UniaxialMaterial>> = Vec::new();
    for k in [f.k_h, f.k_v, f.k_r] {
        mats.push(Box::new(Elastic::new(k)?));
    }
    for c in [f.c_h, f.c_v, f.c_r] {
        mats.push(Box::new(Viscous::new(c, 1.0)?));
    }
    add_element(d, SUPPORT, &[GROUND, SLAB], |n, x| {
        Ok(Box::new(
            ZeroLength::new(
                n,
                x,
                2,
                3,
                mats,
                &[1, 2, 3, 1, 2, 3],
                Orientation::default(),
            )?
            // a domain's Rayleigh damping acts on the footing (OpenSees: `-doRayleigh 1`)
            .with_rayleigh(true),
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Gazetas (1991, Foundation Engineering Handbook, Table 15.1) surface rectangle
    /// `2B x 2L` (`L >= B`), static stiffnesses: `K_z = 2 G L / (1 − ν) (0.73 + 1.54 χ^0.75)`,
    /// `K_y = 2 G L / (2 − ν) (2 + 2.5 χ^0.85)`, rocking about the long axis
    /// `K_rx = G / (1 − ν) I_bx^0.75 (L/B)^0.25 (2.4 + 0.5 B/L)`, `χ = A_b / (4 L²)`; the
    /// equivalent circles of 1983 must agree with these later closed forms for a square
    /// (within 1 % for the translations, 11 % for rocking, the accuracy of the
    /// equivalent-radius rule).
    #[test]
    fn square_footing_matches_gazetas_rectangle_formulas() {
        let soil = HalfSpace::new(2.5, 1000.0, 0.3).unwrap();
        let g = soil.shear_modulus();
        assert_eq!(g, 2.5e6);
        let (b, l) = (0.8, 0.8);
        let f = soil.rectangular(b, l).unwrap();
        let nu = 0.3;
        let chi = 4.0 * b * l / (4.0 * l * l);
        let kz = 2.0 * g * l / (1.0 - nu) * (0.73 + 1.54 * f64::powf(chi, 0.75));
        let ky = 2.0 * g * l / (2.0 - nu) * (2.0 + 2.5 * f64::powf(chi, 0.85));
        let ibx = (2.0 * l) * (2.0 * b).powi(3) / 12.0;
        let kr = g / (1.0 - nu) * ibx.powf(0.75) * (l / b).powf(0.25) * (2.4 + 0.5 * b / l);
        assert!((f.k_v / kz - 1.0).abs() < 0.01, "{} vs {kz}", f.k_v);
        assert!((f.k_h / ky - 1.0).abs() < 0.01, "{} vs {ky}", f.k_h);
        assert!((f.k_r / kr - 1.0).abs() < 0.11, "{} vs {kr}", f.k_r);
    }

    /// The vertical Lysmer-analog dashpot is the radiation dashpot `ρ V_La A` with Lysmer's
    /// analog velocity `V_La = 3.4 V_s / (π (1 − ν))` (Gazetas 1991, Eq. 15.10); a footing of
    /// equal area has equal translational terms; the rocking terms scale as `r⁴` / `r³`.
    #[test]
    fn dashpots_and_circle_limits() {
        let soil = HalfSpace::new(2.0, 300.0, 0.25).unwrap();
        let r0 = 1.5;
        let f = soil.circular(r0).unwrap();
        let pi = std::f64::consts::PI;
        let v_la = 3.4 * 300.0 / (pi * 0.75);
        assert!((f.c_v / (2.0 * v_la * pi * r0 * r0) - 1.0).abs() < 1e-12);
        // same area pi r0² as a 2B x 2L rectangle: same vertical and horizontal terms
        let (b, l) = (1.0, pi * r0 * r0 / 4.0);
        let rect = soil.rectangular(b, l).unwrap();
        assert!((rect.k_v / f.k_v - 1.0).abs() < 1e-12);
        assert!((rect.c_h / f.c_h - 1.0).abs() < 1e-12);
        // halving the radius: springs / 2 (translation), / 8 (rocking), dashpots / 4, / 16
        let half = soil.circular(r0 / 2.0).unwrap();
        assert!((f.k_v / half.k_v - 2.0).abs() < 1e-12);
        assert!((f.k_r / half.k_r - 8.0).abs() < 1e-12);
        assert!((f.c_v / half.c_v - 4.0).abs() < 1e-12);
        assert!((f.c_r / half.c_r - 16.0).abs() < 1e-12);
    }

    /// `T_v = 2π √(m / K_v)` equals `2π √(δ / g)` with `δ` the static settlement of the
    /// augmented DRB's base under its weight after the FE gravity stage, less the share of
    /// the contact fibers in series (`E_f A` 7500 times `K_v` here).
    #[test]
    fn vertical_period_from_the_static_settlement() {
        use crate::fe::DeformableRockingBody;
        use crate::rigid::RigidBlock;
        let soil = HalfSpace::new(2.5, 1000.0, 0.3).unwrap();
        let (b, h, t, m) = (2.0, 6.0, 1.0, 25.0 * 4.0 * 12.0);
        let mut drb = DeformableRockingBody::new(RigidBlock::new(b, h).unwrap(), m).unwrap();
        drb.support = Some(soil);
        let model = drb.build().unwrap();
        let settlement = -model.domain.node_disp(model.base, 1).unwrap();
        let g = drb.block.g();
        let tv = soil
            .rectangular(b, 0.5 * t)
            .unwrap()
            .vertical_period(m)
            .unwrap();
        // the fibers' share W / (E_f 2 b t) of the settlement, in series with K_v
        let soil_settlement = settlement - m * g / (drb.e_f * 2.0 * b * t);
        let from_settlement = 2.0 * std::f64::consts::PI * (soil_settlement / g).sqrt();
        assert!(
            (tv / from_settlement - 1.0).abs() < 1e-9,
            "{tv} vs {from_settlement}"
        );
        assert!(soil.circular(1.0).unwrap().vertical_period(0.0).is_err());
    }

    #[test]
    fn bad_soil_is_a_typed_error() {
        for (rho, vs, nu) in [(0.0, 100.0, 0.3), (2.0, -1.0, 0.3), (2.0, 100.0, 0.5)] {
            assert!(matches!(
                HalfSpace::new(rho, vs, nu),
                Err(FeError::BadParameter {
                    model: "HalfSpace",
                    ..
                })
            ));
        }
        let soil = HalfSpace::new(2.0, 100.0, 0.3).unwrap();
        assert!(soil.rectangular(0.0, 1.0).is_err());
        assert!(soil.circular(f64::NAN).is_err());
    }
}
