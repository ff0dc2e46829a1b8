//! Fig. 5.4: mesh convergence of the force-based fiber model of the 9-story RC wall of
//! Section 5.3 (Fig. 5.3: 108 ft tall, 20 ft x 1.5 ft) under Takatori 090 (1995 Kobe): 1, 2
//! and 3 forceBeamColumn elements per story give the same peak top displacement.
//!
//! Fig. 5.3's reinforcement drawing is not in the text: the boundary elements, bar layout,
//! floor masses and gravity loads below are our choices (listed in the entry's inputs); the
//! materials are Tables 5.1-5.2 and the shear spring Eq. 5.1 (status `substitute`).

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::wall9::{fixed_base, section, setup, HS, STORIES};
use seisfe::motions::{data::data_path, read_record, GroundMotion};
use seisfe::prelude::*;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig5.4",
        title:
            "Mesh convergence of the force-based fiber model of the 9-story RC wall (Takatori 090)",
        status: Status::Substitute,
        // the quick form (three meshes, 8 s of record) takes ~20 s on a loaded 2-core machine
        quick_in_tests: false,
        run,
    }]
}

const RECORD: &str = "RSN1120_KOBE_TAK090.AT2";
/// The record's accelerations come in m/s^2: to in/s^2.
const M_TO_IN: f64 = 1.0 / 0.0254;

/// Roof displacement history `(t, u)` of the wall with `per_story` elements per story under
/// the first `steps` steps of the record.
fn response(
    per_story: usize,
    sec: &SectionAggregator,
    record: &GroundMotion,
    steps: usize,
) -> Result<Vec<(f64, f64)>, ValidationError> {
    let (mut d, roof) = fixed_base(per_story, sec)?;
    d.add_pattern(uniform_excitation(2, 0, record, M_TO_IN)?)?;
    let mut an = Analysis::new(setup(Box::new(Newmark::average_acceleration()))?);
    let mut out = Vec::with_capacity(steps);
    for _ in 0..steps {
        an.step(&mut d, record.dt())?;
        out.push((d.time(), d.node_disp(roof, 0)?));
    }
    Ok(out)
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let record = read_record(data_path(&format!("ground_motions/{RECORD}"))?)?;
    let sec = section()?;
    // quick: the strong-motion window up to 8 s; full: the whole record
    let steps = if opts.quick {
        (8.0 / record.dt()).round() as usize
    } else {
        record.npts()
    };
    let mut plot = Plot::new(
        "Fig. 5.4: roof displacement of the 9-story wall, Takatori 090",
        "time (s)",
        "roof displacement (in)",
    );
    let mut peaks = Vec::new();
    for per_story in [1, 2, 3] {
        let h = response(per_story, &sec, &record, steps)?;
        peaks.push(h.iter().fold(0.0_f64, |m, p| m.max(p.1.abs())));
        plot = plot.line(
            &format!("{} element(s) per story", per_story),
            h.iter().step_by(2).copied().collect(),
        );
    }
    let checks = vec![
        Check::rel(
            "peak roof displacement, 1 vs 3 elements per story",
            peaks[0],
            peaks[2],
            0.03,
            "in",
        ),
        Check::rel(
            "peak roof displacement, 2 vs 3 elements per story",
            peaks[1],
            peaks[2],
            0.03,
            "in",
        ),
        // the comparison is made in the nonlinear range: peak roof drift above 0.2 %
        Check::at_most(
            "nonlinear range: -(peak roof drift) vs -0.2 %",
            -peaks[2] / (HS * STORIES as f64),
            -0.002,
            "-",
        ),
    ];
    Ok(Outcome {
        inputs: json!({
            "units": "kip, in, s",
            "wall": "9 stories x 144 in (108 ft), 240 x 18 in (Fig. 5.3), fixed base",
            "record": RECORD,
            "record_scale": 1.0,
            "duration_s": steps as f64 * record.dt(),
            "materials": "Tables 5.1-5.2: Concrete02 confined (-7.5, -0.00372, -1.5, -0.0186, 0.1, 0.5, 416.667), unconfined (-5.0, -0.00248, -1.0, -0.00496, 0.1, 0.5, 416.667); Steel02 #11 (70, 29000, 0.01, 18, 0.925, 0.15), #5 (65, 29000, 0.01, 15, 0.925, 0.15)",
            "section_choice": "boundary elements 36 in at each end: confined core 34.5 x 15 in (12 fibers), 1.5 in cover (face strips 12 fibers, end strip 1); web 168 in (28 fibers); 10 #11 per boundary element (5 per face, 8 in spacing); #5 at 12 in both faces in the web (26 bars)",
            "shear_spring": "Eq. 5.1: V = gamma G_eff kappa_s A_cv, G_eff = 0.04 Ec, Ec = 57 sqrt(5000 psi) ksi, kappa_s = 5/6, A_cv = 4320 in^2 (SectionAggregator, Vy)",
            "mass_choice": "240 kip per floor (tributary floor weight, so that the axial load at the base is 0.1 f'c Ag = 2160 kip), lumped at the floor nodes (horizontal), gravity as nodal loads",
            "elements": "forceBeamColumn, Lobatto 5, PDelta, 1 / 2 / 3 per story",
            "damping": "Rayleigh 5 % in modes 1 and 9 (Section 5.4.1), mass + initial stiffness",
            "analysis": "Newmark average acceleration, dt = record dt, Newton, NormDispIncr 1e-8 in",
        }),
        checks,
        plot: Some(plot),
        tables: json!({"peak_roof_disp_in": peaks}),
    })
}
