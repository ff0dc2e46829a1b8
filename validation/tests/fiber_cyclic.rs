//! The RC wall of OpenSees's `fiber_cyclic` reference (reference README section 4) through
//! `seisfe::models::fiber_wall`: base shear at every step within 2 % of OpenSees's peak base shear and
//! the half-cycle envelope within 1 %, for the force-based (3 elements) and displacement-based
//! (6 elements) models; and parallel element state determination equal to sequential.
//!
//! The default suite runs the protocol up to the end of the 1 % drift cycles (the `fig5.2`
//! entry runs all 6048 steps).

use seisfe::models::fiber_wall::{self, Variant};
use seisfe_validation::reference;

/// Steps up to the end of the 1 % drift cycles (0.25, 0.5, 1 % x 2 cycles).
fn prefix() -> usize {
    fiber_wall::steps_of_amplitudes(3)
}

fn check(variant: Variant) {
    let (Ok(sec), Ok(reference)) = (
        reference::fiber_cyclic_section(),
        reference::fiber_cyclic_reference(variant),
    ) else {
        println!("fiber_cyclic reference missing: skipped");
        return;
    };
    let run = fiber_wall::run(variant, &sec, prefix()).unwrap();
    assert_eq!(run.rows.len(), prefix());
    let cmp = fiber_wall::compare(&run.rows, &reference);
    assert!(cmp.max_du < 1e-9, "protocols differ by {} in", cmp.max_du);
    assert!(
        cmp.worst < 0.02,
        "{}: base shear differs by {:.3e} of OpenSees's peak",
        variant.name(),
        cmp.worst
    );
    let ours = fiber_wall::half_cycle_peaks(&run.rows);
    let theirs = fiber_wall::half_cycle_peaks(&reference[..prefix()]);
    assert_eq!(ours.len(), theirs.len());
    assert!(!ours.is_empty());
    for (k, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert!(
            (a - b).abs() < 0.01 * b.abs(),
            "{}: half cycle {k}: peak {a} vs OpenSees {b}",
            variant.name()
        );
    }
}

#[test]
fn force_based_wall_to_one_percent_drift() {
    check(Variant::Force);
}

#[test]
fn disp_based_wall_to_one_percent_drift() {
    check(Variant::Disp);
}

/// Elements are independent and the assembly order is fixed: updating them in parallel
/// (rayon) gives the sequential numbers bit for bit.
#[test]
fn parallel_state_determination_equals_sequential() {
    let Ok(sec) = reference::fiber_cyclic_section() else {
        println!("fiber_cyclic reference missing: skipped");
        return;
    };
    for variant in [Variant::Force, Variant::Disp] {
        let (mut d1, top) = fiber_wall::build(variant, &sec).unwrap();
        let mut d2 = d1.clone();
        let parallel = fiber_wall::run_cyclic(&mut d1, top, 150, true, Some(0)).unwrap();
        let sequential = fiber_wall::run_cyclic(&mut d2, top, 150, true, Some(usize::MAX)).unwrap();
        assert_eq!(parallel.rows.len(), 150);
        assert_eq!(parallel.rows, sequential.rows, "{}", variant.name());
    }
}
