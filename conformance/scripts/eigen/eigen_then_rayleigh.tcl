# Rayleigh factors from the first two eigenvalues, then a damped free vibration
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 3} {incr i} { node [expr $i+1] 0.0 [expr $i*3.0] }
fix 1 1 1 1
for {set i 2} {$i <= 4} {incr i} { mass $i 10.0 10.0 0.0 }
geomTransf Linear 1
for {set i 1} {$i <= 3} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.1 30e6 8e-4 1 }
set lam [eigen 2]
set w1 [expr sqrt([lindex $lam 0])]
set w2 [expr sqrt([lindex $lam 1])]
set z 0.05
set a0 [expr 2.0*$z*$w1*$w2/($w1+$w2)]
set a1 [expr 2.0*$z/($w1+$w2)]
rayleigh $a0 0.0 $a1 0.0
timeSeries Trig 1 0.0 0.3 0.3 -factor 20.0
pattern Plain 1 1 { load 4 1.0 0.0 0.0 }
recorder Node -file disp.out -time -precision 16 -node 2 3 4 -dof 1 disp
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 200 0.01

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
