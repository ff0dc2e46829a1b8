//! The deformable rocking column-foundation of Section 4.2.2 (Eq. 4.11-4.27).

mod column;
mod impact;
pub mod physics;
mod solve;

pub use column::FlexibleColumn;
pub use impact::{impact, impact_by, ImpactLaw, ImpactMechanism, ImpactOutcome};
pub use solve::{
    rock_flexible, rock_flexible_by, rock_flexible_from, FlexibleImpact, FlexibleResponse,
};

#[cfg(test)]
mod impact_tests;
