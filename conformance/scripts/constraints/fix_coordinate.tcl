# fixX / fixY select the support nodes by coordinate
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 5 0; node 3 10 0; node 4 0 3; node 5 5 3; node 6 10 3
fixY 0.0 1 1 1
geomTransf Linear 1
foreach {e i j} {1 1 4 2 2 5 3 3 6} { element elasticBeamColumn $e $i $j 0.1 30e6 8e-4 1 }
foreach {e i j} {4 4 5 5 5 6} { element elasticBeamColumn $e $i $j 0.12 30e6 1.2e-3 1 }
timeSeries Linear 1
pattern Plain 1 1 { load 4 30 0 0; load 5 0 -60 0 }
recorder Node -file disp.out -time -precision 16 -node 4 5 6 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 3 -dof 1 2 3 reaction

constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
