//! The state HHT commits: it iterates on the equation of motion at `u_{n+alpha}`, and the
//! kernel evaluates the elements at `u_{n+1}` before they commit (`Analysis::attempt`, as
//! OpenSees's `HHT::commit`), so the committed element state and the reactions are those of
//! the end of the step.

use crate::mocks::Bilinear;
use seisfe_kernel::{Analysis, AnalysisSetup, Domain, EleTag, NodeTag, Numberer};
use seisfe_solvers::linear::DenseLu;
use seisfe_solvers::{Hht, Newmark, Newton, NormTest};

const M: f64 = 2.0;
const K: f64 = 50.0;
const U0: f64 = 0.1;
const DT: f64 = 0.05;

/// Free vibration of a mass `M` on a spring `K` from `u = U0`, at rest.
fn oscillator() -> Domain {
    let mut d = Domain::new(1, 1).unwrap();
    let a = d.add_node(NodeTag(1), &[0.0]).unwrap();
    let b = d.add_node(NodeTag(2), &[1.0]).unwrap();
    d.fix(NodeTag(1), &[true]).unwrap();
    d.set_mass(NodeTag(2), &[M]).unwrap();
    // elastic: the spring only records the deformation it commits
    let spring = Bilinear::new([a, b], K, f64::INFINITY, 0.0);
    d.add_element(EleTag(1), Box::new(spring)).unwrap();
    d.set_node_disp(NodeTag(2), 0, U0).unwrap();
    d.set_node_accel(NodeTag(2), 0, -K * U0 / M).unwrap();
    d
}

/// One step of the HHT scheme (OpenSees convention, `alpha` in [2/3, 1]) on the linear
/// oscillator, solved by hand: `M a1 + K ((1 - alpha) u0 + alpha u1) = 0` with Newmark's
/// `u1 = u0 + dt v0 + dt^2 ((1/2 - beta) a0 + beta a1)`, `v1 = v0 + dt ((1 - gamma) a0 +
/// gamma a1)`, `gamma = 3/2 - alpha`, `beta = (2 - alpha)^2 / 4`.
fn hht_step(alpha: f64, (u0, v0, a0): (f64, f64, f64)) -> (f64, f64, f64) {
    let gamma = 1.5 - alpha;
    let beta = (2.0 - alpha).powi(2) / 4.0;
    let predicted = u0 + DT * v0 + DT * DT * (0.5 - beta) * a0;
    let c = M / (beta * DT * DT);
    let u1 = (c * predicted - (1.0 - alpha) * K * u0) / (c + alpha * K);
    let a1 = (u1 - predicted) / (beta * DT * DT);
    let v1 = v0 + DT * ((1.0 - gamma) * a0 + gamma * a1);
    (u1, v1, a1)
}

fn analysis(alpha: f64) -> Analysis {
    let integrator: Box<dyn seisfe_kernel::Integrator> = if alpha == 1.0 {
        Box::new(Newmark::average_acceleration())
    } else {
        Box::new(Hht::new(alpha).unwrap())
    };
    Analysis::new(
        AnalysisSetup::new(
            integrator,
            Box::new(Newton::default()),
            Box::new(NormTest::norm_disp_incr(1e-12, 10).unwrap()),
            Box::new(DenseLu::new()),
        )
        .with_numberer(Numberer::Plain),
    )
}

#[test]
fn hht_commits_the_elements_at_the_end_of_the_step() {
    // alpha = 1 is Newmark's average acceleration, which evaluates at the trial state
    for alpha in [0.7, 0.85, 1.0] {
        let mut d = oscillator();
        let mut analysis = analysis(alpha);
        let mut state = (U0, 0.0, -K * U0 / M);
        for step in 1..=20 {
            let before = state.0;
            analysis.step(&mut d, DT).unwrap();
            state = hht_step(alpha, state);
            let (u, v, a) = state;
            let tol = 1e-12 * U0;
            assert!((d.node_disp(NodeTag(2), 0).unwrap() - u).abs() < tol);
            assert!((d.node_vel(NodeTag(2), 0).unwrap() - v).abs() < 1e-10);
            assert!((d.node_accel(NodeTag(2), 0).unwrap() - a).abs() < 1e-9);
            // the spring committed u_{n+1}, not u_{n+alpha} = (1 - alpha) u_n + alpha u_{n+1}
            let s = Bilinear::state(d.element(EleTag(1)).unwrap());
            assert_eq!(s.commits, step);
            assert!((s.deformation - u).abs() < tol, "alpha {alpha} step {step}");
            if alpha < 1.0 {
                let at_alpha = (1.0 - alpha) * before + alpha * u;
                assert!((s.deformation - at_alpha).abs() > 1e3 * tol);
            }
            // the support reaction is the spring force at u_{n+1}
            let reaction = d.node_reaction(NodeTag(1), 0).unwrap();
            assert!((reaction + K * u).abs() < 1e-9, "alpha {alpha} step {step}");
        }
    }
}
