# shear frame with rigid floors (equalDOF) under ground motion
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0; node 3 0 3; node 4 6 3; node 5 0 6; node 6 6 6
fix 1 1 1 1; fix 2 1 1 1
mass 3 20 0 0; mass 4 20 0 0; mass 5 15 0 0; mass 6 15 0 0
equalDOF 3 4 1
equalDOF 5 6 1
geomTransf Linear 1
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6} { element elasticBeamColumn $e $i $j 0.16 30e6 2.1e-3 1 }
element elasticBeamColumn 5 3 4 0.2 30e6 4e-3 1
element elasticBeamColumn 6 5 6 0.2 30e6 4e-3 1
timeSeries Trig 1 0.0 1.0 0.4 -factor 3.0
pattern UniformExcitation 1 1 -accel 1
rayleigh 0.3 0.0 0.0 0.002
recorder Node -file disp.out -time -precision 16 -node 3 4 5 6 -dof 1 3 disp
constraints Transformation
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 150 0.01
