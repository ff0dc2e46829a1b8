//! `reference/frame_modal_pdelta`, elastic P-Delta variant: periods before and after gravity
//! within 1e-6 of OpenSees, roof displacement history within 1 % of its peak.

use seisfe::models::frame9;
use seisfe::models::PlaneFrame;
use seisfe_validation::reference;

#[test]
fn periods_and_roof_history_match_opensees() {
    let mut p = match reference::frame9().and_then(|f| Ok(frame9::prepare(&f)?)) {
        Ok(p) => p,
        Err(seisfe_validation::ValidationError::MissingData(e)) => {
            eprintln!("skipped: {e}");
            return;
        }
        Err(e) => panic!("{e}"),
    };
    let s = reference::json(frame9::SUMMARY).unwrap();
    let v = "/variants/elastic_pdelta_sf1";
    let pre = reference::array(&s, &format!("{v}/periods_pre_gravity"), "").unwrap();
    let post = reference::array(&s, &format!("{v}/periods_post_gravity"), "").unwrap();
    for i in 0..6 {
        assert!(
            (p.periods_pre[i] - pre[i]).abs() < 1e-6 * pre[i],
            "pre-gravity T{}: {} vs {}",
            i + 1,
            p.periods_pre[i],
            pre[i]
        );
        assert!(
            (p.periods_post[i] - post[i]).abs() < 1e-6 * post[i],
            "post-gravity T{}: {} vs {}",
            i + 1,
            p.periods_post[i],
            post[i]
        );
    }
    let (_, rows) =
        reference::csv("reference/frame_modal_pdelta/out/elastic_pdelta_sf1.csv").unwrap();
    let roof = PlaneFrame::node(0, 9);
    let mut an = frame9::transient(108).unwrap();
    let peak_ref = rows.iter().map(|r| r[1].abs()).fold(0.0, f64::max);
    let mut worst = 0.0f64;
    for row in rows.iter().skip(1).take(p.steps) {
        an.step(&mut p.domain, p.dt).unwrap();
        assert!((p.domain.time() - row[0]).abs() < 1e-9);
        worst = worst.max((p.domain.node_disp(roof, 0).unwrap() - row[1]).abs());
    }
    assert!(
        worst < 0.01 * peak_ref,
        "roof displacement differs by {worst} m (peak {peak_ref} m)"
    );
    eprintln!(
        "roof displacement: max difference {:.3e} of peak {:.4} m",
        worst / peak_ref,
        peak_ref
    );
}
