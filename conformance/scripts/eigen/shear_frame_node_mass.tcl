# three-story frame, masses given with node -mass, eigen -fullGenLapack
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0
node 3 0 3 -mass 20 0 0; node 4 6 3 -mass 20 0 0
node 5 0 6 -mass 20 0 0; node 6 6 6 -mass 20 0 0
node 7 0 9 -mass 15 0 0; node 8 6 9 -mass 15 0 0
fix 1 1 1 1; fix 2 1 1 1
geomTransf Linear 1
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6 5 5 7 6 6 8} { element elasticBeamColumn $e $i $j 0.16 30e6 2.1e-3 1 }
foreach {e i j} {7 3 4 8 5 6 9 7 8} { element elasticBeamColumn $e $i $j 0.2 30e6 4e-3 1 }
set lam [eigen -fullGenLapack 3]

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
