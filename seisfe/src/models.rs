//! Ready-made models used across examples, validation and benchmarks.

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

fn material_error(story: usize, e: seisfe_kernel::MaterialError) -> ModelError {
    ModelError::Invalid {
        object: format!("story {story}"),
        reason: e.to_string(),
    }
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
        let spring = Steel01::new(k * yield_drift, k, post_yield_ratio)
            .map_err(|e| material_error(story, e))?;
        let mut materials: Vec<Box<dyn UniaxialMaterial>> = vec![Box::new(spring)];
        let mut dirs = vec![1];
        if let Some(dmp) = dampers[i] {
            let v = Viscous::new(dmp.c, dmp.alpha).map_err(|e| material_error(story, e))?;
            materials.push(Box::new(v));
            dirs.push(1);
        }
        let (nodes, coords) = d.element_nodes(tag, &[NodeTag(i as u32), NodeTag(story as u32)])?;
        let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
        let element = ZeroLength::new(
            &nodes,
            &coords,
            1,
            1,
            materials,
            &dirs,
            Orientation::default(),
        )
        .map_err(|source| ModelError::Element {
            element: tag,
            source,
        })?;
        d.add_element(tag, Box::new(element))?;
    }
    Ok(d)
}

/// Elastic section properties of a frame member.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MemberProps {
    /// Area.
    pub a: f64,
    /// Moment of inertia.
    pub i: f64,
}

/// A plane moment frame (ndm 2, ndf 3) of elastic beam-columns, one element per member:
/// columns with `column_transf` (e.g. P-Delta), beams with `beam_transf`; node
/// `1000 (level + 1) + (line + 1)` (as `shared/reference/frame_modal_pdelta`); base fixed;
/// `floor_mass` split equally over the floor's nodes (horizontal DOF only).
#[derive(Clone, Debug, PartialEq)]
pub struct PlaneFrame {
    /// Number of bays.
    pub bays: usize,
    /// Bay width.
    pub bay_width: f64,
    /// Story heights, bottom up.
    pub story_heights: Vec<f64>,
    /// Column properties per story.
    pub columns: Vec<MemberProps>,
    /// Beam properties per floor.
    pub beams: Vec<MemberProps>,
    /// Young's modulus.
    pub e: f64,
    /// Mass per floor.
    pub floor_mass: f64,
    /// Transformation of the columns.
    pub column_transf: seisfe_elements::GeomTransf,
    /// Transformation of the beams.
    pub beam_transf: seisfe_elements::GeomTransf,
}

impl PlaneFrame {
    /// Tag of the node on column line `line` (0-based) at `level` (0 = base).
    pub fn node(line: usize, level: usize) -> NodeTag {
        NodeTag((1000 * (level + 1) + line + 1) as u32)
    }

    /// Builds the model.
    pub fn build(&self) -> Result<Domain, ModelError> {
        use seisfe_elements::{ElasticBeamColumn, ElasticSection2d, LineMass};
        let stories = self.story_heights.len();
        if self.columns.len() != stories || self.beams.len() != stories || self.bays == 0 {
            return Err(ModelError::Invalid {
                object: "plane frame".into(),
                reason: "need one column and one beam property per story and at least one bay"
                    .into(),
            });
        }
        let mut d = Domain::new(2, 3)?;
        let mut y = 0.0;
        for level in 0..=stories {
            if level > 0 {
                y += self.story_heights[level - 1];
            }
            for line in 0..=self.bays {
                let n = Self::node(line, level);
                d.add_node(n, &[line as f64 * self.bay_width, y])?;
                if level == 0 {
                    d.fix(n, &[true, true, true])?;
                } else {
                    d.set_mass(n, &[self.floor_mass / (self.bays + 1) as f64, 0.0, 0.0])?;
                }
            }
        }
        let mut tag = 1;
        let mut member = |d: &mut Domain, a: NodeTag, b: NodeTag, p: MemberProps, t| {
            let etag = EleTag(tag);
            tag += 1;
            let (nodes, coords) = d.element_nodes(etag, &[a, b])?;
            let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
            let s = ElasticSection2d {
                e: self.e,
                a: p.a,
                iz: p.i,
            };
            let el = ElasticBeamColumn::new_2d(&nodes, &coords, 2, s, t, LineMass::None).map_err(
                |source| ModelError::Element {
                    element: etag,
                    source,
                },
            )?;
            d.add_element(etag, Box::new(el)).map(|_| ())
        };
        for level in 0..stories {
            for line in 0..=self.bays {
                let (a, b) = (Self::node(line, level), Self::node(line, level + 1));
                member(&mut d, a, b, self.columns[level], self.column_transf)?;
            }
        }
        for level in 1..=stories {
            for line in 0..self.bays {
                let (a, b) = (Self::node(line, level), Self::node(line + 1, level));
                member(&mut d, a, b, self.beams[level - 1], self.beam_transf)?;
            }
        }
        Ok(d)
    }
}

/// A regular 3D frame of elastic beam-columns (ndm 3, ndf 6): `nx x ny` bays of width
/// `bay`, `stories` stories of height `height`, columns and beams of one section, lumped
/// translational mass `mass` per node, base fixed. Node `(i, j, k)` has tag
/// `1 + i + (nx + 1) (j + (ny + 1) k)`. About `6 (nx+1)(ny+1) stories` equations.
pub fn grid_frame_3d(
    nx: usize,
    ny: usize,
    stories: usize,
    bay: f64,
    height: f64,
    mass: f64,
) -> Result<Domain, ModelError> {
    use seisfe_elements::{ElasticBeamColumn, ElasticSection3d, GeomTransf, LineMass};
    let tag =
        |i: usize, j: usize, k: usize| NodeTag((1 + i + (nx + 1) * (j + (ny + 1) * k)) as u32);
    let mut d = Domain::new(3, 6)?;
    for k in 0..=stories {
        for j in 0..=ny {
            for i in 0..=nx {
                let n = tag(i, j, k);
                d.add_node(n, &[i as f64 * bay, j as f64 * bay, k as f64 * height])?;
                if k == 0 {
                    d.fix(n, &[true; 6])?;
                } else {
                    d.set_mass(n, &[mass, mass, mass, 0.0, 0.0, 0.0])?;
                }
            }
        }
    }
    let section = ElasticSection3d {
        e: 3.0e7,
        a: 0.25,
        iz: 5.2e-3,
        iy: 5.2e-3,
        g: 1.25e7,
        j: 8.8e-3,
    };
    let mut etag = 0u32;
    let mut add = |d: &mut Domain, a: NodeTag, b: NodeTag, vecxz: [f64; 3]| {
        etag += 1;
        let t = EleTag(etag);
        let (nodes, coords) = d.element_nodes(t, &[a, b])?;
        let coords: Vec<&[f64]> = coords.iter().map(Vec::as_slice).collect();
        let el = ElasticBeamColumn::new_3d(
            &nodes,
            &coords,
            3,
            section,
            GeomTransf::Linear,
            vecxz,
            LineMass::None,
        )
        .map_err(|source| ModelError::Element { element: t, source })?;
        d.add_element(t, Box::new(el)).map(|_| ())
    };
    for k in 1..=stories {
        for j in 0..=ny {
            for i in 0..=nx {
                add(&mut d, tag(i, j, k - 1), tag(i, j, k), [1.0, 0.0, 0.0])?;
                if i < nx {
                    add(&mut d, tag(i, j, k), tag(i + 1, j, k), [0.0, 0.0, 1.0])?;
                }
                if j < ny {
                    add(&mut d, tag(i, j, k), tag(i, j + 1, k), [0.0, 0.0, 1.0])?;
                }
            }
        }
    }
    Ok(d)
}
