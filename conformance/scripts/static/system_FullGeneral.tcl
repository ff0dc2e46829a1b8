# the same elastic frame solved with system FullGeneral
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 5 0; node 3 0 3; node 4 5 3; node 5 0 6; node 6 5 6
fix 1 1 1 1; fix 2 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 3 0.1 30e6 8e-4 1
element elasticBeamColumn 2 2 4 0.1 30e6 8e-4 1
element elasticBeamColumn 3 3 5 0.1 30e6 8e-4 1
element elasticBeamColumn 4 4 6 0.1 30e6 8e-4 1
element elasticBeamColumn 5 3 4 0.12 30e6 1.4e-3 1
element elasticBeamColumn 6 5 6 0.12 30e6 1.4e-3 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 10 -40 0; load 5 20 -40 0; load 6 0 -40 0 }
recorder Node -file disp.out -precision 16 -node 3 4 5 6 -dof 1 2 3 disp
constraints Plain
numberer RCM
system FullGeneral
test NormUnbalance 1e-10 10
algorithm Linear
integrator LoadControl 1.0
analysis Static
analyze 1
