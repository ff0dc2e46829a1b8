# settlement of a support imposed with sp in a Plain pattern
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 4 0; node 3 8 0
fix 1 1 1 1; fix 2 0 1 0; fix 3 0 1 0
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.05 200e6 2e-4 1
element elasticBeamColumn 2 2 3 0.05 200e6 2e-4 1
timeSeries Linear 1
pattern Plain 1 1 {
    sp 3 2 -0.01
    load 2 0 -20 0
}
recorder Node -file disp.out -time -precision 16 -node 2 3 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 3 -dof 2 reaction
constraints Transformation
numberer RCM
system UmfPack
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.2
analysis Static
analyze 5
