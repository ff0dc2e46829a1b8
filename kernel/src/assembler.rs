//! Element state determination (in parallel) and assembly through a precomputed scatter map
//! from each element's local matrix entries to the value slots of the global sparse matrix.

use crate::dof_map::DofMap;
use crate::domain::Domain;
use crate::element::{Element, ElementTrial};
use crate::error::{AnalysisError, ModelError};
use crate::linear::SparsityPattern;
use crate::modal_damping::ModalDamping;
use crate::numbering::Numberer;
use crate::pattern::LoadPattern;
use crate::rayleigh::Rayleigh;
use faer::Mat;
use rayon::prelude::*;

/// Coefficients of the effective matrix `K* = stiffness K + damping C + mass M`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TangentCoefficients {
    /// Coefficient of the stiffness.
    pub stiffness: f64,
    /// Coefficient of the damping (element damping plus Rayleigh).
    pub damping: f64,
    /// Coefficient of the mass.
    pub mass: f64,
    /// Use the initial stiffness instead of the current tangent.
    pub initial_stiffness: bool,
}

impl TangentCoefficients {
    /// `K` alone (static analysis).
    pub const STATIC: Self = Self {
        stiffness: 1.0,
        damping: 0.0,
        mass: 0.0,
        initial_stiffness: false,
    };
}

/// Per-element work space, allocated once per analysis.
#[derive(Clone, Debug)]
struct ElementWork {
    dofs: Vec<usize>,
    ndf: usize,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    uc: Vec<f64>,
    force: Vec<f64>,
    iota_force: Vec<f64>,
    scratch: Mat<f64>,
    local: Mat<f64>,
    mass: Option<Mat<f64>>,
    k_init: Option<Mat<f64>>,
    k_comm: Option<Mat<f64>>,
    /// Whether the domain's Rayleigh damping acts on the element ([`Element::rayleigh_damping`]).
    rayleigh: bool,
    /// The element's tangent is always `k_init` ([`Element::constant_tangent`]).
    constant: bool,
    /// (local row, local column, global slot, coefficient)
    scatter: Vec<(u16, u16, u32, f64)>,
}

/// What the elements are evaluated for.
#[derive(Clone, Copy, Debug)]
pub struct EvalContext {
    /// Time at which loads and prescribed motions are evaluated.
    pub time: f64,
    /// Time step (0 in static analysis).
    pub dt: f64,
    /// Include inertia and damping forces.
    pub dynamic: bool,
}

/// A mode of the modal damping in equation space: `(2 zeta omega, project(M phi))`.
type EquationMode = (f64, Vec<f64>);

/// The analysis-side image of a domain: DOF map, sparsity pattern, scatter maps, buffers.
#[derive(Clone, Debug)]
pub struct Assembler {
    /// DOF to equation map.
    pub dofs: DofMap,
    /// Pattern of every global matrix (K, C, M, K*).
    pub pattern: SparsityPattern,
    work: Vec<ElementWork>,
    nodal_mass: Vec<f64>,
    mass_scatter: Vec<(usize, usize, f64)>,
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
    u_committed: Vec<f64>,
    node_force: Vec<f64>,
    /// Scratch: the static node forces of the reactions at a commit.
    static_force: Vec<f64>,
    /// Whether the last residual was a dynamic one (with the ground-motion loads).
    dynamic_residual: bool,
    /// The modal damping's modes in equation space, with the domain's modal-damping
    /// generation they were projected for (projected once, not at every assembly).
    modal_modes: Option<(u64, Vec<EquationMode>)>,
    /// Node-DOF work vectors of [`Assembler::mass_product`].
    product_in: Vec<f64>,
    product_out: Vec<f64>,
    /// Prescribed displacement, velocity, acceleration of each single-point constraint.
    prescribed: [Vec<f64>; 3],
    /// Sum of the elements' [`Element::state_cost`].
    state_cost: usize,
    /// Every element has a constant tangent ([`Element::constant_tangent`]).
    constant_tangent: bool,
    /// Every element has a symmetric tangent ([`Element::symmetric_tangent`]).
    symmetric_tangent: bool,
    parallel_threshold: usize,
    version: u64,
}

/// A local row or column index of the scatter map. An element's dense matrices of 65,536
/// DOFs or more (32 GiB each) cannot be formed in the first place.
fn local(i: usize) -> u16 {
    u16::try_from(i).expect("an element of fewer than 65,536 DOFs")
}

fn zero(m: &mut Mat<f64>) {
    m.fill(0.0);
}

/// Keeps the element's committed tangent for `rayleigh ... betaKcomm`.
fn keep_committed_tangent(w: &mut ElementWork, e: &dyn Element) {
    let n = w.dofs.len();
    let kc = w.k_comm.get_or_insert_with(|| Mat::zeros(n, n));
    zero(kc);
    e.tangent(kc.as_mut());
}

/// The Rayleigh coefficients that act on one element: the domain's, or none.
fn element_rayleigh(domain: Rayleigh, applies: bool) -> Rayleigh {
    if applies {
        domain
    } else {
        Rayleigh::default()
    }
}

impl Assembler {
    /// Numbers the DOFs, builds the pattern and the scatter maps. Element initial stiffness
    /// and mass are cached here.
    pub fn new(domain: &Domain, numberer: Numberer) -> Result<Self, ModelError> {
        let element_dofs: Vec<Vec<usize>> = domain
            .elements
            .iter()
            .map(|e| {
                let ndf = e.ndf();
                e.nodes()
                    .iter()
                    .flat_map(|&n| (0..ndf).map(move |d| domain.dof_offset(n) + d))
                    .collect()
            })
            .collect();
        let dofs = DofMap::build(domain, &element_dofs, numberer)?;
        let ndofs = dofs.ndofs();
        // pattern: element cliques, node mass cliques and the diagonal
        let mut entries: Vec<(usize, usize)> = (0..dofs.neq).map(|i| (i, i)).collect();
        let eqs_of = |list: &[usize]| {
            let mut eqs: Vec<usize> = list
                .iter()
                .flat_map(|&i| dofs.eq_terms(i).iter().map(|t| t.0))
                .collect();
            eqs.sort_unstable();
            eqs.dedup();
            eqs
        };
        for ed in &element_dofs {
            let eqs = eqs_of(ed);
            for &a in &eqs {
                for &b in &eqs {
                    entries.push((a, b));
                }
            }
        }
        let mut nodal_mass = vec![0.0; ndofs];
        for (n, node) in domain.nodes().iter().enumerate() {
            let off = domain.dof_offset(crate::NodeIdx(n));
            nodal_mass[off..off + node.ndf].copy_from_slice(&node.mass);
            let massive: Vec<usize> = (0..node.ndf)
                .filter(|&d| node.mass[d] != 0.0)
                .map(|d| off + d)
                .collect();
            let eqs = eqs_of(&massive);
            for &a in &eqs {
                for &b in &eqs {
                    entries.push((a, b));
                }
            }
        }
        let pattern = SparsityPattern::from_entries(dofs.neq, entries);
        let mut mass_scatter = Vec::new();
        for (i, &m) in nodal_mass.iter().enumerate() {
            if m == 0.0 {
                continue;
            }
            for &(ea, ca) in dofs.eq_terms(i) {
                for &(eb, cb) in dofs.eq_terms(i) {
                    let slot = pattern.slot(ea, eb).expect("mass entry in pattern");
                    mass_scatter.push((slot, i, ca * cb));
                }
            }
        }
        let work: Vec<ElementWork> = domain
            .elements
            .iter()
            .zip(&element_dofs)
            .map(|(e, ed)| Self::element_work(e.as_ref(), ed, &dofs, &pattern))
            .collect();
        let constant_tangent = work.iter().all(|w| w.constant);
        Ok(Self {
            pattern,
            work,
            nodal_mass,
            mass_scatter,
            u: vec![0.0; ndofs],
            v: vec![0.0; ndofs],
            a: vec![0.0; ndofs],
            u_committed: domain.displacements().to_vec(),
            node_force: vec![0.0; ndofs],
            static_force: vec![0.0; ndofs],
            dynamic_residual: false,
            modal_modes: None,
            product_in: vec![0.0; ndofs],
            product_out: vec![0.0; ndofs],
            prescribed: std::array::from_fn(|_| vec![0.0; domain.sps.len()]),
            state_cost: domain.elements.iter().map(|e| e.state_cost()).sum(),
            constant_tangent,
            symmetric_tangent: domain.elements.iter().all(|e| e.symmetric_tangent()),
            parallel_threshold: 64,
            version: domain.version(),
            dofs,
        })
    }

    fn element_work(
        e: &dyn Element,
        ed: &[usize],
        dofs: &DofMap,
        pattern: &SparsityPattern,
    ) -> ElementWork {
        let n = ed.len();
        let mut scatter = Vec::new();
        for (i, &di) in ed.iter().enumerate() {
            for (j, &dj) in ed.iter().enumerate() {
                for &(ea, ca) in dofs.eq_terms(di) {
                    for &(eb, cb) in dofs.eq_terms(dj) {
                        let slot = pattern.slot(ea, eb).expect("element entry in pattern");
                        scatter.push((local(i), local(j), slot as u32, ca * cb));
                    }
                }
            }
        }
        let mut k_init = Mat::zeros(n, n);
        e.initial_stiffness(k_init.as_mut());
        let mass = e.has_mass().then(|| {
            let mut m = Mat::zeros(n, n);
            e.mass(m.as_mut());
            m
        });
        ElementWork {
            dofs: ed.to_vec(),
            ndf: e.ndf(),
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
            uc: vec![0.0; n],
            force: vec![0.0; n],
            iota_force: vec![0.0; n],
            scratch: Mat::zeros(n, n),
            local: Mat::zeros(n, n),
            mass,
            k_init: Some(k_init),
            k_comm: None,
            rayleigh: e.rayleigh_damping(),
            constant: e.constant_tangent(),
            scatter,
        }
    }

    /// Whether every element's tangent, damping and mass are constant: the assembled
    /// matrices of one step size never change.
    pub fn constant_tangent(&self) -> bool {
        self.constant_tangent
    }

    /// Whether every element's tangent and damping are symmetric: so are the assembled
    /// matrices (constraints by transformation and penalty keep the symmetry).
    pub fn symmetric_tangent(&self) -> bool {
        self.symmetric_tangent
    }

    /// The domain version this assembler was built for.
    pub fn version(&self) -> u64 {
        self.version
    }

    /// Elements are updated in parallel when their total [`Element::state_cost`] reaches
    /// `threshold` (default 64: 64 elements of the default cost 1), and their
    /// matrices are formed in parallel when there are at least `threshold` elements.
    /// `usize::MAX` keeps everything on the calling thread.
    pub fn set_parallel_threshold(&mut self, threshold: usize) {
        self.parallel_threshold = threshold;
    }

    /// Node DOF trial displacements (after [`Assembler::set_trial`]).
    pub fn trial_displacements(&self) -> &[f64] {
        &self.u
    }

    /// Expands the unknowns (eq space) and the prescribed motions at `time` into node DOFs.
    pub fn set_trial(&mut self, domain: &Domain, u: &[f64], v: &[f64], a: &[f64], time: f64) {
        for (k, sp) in domain.sps.iter().enumerate() {
            let (pu, pv, pa) = sp.kind.motion(time);
            self.prescribed[0][k] = pu;
            self.prescribed[1][k] = pv;
            self.prescribed[2][k] = pa;
        }
        let [pu, pv, pa] = &self.prescribed;
        self.dofs.expand(u, pu, &mut self.u);
        self.dofs.expand(v, pv, &mut self.v);
        self.dofs.expand(a, pa, &mut self.a);
    }

    /// State determination of every element at the trial state, and each element's total
    /// local force (resisting + inertia + Rayleigh damping when dynamic).
    pub fn evaluate(&mut self, domain: &mut Domain, ctx: EvalContext) -> Result<(), AnalysisError> {
        let domain_rayleigh = if ctx.dynamic {
            domain.rayleigh.unwrap_or_default()
        } else {
            Default::default()
        };
        let (u, v, a, uc) = (&self.u, &self.v, &self.a, &self.u_committed);
        let dynamic = ctx.dynamic;
        let run = |(e, w): (&mut Box<dyn Element>, &mut ElementWork)| {
            for (k, &d) in w.dofs.iter().enumerate() {
                w.u[k] = u[d];
                w.v[k] = if dynamic { v[d] } else { 0.0 };
                w.a[k] = if dynamic { a[d] } else { 0.0 };
                w.uc[k] = uc[d];
            }
            let trial = ElementTrial {
                u: &w.u,
                v: &w.v,
                a: &w.a,
                u_committed: &w.uc,
                dt: ctx.dt,
                time: ctx.time,
            };
            e.update(&trial)?;
            let rayleigh = element_rayleigh(domain_rayleigh, w.rayleigh);
            let f = e.resisting_force();
            w.force.copy_from_slice(f);
            if w.force.iter().any(|x| !x.is_finite()) {
                return Err(crate::element::ElementError::NonFinite("resisting force"));
            }
            if dynamic {
                if let Some(m) = &w.mass {
                    add_mat_vec(m, &w.a, 1.0, &mut w.force);
                    add_mat_vec(m, &w.v, rayleigh.alpha_m, &mut w.force);
                }
                if rayleigh.beta_k != 0.0 {
                    // a constant tangent is the cached initial stiffness
                    let k = match &w.k_init {
                        Some(k) if w.constant => k,
                        _ => {
                            zero(&mut w.scratch);
                            e.tangent(w.scratch.as_mut());
                            &w.scratch
                        }
                    };
                    add_mat_vec(k, &w.v, rayleigh.beta_k, &mut w.force);
                }
                if rayleigh.beta_k_init != 0.0 {
                    if let Some(k) = &w.k_init {
                        add_mat_vec(k, &w.v, rayleigh.beta_k_init, &mut w.force);
                    }
                }
                if rayleigh.beta_k_comm != 0.0 {
                    if let Some(k) = w.k_comm.as_ref().or(w.k_init.as_ref()) {
                        add_mat_vec(k, &w.v, rayleigh.beta_k_comm, &mut w.force);
                    }
                }
            }
            Ok(())
        };
        let indexed = |(k, pair)| run(pair).map_err(|source| (k, source));
        let result = if self.state_cost >= self.parallel_threshold {
            domain
                .elements
                .par_iter_mut()
                .zip(self.work.par_iter_mut())
                .enumerate()
                .try_for_each(indexed)
        } else {
            domain
                .elements
                .iter_mut()
                .zip(self.work.iter_mut())
                .enumerate()
                .try_for_each(indexed)
        };
        result.map_err(|(k, source)| AnalysisError::Element {
            element: domain.element_tags()[k],
            time: ctx.time,
            source,
        })
    }

    /// Node DOF unbalance `f_ext - f_resisting - f_inertia - f_damping` of the last
    /// evaluation, into `self.node_force`; then projected onto the equations in `residual`.
    pub fn residual(&mut self, domain: &Domain, ctx: EvalContext, residual: &mut [f64]) {
        let nf = &mut self.node_force;
        nf.iter_mut().for_each(|x| *x = 0.0);
        add_applied_loads(domain, ctx.time, nf);
        self.dynamic_residual = ctx.dynamic;
        if ctx.dynamic {
            let alpha_m = domain.rayleigh.map_or(0.0, |r| r.alpha_m);
            for (i, &m) in self.nodal_mass.iter().enumerate() {
                if m != 0.0 {
                    nf[i] -= m * (self.a[i] + alpha_m * self.v[i]);
                }
            }
            if let Some(md) = &domain.modal_damping {
                md.subtract_force(&self.v, nf);
            }
            add_ground_loads(
                domain,
                ctx.time,
                (&self.nodal_mass, &self.dofs),
                &mut self.work,
                nf,
            );
        }
        for w in &self.work {
            for (k, &d) in w.dofs.iter().enumerate() {
                nf[d] -= w.force[k];
            }
        }
        residual.iter_mut().for_each(|x| *x = 0.0);
        self.dofs.project(nf, residual);
    }

    /// The reactions of the last evaluation into the domain, both as OpenSees computes
    /// them: `reaction` (`calculateNodalReactions(0)`: the elements' resisting forces minus
    /// the applied and ground-motion loads, no inertia of the relative motion, no damping)
    /// and `reaction_dynamic` (`calculateNodalReactions(1)`: minus the whole unbalance).
    fn store_reactions(&mut self, domain: &mut Domain, time: f64) {
        let nf = &mut self.static_force;
        nf.iter_mut().for_each(|x| *x = 0.0);
        add_applied_loads(domain, time, nf);
        if self.dynamic_residual {
            add_ground_loads(
                domain,
                time,
                (&self.nodal_mass, &self.dofs),
                &mut self.work,
                nf,
            );
        }
        for (e, w) in domain.elements.iter().zip(&self.work) {
            for (k, &d) in w.dofs.iter().enumerate() {
                nf[d] -= e.resisting_force()[k];
            }
        }
        for (r, &f) in domain.reaction.iter_mut().zip(nf.iter()) {
            *r = -f;
        }
        for (r, &f) in domain.reaction_dynamic.iter_mut().zip(&self.node_force) {
            *r = -f;
        }
    }

    /// Assembles `K* = cK K + cC C + cM M` into `values` (pattern order). Element tangents
    /// are formed from the last evaluation.
    pub fn assemble(&mut self, domain: &Domain, coef: TangentCoefficients, values: &mut [f64]) {
        values.iter_mut().for_each(|x| *x = 0.0);
        let domain_rayleigh = domain.rayleigh.unwrap_or_default();
        let (ck, cc, cm) = (coef.stiffness, coef.damping, coef.mass);
        #[allow(clippy::borrowed_box)]
        let form = |(e, w): (&Box<dyn Element>, &mut ElementWork)| {
            let rayleigh = element_rayleigh(domain_rayleigh, w.rayleigh);
            zero(&mut w.local);
            // the current tangent goes straight into the (zeroed) local matrix
            let c_tangent = if coef.initial_stiffness { 0.0 } else { ck } + cc * rayleigh.beta_k;
            if c_tangent != 0.0 {
                e.tangent(w.local.as_mut());
                if c_tangent != 1.0 {
                    w.local *= faer::Scale(c_tangent);
                }
            }
            if let Some(k) = &w.k_init {
                let c = if coef.initial_stiffness { ck } else { 0.0 } + cc * rayleigh.beta_k_init;
                add_scaled(&mut w.local, k, c);
                if cc * rayleigh.beta_k_comm != 0.0 {
                    let kc = w.k_comm.as_ref().unwrap_or(k);
                    add_scaled(&mut w.local, kc, cc * rayleigh.beta_k_comm);
                }
            }
            if cc != 0.0 && e.has_damping() {
                zero(&mut w.scratch);
                e.damping(w.scratch.as_mut());
                add_scaled(&mut w.local, &w.scratch, cc);
            }
            if let Some(m) = &w.mass {
                add_scaled(&mut w.local, m, cm + cc * rayleigh.alpha_m);
            }
        };
        if domain.elements.len() >= self.parallel_threshold {
            domain
                .elements
                .par_iter()
                .zip(self.work.par_iter_mut())
                .for_each(form);
        } else {
            domain
                .elements
                .iter()
                .zip(self.work.iter_mut())
                .for_each(form);
        }
        for w in &self.work {
            for &(i, j, slot, c) in &w.scatter {
                values[slot as usize] += c * w.local[(usize::from(i), usize::from(j))];
            }
        }
        let node_coef = cm + cc * domain_rayleigh.alpha_m;
        if node_coef != 0.0 {
            for &(slot, i, c) in &self.mass_scatter {
                values[slot] += node_coef * c * self.nodal_mass[i];
            }
        }
        if let (Some(md), true) = (&domain.modal_damping, cc != 0.0) {
            self.add_modal_damping(md, domain.modal_generation, cc, values);
        }
    }

    /// `values += cc C` of the modal damping, at the stored entries only (as OpenSees: the
    /// full `C` is in the residual, see [`ModalDamping`]).
    fn add_modal_damping(
        &mut self,
        md: &ModalDamping,
        generation: u64,
        cc: f64,
        values: &mut [f64],
    ) {
        if self.modal_modes.as_ref().map(|(g, _)| *g) != Some(generation) {
            let dofs = &self.dofs;
            let modes = md.equation_modes(dofs.neq, |x, out| dofs.project(x, out));
            self.modal_modes = Some((generation, modes));
        }
        let Some((_, modes)) = &self.modal_modes else {
            return;
        };
        let p = &self.pattern;
        for j in 0..p.n {
            let range = p.col_ptr[j]..p.col_ptr[j + 1];
            for (v, &i) in values[range.clone()].iter_mut().zip(&p.row_idx[range]) {
                *v += cc * modes.iter().map(|(c, e)| c * e[i] * e[j]).sum::<f64>();
            }
        }
    }

    /// `out = M x` in node-DOF space (nodal and element masses; `out` overwritten).
    pub fn mass_product_dofs(&self, x: &[f64], out: &mut [f64]) {
        mass_product_dofs(&self.nodal_mass, &self.work, x, out);
    }

    /// `out = M x` in equation space (nodal and element masses).
    pub fn mass_product(&mut self, x: &[f64], out: &mut [f64]) {
        // prescribed DOFs do not move in the product: their terms are zero
        self.product_out.fill(0.0);
        self.dofs.expand(x, &self.product_out, &mut self.product_in);
        mass_product_dofs(
            &self.nodal_mass,
            &self.work,
            &self.product_in,
            &mut self.product_out,
        );
        out.fill(0.0);
        self.dofs.project(&self.product_out, out);
    }

    /// Reference load `sum dlambda/dt * P` of the plain patterns that are not constant, in
    /// equation space (used by displacement and arc-length control).
    pub fn reference_load(&self, domain: &Domain, time: f64, out: &mut [f64]) {
        let mut nf = vec![0.0; self.dofs.ndofs()];
        for p in &domain.patterns {
            if let LoadPattern::Plain {
                series,
                loads,
                constant: None,
                ..
            } = p
            {
                let rate = series.rate(time);
                for l in loads {
                    let off = domain.dof_offset(l.node);
                    for (d, &val) in l.values.iter().enumerate() {
                        nf[off + d] += rate * val;
                    }
                }
            }
        }
        out.iter_mut().for_each(|v| *v = 0.0);
        self.dofs.project(&nf, out);
    }

    /// Commits every element, copies the trial node state into the domain and computes the
    /// reactions ([`Domain::node_reaction`], [`Domain::node_reaction_dynamic`]).
    pub fn commit(&mut self, domain: &mut Domain, time: f64) -> Result<(), AnalysisError> {
        let keep_committed = domain.rayleigh.is_some_and(|r| r.beta_k_comm != 0.0);
        for (k, (e, w)) in domain.elements.iter_mut().zip(&mut self.work).enumerate() {
            if let Err(source) = e.commit() {
                return Err(AnalysisError::Element {
                    element: domain.element_tags()[k],
                    time,
                    source,
                });
            }
            if keep_committed && w.rayleigh {
                keep_committed_tangent(w, e.as_ref());
            }
        }
        domain.disp.copy_from_slice(&self.u);
        domain.vel.copy_from_slice(&self.v);
        domain.accel.copy_from_slice(&self.a);
        self.store_reactions(domain, time);
        self.u_committed.copy_from_slice(&self.u);
        domain.time = time;
        Ok(())
    }

    /// After the domain's elements were restored from a checkpoint
    /// ([`Domain::restore_state`]): the committed tangents that `rayleigh ... betaKcomm`
    /// uses, as [`Assembler::commit`] left them.
    pub fn restore_committed(&mut self, domain: &Domain) {
        if domain.rayleigh.is_some_and(|r| r.beta_k_comm != 0.0) {
            for (e, w) in domain.elements.iter().zip(&mut self.work) {
                if w.rayleigh {
                    keep_committed_tangent(w, e.as_ref());
                }
            }
        }
        self.u_committed.copy_from_slice(domain.displacements());
    }

    /// Reverts every element to its committed state.
    pub fn revert(&mut self, domain: &mut Domain) {
        for e in &mut domain.elements {
            e.revert();
        }
    }

    /// Free DOFs without mass (node DOF index), for explicit integrators.
    pub fn massless_equations(&self) -> Vec<usize> {
        let neq = self.dofs.neq;
        let mut diag = vec![0.0; neq];
        let mut values = vec![0.0; self.pattern.nnz()];
        for &(slot, i, c) in &self.mass_scatter {
            values[slot] += c * self.nodal_mass[i];
        }
        for w in &self.work {
            if let Some(m) = &w.mass {
                for &(i, j, slot, c) in &w.scatter {
                    values[slot as usize] += c * m[(usize::from(i), usize::from(j))];
                }
            }
        }
        for (col, d) in diag.iter_mut().enumerate() {
            if let Some(s) = self.pattern.slot(col, col) {
                *d = values[s];
            }
        }
        (0..neq)
            .filter(|&i| diag[i] <= 0.0)
            .map(|i| self.dofs.eq_owner[i])
            .collect()
    }
}

/// The applied nodal loads of the plain patterns at `time`, added to `nf` (node DOFs).
fn add_applied_loads(domain: &Domain, time: f64, nf: &mut [f64]) {
    for p in &domain.patterns {
        if let LoadPattern::Plain { loads, .. } = p {
            let lambda = p.plain_factor(time);
            if lambda == 0.0 {
                continue;
            }
            for l in loads {
                let off = domain.dof_offset(l.node);
                for (d, &val) in l.values.iter().enumerate() {
                    nf[off + d] += lambda * val;
                }
            }
        }
    }
}

/// The loads of the uniform excitations at `time`, `-M ι ü_g` of the nodal and the element
/// masses, added to `nf` (node DOFs).
fn add_ground_loads(
    domain: &Domain,
    time: f64,
    (nodal_mass, dofs): (&[f64], &DofMap),
    work: &mut [ElementWork],
    nf: &mut [f64],
) {
    for p in &domain.patterns {
        if let LoadPattern::UniformExcitation { dir, accel, .. } = p {
            let ag = accel.factor(time);
            if ag == 0.0 {
                continue;
            }
            for (i, &m) in nodal_mass.iter().enumerate() {
                if m != 0.0 && dofs.dof_node[i].1 == *dir {
                    nf[i] -= m * ag;
                }
            }
            for w in work.iter_mut() {
                if let Some(mass) = &w.mass {
                    let ndf = w.ndf;
                    for (k, x) in w.iota_force.iter_mut().enumerate() {
                        *x = if k % ndf == *dir { ag } else { 0.0 };
                    }
                    for (k, &d) in w.dofs.iter().enumerate() {
                        let mut s = 0.0;
                        for j in 0..w.dofs.len() {
                            s += mass[(k, j)] * w.iota_force[j];
                        }
                        nf[d] -= s;
                    }
                }
            }
        }
    }
}

/// `y += s (m x)`. The products are summed column by column (contiguous in the
/// column-major `m`) into one accumulator per row, in the order `j = 0, 1, ...` of a
/// row-wise dot product, so the result is the same to the last bit.
fn add_mat_vec(m: &Mat<f64>, x: &[f64], s: f64, y: &mut [f64]) {
    if s == 0.0 {
        return;
    }
    // rows in blocks of BLOCK accumulators on the stack: no allocation for any size
    const BLOCK: usize = 24;
    let mut acc = [0.0; BLOCK];
    for (b, y_block) in y.chunks_mut(BLOCK).enumerate() {
        let (r0, acc) = (b * BLOCK, &mut acc[..y_block.len()]);
        acc.fill(0.0);
        for (j, &xj) in x.iter().enumerate() {
            let col = &m.col_as_slice(j)[r0..r0 + acc.len()];
            for (a, &mij) in acc.iter_mut().zip(col) {
                *a += mij * xj;
            }
        }
        for (yi, a) in y_block.iter_mut().zip(acc.iter()) {
            *yi += s * a;
        }
    }
}

fn add_scaled(dst: &mut Mat<f64>, src: &Mat<f64>, s: f64) {
    if s == 0.0 {
        return;
    }
    for j in 0..dst.ncols() {
        for i in 0..dst.nrows() {
            dst[(i, j)] += s * src[(i, j)];
        }
    }
}

/// `out = M x` in node-DOF space from the nodal masses and the elements' mass matrices.
fn mass_product_dofs(nodal_mass: &[f64], work: &[ElementWork], x: &[f64], out: &mut [f64]) {
    for ((o, &m), &xi) in out.iter_mut().zip(nodal_mass).zip(x) {
        *o = m * xi;
    }
    for w in work {
        if let Some(m) = &w.mass {
            for (k, &dk) in w.dofs.iter().enumerate() {
                for (j, &dj) in w.dofs.iter().enumerate() {
                    out[dk] += m[(k, j)] * x[dj];
                }
            }
        }
    }
}
