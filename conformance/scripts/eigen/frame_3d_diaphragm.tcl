# 3D one-story frame with a rigid diaphragm: two translations and torsion
wipe
model basic -ndm 3 -ndf 6
node 1 0 0 0; node 2 6 0 0; node 3 6 4 0; node 4 0 4 0
node 5 0 0 3; node 6 6 0 3; node 7 6 4 3; node 8 0 4 3
node 9 3.5 2 3
foreach n {1 2 3 4} { fix $n 1 1 1 1 1 1 }
fix 9 0 0 1 1 1 0
mass 9 40 40 0 0 0 180
rigidDiaphragm 3 9 5 6 7 8
geomTransf Linear 1 1 0 0
foreach {e i j} {1 1 5 2 2 6 3 3 7 4 4 8} { element elasticBeamColumn $e $i $j 0.16 30e6 12e6 3.6e-3 2.1e-3 2.1e-3 1 }
set lam [eigen -fullGenLapack 3]

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
