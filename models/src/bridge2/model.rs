//! The FE model of the bridge, its support motions, and a run of one design case.

use super::*;

/// The bearing law of a run.
#[derive(Clone, Debug, PartialEq)]
pub enum Bearings {
    /// Elastic-perfectly-plastic, stiffness per bearing (kN/m) and yield displacement.
    Epp(f64, f64),
    /// Linear springs and dashpots per location and direction (totals of the location):
    /// `k[loc][dir]`, `c[loc][dir]` (the optimal passive design).
    Linear([[f64; 2]; 3], [[f64; 2]; 3]),
}

/// One design case.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// Bearings.
    pub bearings: Bearings,
    /// Nonlinear fluid dampers of the initial passive design.
    pub dampers: bool,
    /// Active control.
    pub active: Option<Active>,
    /// The bridge.
    pub geometry: Geometry,
}

impl Case {
    /// Bearings only, of stiffness `k` (kN/m per bearing), on the default bridge.
    pub fn uncontrolled(k: f64) -> Self {
        let geometry = Geometry::default();
        Self {
            bearings: Bearings::Epp(k, geometry.bearing_dy),
            dampers: false,
            active: None,
            geometry,
        }
    }
    /// The same case on another bridge (elastic-perfectly-plastic bearings take its yield
    /// displacement).
    pub fn with_geometry(mut self, geometry: Geometry) -> Self {
        if let Bearings::Epp(_, dy) = &mut self.bearings {
            *dy = geometry.bearing_dy;
        }
        self.geometry = geometry;
        self
    }
    /// Bearings and the fluid dampers.
    pub fn initial_passive(k: f64) -> Self {
        Self {
            dampers: true,
            ..Self::uncontrolled(k)
        }
    }
    /// Bearings and actuators.
    pub fn active(k: f64, a: Active) -> Self {
        Self {
            active: Some(a),
            ..Self::uncontrolled(k)
        }
    }
}

/// Histories of a run, one row per step.
#[derive(Clone, Debug, Default)]
pub struct History {
    /// Time (s).
    pub t: Vec<f64>,
    /// Bearing deformation `[loc][dir]` per step (m).
    pub bearing: Vec<[[f64; 2]; 3]>,
    /// Bearing force `[loc][dir]` per step (kN, location total).
    pub bearing_force: Vec<[[f64; 2]; 3]>,
    /// Control forces `[loc][dir]` on the deck (kN, location total).
    pub control: Vec<[[f64; 2]; 3]>,
    /// Total deck acceleration at the bridge center `[dir]` (m/s^2).
    pub deck_accel: Vec<[f64; 2]>,
    /// Column drift `[dir]`: pier-cap displacement relative to the pile cap (m).
    pub column_drift: Vec<[f64; 2]>,
    /// Fluid damper force `[loc][dir]` per step (kN, location total; zero without dampers).
    pub damper_force: Vec<[[f64; 2]; 3]>,
    /// The bridge of the run.
    pub geometry: Geometry,
}

impl History {
    /// Peak |bearing deformation| `[loc][dir]`.
    pub fn bearing_peaks(&self) -> [[f64; 2]; 3] {
        let mut p = [[0.0f64; 2]; 3];
        for row in &self.bearing {
            for l in 0..3 {
                for d in 0..2 {
                    p[l][d] = p[l][d].max(row[l][d].abs());
                }
            }
        }
        p
    }
    /// Peak |deck acceleration| `[dir]`.
    pub fn accel_peaks(&self) -> [f64; 2] {
        let mut p = [0.0f64; 2];
        for row in &self.deck_accel {
            for d in 0..2 {
                p[d] = p[d].max(row[d].abs());
            }
        }
        p
    }
    /// Peak |control force| per actuator (kN).
    pub fn control_peak(&self) -> f64 {
        let mut p = 0.0f64;
        for row in &self.control {
            for (l, r) in row.iter().enumerate() {
                for f in r {
                    p = p.max(f.abs() / self.geometry.count[l] as f64);
                }
            }
        }
        p
    }
    /// The demands of Eq. 3.12 in direction `dir`: each of the 10 bearings with its
    /// location's peak, the deck acceleration peak.
    pub fn demands(&self, dir: usize) -> Demands {
        let p = self.bearing_peaks();
        let bearings = (0..3)
            .flat_map(|l| std::iter::repeat_n(p[l][dir], self.geometry.count[l]))
            .collect();
        Demands {
            bearings,
            deck_accel: self.accel_peaks()[dir],
        }
    }
}

pub(super) fn zero_length(
    d: &mut Domain,
    tag: u32,
    nodes: [u32; 2],
    materials: Vec<Box<dyn UniaxialMaterial>>,
    dirs: &[usize],
) -> Result<(), Error> {
    let ends = [NodeTag(nodes[0]), NodeTag(nodes[1])];
    d.add_element_with(EleTag(tag), &ends, |idx, coords| {
        ZeroLength::new(idx, coords, 2, 3, materials, dirs, Orientation::default())
    })?;
    Ok(())
}

/// The model without support conditions on x, y (rotations of ground and pier nodes
/// fixed): the caller prescribes or fixes the supports.
pub(super) fn model(case: &Case) -> Result<Domain, Error> {
    let g = &case.geometry;
    let mut d = Domain::new(2, 3)?;
    let (_, _, _, rho) = g.deck;
    let x = [0.0, g.span, 2.0 * g.span];
    for (tag, xi) in [(1, x[0]), (2, x[2]), (3, x[1]), (4, x[1]), (5, x[1])] {
        d.add_node(NodeTag(tag), &[xi, 0.0])?;
        d.fix(NodeTag(tag), &[false, false, true])?;
    }
    d.set_mass(NodeTag(4), &[g.pier_mass.1, g.pier_mass.1, 0.0])?;
    d.set_mass(NodeTag(5), &[g.pier_mass.0, g.pier_mass.0, 0.0])?;
    for (i, &tag) in DECK_NODES.iter().enumerate() {
        d.add_node(NodeTag(tag), &[x[i], 0.0])?;
        let m = rho * g.span * if i == 1 { 1.0 } else { 0.5 };
        d.set_mass(
            NodeTag(tag),
            &[m, m, m * g.deck_width * g.deck_width / 12.0],
        )?;
    }
    // bearings
    for l in 0..3 {
        let n = g.count[l] as f64;
        let mats: Vec<Box<dyn UniaxialMaterial>> = match &case.bearings {
            Bearings::Epp(k, dy) => {
                let b = ElastomericBearing {
                    shear: BearingShear::ElasticPerfectlyPlastic { k: n * k, dy: *dy },
                    axial_k: 1.0,
                };
                vec![b.shear_material()?, b.shear_material()?]
            }
            Bearings::Linear(k, c) => (0..2)
                .map(|dir| -> Result<Box<dyn UniaxialMaterial>, Error> {
                    Ok(Box::new(Elastic::with_damping(k[l][dir], c[l][dir])?))
                })
                .collect::<Result<_, _>>()?,
        };
        zero_length(
            &mut d,
            1 + l as u32,
            [BELOW[l], DECK_NODES[l]],
            mats,
            &[1, 2],
        )?;
        if case.dampers {
            let mats: Vec<Box<dyn UniaxialMaterial>> = (0..2)
                .map(|_| -> Result<Box<dyn UniaxialMaterial>, Error> {
                    Ok(Box::new(Viscous::new(n * g.damper.0, g.damper.1)?))
                })
                .collect::<Result<_, _>>()?;
            zero_length(
                &mut d,
                21 + l as u32,
                [BELOW[l], DECK_NODES[l]],
                mats,
                &[1, 2],
            )?;
        }
    }
    // SSI and column
    let ssi = SsiFoundation {
        springs: vec![(1, g.ssi.0, g.ssi.1), (2, g.ssi.0, g.ssi.1)],
    };
    d.add_element_with(EleTag(4), &[NodeTag(3), NodeTag(4)], |idx, coords| {
        ssi.element(idx, coords, 2, 3, Orientation::default())
    })?;
    let (k, dy, b) = g.column;
    let col = || -> Result<Box<dyn UniaxialMaterial>, Error> {
        Ok(Box::new(Steel01::new(k * dy, k, b)?))
    };
    zero_length(&mut d, 5, [4, 5], vec![col()?, col()?], &[1, 2])?;
    // deck
    let (e, a, i, _) = g.deck;
    for (tag, n) in [(6, [11, 12]), (7, [12, 13])] {
        d.add_element_with(
            EleTag(tag),
            &[NodeTag(n[0]), NodeTag(n[1])],
            |idx, coords| {
                let section = ElasticSection2d { e, a, iz: i };
                ElasticBeamColumn::new_2d(
                    idx,
                    coords,
                    2,
                    section,
                    GeomTransf::Linear,
                    LineMass::None,
                )
            },
        )?;
    }
    Ok(d)
}

/// Support DOFs in the order of the influence matrix: (node, dof) for x then y.
pub(super) const SUPPORTS: [(u32, usize); 6] = [(1, 0), (3, 0), (2, 0), (1, 1), (3, 1), (2, 1)];

/// x then y of deck west, center, east, pier cap, pile cap; then the deck rotations.
pub(super) fn effective_dofs() -> Vec<(NodeTag, usize)> {
    let mut v: Vec<(NodeTag, usize)> = (0..2)
        .flat_map(|dir| {
            [11, 12, 13, 5, 4]
                .into_iter()
                .map(move |n| (NodeTag(n), dir))
        })
        .collect();
    v.extend(DECK_NODES.iter().map(|&n| (NodeTag(n), 2)));
    v
}

pub(super) fn support_kinematics(inp: &Input, node: u32, dir: usize) -> Option<&Kinematics> {
    if node == 3 {
        inp.free[dir].as_ref()
    } else {
        inp.abutment[dir].as_ref()
    }
}

pub(super) fn series(values: &[f64], dt: f64) -> Result<Box<dyn TimeSeries>, Error> {
    Ok(Box::new(PathSeries::new(dt, values.to_vec(), 1.0)?))
}

pub(super) fn support_motion(inp: &Input, node: u32, dir: usize) -> Result<SupportMotion, Error> {
    let zeros = vec![0.0; inp.samples];
    let (d, v, a) = match support_kinematics(inp, node, dir) {
        Some(k) => (&k.disp, &k.vel, &k.acc),
        None => (&zeros, &zeros, &zeros),
    };
    Ok(SupportMotion {
        disp: series(d, inp.dt)?,
        vel: series(v, inp.dt)?,
        accel: series(a, inp.dt)?,
    })
}

/// The force of material `index` of a zero-length element (NaN where it has none).
fn material_force(e: &dyn seisfe_kernel::Element, index: usize) -> f64 {
    e.response(&Response::Material { index })
        .and_then(|r| r.first().copied())
        .unwrap_or(f64::NAN)
}

/// Runs `case` under `inp` at `substeps` analysis steps per record step: the complete FE
/// model (average-acceleration Newmark, Krylov-Newton) for passive cases, the controlled
/// alpha-OS for active ones. [`run_hybrid`] runs a passive case as the hybrid model.
pub fn run(case: &Case, inp: &Input, substeps: usize) -> Result<History, Error> {
    let mut d = model(case)?;
    for &(node, dir) in &SUPPORTS {
        let m = support_motion(inp, node, dir)?;
        d.prescribe(NodeTag(node), dir, 1.0, m.disp, Some(m.vel), Some(m.accel))?;
    }
    let mut probe = None;
    let integrator: Box<dyn seisfe_kernel::Integrator> = match case.active {
        Some(a) => {
            let (ss, _, r) = state_space(case)?;
            let (_, design, _) = state_space(&design_case(case))?;
            let inner = controller(&ss, &design, a, &case.geometry)?;
            // coordinates of each controller: see [`Active`]
            let (measured, form): (Box<dyn Controller>, _) = match a {
                Active::Lqr { .. } => {
                    let supports = SUPPORTS
                        .iter()
                        .map(|&(n, k)| support_motion(inp, n, k))
                        .collect::<Result<Vec<_>, _>>()?;
                    let wrapped = SupportRelative::new(&ss, inner, r.as_ref(), supports)?;
                    (Box::new(wrapped), ControlForm::Folded)
                }
                Active::Smc { .. } => (inner, ControlForm::Predictor),
            };
            let integ = ControlledAlphaOs::new(0.0, measured, form, &effective_dofs(), &ss, None)?;
            probe = Some(integ.probe());
            Box::new(integ)
        }
        None => Box::new(Newmark::average_acceleration()),
    };
    let mut analysis = Analysis::new(
        AnalysisSetup::new(
            integrator,
            Box::new(KrylovNewton::default()),
            Box::new(NormTest::norm_disp_incr(1e-8, 50)?),
            Box::new(DenseLu::new()),
        )
        .with_fallbacks(vec![Box::new(NewtonLineSearch::default())])
        .with_numberer(Numberer::Plain),
    );
    let dt = inp.dt / substeps as f64;
    let steps = (inp.samples - 1) * substeps;
    let mut h = History {
        geometry: case.geometry,
        ..History::default()
    };
    for _ in 0..steps {
        analysis.step(&mut d, dt)?;
        let mut bearing = [[0.0; 2]; 3];
        let mut force = [[0.0; 2]; 3];
        let mut control = [[0.0; 2]; 3];
        let mut damper = [[0.0; 2]; 3];
        for l in 0..3 {
            let e = d.element(EleTag(1 + l as u32))?;
            for dir in 0..2 {
                bearing[l][dir] = d.node_disp(NodeTag(DECK_NODES[l]), dir)?
                    - d.node_disp(NodeTag(BELOW[l]), dir)?;
                force[l][dir] = material_force(e, dir);
                if case.dampers {
                    damper[l][dir] = material_force(d.element(EleTag(21 + l as u32))?, dir);
                }
            }
        }
        if let Some(p) = &probe {
            let u = p.last().1;
            for (c, &uc) in u.iter().enumerate() {
                control[c % 3][c / 3] = uc;
            }
        }
        h.t.push(d.time());
        h.bearing.push(bearing);
        h.bearing_force.push(force);
        h.control.push(control);
        h.damper_force.push(damper);
        h.column_drift.push([
            d.node_disp(NodeTag(5), 0)? - d.node_disp(NodeTag(4), 0)?,
            d.node_disp(NodeTag(5), 1)? - d.node_disp(NodeTag(4), 1)?,
        ]);
        h.deck_accel.push([
            d.node_accel_total(NodeTag(12), 0)?,
            d.node_accel_total(NodeTag(12), 1)?,
        ]);
    }
    Ok(h)
}
