# 3D two-column frame with a rigid floor diaphragm, eccentric lateral load
wipe
model basic -ndm 3 -ndf 6
node 1 0 0 0; node 2 6 0 0; node 3 6 4 0; node 4 0 4 0
node 5 0 0 3; node 6 6 0 3; node 7 6 4 3; node 8 0 4 3
node 9 3 2 3
foreach n {1 2 3 4} { fix $n 1 1 1 1 1 1 }
fix 9 0 0 1 1 1 0
rigidDiaphragm 3 9 5 6 7 8
geomTransf Linear 1 1 0 0
element elasticBeamColumn 1 1 5 0.16 30e6 12e6 3.6e-3 2.1e-3 2.1e-3 1
element elasticBeamColumn 2 2 6 0.16 30e6 12e6 3.6e-3 2.1e-3 2.1e-3 1
element elasticBeamColumn 3 3 7 0.25 30e6 12e6 6e-3 5e-3 5e-3 1
element elasticBeamColumn 4 4 8 0.16 30e6 12e6 3.6e-3 2.1e-3 2.1e-3 1
timeSeries Linear 1
pattern Plain 1 1 { load 9 100 30 0 0 0 20 }
recorder Node -file disp.out -time -precision 16 -node 5 6 7 8 9 -dof 1 2 6 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 3 4 -dof 1 2 6 reaction

constraints Transformation
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
