# cantilever column, 10 elements, PDelta: axial 148.0 and lateral 2.0 applied together
wipe
model basic -ndm 2 -ndf 3
set L 4.0
for {set i 0} {$i <= 10} {incr i} { node [expr $i+1] 0.0 [expr $i*$L/10] }
fix 1 1 1 1
geomTransf PDelta 1
for {set i 1} {$i <= 10} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.01 200e6 8e-6 1 }
timeSeries Linear 1
pattern Plain 1 1 { load [expr 10+1] 2.0 -148.0 0.0 }
recorder Node -file tip.out -time -precision 16 -node [expr 10+1] -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 50
algorithm Newton
integrator LoadControl [expr 1.0/10]
analysis Static
analyze 10
