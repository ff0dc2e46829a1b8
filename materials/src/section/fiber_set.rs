//! The fiber loop shared by the 2D and 3D fiber sections.

use super::fiber::Fiber;
use crate::validate::invalid;
use seisfe_kernel::{MaterialError, UniaxialMaterial};

/// Fibers with their area centroid; the state loop, generic in the number `N` of
/// deformations the fiber strain depends on.
#[derive(Clone, Debug)]
pub(crate) struct FiberSet {
    pub(crate) fibers: Vec<Fiber>,
    /// Area centroid (OpenSees measures fiber coordinates from it).
    pub(crate) y_bar: f64,
    pub(crate) z_bar: f64,
}

/// Maps a fiber (with the centroid) to its strain-displacement row `a`: `eps = a . d`.
/// Generic (not a function pointer) so that the fiber loop inlines it.
pub(crate) trait Arm<const N: usize>: Fn(&Fiber, f64, f64) -> [f64; N] + Copy {}
impl<const N: usize, F: Fn(&Fiber, f64, f64) -> [f64; N] + Copy> Arm<N> for F {}

impl FiberSet {
    /// Checks that there is at least one fiber and computes the area centroid.
    pub(crate) fn new(section: &'static str, fibers: Vec<Fiber>) -> Result<Self, MaterialError> {
        if fibers.is_empty() {
            return Err(invalid(
                section,
                "fibers",
                0.0,
                "a fiber section needs at least one fiber",
            ));
        }
        let area: f64 = fibers.iter().map(|f| f.area).sum();
        let y_bar = fibers.iter().map(|f| f.y * f.area).sum::<f64>() / area;
        let z_bar = fibers.iter().map(|f| f.z * f.area).sum::<f64>() / area;
        Ok(Self {
            fibers,
            y_bar,
            z_bar,
        })
    }

    /// Sets every fiber's trial strain `a . d` and accumulates the resultants `sum(sig A a)`
    /// and the tangent `sum(E A a a^T)`, in one pass over the fibers. Allocates nothing.
    pub(crate) fn set_trial<const N: usize>(
        &mut self,
        arm: impl Arm<N>,
        d: &[f64; N],
        res: &mut [f64; N],
        k: &mut [[f64; N]; N],
    ) -> Result<(), MaterialError> {
        let (yb, zb) = (self.y_bar, self.z_bar);
        // local sums (kept in registers across the material calls)
        let (mut r, mut kk) = ([0.0; N], [[0.0; N]; N]);
        for f in &mut self.fibers {
            let a = arm(f, yb, zb);
            let eps = (0..N).map(|i| a[i] * d[i]).sum();
            f.material.set_trial(eps, 0.0)?;
            accumulate(
                &a,
                f.area,
                f.material.stress(),
                f.material.tangent(),
                &mut r,
                &mut kk,
            );
        }
        symmetrize(&mut kk);
        (*res, *k) = (r, kk);
        Ok(())
    }

    /// Resultants and tangent (or, with `initial`, the initial tangent) of the current states.
    pub(crate) fn sum<const N: usize>(
        &self,
        arm: impl Arm<N>,
        initial: bool,
        res: &mut [f64; N],
        k: &mut [[f64; N]; N],
    ) {
        *res = [0.0; N];
        *k = [[0.0; N]; N];
        for f in &self.fibers {
            let a = arm(f, self.y_bar, self.z_bar);
            let m = &f.material;
            let (s, e) = if initial {
                (0.0, m.initial_tangent())
            } else {
                (m.stress(), m.tangent())
            };
            accumulate(&a, f.area, s, e, res, k);
        }
        symmetrize(k);
    }

    /// Commits every fiber.
    pub(crate) fn commit(&mut self) {
        self.fibers.iter_mut().for_each(|f| f.material.commit());
    }

    /// Reverts every fiber to its committed state.
    pub(crate) fn revert(&mut self) {
        self.fibers.iter_mut().for_each(|f| f.material.revert());
    }

    /// Returns every fiber to its virgin state.
    pub(crate) fn revert_to_start(&mut self) {
        self.fibers
            .iter_mut()
            .for_each(|f| f.material.revert_to_start());
    }

    /// `[stress, strain]` of the fiber nearest to `(y, z)` (section input coordinates).
    pub(crate) fn nearest(&self, y: f64, z: f64) -> Option<Vec<f64>> {
        let d2 = |f: &Fiber| (f.y - y).powi(2) + (f.z - z).powi(2);
        self.fibers
            .iter()
            .min_by(|a, b| d2(a).total_cmp(&d2(b)))
            .map(|f| vec![f.material.stress(), f.material.strain()])
    }
}

/// Adds one fiber's `sig A a` to `res` and `E A a a^T` to the upper triangle of `k`.
#[inline(always)]
fn accumulate<const N: usize>(
    a: &[f64; N],
    area: f64,
    stress: f64,
    tangent: f64,
    res: &mut [f64; N],
    k: &mut [[f64; N]; N],
) {
    let (sa, ea) = (stress * area, tangent * area);
    for (i, (ri, ki)) in res.iter_mut().zip(k.iter_mut()).enumerate() {
        *ri += sa * a[i];
        let eai = ea * a[i];
        for (kij, aj) in ki.iter_mut().zip(a).skip(i) {
            *kij += eai * aj;
        }
    }
}

/// Copies the upper triangle of `k` into the lower one.
#[allow(clippy::needless_range_loop)] // k[i][j] = k[j][i] reads one row while writing another
fn symmetrize<const N: usize>(k: &mut [[f64; N]; N]) {
    for i in 1..N {
        for j in 0..i {
            k[i][j] = k[j][i];
        }
    }
}
