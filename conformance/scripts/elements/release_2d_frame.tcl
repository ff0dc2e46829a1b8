# portal frame with a pinned-end beam (-release 3) and a propped column (-releasez 1),
# gravity then lateral load, and a released beam with the consistent mass in an eigen run
wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 6.0 0.0; node 3 0.0 3.5; node 4 6.0 3.5; node 5 3.0 3.5
fix 1 1 1 1; fix 2 1 1 1
geomTransf Linear 1
geomTransf PDelta 2
element elasticBeamColumn 1 1 3 0.09 30e6 6.75e-4 2
element elasticBeamColumn 2 2 4 0.09 30e6 6.75e-4 2 -releasez 0
element elasticBeamColumn 3 3 5 0.06 30e6 8.0e-4 1 -release 1
element elasticBeamColumn 4 5 4 0.06 30e6 8.0e-4 1 -release 2
recorder Node -file disp.out -time -precision 16 -node 3 4 5 -dof 1 2 3 disp
recorder Node -file react.out -time -precision 16 -node 1 2 -dof 1 2 3 reaction
recorder Element -file force.out -time -precision 16 -ele 1 2 localForce
recorder Element -file beam.out -time -precision 16 -ele 3 4 force
timeSeries Linear 1
pattern Plain 1 1 { load 5 0.0 -80.0 6.0; load 3 0.0 -40.0 3.0; load 4 0.0 -40.0 -2.0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 20
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
loadConst -time 0.0
pattern Plain 2 1 { load 3 10.0 0.0 0.0 }
integrator LoadControl 0.25
analyze 4
