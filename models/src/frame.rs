//! Plane moment frames and regular 3D frames of elastic beam-columns.

use seisfe_kernel::{Domain, EleTag, ModelError, NodeTag};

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
            let s = ElasticSection2d {
                e: self.e,
                a: p.a,
                iz: p.i,
            };
            d.add_element_with(etag, &[a, b], |nodes, coords| {
                ElasticBeamColumn::new_2d(nodes, coords, 2, s, t, LineMass::None)
            })
            .map(|_| ())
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
        d.add_element_with(EleTag(etag), &[a, b], |nodes, coords| {
            ElasticBeamColumn::new_3d(
                nodes,
                coords,
                3,
                section,
                GeomTransf::Linear,
                vecxz,
                LineMass::None,
            )
        })
        .map(|_| ())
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
