wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3; node 3 4 3; node 4 4 0
fix 1 1 1 1; fix 4 1 1 1
mass 2 10 10 0; mass 3 10 10 0
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
element elasticBeamColumn 2 2 3 0.1 30e6 8e-4 1
element elasticBeamColumn 3 4 3 0.1 30e6 8e-4 1
timeSeries Trig 1 0.0 1.0 0.5 -factor 100.0
pattern Plain 1 1 { load 2 1.0 0.0 0.0 }

recorder EnvelopeNode -file env_disp.out -time -precision 16 -node 2 3 -dof 1 2 disp
recorder EnvelopeElement -file env_force.out -time -precision 16 -ele 1 localForce

constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 150 0.01
