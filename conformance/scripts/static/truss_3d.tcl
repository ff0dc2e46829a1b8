# tripod space truss
wipe
model basic -ndm 3 -ndf 3
node 1 0 0 0; node 2 4 0 0; node 3 2 3.5 0; node 4 2 1.2 3
fix 1 1 1 1; fix 2 1 1 1; fix 3 1 1 1
uniaxialMaterial Elastic 1 70e6
element truss 1 1 4 0.001 1
element truss 2 2 4 0.001 1
element truss 3 3 4 0.0012 1
timeSeries Linear 1
pattern Plain 1 1 { load 4 10 -5 -40 }
recorder Node -file disp.out -time -precision 16 -node 4 -dof 1 2 3 disp
recorder Node -file reac.out -precision 16 -node 1 2 3 -dof 1 2 3 reaction
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
