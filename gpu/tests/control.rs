//! Progress counts every system of a finished run; a cancelled run returns a typed error.

mod common;

use common::cases::pulse_ensemble;
use seisfe_gpu::{Control, Cpu, EnsembleBackend, EnsembleError};

#[test]
fn progress_reaches_the_number_of_systems() {
    let e = pulse_ensemble(100, 5);
    let control = Control::new();
    let r = Cpu::new().with_control(control.clone()).run(&e).unwrap();
    assert_eq!(r.len(), 100);
    assert_eq!(control.progress(), (100, 100));
    assert!(!control.is_cancelled());
}

#[test]
fn a_cancelled_run_is_an_error_not_a_partial_result() {
    let e = pulse_ensemble(100, 5);
    let control = Control::new();
    control.cancel();
    let r = Cpu::with_threads(1).with_control(control).run(&e);
    assert!(matches!(r, Err(EnsembleError::Cancelled)), "{r:?}");
}
