# cantilever with Corotational transformation under a large tip load
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 6} {incr i} { node [expr $i+1] [expr $i*0.5] 0.0 }
fix 1 1 1 1
geomTransf Corotational 1
for {set i 1} {$i <= 6} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.01 200e6 1e-6 1 }
timeSeries Linear 1
pattern Plain 1 1 { load 7 0 -2.0 0 }
recorder Node -file tip.out -time -precision 16 -node 7 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.1
analysis Static
analyze 10
