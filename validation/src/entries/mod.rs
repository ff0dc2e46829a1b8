//! The entries, one file per figure or table.

mod eq4_10;
mod fig2_10;
mod fig2_2;
mod fig2_4;
mod fig2_9;
mod fig3_10;
mod fig3_11;
mod fig4_13;
mod fig4_15;
mod fig4_16;
mod fig4_19;
mod fig4_19_runs;
mod fig4_29;
mod fig4_30;
mod fig4_33;
mod fig4_36;
mod fig4_43;
mod fig5_11;
mod fig5_14;
mod fig5_2;
mod fig5_4;
mod fig5_6;
mod fig5_8;
mod fig5_wall;
mod table2_3;
mod table2_4;
mod table3_1;
mod table3_2;

use crate::registry::Entry;

/// Every entry, in dissertation order.
pub fn all() -> Vec<Entry> {
    vec![
        fig2_2::entry(),
        fig2_4::entry_a(),
        fig2_4::entry_b(),
        fig2_4::entry_c(),
        fig2_4::entry_d(),
        table2_3::entry(),
        fig2_9::entry(),
        table2_4::entry(),
        fig2_10::entry_10(),
        fig2_10::entry_11(),
        fig2_10::entry_12(),
        fig2_10::entry_13(),
        table3_1::entry(),
        table3_2::entry(),
        fig3_10::entry(),
        fig3_11::entry(),
        eq4_10::entry(),
        fig4_13::entry(),
        fig4_15::entry(),
        fig4_16::entry(),
        fig4_19::entry("fig4.19"),
        fig4_19::entry("fig4.20"),
        fig4_19::entry("fig4.21"),
        fig4_19::entry("fig4.22"),
        fig4_19::entry("fig4.24"),
        fig4_19::entry("fig4.25"),
        fig4_29::entry(),
        fig4_30::entry("fig4.30"),
        fig4_30::entry("fig4.31"),
        fig4_33::entry(),
        fig4_36::entry(),
        fig4_43::entry(),
        fig4_43::entry_cdf(),
        fig5_2::entry(),
        fig5_4::entry(),
        fig5_6::entry("fig5.6"),
        fig5_6::entry("fig5.7"),
        fig5_8::entry("fig5.8"),
        fig5_8::entry("fig5.9"),
        fig5_8::entry("fig5.10"),
        fig5_11::entry("fig5.11"),
        fig5_11::entry("fig5.12"),
        fig5_14::entry("fig5.14"),
        fig5_14::entry("fig5.15"),
    ]
}
