# forceBeamColumn with an Elastic section: the exact elastic cantilever
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 2.5; node 3 0 5
fix 1 1 1 1
section Elastic 1 30e6 0.09 6.75e-4
geomTransf Linear 1
beamIntegration Lobatto 1 1 5
element forceBeamColumn 1 1 2 1 1
element forceBeamColumn 2 2 3 1 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 10 -100 5 }
recorder Node -file disp.out -time -precision 16 -node 2 3 -dof 1 2 3 disp
recorder Element -file force.out -time -precision 16 -ele 1 2 localForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
