# eigenvalues of a frame after a nonlinear gravity analysis (tangent at the committed state)
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3; node 3 0 6
fix 1 1 1 1
mass 2 20 20 0; mass 3 20 20 0
geomTransf PDelta 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
element elasticBeamColumn 2 2 3 0.1 30e6 8e-4 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 0 -800 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
set lam [eigen 2]

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
