# 3D Timoshenko frame (Linear), static then eigen with the consistent mass
wipe
model basic -ndm 3 -ndf 6
node 1 0.0 0.0 0.0; node 2 0.0 0.0 2.5; node 3 3.0 0.0 2.5; node 4 3.0 2.0 2.5
fix 1 1 1 1 1 1 1; fix 4 1 1 1 1 1 1
geomTransf Linear 1 1 0 0
geomTransf Linear 2 0 0 1
element ElasticTimoshenkoBeam 1 1 2 30e6 12.5e6 0.24 0.004 0.0032 0.0018 0.2 0.2 1 -mass 0.6 -cMass
element ElasticTimoshenkoBeam 2 2 3 30e6 12.5e6 0.18 0.002 0.0009 0.0024 0.15 0.15 2 -mass 0.45 -cMass
element ElasticTimoshenkoBeam 3 3 4 30e6 12.5e6 0.18 0.002 0.0009 0.0024 0.15 0.15 2 -mass 0.45
recorder Node -file disp.out -time -precision 16 -node 2 3 -dof 1 2 3 4 5 6 disp
recorder Element -file force.out -time -precision 16 -ele 1 2 3 localForce
recorder Element -file gforce.out -time -precision 16 -ele 2 force
timeSeries Linear 1
pattern Plain 1 1 { load 3 10.0 -6.0 -20.0 1.0 2.0 -3.0; load 2 4.0 8.0 0.0 0.0 0.0 0.0 }
constraints Plain
numberer Plain
system FullGeneral
test NormDispIncr 1e-12 20
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
set f [open eigen.out w]
foreach l [eigen -fullGenLapack 5] { puts $f [format %.17g $l] }
close $f
