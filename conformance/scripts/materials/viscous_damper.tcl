# ViscousDamper (Maxwell spring-dashpot, adaptive Dormand-Prince over the time step) in parallel with an elastic spring
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0 -mass 2.0
fix 1 1
uniaxialMaterial ViscousDamper 11 500.0 10.0 0.5
uniaxialMaterial Elastic 12 400.0
uniaxialMaterial Parallel 1 11 12
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Trig 1 0.0 1.0 0.5 -factor 50.0
pattern Plain 1 1 { load 2 1.0 }
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
recorder Node -file vel.out -time -precision 16 -node 2 -dof 1 vel
recorder Element -file force.out -time -precision 16 -ele 1 force
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 50
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 300 0.01
