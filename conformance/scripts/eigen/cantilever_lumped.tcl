# cantilever with lumped masses: first three eigenvalues
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 5} {incr i} { node [expr $i+1] 0.0 [expr $i*1.2] }
fix 1 1 1 1
for {set i 2} {$i <= 6} {incr i} { mass $i 2.0 2.0 0.01 }
geomTransf Linear 1
for {set i 1} {$i <= 5} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.1 30e6 8e-4 1 }
set lam [eigen 3]

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
