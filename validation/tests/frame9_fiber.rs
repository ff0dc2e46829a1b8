//! `reference/frame_modal_pdelta`, variant `fiber_sf1` (forceBeamColumn with W-shape Steel02
//! fiber sections): periods before and after gravity within 1e-5 of OpenSees's, roof
//! displacement history within 1 % of its peak over the 20 s of El Centro.

use seisfe::models::PlaneFrame;
use seisfe::models::{frame9, frame9_fiber};
use seisfe_validation::reference;

#[test]
fn fiber_frame_matches_opensees() {
    let mut p = match reference::frame9().and_then(|f| Ok(frame9_fiber::prepare(&f, 1.0)?)) {
        Ok(p) => p,
        Err(seisfe_validation::ValidationError::MissingData(e)) => {
            eprintln!("skipped: {e}");
            return;
        }
        Err(e) => panic!("{e}"),
    };
    let s = reference::json(frame9::SUMMARY).unwrap();
    let v = "/variants/fiber_sf1";
    let pre = reference::array(&s, &format!("{v}/periods_pre_gravity"), "").unwrap();
    let post = reference::array(&s, &format!("{v}/periods_post_gravity"), "").unwrap();
    for i in 0..6 {
        let (e_pre, e_post) = (
            (p.periods_pre[i] - pre[i]).abs() / pre[i],
            (p.periods_post[i] - post[i]).abs() / post[i],
        );
        assert!(
            e_pre < 1e-5 && e_post < 1e-5,
            "T{}: {e_pre:.2e} {e_post:.2e}",
            i + 1
        );
    }
    let (_, rows) = reference::csv("reference/frame_modal_pdelta/out/fiber_sf1.csv").unwrap();
    let roof = PlaneFrame::node(0, 9);
    let mut an = frame9::transient(108).unwrap();
    let peak_ref = rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    let mut worst = 0.0f64;
    let t0 = std::time::Instant::now();
    for row in rows.iter().skip(1).take(p.steps) {
        an.step(&mut p.domain, p.dt).unwrap();
        assert!((p.domain.time() - row[0]).abs() < 1e-9);
        worst = worst.max((p.domain.node_disp(roof, 0).unwrap() - row[1]).abs());
    }
    eprintln!(
        "fiber_sf1 roof displacement: max difference {:.3e} of peak {:.4} m ({:.2} s)",
        worst / peak_ref,
        peak_ref,
        t0.elapsed().as_secs_f64()
    );
    assert!(
        worst < 0.01 * peak_ref,
        "roof displacement differs by {worst} m (peak {peak_ref} m)"
    );
}
