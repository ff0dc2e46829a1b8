# 3D cantilever with PDelta, axial load and biaxial lateral load
wipe
model basic -ndm 3 -ndf 6
node 1 0 0 0; node 2 0 0 2; node 3 0 0 4
fix 1 1 1 1 1 1 1
geomTransf PDelta 1 1 0 0
element elasticBeamColumn 1 1 2 0.01 200e6 80e6 1e-5 8e-6 6e-6 1
element elasticBeamColumn 2 2 3 0.01 200e6 80e6 1e-5 8e-6 6e-6 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 1.0 2.0 -60.0 0 0 0 }
recorder Node -file tip.out -time -precision 16 -node 3 -dof 1 2 3 4 5 6 disp
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 50
algorithm Newton
integrator LoadControl 0.1
analysis Static
analyze 10
