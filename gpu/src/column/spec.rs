//! One deformable column-foundation of an ensemble: its parameters, initial state and
//! ground motion.

use seisfe_rocking::flexible::{FlexibleColumn, ImpactMechanism};

/// A deformable rocking column-foundation (Section 4.2.2, Figure 4.3) as one system of a
/// [`crate::ColumnEnsemble`]: the rocking crate's [`FlexibleColumn`] (deck mass `m`,
/// foundation mass `m_b` and inertia `I_bc`, height `H`, half-width `b`, fixed-base
/// frequency `w_n`, damping ratio `ξ`, gravity `g`), its initial state `[θ, θ', u, u']`,
/// the index of its ground motion in the [`crate::MotionSet`], a factor on that motion and
/// the impact mechanism (default [`ImpactMechanism::FullContact`], Eq. 4.21-4.25;
/// [`ImpactMechanism::CheckUplift`] adds immediate rocking on the new pivot, Eq. 4.26-4.27).
///
/// A system whose initial `θ` and `θ'` are zero starts in full contact (and uplifts at
/// once if Eq. 4.19 already holds); otherwise it starts rocking on the side of `θ`
/// (else of `θ'`). Values are checked when the ensemble is built.
///
/// ```
/// use seisfe_gpu::ColumnSpec;
/// use seisfe_rocking::flexible::{FlexibleColumn, ImpactMechanism};
/// let col = FlexibleColumn::new(10.0, 2.0, 0.8, 4.0, 1.0, 12.0, 0.02)?;
/// let s = ColumnSpec::new(col, 0).with_initial([0.0, 0.0, 0.01, 0.0]).with_scale(2.0);
/// assert_eq!(s.initial[2], 0.01);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColumnSpec {
    /// The column-foundation.
    pub column: FlexibleColumn,
    /// Initial state `[θ (rad), θ' (rad/s), u (m), u' (m/s)]`.
    pub initial: [f64; 4],
    /// Index of the ground motion in the motion set.
    pub motion: usize,
    /// Factor on the ground motion (finite), so that scaled copies share its samples.
    pub scale: f64,
    /// What follows an impact.
    pub mechanism: ImpactMechanism,
}

impl ColumnSpec {
    /// The column at rest in full contact under motion `motion`, unscaled.
    pub fn new(column: FlexibleColumn, motion: usize) -> Self {
        Self {
            column,
            initial: [0.0; 4],
            motion,
            scale: 1.0,
            mechanism: ImpactMechanism::FullContact,
        }
    }

    /// The same system with impact mechanism `mechanism`.
    pub fn with_mechanism(mut self, mechanism: ImpactMechanism) -> Self {
        self.mechanism = mechanism;
        self
    }

    /// The same system released from `[θ, θ', u, u']`.
    pub fn with_initial(mut self, initial: [f64; 4]) -> Self {
        self.initial = initial;
        self
    }

    /// The same system under its motion times `scale`.
    pub fn with_scale(mut self, scale: f64) -> Self {
        self.scale = scale;
        self
    }
}
