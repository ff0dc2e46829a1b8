# shallow two-bar corotational truss under a vertical load (geometric nonlinearity)
wipe
model basic -ndm 2 -ndf 2
node 1 0 0; node 2 5 0.5; node 3 10 0
fix 1 1 1; fix 3 1 1
uniaxialMaterial Elastic 1 200e6
element corotTruss 1 1 2 0.001 1
element corotTruss 2 2 3 0.001 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 0 -100 }
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 2 disp
recorder Element -file force.out -time -precision 16 -ele 1 2 axialForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.1
analysis Static
analyze 10
