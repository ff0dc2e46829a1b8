# a continuous beam whose first span is pinned into the support (-release 1), with the
# consistent and the lumped mass: OpenSees keeps the mass matrix of the unreleased element
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 8} {incr i} { node [expr $i+1] [expr $i*1.0] 0.0 }
fix 1 1 1 1; fix 5 0 1 0; fix 9 0 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.05 200e6 2e-4 1 -mass 0.4 -cMass -release 1
for {set i 2} {$i <= 7} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.05 200e6 2e-4 1 -mass 0.4 -cMass }
element elasticBeamColumn 8 8 9 0.05 200e6 2e-4 1 -mass 0.4 -release 2
set f [open eigen.out w]
foreach l [eigen -fullGenLapack 5] { puts $f [format %.17g $l] }
close $f
