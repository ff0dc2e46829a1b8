//! Bad input gives a typed error naming the object, never a panic.

use seisfe::kernel::faer::MatMut;
use seisfe::kernel::{ElementError, ElementTrial, NodeIdx};
use seisfe::models::shear_building;
use seisfe::prelude::*;

fn setup(
    integrator: Box<dyn seisfe::kernel::Integrator>,
    max_iter: usize,
    policy: FallbackPolicy,
) -> Analysis {
    Analysis::new(
        AnalysisSetup::new(
            integrator,
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-12, max_iter).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain)
        .with_policy(policy),
    )
}

#[test]
fn duplicate_node_tag() {
    let mut d = Domain::new(2, 3).unwrap();
    d.add_node(NodeTag(7), &[0.0, 0.0]).unwrap();
    let e = d.add_node(NodeTag(7), &[1.0, 0.0]).unwrap_err();
    assert_eq!(e, ModelError::DuplicateNode(NodeTag(7)));
    assert_eq!(e.to_string(), "duplicate node 7");
}

#[test]
fn element_on_a_missing_node() {
    let mut d = Domain::new(1, 1).unwrap();
    d.add_node(NodeTag(1), &[0.0]).unwrap();
    let e = d
        .element_nodes(EleTag(3), &[NodeTag(1), NodeTag(2)])
        .unwrap_err();
    assert!(matches!(
        e,
        ModelError::MissingNode {
            node: NodeTag(2),
            ..
        }
    ));
    assert!(
        e.to_string().contains("element 3") && e.to_string().contains("node 2"),
        "{e}"
    );
}

#[test]
fn free_dof_without_mass_in_an_explicit_analysis() {
    let k = [1.0e5, 1.0e5];
    let mut d = shear_building(&[10.0, 10.0], &k, 0.02, 0.1, None).unwrap();
    d.set_mass(NodeTag(2), &[0.0]).unwrap();
    let mut an = setup(
        Box::new(CentralDifference::new()),
        10,
        FallbackPolicy::default(),
    );
    let e = an.step(&mut d, 1e-3).unwrap_err();
    assert!(
        matches!(
            e,
            AnalysisError::MasslessDof {
                node: NodeTag(2),
                dof: 1,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn singular_stiffness_names_the_dof() {
    let mut d = shear_building(&[10.0], &[1.0e5], 0.02, 0.1, None).unwrap();
    d.add_node(NodeTag(9), &[0.0]).unwrap(); // connected to nothing
    let load = d.nodal_load(NodeTag(1), &[1.0]).unwrap();
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![load],
        constant: None,
    })
    .unwrap();
    let mut an = setup(
        Box::new(LoadControl::new(1.0).unwrap()),
        10,
        FallbackPolicy::default(),
    );
    let e = an.step(&mut d, 0.0).unwrap_err();
    assert!(
        matches!(
            e,
            AnalysisError::Singular {
                node: NodeTag(9),
                dof: 1,
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn nan_in_a_ground_motion_file() {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("seisfe-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.AT2");
    std::fs::write(
        &path,
        "PEER NGA STRONG MOTION DATABASE RECORD\nTest 1979, Station, 000\nACCELERATION TIME SERIES IN UNITS OF G\nNPTS=    4, DT=   .0100 SEC\n 0.1 0.2 NaN 0.3\n",
    )
    .unwrap();
    let e = read_record(&path).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("bad.AT2") && msg.contains('5'),
        "error should name the file and line 5: {msg}"
    );
}

/// A spring whose reported tangent is wrong by a factor 1e-3: Newton cannot converge.
#[derive(Clone, Debug)]
struct WrongTangent {
    nodes: [NodeIdx; 2],
    f: [f64; 2],
}

impl Element for WrongTangent {
    fn type_name(&self) -> &'static str {
        "wrongTangent"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, t: &ElementTrial<'_>) -> Result<(), ElementError> {
        let s = 1.0e3 * (t.u[1] - t.u[0]);
        self.f = [-s, s];
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.f
    }
    fn tangent(&self, mut k: MatMut<'_, f64>) {
        k[(0, 0)] = 1.0;
        k[(1, 1)] = 1.0;
        k[(0, 1)] = -1.0;
        k[(1, 0)] = -1.0;
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        self.tangent(k)
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
}

#[test]
fn a_step_that_does_not_converge_names_time_algorithm_iterations_and_norm() {
    let mut d = Domain::new(1, 1).unwrap();
    let a = d.add_node(NodeTag(0), &[0.0]).unwrap();
    let b = d.add_node(NodeTag(1), &[0.0]).unwrap();
    d.fix(NodeTag(0), &[true]).unwrap();
    d.add_element(
        EleTag(1),
        Box::new(WrongTangent {
            nodes: [a, b],
            f: [0.0; 2],
        }),
    )
    .unwrap();
    let load = d.nodal_load(NodeTag(1), &[1.0]).unwrap();
    d.add_pattern(LoadPattern::Plain {
        tag: 1,
        series: Box::new(LinearSeries(1.0)),
        loads: vec![load],
        constant: None,
    })
    .unwrap();
    let policy = FallbackPolicy {
        try_algorithms: true,
        max_halvings: 0,
    };
    let mut an = setup(Box::new(LoadControl::new(0.5).unwrap()), 6, policy);
    let e = an.step(&mut d, 0.0).unwrap_err();
    let msg = e.to_string();
    assert!(
        matches!(e, AnalysisError::NotConverged { time, .. } if time == 0.5),
        "{msg}"
    );
    assert!(
        msg.contains("Newton: 6 iterations") && msg.contains("NormDispIncr norm"),
        "{msg}"
    );
    // the domain is left at the last committed state
    assert_eq!(d.node_disp(NodeTag(1), 0).unwrap(), 0.0);
}

#[test]
fn invalid_parameters_are_typed_errors() {
    assert!(Newmark::new(0.5, 0.0).is_err());
    assert!(Hht::new(0.5).is_err());
    assert!(AlphaOs::new(0.2).is_err());
    assert!(NormTest::norm_unbalance(-1.0, 10).is_err());
    assert!(Steel01::new(-1.0, 100.0, 0.1).is_err());
    assert!(Viscous::new(1.0, 0.0).is_err());
    let mut d = Domain::new(1, 1).unwrap();
    d.add_node(NodeTag(1), &[0.0]).unwrap();
    assert!(d.set_mass(NodeTag(1), &[f64::NAN]).is_err());
    assert!(d.add_node(NodeTag(2), &[f64::INFINITY]).is_err());
    assert!(PathSeries::new(0.01, vec![0.0, f64::NAN], 1.0).is_err());
}
