# elastic cantilever, 4 elements, tip load and moment in 10 load steps
wipe
model basic -ndm 2 -ndf 3
set L 3.0
for {set i 0} {$i <= 4} {incr i} { node [expr $i+1] 0.0 [expr $i*$L/4.0] }
fix 1 1 1 1
geomTransf Linear 1
for {set i 1} {$i <= 4} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.04 30e6 1.2e-4 1 }
timeSeries Linear 1
pattern Plain 1 1 {
    load 5 12.0 -50.0 4.0
}
recorder Node -file tip.out -time -precision 16 -node 5 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
recorder Node -file all.out -precision 16 -nodeRange 2 5 -dof 1 3 disp
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 25
algorithm Newton
integrator LoadControl 0.1
analysis Static
analyze 10
