//! The bridge as a hybrid (substructured) model, the scheme of Section 3.3.3: the alpha-OS
//! coordinator of UI-SIMCOR (Eq. 2.2-2.8) over the effective DOFs, with the bridge (deck,
//! column, pile-cap SSI), the isolation bearings and the nonlinear fluid dampers as three
//! substructures under the multi-support excitation of Eq. 3.1-3.2, the dampers iterated on
//! the acceleration by Broyden's method (Eq. 3.3-3.5), the other parts at the predictor.

use super::*;
use seisfe_solvers::substructure::{AccelIteration, AlphaOsCoordinator, FeSubstructure, Interface};

/// Element tags of each substructure: the bridge (SSI, column, deck), the bearings, the
/// dampers.
const PARTS: [(&str, &[u32]); 3] = [
    ("bridge", &[4, 5, 6, 7]),
    ("bearings", &[1, 2, 3]),
    ("dampers", &[21, 22, 23]),
];

/// One substructure: the model of `case` keeping the elements `keep`, without mass (mass
/// belongs to the coordinator), its supports prescribed by `inp`, interfaced at every
/// effective DOF.
fn part(case: &Case, inp: &Input, name: &str, keep: &[u32]) -> Result<FeSubstructure, Error> {
    let mut d = model(case)?;
    let tags: Vec<EleTag> = d.element_tags().to_vec();
    for tag in tags.into_iter().filter(|t| !keep.contains(&t.0)) {
        d.remove_element(tag)?;
    }
    let nodes: Vec<NodeTag> = d.nodes().iter().map(|n| n.tag).collect();
    for tag in nodes {
        d.set_mass(tag, &[0.0; 3])?;
    }
    for &(node, dir) in &SUPPORTS {
        let m = support_motion(inp, node, dir)?;
        d.prescribe(NodeTag(node), dir, 1.0, m.disp, Some(m.vel), Some(m.accel))?;
    }
    Ok(FeSubstructure::new(name, d, &effective_dofs())?)
}

/// The coordinator's lumped mass matrix: the complete model's node masses at the
/// effective DOFs (column-major).
fn mass_matrix(case: &Case) -> Result<Vec<f64>, Error> {
    let d = model(case)?;
    let dofs = effective_dofs();
    let n = dofs.len();
    let mut m = vec![0.0; n * n];
    for (k, &(tag, dof)) in dofs.iter().enumerate() {
        m[k + n * k] = d.node(d.node_idx(tag, "bridge2 hybrid")?).mass[dof];
    }
    Ok(m)
}

/// Runs the passive `case` as the hybrid model (Fig. 3.5) at `substeps` steps per record
/// step (the last record step left out): Hilber's `alpha` in [-1/3, 0]; the dampers'
/// acceleration iteration `iteration` (Broyden, Eq. 3.3-3.5, as the text; Newton,
/// Eq. 2.22-2.24, with the parts' tangents).
pub fn run_hybrid(
    case: &Case,
    inp: &Input,
    substeps: usize,
    alpha: f64,
    iteration: AccelIteration,
) -> Result<History, Error> {
    if case.active.is_some() {
        return Err(Error::Invalid {
            model: "bridge2 hybrid",
            reason: "the hybrid model is for passive cases; an active case runs the \
                     controlled alpha-OS of run()"
                .into(),
        });
    }
    let dofs = effective_dofs();
    let n = dofs.len();
    let at = |node: u32, dir: usize| {
        dofs.iter()
            .position(|&(t, k)| t == NodeTag(node) && k == dir)
            .expect("the effective DOFs list every deck, pier-cap and pile-cap translation")
    };
    let mut parts = Vec::new();
    let mut iterated = Vec::new();
    for (name, keep) in PARTS {
        if name == "dampers" {
            if !case.dampers {
                continue;
            }
            iterated.push(parts.len());
        }
        parts.push(Interface {
            substructure: Box::new(part(case, inp, name, keep)?),
            dofs: (0..n).collect(),
        });
    }
    let mut co = AlphaOsCoordinator::new(alpha, n, mass_matrix(case)?, vec![0.0; n * n], parts)?;
    co.set_iteration(iteration, &iterated)?;
    let ground: Vec<[SupportMotion; 2]> = [1, 2]
        .iter()
        .map(|&node| Ok([support_motion(inp, node, 0)?, support_motion(inp, node, 1)?]))
        .collect::<Result<_, Error>>()?;
    let dt = inp.dt / substeps as f64;
    // the record's last sample is where the support series (as OpenSees's Path) fall to 0:
    // stop one step before it
    let steps = (inp.samples - 1) * substeps - 1;
    let f = vec![0.0; n];
    let mut h = History {
        geometry: case.geometry,
        ..History::default()
    };
    for k in 1..=steps {
        co.step(dt, &f)?;
        let t = k as f64 * dt;
        let (u, a) = (co.displacement(), co.acceleration());
        let force = |p: usize, l: usize, dir: usize| {
            co.parts()[p].substructure.restoring_force()[at(DECK_NODES[l], dir)]
        };
        let mut bearing = [[0.0; 2]; 3];
        let mut bearing_force = [[0.0; 2]; 3];
        let mut damper = [[0.0; 2]; 3];
        for l in 0..3 {
            for dir in 0..2 {
                let below = match BELOW[l] {
                    5 => u[at(5, dir)],
                    node => ground[usize::from(node == 2)][dir].disp.factor(t),
                };
                bearing[l][dir] = u[at(DECK_NODES[l], dir)] - below;
                bearing_force[l][dir] = force(1, l, dir);
                if case.dampers {
                    damper[l][dir] = force(2, l, dir);
                }
            }
        }
        h.t.push(t);
        h.bearing.push(bearing);
        h.bearing_force.push(bearing_force);
        h.control.push([[0.0; 2]; 3]);
        h.damper_force.push(damper);
        h.column_drift
            .push([0, 1].map(|dir| u[at(5, dir)] - u[at(4, dir)]));
        h.deck_accel.push([a[at(12, 0)], a[at(12, 1)]]);
    }
    Ok(h)
}
