# one-bay 3D frame with vecxz orientations, lateral and torsional loading
wipe
model basic -ndm 3 -ndf 6
node 1 0 0 0; node 2 5 0 0; node 3 5 4 0; node 4 0 4 0
node 5 0 0 3; node 6 5 0 3; node 7 5 4 3; node 8 0 4 3
foreach n {1 2 3 4} { fix $n 1 1 1 1 1 1 }
geomTransf Linear 1 1 0 0
geomTransf Linear 2 0 0 1
foreach {e i j} {1 1 5 2 2 6 3 3 7 4 4 8} { element elasticBeamColumn $e $i $j 0.16 30e6 12e6 3.6e-3 2.1e-3 2.1e-3 1 }
foreach {e i j} {5 5 6 6 6 7 7 7 8 8 8 5} { element elasticBeamColumn $e $i $j 0.2 30e6 12e6 4e-3 1.5e-3 4.2e-3 2 }
timeSeries Linear 1
pattern Plain 1 1 {
    load 5 20 0 -50 0 0 0
    load 6 20 5 -50 0 0 0
    load 7 0 10 -50 0 0 3
    load 8 0 0 -50 0 0 0
}
recorder Node -file disp.out -time -precision 16 -nodeRange 5 8 -dof 1 2 3 4 5 6 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 3 4 -dof 1 2 3 4 5 6 reaction
recorder Element -file force.out -precision 16 -ele 1 5 localForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
