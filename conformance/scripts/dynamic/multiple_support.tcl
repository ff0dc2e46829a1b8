# two-span beam with supports moving out of phase (MultipleSupport, imposedMotion)
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 5 0; node 3 10 0; node 4 2.5 0; node 5 7.5 0
fix 1 1 1 0; fix 2 0 1 0; fix 3 0 1 0
mass 4 10 10 0; mass 5 10 10 0
geomTransf Linear 1
element elasticBeamColumn 1 1 4 0.05 200e6 2e-4 1
element elasticBeamColumn 2 4 2 0.05 200e6 2e-4 1
element elasticBeamColumn 3 2 5 0.05 200e6 2e-4 1
element elasticBeamColumn 4 5 3 0.05 200e6 2e-4 1
timeSeries Trig 1 0.0 1.0 0.5 -factor 0.01
timeSeries Trig 2 0.1 1.1 0.5 -factor 0.01
pattern MultipleSupport 1 {
    groundMotion 1 Plain -disp 1
    groundMotion 2 Plain -disp 2
    imposedMotion 2 2 1
    imposedMotion 3 2 2
}
recorder Node -file disp.out -time -precision 16 -node 2 3 4 5 -dof 2 disp
recorder Node -file rot.out -time -precision 16 -node 1 2 3 -dof 3 disp
constraints Transformation
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 150 0.01
