# recorder Node/Element -load: OpenSees reads it as -time
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3
fix 1 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 10.0 -50.0 0.0 }
recorder Node -file disp.out -load -precision 16 -node 2 -dof 1 2 3 disp
recorder Element -file force.out -load -precision 16 -ele 1 localForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.25
analysis Static
analyze 4
