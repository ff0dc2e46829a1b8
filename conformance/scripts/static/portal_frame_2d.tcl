# portal frame: gravity on the beam nodes and a lateral load, elastic members
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0; node 3 0 4; node 4 6 4; node 5 3 4
fix 1 1 1 1; fix 2 1 1 0
geomTransf Linear 1
geomTransf Linear 2
element elasticBeamColumn 1 1 3 0.09 25e6 6.75e-4 1
element elasticBeamColumn 2 2 4 0.09 25e6 6.75e-4 1
element elasticBeamColumn 3 3 5 0.12 25e6 1.6e-3 2
element elasticBeamColumn 4 5 4 0.12 25e6 1.6e-3 2
timeSeries Linear 1
pattern Plain 1 1 {
    load 3 0 -100 0
    load 4 0 -100 0
    load 5 25 -200 0
}
recorder Node -file disp.out -time -precision 16 -node 3 4 5 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 -dof 1 2 3 reaction
recorder Element -file force.out -time -precision 16 -ele 1 2 3 4 globalForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.25
analysis Static
analyze 4
