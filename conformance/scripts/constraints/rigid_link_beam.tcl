# a column with a rigid offset arm (rigidLink beam) loaded at the arm's end
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3; node 3 1.5 3
fix 1 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
rigidLink beam 2 3
timeSeries Linear 1
pattern Plain 1 1 { load 3 5 -40 0 }
recorder Node -file disp.out -time -precision 16 -node 2 3 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 -dof 1 2 3 reaction

constraints Transformation
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
