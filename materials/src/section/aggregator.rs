//! Section aggregator: uncoupled uniaxial responses added to a section (OpenSees
//! `section Aggregator`).

use crate::uniaxial::Elastic;
use crate::validate::{invalid, positive};
use faer::MatMut;
use seisfe_kernel::{
    check_finite, MaterialError, Response, Section, SectionCode, UniaxialMaterial,
};

const NAME: &str = "SectionAggregator";

/// The equivalent linear shear spring of a wall section, Eq. 5.1:
/// `V = gamma G_eff kappa_s A_cv`, as an [`Elastic`] material of modulus `G_eff kappa_s A_cv`
/// (the dissertation uses `G_eff = 0.1 G_c = 0.04 E_c` and `kappa_s = 5/6`). Aggregate it with
/// [`SectionCode::Vy`] onto a fiber section.
pub fn wall_shear_spring(g_eff: f64, kappa_s: f64, a_cv: f64) -> Result<Elastic, MaterialError> {
    const N: &str = "wall shear spring (Eq. 5.1)";
    Elastic::new(
        positive(N, "G_eff", g_eff)?
            * positive(N, "kappa_s", kappa_s)?
            * positive(N, "A_cv", a_cv)?,
    )
}

/// A section (optional) plus uniaxial materials acting on further, uncoupled resultants,
/// OpenSees `section Aggregator tag matTag1 code1 ... <-section secTag>`. The codes are the
/// base section's followed by the added ones; the tangent is block diagonal.
#[derive(Clone, Debug)]
pub struct SectionAggregator {
    base: Option<Box<dyn Section>>,
    materials: Vec<Box<dyn UniaxialMaterial>>,
    codes: Vec<SectionCode>,
    nb: usize,
    def: Vec<f64>,
    committed_def: Vec<f64>,
    res: Vec<f64>,
}

impl SectionAggregator {
    /// Aggregates `materials` (each with the resultant it carries) onto `base`. Errors if a
    /// code repeats (in the base or among the materials) or if there is nothing at all.
    pub fn new(
        base: Option<Box<dyn Section>>,
        materials: Vec<(Box<dyn UniaxialMaterial>, SectionCode)>,
    ) -> Result<Self, MaterialError> {
        let mut codes: Vec<SectionCode> = base
            .as_ref()
            .map(|b| b.codes().to_vec())
            .unwrap_or_default();
        let nb = codes.len();
        let mut mats = Vec::with_capacity(materials.len());
        for (i, (m, code)) in materials.into_iter().enumerate() {
            if codes.contains(&code) {
                return Err(invalid(
                    NAME,
                    "code",
                    i as f64,
                    &format!("resultant {code:?} is already carried"),
                ));
            }
            codes.push(code);
            mats.push(m);
        }
        if codes.is_empty() {
            return Err(invalid(
                NAME,
                "materials",
                0.0,
                "neither a section nor materials given",
            ));
        }
        let n = codes.len();
        let mut s = Self {
            base,
            materials: mats,
            codes,
            nb,
            def: vec![0.0; n],
            committed_def: vec![0.0; n],
            res: vec![0.0; n],
        };
        s.revert_to_start();
        Ok(s)
    }

    fn refresh(&mut self) {
        if let Some(b) = &self.base {
            self.res[..self.nb].copy_from_slice(b.resultant());
        }
        for (r, m) in self.res[self.nb..].iter_mut().zip(&self.materials) {
            *r = m.stress();
        }
    }

    fn write(&self, mut k: MatMut<'_, f64>, initial: bool) {
        let n = self.codes.len();
        for i in 0..n {
            for j in 0..n {
                k[(i, j)] = 0.0;
            }
        }
        if let Some(b) = &self.base {
            let sub = k.as_mut().submatrix_mut(0, 0, self.nb, self.nb);
            if initial {
                b.initial_tangent(sub);
            } else {
                b.tangent(sub);
            }
        }
        for (i, m) in self.materials.iter().enumerate() {
            let d = self.nb + i;
            k[(d, d)] = if initial {
                m.initial_tangent()
            } else {
                m.tangent()
            };
        }
    }
}

impl Section for SectionAggregator {
    fn state_cost(&self) -> usize {
        self.base.as_ref().map_or(0, |b| b.state_cost()) + self.materials.len()
    }
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        if let Some(b) = &self.base {
            b.save_state(w)?;
        }
        for m in &self.materials {
            m.save_state(w)?;
        }
        w.put(&(&self.def, &self.committed_def, &self.res))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        if let Some(b) = &mut self.base {
            b.restore_state(r)?;
        }
        for m in &mut self.materials {
            m.restore_state(r)?;
        }
        (self.def, self.committed_def, self.res) = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn codes(&self) -> &[SectionCode] {
        &self.codes
    }
    fn set_trial(&mut self, deformation: &[f64]) -> Result<(), MaterialError> {
        check_finite(NAME, deformation)?;
        if deformation.len() != self.codes.len() {
            return Err(MaterialError::Other {
                material: NAME,
                message: format!(
                    "expected {} deformations, got {}",
                    self.codes.len(),
                    deformation.len()
                ),
            });
        }
        self.def.copy_from_slice(deformation);
        if let Some(b) = &mut self.base {
            b.set_trial(&deformation[..self.nb])?;
        }
        for (m, &d) in self.materials.iter_mut().zip(&deformation[self.nb..]) {
            m.set_trial(d, 0.0)?;
        }
        self.refresh();
        Ok(())
    }
    fn deformation(&self) -> &[f64] {
        &self.def
    }
    fn resultant(&self) -> &[f64] {
        &self.res
    }
    fn tangent(&self, k: MatMut<'_, f64>) {
        self.write(k, false);
    }
    fn initial_tangent(&self, k: MatMut<'_, f64>) {
        self.write(k, true);
    }
    fn commit(&mut self) {
        if let Some(b) = &mut self.base {
            b.commit();
        }
        self.materials.iter_mut().for_each(|m| m.commit());
        self.committed_def.copy_from_slice(&self.def);
    }
    fn revert(&mut self) {
        if let Some(b) = &mut self.base {
            b.revert();
        }
        self.materials.iter_mut().for_each(|m| m.revert());
        self.def.copy_from_slice(&self.committed_def);
        self.refresh();
    }
    fn revert_to_start(&mut self) {
        if let Some(b) = &mut self.base {
            b.revert_to_start();
        }
        self.materials.iter_mut().for_each(|m| m.revert_to_start());
        self.def.iter_mut().for_each(|d| *d = 0.0);
        self.committed_def.iter_mut().for_each(|d| *d = 0.0);
        self.refresh();
    }
    fn response(&self, query: &Response) -> Option<Vec<f64>> {
        self.base.as_ref().and_then(|b| b.response(query))
    }
}
