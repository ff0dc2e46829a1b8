# simply supported beam with distributed (lumped) element mass: -mass
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 8} {incr i} { node [expr $i+1] [expr $i*1.0] 0.0 }
fix 1 1 1 0; fix 9 0 1 0
geomTransf Linear 1
for {set i 1} {$i <= 8} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.05 200e6 2e-4 1 -mass 0.4 }
set lam [eigen 4]

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
