//! Second-order benchmark: a cantilever of `elasticBeamColumn` with `geomTransf PDelta` under
//! an axial compression `P = 0.6 Pcr` and a lateral tip load `H`, solved with the symmetric
//! `system ProfileSPD` in one load step. The closed form (beam-column with axial load, Timoshenko
//! & Gere) is tip `delta = H / (k P) (tan kL - kL)` and base moment `M = H tan(kL) / k`,
//! `k = sqrt(P / EI)`; the P-Delta transformation (chord rotation only) converges to it as the
//! mesh is refined, and Newton converges in a few iterations, as in OpenSees.

mod common;

/// `(tip, base moment, iterations)` of the cantilever with `n` elements.
fn cantilever(n: usize) -> (f64, f64, usize) {
    let dir = common::scratch(&format!("pdelta-{n}"));
    let script = format!(
        "model basic -ndm 2 -ndf 3
set L 5.0; set E 2.0e8; set A 0.01; set I 1.0e-4; set n {n}
set Pcr [expr {{3.141592653589793**2*$E*$I/(4.0*$L*$L)}}]
set P [expr {{0.6*$Pcr}}]; set H [expr {{0.01*$Pcr}}]
for {{set i 0}} {{$i <= $n}} {{incr i}} {{ node [expr $i+1] 0.0 [expr {{$L*$i/$n}}] }}
fix 1 1 1 1
geomTransf PDelta 1
for {{set i 1}} {{$i <= $n}} {{incr i}} {{ element elasticBeamColumn $i $i [expr $i+1] $A $E $I 1 }}
timeSeries Linear 1
pattern Plain 1 1 {{ load [expr $n+1] $H [expr -$P] 0.0 }}
constraints Plain
numberer RCM
system ProfileSPD
test NormDispIncr 1e-12 6
algorithm Newton
integrator LoadControl 1.0
analysis Static
if {{[analyze 1] != 0}} {{ error \"no convergence\" }}
reactions
puts \"[nodeDisp [expr $n+1] 1] [nodeReaction 1 3] [testIter]\"
"
    );
    let o = common::run_script(&dir, &script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    let v: Vec<f64> = out
        .split_whitespace()
        .map(|w| w.parse().expect("number"))
        .collect();
    (v[0], v[1].abs(), v[2] as usize)
}

#[test]
fn pdelta_cantilever_converges_to_the_closed_form_amplification() {
    let (l, e, i) = (5.0_f64, 2.0e8, 1.0e-4);
    let pcr = std::f64::consts::PI.powi(2) * e * i / (4.0 * l * l);
    let (p, h) = (0.6 * pcr, 0.01 * pcr);
    let k = (p / (e * i)).sqrt();
    let tip = h / (k * p) * ((k * l).tan() - k * l);
    let moment = h * (k * l).tan() / k;
    let mut last_error = f64::INFINITY;
    for n in [1, 2, 4, 10] {
        let (d, m, iterations) = cantilever(n);
        let error = (d - tip).abs() / tip;
        // refinement approaches the closed form from below (chord rotation only)
        assert!(d < tip && error < last_error, "n = {n}: tip {d} vs {tip}");
        assert!(iterations <= 4, "n = {n}: {iterations} Newton iterations");
        if n == 10 {
            assert!(error < 0.005, "tip {d} vs closed form {tip}");
            assert!(
                (m - moment).abs() / moment < 0.005,
                "moment {m} vs {moment}"
            );
        }
        last_error = error;
    }
}
