//! The inelastic shear building of Chapter 2 (Table 2.2; `shared/reference/shear8`).

use seisfe_elements::{Orientation, ZeroLength};
use seisfe_kernel::{Domain, EleTag, ModelError, NodeTag, UniaxialMaterial};
use seisfe_materials::{Steel01, Viscous};

/// Nonlinear viscous dampers in every story: `F = c |v|^alpha sign v` (Eq. 2.20).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoryDampers {
    /// Coefficient `c` (e.g. kN (s/m)^alpha).
    pub c: f64,
    /// Exponent `alpha` in (0, 1].
    pub alpha: f64,
}

/// The inelastic shear building of Table 2.2 (and `shared/reference/shear8`): a 1D model
/// (ndm 1, ndf 1) with node 0 fixed at the ground and node `i` the floor `i` of mass
/// `masses[i-1]`; story `i` is a `zeroLength` element between nodes `i-1` and `i` with
/// `Steel01(Fy = k_i * yield_drift, E0 = k_i, b)` and, optionally, `Viscous(c, alpha)` in
/// parallel. No inherent damping. Element tags are the story numbers.
pub fn shear_building(
    masses: &[f64],
    stiffness: &[f64],
    yield_drift: f64,
    post_yield_ratio: f64,
    dampers: Option<StoryDampers>,
) -> Result<Domain, ModelError> {
    let stories = vec![yield_drift; stiffness.len()];
    let dampers = vec![dampers; stiffness.len()];
    shear_building_per_story(masses, stiffness, &stories, post_yield_ratio, &dampers)
}

/// [`shear_building`] with a yield drift and optional dampers per story (e.g. the passive
/// designs of Table 2.4, or one story's properties disturbed as in Figure 2.13).
pub fn shear_building_per_story(
    masses: &[f64],
    stiffness: &[f64],
    yield_drifts: &[f64],
    post_yield_ratio: f64,
    dampers: &[Option<StoryDampers>],
) -> Result<Domain, ModelError> {
    if masses.len() != stiffness.len()
        || masses.is_empty()
        || yield_drifts.len() != stiffness.len()
        || dampers.len() != stiffness.len()
    {
        return Err(ModelError::Invalid {
            object: "shear building".into(),
            reason: format!(
                "{} masses, {} story stiffnesses, {} yield drifts and {} damper entries given",
                masses.len(),
                stiffness.len(),
                yield_drifts.len(),
                dampers.len()
            ),
        });
    }
    let mut d = Domain::new(1, 1)?;
    d.add_node(NodeTag(0), &[0.0])?;
    d.fix(NodeTag(0), &[true])?;
    for (i, &m) in masses.iter().enumerate() {
        let tag = NodeTag(i as u32 + 1);
        d.add_node(tag, &[0.0])?;
        d.set_mass(tag, &[m])?;
    }
    for (i, (&k, &yield_drift)) in stiffness.iter().zip(yield_drifts).enumerate() {
        let story = i + 1;
        let tag = EleTag(story as u32);
        let nodes = [NodeTag(i as u32), NodeTag(story as u32)];
        d.add_element_with(tag, &nodes, |nodes, coords| {
            let spring = Steel01::new(k * yield_drift, k, post_yield_ratio)?;
            let mut materials: Vec<Box<dyn UniaxialMaterial>> = vec![Box::new(spring)];
            let mut dirs = vec![1];
            if let Some(dmp) = dampers[i] {
                materials.push(Box::new(Viscous::new(dmp.c, dmp.alpha)?));
                dirs.push(1);
            }
            ZeroLength::new(
                nodes,
                coords,
                1,
                1,
                materials,
                &dirs,
                Orientation::default(),
            )
        })?;
    }
    Ok(d)
}

/// The parameters of [`shear_building_per_story`] as one value; [`Default`] is the
/// eight-story building of Table 2.2 (345.6 t per floor, story stiffnesses 3.4e5 ...
/// 1.37e5 kN/m) with the Section 2.5.3 stories (yield drift 0.02 m, post-yield ratio 0.1)
/// and no dampers.
#[derive(Clone, Debug, PartialEq)]
pub struct ShearBuildingParams {
    /// Floor masses, bottom up (t).
    pub masses: Vec<f64>,
    /// Story stiffnesses, bottom up (kN/m).
    pub stiffness: Vec<f64>,
    /// Yield drift per story (m).
    pub yield_drifts: Vec<f64>,
    /// Post-yield stiffness ratio of the Steel01 springs.
    pub post_yield_ratio: f64,
    /// Dampers per story.
    pub dampers: Vec<Option<StoryDampers>>,
}

impl Default for ShearBuildingParams {
    fn default() -> Self {
        use crate::shear8_control::{B, DY, K, MASS};
        Self {
            masses: vec![MASS; K.len()],
            stiffness: K.to_vec(),
            yield_drifts: vec![DY; K.len()],
            post_yield_ratio: B,
            dampers: vec![None; K.len()],
        }
    }
}

impl ShearBuildingParams {
    /// Builds the model ([`shear_building_per_story`]).
    pub fn build(&self) -> Result<Domain, ModelError> {
        shear_building_per_story(
            &self.masses,
            &self.stiffness,
            &self.yield_drifts,
            self.post_yield_ratio,
            &self.dampers,
        )
    }
}
