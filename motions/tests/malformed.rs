//! Malformed files give typed errors that name the file, the line and what was expected.

mod common;

use seisfe_motions::{read_columns, read_peer_at2, read_record, MotionError, Units};
use std::path::PathBuf;

const HEADER: &str = "PEER NGA STRONG MOTION DATABASE RECORD\n\
Test-01, 1/1/2000, Nowhere, 90\n\
ACCELERATION TIME SERIES IN UNITS OF G\n";

fn write(name: &str, body: &str) -> PathBuf {
    let path = common::scratch("malformed").join(name);
    std::fs::write(&path, body).unwrap();
    path
}

#[test]
fn nan_and_inf_are_errors_with_line() {
    let p = write(
        "nan.AT2",
        &format!("{HEADER}NPTS=  4, DT= .01 SEC\n .1E-02 .2E-02\n NaN .3E-02\n"),
    );
    match read_peer_at2(&p) {
        Err(MotionError::NonFinite { path, line, value }) => {
            assert_eq!((path, line, value.as_str()), (p.clone(), 6, "NaN"));
        }
        other => panic!("{other:?}"),
    }
    let p = write("inf.txt", "0.1\n0.2\ninf\n");
    match read_columns(&p, 0.01, Units::G) {
        Err(MotionError::NonFinite { line, .. }) => assert_eq!(line, 3),
        other => panic!("{other:?}"),
    }
}

#[test]
fn bad_token_names_line_and_expectation() {
    let p = write(
        "bad.AT2",
        &format!("{HEADER}NPTS=  3, DT= .01 SEC\r\n .1E-02 .2E-02\r\n 0.3x\r\n"),
    );
    let err = read_record(&p).unwrap_err();
    match &err {
        MotionError::Parse {
            path,
            line,
            expected,
            found,
        } => {
            assert_eq!((path, *line), (&p, 6));
            assert_eq!(expected, "a number");
            assert_eq!(found, "0.3x");
        }
        other => panic!("{other:?}"),
    }
    let msg = err.to_string();
    assert!(msg.contains("bad.AT2") && msg.contains("line 6"), "{msg}");
}

#[test]
fn npts_disagreeing_with_data_is_an_error() {
    let p = write(
        "count.AT2",
        &format!("{HEADER}NPTS=  5, DT= .01 SEC\n .1 .2 .3\n .4\n"),
    );
    match read_record(&p) {
        Err(MotionError::CountMismatch {
            line,
            header,
            found,
            ..
        }) => assert_eq!((line, header, found), (4, 5, 4)),
        other => panic!("{other:?}"),
    }
}

#[test]
fn malformed_size_line_and_units() {
    let p = write(
        "size.AT2",
        &format!("{HEADER}NPTS=  abc, DT= .01 SEC\n .1\n"),
    );
    match read_record(&p) {
        Err(MotionError::Parse { line, expected, .. }) => {
            assert_eq!(line, 4);
            assert!(expected.contains("NPTS"), "{expected}");
        }
        other => panic!("{other:?}"),
    }
    let p = write("dt0.AT2", &format!("{HEADER}NPTS=  1, DT= 0.0 SEC\n .1\n"));
    assert!(matches!(
        read_record(&p),
        Err(MotionError::Parse { line: 4, .. })
    ));
    let p = write(
        "units.AT2",
        "PEER NGA STRONG MOTION DATABASE RECORD\nA, 1/1/2000, B, 90\n\
         ACCELERATION TIME SERIES IN UNITS OF FURLONGS\nNPTS= 1, DT= .01 SEC\n .1\n",
    );
    match read_record(&p) {
        Err(MotionError::Parse { line, expected, .. }) => {
            assert_eq!(line, 3);
            assert!(expected.contains("units"), "{expected}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn gal_units_and_fortran_d_exponents() {
    let p = write(
        "gal.AT2",
        "PEER STRONG MOTION DATABASE RECORD\nX 1/1/00, S, N\n\
         ACCELERATION TIME HISTORY IN UNITS OF CM/SEC/SEC\nNPTS= 2, DT= .01 SEC\n 1.5D+01 -2.0d0\n",
    );
    let gm = read_record(&p).unwrap();
    assert_eq!(gm.units(), Units::CentimetersPerSecondSquared);
    assert_eq!(gm.accelerations(), &[15.0, -2.0]);
    assert!((gm.to_si().accelerations()[0] - 0.15).abs() < 1e-15);
}

#[test]
fn fixed_width_numbers_may_touch() {
    let p = write(
        "touch.AT2",
        "Peknold-style record\nPoints are in the format of 3F10.5\nThe units are (g)\n\
         NPTS=  5, DT= .02000 SEC\n -12.34567-12.34567   0.00100\n   1.00000-99.99999",
    );
    let gm = read_record(&p).unwrap();
    assert_eq!(
        gm.accelerations(),
        &[-12.34567, -12.34567, 0.001, 1.0, -99.99999]
    );
    // the same data free-format would be misread: one token "-12.34567-12.34567"
    let p2 = write(
        "touch_free.AT2",
        &format!("{HEADER}NPTS=  5, DT= .02000 SEC\n -12.34567-12.34567   0.00100\n"),
    );
    assert!(matches!(
        read_record(&p2),
        Err(MotionError::Parse { line: 5, .. })
    ));
}

#[test]
fn io_errors_name_the_file() {
    let p = common::scratch("malformed").join("does-not-exist.AT2");
    match read_record(&p) {
        Err(MotionError::Io { path, .. }) => assert_eq!(path, p),
        other => panic!("{other:?}"),
    }
    let p = write("text.txt", "hello world\n1 2 3\n");
    assert!(matches!(
        read_record(&p),
        Err(MotionError::Parse { line: 1, .. })
    ));
    assert!(matches!(
        read_columns(&p, 0.0, Units::G),
        Err(MotionError::InvalidParameter { .. })
    ));
}

#[test]
fn missing_data_wraps_into_motion_error() {
    let err = seisfe_motions::data::data_path("ground_motions/NOPE.AT2").unwrap_err();
    let e: MotionError = err.into();
    assert!(e.to_string().contains("NOPE.AT2"));
}

/// Found by the `motions_read` fuzz target: a size line claiming 10^14 points made the reader
/// reserve 800 TB up front and abort; the reservation is now bounded by the file's size,
/// and the mismatch is the usual typed error.
#[test]
fn a_huge_npts_is_a_count_mismatch_not_an_abort() {
    let p = write(
        "huge.AT2",
        &format!("{HEADER}NPTS= 99999999999999, DT= .01 SEC\n .1 .2\n"),
    );
    match read_peer_at2(&p) {
        Err(MotionError::CountMismatch { header, found, .. }) => {
            assert_eq!((header, found), (99_999_999_999_999, 2));
        }
        other => panic!("{other:?}"),
    }
}

/// Found by the `motions_read` fuzz target: `1e308` in g is finite but overflows to inf in
/// m/s^2 (x 9.81); such a sample is refused with the file and line.
#[test]
fn a_sample_that_overflows_in_si_units_names_the_line() {
    let p = write(
        "overflow.AT2",
        &format!("{HEADER}NPTS=  2, DT= .01 SEC\n 1e308 .2\n"),
    );
    match read_record(&p) {
        Err(MotionError::Parse { path, line, .. }) => assert_eq!((path, line), (p.clone(), 5)),
        other => panic!("{other:?}"),
    }
    let p = write("overflow.txt", "0.1\n1e308\n");
    match read_columns(&p, 0.01, Units::G) {
        Err(MotionError::Parse { line, .. }) => assert_eq!(line, 2),
        other => panic!("{other:?}"),
    }
    assert!(read_columns(&p, 0.01, Units::MetersPerSecondSquared).is_ok());
    assert!(seisfe_motions::GroundMotion::new(0.01, vec![1e308], Units::G).is_err());
}
