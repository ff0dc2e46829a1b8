# Elastic two-story frame in free vibration from a static push, damped by modalDamping with
# one ratio per mode of `eigen 4` (2 %, 5 %, 3 %, 4 %); sparse storage, so the tangent
# holds C only at the stored entries and Newton iterates to the residual with the full C.
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0; node 3 0 3.5; node 4 6 3.5; node 5 0 7; node 6 6 7
fix 1 1 1 1; fix 2 1 1 1
mass 3 40 40 0; mass 4 40 40 0; mass 5 30 30 0; mass 6 30 30 0
geomTransf Linear 1
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6} { element elasticBeamColumn $e $i $j 0.16 30e6 2.1e-3 1 }
element elasticBeamColumn 5 3 4 0.2 30e6 4e-3 1
element elasticBeamColumn 6 5 6 0.2 30e6 4e-3 1
timeSeries Linear 1
pattern Plain 1 1 { load 5 50 0 0; load 6 50 0 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
remove loadPattern 1
wipeAnalysis
setTime 0.0
set lambda [eigen 4]
modalDamping 0.02 0.05 0.03 0.04
recorder Node -file disp.out -time -precision 16 -node 3 5 -dof 1 2 disp
recorder Node -file vel.out -time -precision 16 -node 3 5 -dof 1 vel
constraints Plain
numberer Plain
system UmfPack
test NormDispIncr 1e-12 50
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 200 0.01
