//! Fig. 5.2: cyclic response of the PW1-type slender RC wall (12 ft, 6 x 120 in) modelled
//! with fiber beam-columns, against OpenSees's run of the same model
//! (`reference/fiber_cyclic`, README section 4): 3 forceBeamColumn (Lobatto 5) and
//! 6 dispBeamColumn (Lobatto 5), Concrete02 + Steel02 fibers, Corotational, axial load then
//! the cyclic drift protocol of [`fiber_wall`](seisfe::models::fiber_wall).
//!
//! The dissertation compares OpenSees with the PW1 test data, which we do not have; the
//! entry therefore compares seisfe with OpenSees on the reference's inputs (status
//! `substitute`). Checks per variant: base shear at every step within 2 % of OpenSees's peak
//! base shear, the peak of every half cycle within 1 %, the same displacement protocol.

use crate::reference;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::materials::FiberSection2d;
use seisfe::models::fiber_wall::{self, Variant};
use seisfe::prelude::UniaxialMaterial;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig5.2",
        title: "Cyclic response of the PW1-type RC wall, fiber force/disp beam-columns vs OpenSees",
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }]
}

/// Initial `[EA, EI]` of a fiber section, summed over its fibers about the area centroid.
fn initial_stiffness(s: &FiberSection2d) -> [f64; 2] {
    let yb = s.centroid();
    s.fibers().iter().fold([0.0, 0.0], |[ea, ei], f| {
        let e = f.material.initial_tangent() * f.area;
        [ea + e, ei + e * (f.y - yb).powi(2)]
    })
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let sec = reference::fiber_cyclic_section()?;
    let rebuilt = fiber_wall::section_from_patches()?;
    let mut checks = Vec::new();
    // the fiber layout of model.py rebuilt with patches reproduces the reference's fiber list
    checks.push(Check::abs(
        "fibers rebuilt from model.py (count) vs section_fibers.csv",
        rebuilt.fibers().len() as f64,
        sec.fibers().len() as f64,
        0.0,
        "fibers",
    ));
    let (k_ref, k_new) = (initial_stiffness(&sec), initial_stiffness(&rebuilt));
    checks.push(Check::rel(
        "initial EA of the rebuilt section",
        k_new[0],
        k_ref[0],
        1e-6,
        "kip",
    ));
    checks.push(Check::rel(
        "initial EI of the rebuilt section",
        k_new[1],
        k_ref[1],
        1e-6,
        "kip in^2",
    ));

    // quick: the 0.25 % drift cycles; full: the whole protocol (6048 steps)
    let steps = if opts.quick {
        fiber_wall::steps_of_amplitudes(1)
    } else {
        usize::MAX
    };
    let mut plot = Plot::new(
        "Fig. 5.2 case: base shear vs top displacement (fiber_cyclic)",
        "top displacement (in)",
        "base shear (kip)",
    );
    let mut tables = serde_json::Map::new();
    for variant in [Variant::Force, Variant::Disp] {
        let name = variant.name();
        let reference = reference::fiber_cyclic_reference(variant)?;
        let run = fiber_wall::run(variant, &sec, steps)?;
        let n = run.rows.len().min(reference.len());
        checks.push(Check::abs(
            format!("{name}: steps run"),
            run.rows.len() as f64,
            steps.min(reference.len()) as f64,
            0.0,
            "steps",
        ));
        let cmp = fiber_wall::compare(&run.rows, &reference);
        checks.push(Check::at_most(
            format!("{name}: top displacement protocol vs OpenSees"),
            cmp.max_du,
            1e-9,
            "in",
        ));
        checks.push(Check::at_most(
            format!("{name}: max |V - V_OpenSees| / OpenSees peak |V|, every step"),
            cmp.worst,
            0.02,
            "-",
        ));
        let ours = fiber_wall::half_cycle_peaks(&run.rows);
        let theirs = fiber_wall::half_cycle_peaks(&reference[..n]);
        for (k, (a, b)) in ours.iter().zip(&theirs).enumerate() {
            checks.push(Check::rel(
                format!("{name}: peak base shear of half cycle {}", k + 1),
                *a,
                *b,
                0.01,
                "kip",
            ));
        }
        let every = (n / 1500).max(1);
        plot = plot
            .line(
                &format!("OpenSees {name}"),
                reference[..n].iter().step_by(every).copied().collect(),
            )
            .line(
                &format!("seisfe {name}"),
                run.rows.iter().step_by(every).copied().collect(),
            );
        tables.insert(
            name.into(),
            json!({
                "steps": n,
                "iterations": run.iterations,
                "fallback_steps": run.fallback_steps,
                "seconds": run.seconds,
                "max_rel_shear_error": cmp.worst,
                "half_cycle_peaks_seisfe": ours,
                "half_cycle_peaks_opensees": theirs,
            }),
        );
    }
    Ok(Outcome {
        inputs: json!({
            "reference": "reference/fiber_cyclic (OpenSees 3.7.1, model.py)",
            "units": "kip, in",
            "wall": "120 x 6 in, 144 in tall, cantilever",
            "section": reference::FIBERS,
            "materials": "Concrete02 confined (-7.5, -0.00372, -1.5, -0.0186, 0.1, 0.5, 416.667), unconfined (-5.0, -0.00248, -1.0, -0.00496, 0.1, 0.5, 416.667); Steel02 #11 (70, 29000, 0.01, 18, 0.925, 0.15), #5 (65, 29000, 0.01, 15, 0.925, 0.15) (Tables 5.1-5.2)",
            "elements": "force: 3 forceBeamColumn Lobatto 5; disp: 6 dispBeamColumn Lobatto 5; Corotational",
            "axial_load_kip": fiber_wall::P_AX,
            "protocol": "drift 0.25, 0.5, 1, 1.5, 2 % x 2 cycles, dU <= 0.01 in (quick: the 0.25 % cycles)",
            "analysis": "DisplacementControl top node, Newton, NormDispIncr 1e-8 in x 100; fallbacks Newton -initial, NewtonLineSearch, KrylovNewton, halving",
            "substitute_for": "the PW1 test data of the dissertation's figure (not available): OpenSees on the same model",
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
