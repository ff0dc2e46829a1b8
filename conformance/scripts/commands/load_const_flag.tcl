# a load with -const keeps factor 1 while the rest of its pattern follows the series
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3; node 3 0 6
fix 1 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
element elasticBeamColumn 2 2 3 0.1 30e6 8e-4 1
timeSeries Linear 1
pattern Plain 1 1 {
    load 3 0.0 -100.0 0.0 -const
    load 3 5.0 0.0 0.0
    load 2 0.0 0.0 2.0 -const
}
recorder Node -file disp.out -time -precision 16 -node 2 3 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 -dof 1 2 3 reaction
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.25
analysis Static
analyze 4
