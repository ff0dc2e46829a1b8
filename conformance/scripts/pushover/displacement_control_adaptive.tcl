# pushover of a 2-story Steel01 shear frame under DisplacementControl with the adaptive increment (numIter dUmin dUmax)
wipe
model basic -ndm 1 -ndf 1
node 0 0.0
fix 0 1
node 1 0.0
node 2 0.0
uniaxialMaterial Steel01 1 100.0 1000.0 0.02
uniaxialMaterial Steel01 2 80.0 800.0 0.02
element zeroLength 1 0 1 -mat 1 -dir 1
element zeroLength 2 1 2 -mat 2 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 1 0.5; load 2 1.0 }
recorder Node -file disp.out -precision 16 -time -node 1 2 -dof 1 disp
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator DisplacementControl 2 1 0.01 2 0.005 0.05
analysis Static
analyze 5
