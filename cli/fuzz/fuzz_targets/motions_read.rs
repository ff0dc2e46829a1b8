//! Fuzzes the ground-motion readers of the motions crate: the first byte selects the reader
//! (PEER AT2, the detecting `read_record`, header-less columns, `read_record_with`), the
//! rest is the file. Every file is either read into a record of finite samples with a
//! positive time step, or rejected with a typed error naming the file; never a panic, an
//! abort or an allocation the file's size does not justify.
#![no_main]

use libfuzzer_sys::fuzz_target;
use seisfe_motions::{
    read_columns, read_peer_at2, read_record, read_record_with, ColumnSpec, Units,
};
use std::path::PathBuf;
use std::sync::OnceLock;

fn path() -> &'static PathBuf {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    PATH.get_or_init(|| {
        std::env::temp_dir().join(format!("seisfe-fuzz-motion-{}.AT2", std::process::id()))
    })
}

fuzz_target!(|data: &[u8]| {
    let Some((&selector, file)) = data.split_first() else {
        return;
    };
    let p = path();
    std::fs::write(p, file).expect("scratch file");
    let dt = [0.01, 0.005, 1e-300, 0.02][(selector >> 2) as usize % 4];
    let read = match selector % 4 {
        0 => read_peer_at2(p),
        1 => read_record(p),
        2 => read_columns(p, dt, Units::G),
        _ => read_record_with(
            p,
            ColumnSpec {
                dt,
                units: Units::CentimetersPerSecondSquared,
            },
        ),
    };
    match read {
        Ok(gm) => {
            assert!(gm.npts() >= 1);
            assert!(gm.dt().is_finite() && gm.dt() > 0.0, "dt {}", gm.dt());
            assert!(gm.accelerations().iter().all(|a| a.is_finite()));
            assert!(
                gm.accelerations_si().iter().all(|a| a.is_finite()),
                "SI overflow"
            );
            assert!(gm.pga().is_finite());
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(!msg.is_empty());
        }
    }
});
