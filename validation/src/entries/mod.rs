//! The entries, one file per figure or table.

mod common;
mod eq4_10;
mod fig2_10;
mod fig2_2;
mod fig2_4;
mod fig2_9;
mod fig3_10;
mod fig3_11;
mod fig3_5;
mod fig3_8;
mod fig4_10;
mod fig4_13;
mod fig4_15;
mod fig4_16;
mod fig4_19;
mod fig4_19_runs;
mod fig4_28;
mod fig4_29;
mod fig4_30;
mod fig4_33;
mod fig4_36;
mod fig4_43;
mod fig5_11;
mod fig5_14;
mod fig5_2;
mod fig5_20;
mod fig5_4;
mod fig5_6;
mod fig5_8;
mod table2_3;
mod table2_4;
mod table3_1;
mod table3_2;
mod table5_6;

use crate::registry::Entry;

/// Every entry, in dissertation order.
pub fn all() -> Vec<Entry> {
    [
        fig2_2::entries(),
        fig2_4::entries(),
        table2_3::entries(),
        fig2_9::entries(),
        table2_4::entries(),
        fig2_10::entries(),
        table3_1::entries(),
        table3_2::entries(),
        fig3_5::entries(),
        fig3_8::entries(),
        fig3_10::entries(),
        fig3_11::entries(),
        eq4_10::entries(),
        fig4_10::entries(),
        fig4_13::entries(),
        fig4_15::entries(),
        fig4_16::entries(),
        fig4_19::entries(),
        fig4_28::entries(),
        fig4_29::entries(),
        fig4_30::entries(),
        fig4_33::entries(),
        fig4_36::entries(),
        fig4_43::entries(),
        fig5_2::entries(),
        fig5_4::entries(),
        fig5_6::entries(),
        fig5_8::entries(),
        fig5_11::entries(),
        fig5_14::entries(),
        fig5_20::entries(),
        table5_6::entries(),
    ]
    .into_iter()
    .flatten()
    .collect()
}
