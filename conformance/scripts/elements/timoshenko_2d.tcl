# deep cantilever of ElasticTimoshenkoBeam (shear deformation matters), Linear and PDelta
wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 0.0 1.0; node 3 0.0 2.0; node 4 1.5 2.0
node 11 3.0 0.0; node 12 3.0 1.0; node 13 3.0 2.0
fix 1 1 1 1; fix 11 1 1 1
geomTransf Linear 1
geomTransf PDelta 2
element ElasticTimoshenkoBeam 1 1 2 30e6 12.5e6 0.3 0.009 0.25 1
element ElasticTimoshenkoBeam 2 2 3 30e6 12.5e6 0.3 0.009 0.25 1
element elasticTimoshenkoBeam 3 3 4 30e6 12.5e6 0.2 0.004 0.16 1
element ElasticTimoshenkoBeam 4 11 12 30e6 12.5e6 0.3 0.009 0.25 2
element ElasticTimoshenkoBeam 5 12 13 30e6 12.5e6 0.3 0.009 0.25 2
recorder Node -file disp.out -time -precision 16 -node 3 4 13 -dof 1 2 3 disp
recorder Node -file react.out -time -precision 16 -node 1 11 -dof 1 2 3 reaction
recorder Element -file force.out -time -precision 16 -ele 1 3 4 force
recorder Element -file local.out -time -precision 16 -ele 1 3 5 localForce
timeSeries Linear 1
pattern Plain 1 1 { load 4 20.0 -30.0 5.0; load 13 50.0 -3000.0 2.0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.2
analysis Static
analyze 5
