//! Elastic sections (OpenSees `section Elastic`).

use crate::validate::positive;
use faer::MatMut;
use seisfe_kernel::{check_finite, MaterialError, Section, SectionCode};

/// A linear section with a diagonal stiffness: resultant_i = k_i * deformation_i.
#[derive(Clone, Debug, PartialEq)]
struct Diagonal {
    name: &'static str,
    codes: Vec<SectionCode>,
    k: Vec<f64>,
    def: Vec<f64>,
    committed: Vec<f64>,
    res: Vec<f64>,
}

impl Diagonal {
    fn new(name: &'static str, codes: Vec<SectionCode>, k: Vec<f64>) -> Self {
        let n = k.len();
        Self {
            name,
            codes,
            k,
            def: vec![0.0; n],
            committed: vec![0.0; n],
            res: vec![0.0; n],
        }
    }

    fn set_trial(&mut self, d: &[f64]) -> Result<(), MaterialError> {
        check_finite(self.name, d)?;
        if d.len() != self.k.len() {
            return Err(MaterialError::Other {
                material: self.name,
                message: format!("expected {} deformations, got {}", self.k.len(), d.len()),
            });
        }
        self.def.copy_from_slice(d);
        self.update();
        Ok(())
    }

    fn update(&mut self) {
        for ((r, k), d) in self.res.iter_mut().zip(&self.k).zip(&self.def) {
            *r = k * d;
        }
    }

    fn tangent(&self, mut k: MatMut<'_, f64>) {
        let n = self.k.len();
        for i in 0..n {
            for j in 0..n {
                k[(i, j)] = if i == j { self.k[i] } else { 0.0 };
            }
        }
    }

    fn revert(&mut self) {
        self.def.copy_from_slice(&self.committed);
        self.update();
    }
}

/// Implements [`Section`] for a wrapper around [`Diagonal`].
macro_rules! diagonal_section {
    ($t:ident) => {
        impl Section for $t {
            fn save_state(
                &self,
                w: &mut seisfe_kernel::snapshot::StateWriter,
            ) -> Result<(), seisfe_kernel::snapshot::StateError> {
                w.put(&(&self.0.def, &self.0.committed, &self.0.res))
            }
            fn restore_state(
                &mut self,
                r: &mut seisfe_kernel::snapshot::StateReader<'_>,
            ) -> Result<(), seisfe_kernel::snapshot::StateError> {
                (self.0.def, self.0.committed, self.0.res) = r.get()?;
                Ok(())
            }
            fn type_name(&self) -> &'static str {
                self.0.name
            }
            fn codes(&self) -> &[SectionCode] {
                &self.0.codes
            }
            fn set_trial(&mut self, deformation: &[f64]) -> Result<(), MaterialError> {
                self.0.set_trial(deformation)
            }
            fn deformation(&self) -> &[f64] {
                &self.0.def
            }
            fn resultant(&self) -> &[f64] {
                &self.0.res
            }
            fn tangent(&self, k: MatMut<'_, f64>) {
                self.0.tangent(k)
            }
            fn initial_tangent(&self, k: MatMut<'_, f64>) {
                self.0.tangent(k)
            }
            fn commit(&mut self) {
                let d = &self.0.def;
                self.0.committed.copy_from_slice(d);
            }
            fn revert(&mut self) {
                self.0.revert()
            }
            fn revert_to_start(&mut self) {
                self.0.committed.iter_mut().for_each(|c| *c = 0.0);
                self.0.revert()
            }
        }
    };
}

/// Elastic planar section, OpenSees `section Elastic tag E A Iz <G alphaY>`: resultants
/// (P, Mz) = (EA eps, EI kappa), and with shear also Vy = alphaY G A gamma.
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticSection2d(Diagonal);

impl ElasticSection2d {
    /// Axial-flexural section (P, Mz); `e, a, iz > 0`.
    pub fn new(e: f64, a: f64, iz: f64) -> Result<Self, MaterialError> {
        const N: &str = "ElasticSection2d";
        let (e, a, iz) = (
            positive(N, "E", e)?,
            positive(N, "A", a)?,
            positive(N, "Iz", iz)?,
        );
        Ok(Self(Diagonal::new(
            N,
            vec![SectionCode::P, SectionCode::Mz],
            vec![e * a, e * iz],
        )))
    }

    /// Section (P, Mz, Vy) with shear modulus `g` and shear shape factor `alpha_y`.
    pub fn with_shear(
        e: f64,
        a: f64,
        iz: f64,
        g: f64,
        alpha_y: f64,
    ) -> Result<Self, MaterialError> {
        const N: &str = "ElasticSection2d";
        let mut s = Self::new(e, a, iz)?;
        let kv = positive(N, "G", g)? * a * positive(N, "alphaY", alpha_y)?;
        s.0 = Diagonal::new(
            N,
            vec![SectionCode::P, SectionCode::Mz, SectionCode::Vy],
            vec![s.0.k[0], s.0.k[1], kv],
        );
        Ok(s)
    }
}

diagonal_section!(ElasticSection2d);

/// Elastic 3D section, OpenSees `section Elastic tag E A Iz Iy G J`: resultants
/// (P, Mz, My, T) = (EA eps, E Iz kappa_z, E Iy kappa_y, GJ theta).
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticSection3d(Diagonal);

impl ElasticSection3d {
    /// All parameters `> 0`.
    pub fn new(e: f64, a: f64, iz: f64, iy: f64, g: f64, j: f64) -> Result<Self, MaterialError> {
        const N: &str = "ElasticSection3d";
        let e = positive(N, "E", e)?;
        let k = vec![
            e * positive(N, "A", a)?,
            e * positive(N, "Iz", iz)?,
            e * positive(N, "Iy", iy)?,
            positive(N, "G", g)? * positive(N, "J", j)?,
        ];
        let codes = vec![
            SectionCode::P,
            SectionCode::Mz,
            SectionCode::My,
            SectionCode::T,
        ];
        Ok(Self(Diagonal::new(N, codes, k)))
    }
}

diagonal_section!(ElasticSection3d);
