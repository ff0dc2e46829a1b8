# elasticBeamColumn -mass with -lMass (lumped, as without -cMass), eigen
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 6} {incr i} { node [expr $i+1] [expr $i*1.0] 0.0 }
fix 1 1 1 0; fix 7 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= 6} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.05 200e6 2e-4 1 -mass 0.4 -lMass }
set lam [eigen 3]
set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
