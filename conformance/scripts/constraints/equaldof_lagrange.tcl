# two-story frame with an axially rigid floor by equalDOF (constraints Lagrange)
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0; node 3 0 3; node 4 6 3; node 5 0 6; node 6 6 6
fix 1 1 1 1; fix 2 1 1 1
equalDOF 3 4 1
equalDOF 5 6 1
geomTransf Linear 1
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6} { element elasticBeamColumn $e $i $j 0.16 30e6 2.1e-3 1 }
element elasticBeamColumn 5 3 4 0.2 30e6 4e-3 1
element elasticBeamColumn 6 5 6 0.2 30e6 4e-3 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 20 -50 0; load 5 40 -50 0; load 6 0 -50 0 }
recorder Node -file disp.out -time -precision 16 -node 3 4 5 6 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 -dof 1 2 3 reaction

constraints Lagrange
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
