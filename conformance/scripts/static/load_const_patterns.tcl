# gravity held with loadConst -time 0, then a second pattern with a Constant series
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3; node 3 0 6
fix 1 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
element elasticBeamColumn 2 2 3 0.1 30e6 8e-4 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 0 -300 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
loadConst -time 0.0
timeSeries Constant 2 -factor 2.0
pattern Plain 2 2 { load 3 5 0 0; load 2 5 0 0 }
recorder Node -file disp.out -time -precision 16 -node 2 3 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 -dof 1 2 3 reaction
integrator LoadControl 1.0
analysis Static
analyze 3
