# modalDamping after eigen, then a transient run
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 3} {incr i} { node [expr $i+1] 0.0 [expr $i*3.0] }
fix 1 1 1 1
for {set i 2} {$i <= 4} {incr i} { mass $i 10.0 10.0 0.0 }
geomTransf Linear 1
for {set i 1} {$i <= 3} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.1 30e6 8e-4 1 }
eigen 3
modalDamping 0.05
timeSeries Trig 1 0.0 0.5 0.5 -factor 20.0
pattern Plain 1 1 { load 4 1.0 0.0 0.0 }
recorder Node -file disp.out -time -precision 16 -node 4 -dof 1 disp
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 100 0.01
