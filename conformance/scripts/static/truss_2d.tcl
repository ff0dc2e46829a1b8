# three-bar truss, Elastic material, lifted by a vertical load
wipe
model basic -ndm 2 -ndf 2
node 1 0 0; node 2 2 0; node 3 5 0; node 4 2 3
fix 1 1 1; fix 2 1 1; fix 3 1 1
uniaxialMaterial Elastic 1 200e6
element truss 1 1 4 0.002 1
element truss 2 2 4 0.001 1
element truss 3 3 4 0.0015 1
timeSeries Linear 1
pattern Plain 1 1 { load 4 50 -120 }
recorder Node -file disp.out -time -precision 16 -node 4 -dof 1 2 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 3 -dof 1 2 reaction
recorder Element -file axial.out -time -precision 16 -ele 1 2 3 axialForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
