//! Substructured alpha-OS: a nonlinear 2-DOF chain split into an FE substructure and a
//! device substructure, integrated by the coordinator, against the kernel's single-domain
//! `AlphaOs` on the whole model (the same equations: agreement to round-off); the linear
//! SDOF against the exact response; a substructure returning NaN is a typed error.

mod common;

use common::add_pair;
use faer::MatMut;
use seisfe_kernel::{
    Analysis, AnalysisSetup, Domain, EleTag, Element, ElementError, ElementTrial, FnSeries,
    LoadPattern, NodeIdx, NodeTag, Numberer,
};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::substructure::{
    AlphaOsCoordinator, DeviceSubstructure, FeSubstructure, Interface, Substructure,
    SubstructureError,
};
use seisfe_solvers::{AlphaOs, LinearAlgorithm, NormTest};

/// A 1-DOF-per-node spring `f = k d + k3 d^3 + c d'` (`d = u_j - u_i`): nonlinear, stateless.
/// (With `c != 0` the two runs differ at O(dt): the kernel puts the element damping matrix
/// into the effective matrix, the coordinator, as UI-SIMCOR, only the predictor force.)
#[derive(Clone, Debug)]
struct Spring {
    nodes: [NodeIdx; 2],
    k: f64,
    k3: f64,
    c: f64,
    f: [f64; 2],
    kt: f64,
}

impl Spring {
    fn new(i: usize, j: usize, k: f64, k3: f64, c: f64) -> Self {
        Self {
            nodes: [NodeIdx(i), NodeIdx(j)],
            k,
            k3,
            c,
            f: [0.0; 2],
            kt: k,
        }
    }
}

impl Element for Spring {
    fn type_name(&self) -> &'static str {
        "testSpring"
    }
    fn nodes(&self) -> &[NodeIdx] {
        &self.nodes
    }
    fn ndf(&self) -> usize {
        1
    }
    fn update(&mut self, t: &ElementTrial<'_>) -> Result<(), ElementError> {
        let d = t.u[1] - t.u[0];
        let dv = t.v[1] - t.v[0];
        let f = self.k * d + self.k3 * d.powi(3) + self.c * dv;
        self.f = [-f, f];
        self.kt = self.k + 3.0 * self.k3 * d * d;
        Ok(())
    }
    fn resisting_force(&self) -> &[f64] {
        &self.f
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        add_pair(k, self.kt);
    }
    fn initial_stiffness(&self, k: MatMut<'_, f64>) {
        add_pair(k, self.k);
    }
    fn has_damping(&self) -> bool {
        self.c != 0.0
    }
    fn damping(&self, c: MatMut<'_, f64>) {
        add_pair(c, self.c);
    }
    fn commit(&mut self) -> Result<(), ElementError> {
        Ok(())
    }
    fn revert(&mut self) {}
    fn revert_to_start(&mut self) {}
}

const M: [f64; 2] = [2.0, 1.0];
fn ag(t: f64) -> f64 {
    3.0 * (7.0 * t).sin() * (-0.3 * t).exp()
}

/// Ground node 0, nodes 1, 2: spring 0-1 (the "device"), spring 1-2 (the "frame").
fn chain(with_mass: bool, with_device: bool, with_frame: bool) -> Domain {
    let mut d = Domain::new(1, 1).unwrap();
    for n in 0..3 {
        d.add_node(NodeTag(n), &[0.0]).unwrap();
    }
    d.fix(NodeTag(0), &[true]).unwrap();
    if with_mass {
        d.set_mass(NodeTag(1), &[M[0]]).unwrap();
        d.set_mass(NodeTag(2), &[M[1]]).unwrap();
        d.add_pattern(LoadPattern::UniformExcitation {
            tag: 1,
            dir: 0,
            accel: Box::new(FnSeries::new("ag", ag)),
        })
        .unwrap();
    }
    if with_device {
        d.add_element(EleTag(1), Box::new(Spring::new(0, 1, 40.0, 25.0, 0.0)))
            .unwrap();
    }
    if with_frame {
        d.add_element(EleTag(2), Box::new(Spring::new(1, 2, 90.0, -10.0, 0.0)))
            .unwrap();
    }
    d
}

#[test]
fn partitioned_alpha_os_equals_monolithic_alpha_os() {
    let (dt, steps, alpha) = (0.01, 800, -0.1);
    // monolithic: the kernel's AlphaOs on the whole model
    let mut whole = chain(true, true, true);
    let mut an = Analysis::new(
        AnalysisSetup::new(
            Box::new(AlphaOs::new(alpha).unwrap()),
            Box::new(LinearAlgorithm),
            Box::new(NormTest::norm_disp_incr(1e-10, 10).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain),
    );
    // partitioned: frame (FE, nodes 1-2, free DOFs both interface) + device (spring 0-1)
    let frame = {
        let d = chain(false, false, true);
        FeSubstructure::new("frame", d, &[(NodeTag(1), 0), (NodeTag(2), 0)]).unwrap()
    };
    let device = DeviceSubstructure::new(
        "device",
        1,
        vec![(
            Box::new(Spring::new(0, 1, 40.0, 25.0, 0.0)),
            vec![None, Some(0)],
        )],
    )
    .unwrap();
    let mut co = AlphaOsCoordinator::new(
        alpha,
        2,
        vec![M[0], 0.0, 0.0, M[1]],
        vec![0.0; 4],
        vec![
            Interface {
                substructure: Box::new(frame),
                dofs: vec![0, 1],
            },
            Interface {
                substructure: Box::new(device),
                dofs: vec![0],
            },
        ],
    )
    .unwrap();
    // K_I of the coordinator = summed initial stiffness [[130, -90], [-90, 90]]
    assert_eq!(co.initial_stiffness(), &[130.0, -90.0, -90.0, 90.0]);
    let mut worst: f64 = 0.0;
    let mut peak: f64 = 0.0;
    for k in 1..=steps {
        an.step(&mut whole, dt).unwrap();
        let t = k as f64 * dt;
        let f = [-M[0] * ag(t), -M[1] * ag(t)];
        co.step(dt, &f).unwrap();
        for (i, tag) in [NodeTag(1), NodeTag(2)].into_iter().enumerate() {
            let u = whole.node_disp(tag, 0).unwrap();
            worst = worst.max((u - co.displacement()[i]).abs());
            peak = peak.max(u.abs());
        }
    }
    assert!(peak > 0.05, "the chain moves ({peak})");
    assert!(
        worst < 1e-11 * peak.max(1.0),
        "max difference {worst} (peak {peak})"
    );
}

#[test]
fn linear_sdof_under_harmonic_force_matches_the_exact_response() {
    // alpha = 0: the scheme is Newmark average acceleration (linear): period elongation
    // (w dt)^2 / 12 only; with w dt = 0.01 the amplitude error after 2 cycles is < 1e-3
    let (k, m): (f64, f64) = (400.0, 1.0);
    let w = (k / m).sqrt();
    let dt = 0.01 / w;
    let dev = DeviceSubstructure::new(
        "spring",
        1,
        vec![(
            Box::new(Spring::new(0, 1, k, 0.0, 0.0)),
            vec![None, Some(0)],
        )],
    )
    .unwrap();
    let mut co = AlphaOsCoordinator::new(
        0.0,
        1,
        vec![m],
        vec![0.0],
        vec![Interface {
            substructure: Box::new(dev),
            dofs: vec![0],
        }],
    )
    .unwrap();
    // f = F sin(W t) from rest: u = F/k / (1 - r^2) (sin W t - r sin w t), r = W / w
    let (f, big_w) = (2.0, 0.6 * w);
    let r = big_w / w;
    let steps = (4.0 * std::f64::consts::PI / (w * dt)) as usize;
    let mut worst: f64 = 0.0;
    let amp = f / k / (1.0 - r * r) * (1.0 + r);
    for _ in 0..steps {
        let t = co.time() + dt;
        co.step(dt, &[f * (big_w * t).sin()]).unwrap();
        let exact = f / k / (1.0 - r * r) * ((big_w * t).sin() - r * (w * t).sin());
        worst = worst.max((co.displacement()[0] - exact).abs());
    }
    assert!(worst < 1e-3 * amp, "{worst} of {amp}");
}

#[derive(Debug)]
struct Broken([f64; 1]);

impl Substructure for Broken {
    fn name(&self) -> &str {
        "broken"
    }
    fn num_dof(&self) -> usize {
        1
    }
    fn set_trial(&mut self, _: &[f64], _: &[f64], _: f64, _: f64) -> Result<(), SubstructureError> {
        self.0 = [f64::NAN];
        Ok(())
    }
    fn restoring_force(&self) -> &[f64] {
        &self.0
    }
    fn initial_stiffness(&self) -> Vec<f64> {
        vec![1.0]
    }
    fn commit(&mut self) -> Result<(), SubstructureError> {
        Ok(())
    }
}

#[test]
fn nan_restoring_force_and_bad_maps_are_typed_errors() {
    let mut co = AlphaOsCoordinator::new(
        -0.05,
        1,
        vec![1.0],
        vec![0.0],
        vec![Interface {
            substructure: Box::new(Broken([0.0])),
            dofs: vec![0],
        }],
    )
    .unwrap();
    match co.step(0.01, &[1.0]) {
        Err(SubstructureError::NonFinite { name, dof: 0, .. }) => assert_eq!(name, "broken"),
        other => panic!("{other:?}"),
    }
    let bad = AlphaOsCoordinator::new(
        -0.05,
        1,
        vec![1.0],
        vec![0.0],
        vec![Interface {
            substructure: Box::new(Broken([0.0])),
            dofs: vec![3],
        }],
    );
    assert!(matches!(bad, Err(SubstructureError::Invalid { .. })));
    assert!(matches!(
        AlphaOsCoordinator::new(-0.5, 1, vec![1.0], vec![0.0], vec![]),
        Err(SubstructureError::Invalid { .. })
    ));
    // an FE substructure whose free DOF is missing from the interface, or that has mass
    let r = FeSubstructure::new("frame", chain(false, true, true), &[(NodeTag(1), 0)]);
    assert!(matches!(r, Err(SubstructureError::Invalid { .. })));
    let r = FeSubstructure::new(
        "frame",
        chain(true, true, true),
        &[(NodeTag(1), 0), (NodeTag(2), 0)],
    );
    assert!(matches!(r, Err(SubstructureError::Invalid { .. })));
}

/// The FE substructure's tangent (`d r / d d`) and damping tangent (`d r / d v`) at a trial
/// state against central differences of its restoring force.
#[test]
fn fe_substructure_tangents_equal_finite_differences_of_the_force() {
    let mut d = Domain::new(1, 1).unwrap();
    for n in 0..3 {
        d.add_node(NodeTag(n), &[0.0]).unwrap();
    }
    d.fix(NodeTag(0), &[true]).unwrap();
    d.add_element(EleTag(1), Box::new(Spring::new(0, 1, 40.0, 25.0, 3.0)))
        .unwrap();
    d.add_element(EleTag(2), Box::new(Spring::new(1, 2, 90.0, -10.0, 0.5)))
        .unwrap();
    let mut s = FeSubstructure::new("pair", d, &[(NodeTag(1), 0), (NodeTag(2), 0)]).unwrap();
    let (u, v) = ([0.3, -0.2], [1.5, 0.7]);
    s.set_trial(&u, &v, 0.01, 0.0).unwrap();
    let (mut k, mut c) = (vec![0.0; 4], vec![0.0; 4]);
    assert!(s.tangent(&mut k, &mut c));
    let h = 1e-6;
    for j in 0..2 {
        for (which, tangent) in [(0, &k), (1, &c)] {
            let mut f = [[0.0; 2]; 2];
            for (side, sign) in [(0, 1.0), (1, -1.0)] {
                let (mut up, mut vp) = (u, v);
                if which == 0 {
                    up[j] += sign * h;
                } else {
                    vp[j] += sign * h;
                }
                s.set_trial(&up, &vp, 0.01, 0.0).unwrap();
                f[side].copy_from_slice(s.restoring_force());
            }
            for i in 0..2 {
                let fd = (f[0][i] - f[1][i]) / (2.0 * h);
                let an = tangent[i + 2 * j];
                assert!(
                    (fd - an).abs() <= 1e-6 * an.abs().max(1.0),
                    "{} ({i}, {j}): {an} vs finite difference {fd}",
                    if which == 0 { "K" } else { "C" }
                );
            }
        }
    }
}
