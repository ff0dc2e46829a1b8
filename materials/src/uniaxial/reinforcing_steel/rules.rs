//! The twelve branch rules of `ReinforcingSteel` (`Rule1` .. `Rule12` of OpenSees's
//! `ReinforcingSteel.cpp`): the tension (1) and compression (2) envelopes, the first reversal
//! branches (3, 4), the returning branches (5, 6) and the transition branches (7 .. 20) that
//! remember the reversal points of inner loops.
//!
//! Each rule returns OpenSees's status sum (`0`, or the negative codes of a failed fit); as
//! there, the status of a rule called from another rule is dropped.

use super::{ReinforcingSteel, State, LAST_RULE};

/// OpenSees's `ZeroTol`.
const ZERO_TOL: f64 = 1.0e-14;

/// Memory slot of a branch (`TBranchMem`).
pub(super) fn slot(branch: i32) -> usize {
    if branch <= 1 {
        0
    } else {
        ((branch + 1) / 2) as usize
    }
}

/// One trial step from the committed natural strain and stress.
pub(super) struct Trial<'a> {
    pub m: &'a ReinforcingSteel,
    pub t: &'a mut State,
    pub c_strain: f64,
    pub c_stress: f64,
}

impl Trial<'_> {
    fn bf(&self, e: f64) -> f64 {
        self.t.backbone.stress(&self.m.bar, e)
    }
    fn be(&self, e: f64) -> f64 {
        self.t.backbone.tangent(&self.m.bar, e)
    }

    /// Dodd and Cooke's unloading modulus from the largest strain excursion.
    fn return_slope(&self) -> f64 {
        let esp = self.m.bar.esp;
        if self.t.abs_max > -self.t.abs_min {
            esp * (0.82 + 1.0 / (5.55 + 1000.0 * self.t.abs_max))
        } else {
            esp * (0.82 + 1.0 / (5.55 - 1000.0 * self.t.abs_min))
        }
    }

    /// `updateHardeningLoaction`: the isotropic factor from the accumulated plastic strain.
    fn harden(&mut self, plastic: f64) {
        let esp = self.m.bar.esp;
        let t_branch = self.t.emax - self.bf(self.t.emax) / esp;
        let c_branch = self.t.emin + self.bf(self.t.emin) / esp;
        let ep = if t_branch > -c_branch {
            plastic - t_branch
        } else {
            plastic + c_branch
        };
        let factor = (1.0 - self.m.a1 * ep).max(self.m.hard_limit).min(1.0);
        self.t.backbone = self.t.backbone.with_factor(&self.m.bar, factor);
    }

    /// `SetTRp` (`toward_positive`) or `SetTRn`: the exponent from the branch's strain span.
    fn set_r(&mut self, toward_positive: bool) {
        let c = &mut self.t.curve;
        let span = if toward_positive {
            c.eb - c.ea
        } else {
            c.ea - c.eb
        };
        let [rc1, rc2, rc3] = self.m.rc;
        c.r = (self.m.bar.fyp / self.m.bar.esp).powf(rc1) * rc2 * (1.0 - rc3 * span);
    }

    fn set_secant(&mut self) {
        let c = &mut self.t.curve;
        c.secant = (c.fb - c.fa) / (c.eb - c.ea);
    }

    /// The secant, with the end slopes kept on either side of it.
    fn set_secant_bounded(&mut self) {
        self.set_secant();
        let c = &mut self.t.curve;
        if c.secant < c.kb {
            c.kb = c.secant * 0.999;
        }
        if c.secant > c.ka {
            c.ka = c.secant * 1.001;
        }
    }

    fn fit(&mut self) -> i32 {
        match self.t.curve.fit() {
            Ok(()) => 0,
            Err(code) => -(code as i32),
        }
    }

    /// `SetPastCurve`: the remembered branch.
    fn past(&mut self, branch: i32) {
        self.t.curve = self.t.memory[slot(branch)];
    }

    /// Replaces the plastic strain of half cycle `k` (and its fatigue damage).
    fn replace_plastic(&mut self, k: usize, ehalf: f64, amplitude: f64) {
        let p = self.m.plastic_strain(ehalf, amplitude);
        self.swap_plastic(k, p);
        self.t.plastic[k] = p;
    }

    /// Counts `p` in place of half cycle `k`'s plastic strain (without storing it).
    fn swap_plastic(&mut self, k: usize, p: f64) {
        let old = self.t.plastic[k];
        self.t.fatigue -= self.m.damage(old);
        self.t.cum_plastic -= old;
        self.t.fatigue += self.m.damage(p);
        self.t.cum_plastic += p;
    }

    fn on_curve(&mut self) {
        let e = self.t.nat_strain;
        self.t.nat_stress = self.t.curve.stress(e);
        self.t.nat_tangent = self.t.curve.tangent(e);
    }

    fn on_backbone(&mut self, e: f64) {
        self.t.nat_stress = self.bf(e);
        self.t.nat_tangent = self.be(e);
    }

    fn up(&self) -> bool {
        self.t.nat_strain - self.c_strain > 0.0
    }
    fn down(&self) -> bool {
        self.t.nat_strain - self.c_strain < 0.0
    }

    /// `BranchDriver`.
    pub fn drive(&mut self) -> i32 {
        match self.t.branch {
            1 => self.rule1(0),
            2 => self.rule2(0),
            3 => self.rule3(0),
            4 => self.rule4(0),
            5 => self.returning(true, 0),
            6 => self.returning(false, 0),
            7 => self.first_transition(false, 0),
            8 => self.first_transition(true, 0),
            -1 => {
                self.t.nat_stress = 0.0;
                self.t.nat_tangent = self.m.bar.esp / 1.0e6;
                0
            }
            0 => {
                self.t.nat_stress = 0.0;
                self.t.nat_tangent = self.m.bar.esp;
                0
            }
            b => match b % 4 {
                0 => self.third_transition(true, 0),
                1 => self.second_transition(true, 0),
                2 => self.second_transition(false, 0),
                _ => self.third_transition(false, 0),
            },
        }
    }

    /// Tension envelope.
    fn rule1(&mut self, mut res: i32) -> i32 {
        let (bar, bb) = (self.m.bar, self.t.backbone);
        let strain = self.t.nat_strain - self.t.eo_p;
        if !self.down() {
            self.on_backbone(strain);
            let (ehalf, amp) = (
                self.t.nat_strain - self.t.abs_min,
                self.t.nat_stress - self.t.memory[1].fa,
            );
            self.replace_plastic(0, ehalf, amp);
            return res;
        }
        if strain - bb.eshp() > -ZERO_TOL || strain - bar.eyp > -ZERO_TOL {
            let hardening = strain - bb.eshp() > -ZERO_TOL;
            let (c_strain, c_stress) = (self.c_strain, self.c_stress);
            self.t.curve.ea = c_strain;
            self.t.emax = c_strain - self.t.eo_p;
            if c_strain > self.t.abs_max {
                self.t.abs_max = c_strain;
            }
            let emin;
            if hardening {
                let mut e = if self.t.emin > -bb.eshp() {
                    -bb.eshp() - 1.0e-14
                } else {
                    self.t.emin
                };
                let ea = self.t.eo_p + bb.eshp() - bb.fshp() / bar.esp;
                let eb = self.t.eo_p + self.t.emax - c_stress / bar.esp;
                let krev = (-self.t.emax / (5000.0 * bar.eyp * bar.eyp)).exp();
                let eon = ea * krev + eb * (1.0 - krev);
                if eon > self.t.eo_n {
                    e -= eon - self.t.eo_n;
                    self.t.eo_n = eon;
                }
                emin = e;
                self.t.curve.eb = self.t.eo_n + emin;
                self.t.curve.fa = c_stress;
                self.t.memory[0].fa = c_stress;
                self.t.curve.ka = self.return_slope();
            } else {
                self.t.curve.fa = c_stress;
                self.t.memory[0].fa = c_stress;
                self.t.curve.ka = self.return_slope();
                let pr = (self.t.emax - bar.eyp) / (bb.eshp() - bar.eyp);
                emin = pr * (bar.eyp - bb.eshp()) - bar.eyp;
                self.t.eo_n = self.t.curve.ea - self.t.curve.fa / bar.esp;
                self.t.curve.eb = self.t.eo_n + emin;
            }
            let c = self.t.curve;
            self.harden(self.t.cum_plastic + c.ea - emin - (c.fa - self.bf(emin)) / bar.esp);
            self.t.curve.fb = self.bf(emin);
            if hardening {
                self.t.curve.kb = self.be(emin);
                self.set_secant();
                let c = &mut self.t.curve;
                if c.secant < c.kb {
                    self.t.eo_n = (c.fb - c.fa) / c.kb + c.ea - emin;
                    c.eb = self.t.eo_n + emin;
                    c.secant = (c.fb - c.fa) / (c.eb - c.ea);
                }
                self.set_r(false);
            } else {
                let pr = (self.t.emax - bar.eyp) / (bb.eshp() - bar.eyp);
                self.t.curve.kb = 1.0
                    / (1.0 / bar.esp + pr * (1.0 / self.t.backbone.eshp_modulus() - 1.0 / bar.esp));
                self.set_r(false);
                self.set_secant_bounded();
            }
            res += self.fit();
            self.t.plastic[2] = 0.0;
            self.t.branch = 3;
            self.rule3(res);
        } else if strain > -ZERO_TOL {
            self.on_backbone(strain);
        } else {
            self.t.branch = 2;
            self.rule2(res);
        }
        res
    }

    /// Compression envelope.
    fn rule2(&mut self, mut res: i32) -> i32 {
        let (bar, bb) = (self.m.bar, self.t.backbone);
        let strain = self.t.nat_strain - self.t.eo_n;
        if !self.up() {
            self.on_backbone(strain);
            let (ehalf, amp) = (
                self.t.abs_max - self.t.nat_strain,
                self.t.memory[0].fa - self.t.nat_stress,
            );
            self.replace_plastic(1, ehalf, amp);
            return res;
        }
        if strain + bb.eshp() < ZERO_TOL || strain + bar.eyp < ZERO_TOL {
            let hardening = strain + bb.eshp() < ZERO_TOL;
            let (c_strain, c_stress) = (self.c_strain, self.c_stress);
            self.t.curve.ea = c_strain;
            self.t.emin = c_strain - self.t.eo_n;
            if c_strain < self.t.abs_min {
                self.t.abs_min = c_strain;
            }
            let emax;
            if hardening {
                let mut e = if self.t.emax < bb.eshp() {
                    bb.eshp() + 1.0e-14
                } else {
                    self.t.emax
                };
                let ea = self.t.eo_n - bb.eshp() + bb.fshp() / bar.esp;
                let eb = self.t.eo_n + self.t.emin - c_stress / bar.esp;
                let krev = (self.t.emin / (5000.0 * bar.eyp * bar.eyp)).exp();
                let eop = ea * krev + eb * (1.0 - krev);
                if eop < self.t.eo_p {
                    e += self.t.eo_p - eop;
                    self.t.eo_p = eop;
                }
                emax = e;
                self.t.curve.eb = self.t.eo_p + emax;
                self.t.curve.fa = c_stress;
                self.t.memory[1].fa = c_stress;
                self.t.curve.ka = self.return_slope();
            } else {
                self.t.curve.fa = c_stress;
                self.t.memory[1].fa = c_stress;
                self.t.curve.ka = self.return_slope();
                let pr = (self.t.emin + bar.eyp) / (bar.eyp - bb.eshp());
                emax = bar.eyp + pr * (bb.eshp() - bar.eyp);
                self.t.eo_p = self.t.curve.ea - self.t.curve.fa / bar.esp;
                self.t.curve.eb = self.t.eo_p + emax;
            }
            let c = self.t.curve;
            self.harden(self.t.cum_plastic + emax - c.ea - (self.bf(emax) - c.fa) / bar.esp);
            self.t.curve.fb = self.bf(emax);
            if hardening {
                self.t.curve.kb = self.be(emax);
                self.set_r(true);
                self.set_secant();
            } else {
                let pr = (self.t.emin + bar.eyp) / (bar.eyp - bb.eshp());
                self.t.curve.kb = 1.0
                    / (1.0 / bar.esp + pr * (1.0 / self.t.backbone.eshp_modulus() - 1.0 / bar.esp));
                self.set_r(true);
                self.set_secant_bounded();
            }
            res += self.fit();
            self.t.plastic[2] = 0.0;
            self.t.branch = 4;
            self.rule4(res);
        } else if strain < ZERO_TOL {
            self.on_backbone(strain);
        } else {
            self.t.branch = 1;
            self.rule1(res);
        }
        res
    }

    /// First reversal from the tension side (unloading toward compression).
    fn rule3(&mut self, mut res: i32) -> i32 {
        let bar = self.m.bar;
        if self.up() {
            if self.t.emin > self.c_strain - self.t.eo_n {
                self.t.emin = self.c_strain - self.t.eo_n;
            }
            let ea = self.c_strain;
            let mut dere = self.t.memory[2].ea - ea - bar.fyp / (1.2 * bar.esp);
            if dere < 0.0 {
                dere = 0.0;
            } else if dere > bar.fyp / 3.0 / bar.esp {
                dere = bar.fyp / 3.0 / bar.esp;
            }
            let eb = self.t.eo_p + self.t.emax + dere;
            self.t.curve.ea = ea;
            self.t.curve.eb = eb;
            self.t.curve.fa = self.c_stress;
            self.t.curve.ka = self.return_slope();
            let fa = self.c_stress;
            self.harden(self.t.cum_plastic + eb - ea - (self.bf(eb - self.t.eo_p) - fa) / bar.esp);
            self.t.curve.fb = self.bf(eb - self.t.eo_p);
            self.t.curve.kb = self.be(eb - self.t.eo_p);
            self.set_r(true);
            self.set_secant_bounded();
            res += self.fit();
            self.t.plastic[3] = 0.0;
            self.t.branch = 5;
            self.returning(true, res);
        } else if self.t.nat_strain - self.t.curve.eb <= ZERO_TOL {
            self.t.plastic[1] = self.t.plastic[2];
            self.t.branch = 2;
            self.rule2(res);
        } else {
            self.on_curve();
            let (ehalf, amp) = (
                self.t.abs_max - self.t.nat_strain,
                self.t.curve.fa - self.t.nat_stress,
            );
            self.replace_plastic(2, ehalf, amp);
        }
        res
    }

    /// First reversal from the compression side (loading toward tension).
    fn rule4(&mut self, mut res: i32) -> i32 {
        let bar = self.m.bar;
        if self.down() {
            if self.t.emax < self.c_strain - self.t.eo_p {
                self.t.emax = self.c_strain - self.t.eo_p;
            }
            let ea = self.c_strain;
            let mut dere = self.t.memory[2].ea - ea + bar.fyp / (1.2 * bar.esp);
            if dere > 0.0 {
                dere = 0.0;
            } else if dere < -bar.fyp / 3.0 / bar.esp {
                dere = -bar.fyp / 3.0 / bar.esp;
            }
            let eb = self.t.eo_n + self.t.emin + dere;
            self.t.curve.ea = ea;
            self.t.curve.eb = eb;
            self.t.curve.fa = self.c_stress;
            self.t.curve.ka = self.return_slope();
            let fa = self.c_stress;
            self.harden(self.t.cum_plastic + ea - eb - (fa - self.bf(eb - self.t.eo_n)) / bar.esp);
            self.t.curve.fb = self.bf(eb - self.t.eo_n);
            self.t.curve.kb = self.be(eb - self.t.eo_n);
            self.set_r(false);
            self.set_secant_bounded();
            res += self.fit();
            self.t.plastic[3] = 0.0;
            self.t.branch = 6;
            self.returning(false, res);
        } else if self.t.nat_strain - self.t.curve.eb >= -ZERO_TOL {
            self.t.plastic[0] = self.t.plastic[2];
            self.t.branch = 1;
            self.rule1(res);
        } else {
            self.on_curve();
            let (ehalf, amp) = (
                self.t.nat_strain - self.t.abs_min,
                self.t.nat_stress - self.t.curve.fa,
            );
            self.replace_plastic(2, ehalf, amp);
        }
        res
    }

    /// The strain on the remembered first-reversal branch (slot 2) corresponding to `e` on
    /// the returning branch (slot 3), by linear interpolation of their end points.
    fn mapped_start(&self, e: f64) -> f64 {
        let (m2, m3) = (&self.t.memory[2], &self.t.memory[3]);
        m3.eb * (e - m3.ea) / (m3.eb - m3.ea) + m2.ea * (m3.eb - e) / (m3.eb - m3.ea)
    }

    /// Rules 5 and 6 on reversal: the branch back toward the remembered reversal point of
    /// slot 3, through the re-entry on the first-reversal branch. `toward_positive` is the
    /// new direction.
    fn reverse_returning(&mut self, toward_positive: bool, mut res: i32) -> i32 {
        let bar = self.m.bar;
        let (c_strain, c_stress) = (self.c_strain, self.c_stress);
        let ea = self.mapped_start(c_strain);
        let eb = self.t.memory[2].eb;
        let (eo_a, eo_b) = if toward_positive {
            (self.t.eo_n, self.t.eo_p)
        } else {
            (self.t.eo_p, self.t.eo_n)
        };
        self.t.curve.ea = ea;
        self.t.curve.eb = eb;
        if toward_positive {
            self.harden(
                self.t.cum_plastic + ea - c_strain + (c_stress - self.bf(ea - eo_a)) / bar.esp,
            );
        } else {
            self.harden(
                self.t.cum_plastic + c_strain - ea + (self.bf(ea - eo_a) - c_stress) / bar.esp,
            );
        }
        self.t.curve.fa = self.bf(ea - eo_a);
        self.t.curve.ka = self.t.memory[2].ka;
        if toward_positive {
            self.harden(
                self.t.cum_plastic + eb - c_strain - (self.bf(eb - eo_b) - c_stress) / bar.esp,
            );
        } else {
            self.harden(
                self.t.cum_plastic + c_strain - eb - (c_stress - self.bf(eb - eo_b)) / bar.esp,
            );
        }
        self.t.curve.fb = self.bf(eb - eo_b);
        self.t.curve.kb = self.be(eb - eo_b);
        self.set_r(toward_positive);
        self.set_secant();
        res += self.fit();
        let target = self.t.memory[3].ea;
        let (fb, kb) = (self.t.curve.stress(target), self.t.curve.tangent(target));
        self.t.curve.ea = c_strain;
        self.t.curve.fa = c_stress;
        self.t.curve.ka = self.return_slope();
        self.t.curve.eb = target;
        self.t.curve.fb = fb;
        self.t.curve.kb = kb;
        self.set_r(toward_positive);
        self.set_secant_bounded();
        res += self.fit();
        self.t.plastic[4] = 0.0;
        res
    }

    /// A new branch from the committed point to `eb` on the curve of `past` (the remembered
    /// branch), with the return slope; `toward_positive` is its direction.
    fn branch_to(&mut self, past: i32, eb: f64, toward_positive: bool) -> i32 {
        self.past(past);
        let (fb, kb) = (self.t.curve.stress(eb), self.t.curve.tangent(eb));
        self.t.curve.ea = self.c_strain;
        self.t.curve.fa = self.c_stress;
        self.t.curve.ka = self.return_slope();
        self.t.curve.eb = eb;
        self.t.curve.fb = fb;
        self.t.curve.kb = kb;
        self.set_r(toward_positive);
        self.set_secant_bounded();
        self.fit()
    }

    /// Rules 7 and 8 reaching their target: back on the first-reversal branch of slot 2
    /// (rule 3 for `toward_negative`, else rule 4).
    fn rejoin_first(&mut self, toward_negative: bool, mut res: i32) -> i32 {
        let bar = self.m.bar;
        let c = self.t.curve;
        self.swap_plastic(4, self.branch_plastic());
        let temp_eb = c.eb;
        let ea = self.mapped_start(c.ea);
        let eb = self.t.memory[2].eb;
        let fb_old = c.fb;
        let (eo_a, eo_b) = if toward_negative {
            (self.t.eo_p, self.t.eo_n)
        } else {
            (self.t.eo_n, self.t.eo_p)
        };
        self.t.curve.ea = ea;
        self.t.curve.eb = eb;
        if toward_negative {
            self.harden(
                self.t.cum_plastic + temp_eb - ea + (self.bf(ea - eo_a) - fb_old) / bar.esp,
            );
        } else {
            self.harden(
                self.t.cum_plastic + ea - temp_eb + (fb_old - self.bf(ea - eo_a)) / bar.esp,
            );
        }
        self.t.curve.fa = self.bf(ea - eo_a);
        self.t.curve.ka = self.t.memory[2].ka;
        if toward_negative {
            self.harden(
                self.t.cum_plastic + temp_eb - eb - (fb_old - self.bf(eb - eo_b)) / bar.esp,
            );
        } else {
            self.harden(
                self.t.cum_plastic + eb - temp_eb - (self.bf(eb - eo_b) - fb_old) / bar.esp,
            );
        }
        self.t.curve.fb = self.bf(eb - eo_b);
        self.t.curve.kb = self.be(eb - eo_b);
        self.set_r(!toward_negative);
        self.set_secant();
        res += self.fit();
        res
    }

    /// Whether the branch heading `toward_positive` reverses in this step.
    fn reverses(&self, toward_positive: bool) -> bool {
        if toward_positive {
            self.down()
        } else {
            self.up()
        }
    }

    /// Whether the trial strain reached the end `eb` of the branch heading `toward_positive`.
    fn reached(&self, toward_positive: bool) -> bool {
        let d = self.t.nat_strain - self.t.curve.eb;
        if toward_positive {
            d >= -ZERO_TOL
        } else {
            d <= ZERO_TOL
        }
    }

    /// On the current branch: its stress and the plastic strain of half cycle `k`.
    fn along(&mut self, k: usize) {
        self.on_curve();
        let c = self.t.curve;
        self.replace_plastic(k, self.t.nat_strain - c.ea, self.t.nat_stress - c.fa);
    }

    /// The plastic strain of the whole current branch (`getPlasticStrain(eb - ea, fb - fa)`;
    /// its magnitudes do not depend on the direction).
    fn branch_plastic(&self) -> f64 {
        let c = self.t.curve;
        self.m.plastic_strain(c.eb - c.ea, c.fb - c.fa)
    }

    /// Rules 5 (`toward_positive`: toward tension, after a reversal of rule 3) and 6: the
    /// returning branches.
    fn returning(&mut self, toward_positive: bool, res: i32) -> i32 {
        if self.reverses(toward_positive) {
            let res = self.reverse_returning(!toward_positive, res);
            self.t.branch = if toward_positive { 7 } else { 8 };
            self.first_transition(!toward_positive, res);
            res
        } else if self.reached(toward_positive) {
            self.swap_plastic(3, self.branch_plastic());
            if toward_positive {
                self.t.branch = 1;
                self.rule1(res);
            } else {
                self.t.branch = 2;
                self.rule2(res);
            }
            res
        } else {
            self.along(3);
            res
        }
    }

    /// Rules 8 (`toward_positive`) and 7: the first transition branches.
    fn first_transition(&mut self, toward_positive: bool, mut res: i32) -> i32 {
        if self.reverses(toward_positive) {
            let target = self.t.memory[4].ea;
            res += self.branch_to(self.t.branch - 2, target, !toward_positive);
            self.t.re = self.t.curve.ea;
            self.t.plastic[5] = 0.0;
            self.t.branch = if toward_positive { 10 } else { 9 };
            self.second_transition(!toward_positive, res);
        } else if self.reached(toward_positive) {
            let res = self.rejoin_first(!toward_positive, res);
            if toward_positive {
                self.t.branch = 4;
                self.rule4(res);
            } else {
                self.t.branch = 3;
                self.rule3(res);
            }
            return res;
        } else {
            self.along(4);
        }
        res
    }

    /// Rules 9 (`toward_positive`: branches 9, 13, 17) and 10 (10, 14, 18): the second
    /// transition branches.
    fn second_transition(&mut self, toward_positive: bool, mut res: i32) -> i32 {
        if self.reverses(toward_positive) {
            if self.t.branch + 4 <= LAST_RULE {
                self.t.re = self.t.curve.ea;
            }
            res += self.branch_to(self.t.branch - 2, self.t.re, !toward_positive);
            self.t.branch += 2;
            self.t.plastic[slot(self.t.branch)] = 0.0;
            self.third_transition(!toward_positive, res);
        } else if self.reached(toward_positive) {
            self.swap_plastic(slot(self.t.branch), self.branch_plastic());
            self.t.branch -= 4;
            self.past(self.t.branch);
            match (toward_positive, self.t.branch) {
                (true, 5) => self.returning(true, res),
                (false, 6) => self.returning(false, res),
                _ => self.second_transition(toward_positive, res),
            };
        } else {
            self.along(slot(self.t.branch));
        }
        res
    }

    /// Rules 12 (`toward_positive`: branches 12, 16, 20) and 11 (11, 15, 19): the third
    /// transition branches; past the last rule they wrap two levels back.
    fn third_transition(&mut self, toward_positive: bool, mut res: i32) -> i32 {
        if self.reverses(toward_positive) {
            let mut eb = self.t.curve.ea;
            let past = if self.t.branch + 2 > LAST_RULE {
                eb = self.t.memory[slot(self.t.branch) - 2].ea;
                self.t.branch - 6
            } else {
                self.t.branch - 2
            };
            res += self.branch_to(past, eb, !toward_positive);
            if self.t.branch + 2 > LAST_RULE {
                self.t.branch -= 2;
            } else {
                self.t.branch += 2;
            }
            self.t.plastic[slot(self.t.branch)] = 0.0;
            self.second_transition(!toward_positive, res);
        } else if self.reached(toward_positive) {
            self.swap_plastic(slot(self.t.branch) - 2, self.branch_plastic());
            self.t.branch -= 4;
            self.past(self.t.branch);
            match (toward_positive, self.t.branch) {
                (true, 8) => self.first_transition(true, res),
                (false, 7) => self.first_transition(false, res),
                _ => self.third_transition(toward_positive, res),
            };
        } else {
            self.along(slot(self.t.branch));
        }
        res
    }
}
