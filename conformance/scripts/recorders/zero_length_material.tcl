wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 0
fix 1 1 1 1; fix 2 0 0 1
mass 2 1.0 1.0 0
uniaxialMaterial Steel01 1 10.0 100.0 0.05
uniaxialMaterial Elastic 2 80.0
element zeroLength 1 1 2 -mat 1 2 -dir 1 2
timeSeries Trig 1 0.0 1.0 0.5 -factor 20.0
pattern Plain 1 1 { load 2 1.0 0.5 0 }
recorder Element -file force.out -time -precision 16 -ele 1 force
recorder Element -file def.out -time -precision 16 -ele 1 deformation
recorder Element -file m1.out -time -precision 16 -ele 1 material 1 stress
recorder Element -file m2.out -time -precision 16 -ele 1 material 2 strain

constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 40
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 100 0.01
