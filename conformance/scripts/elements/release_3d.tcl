# 3D frame member with -releasez and -releasey (OpenSees 3.7 ElasticBeam3d; OpenSeesRT
# 0.1.32 ignores both options)
wipe
model basic -ndm 3 -ndf 6
node 1 0.0 0.0 0.0; node 2 4.0 0.0 0.0; node 3 4.0 0.0 3.0
fix 1 1 1 1 1 1 1; fix 3 1 1 1 1 1 1
geomTransf Linear 1 0 0 1
geomTransf Linear 2 1 0 0
element elasticBeamColumn 1 1 2 0.01 200e6 80e6 2e-4 1e-4 3e-4 1 -releasez 2
element elasticBeamColumn 2 2 3 0.01 200e6 80e6 2e-4 1e-4 3e-4 2 -releasey 1
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 2 3 4 5 6 disp
recorder Element -file force.out -time -precision 16 -ele 1 2 localForce
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0 5.0 -3.0 0.5 2.0 4.0 }
constraints Plain
numberer Plain
system FullGeneral
test NormDispIncr 1e-12 20
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
