# truss tower with -rho mass
wipe
model basic -ndm 2 -ndf 2
node 1 0 0; node 2 2 0; node 3 0 3; node 4 2 3; node 5 0 6; node 6 2 6
fix 1 1 1; fix 2 1 1
uniaxialMaterial Elastic 1 200e6
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6 5 3 4 6 5 6 7 1 4 8 3 6} { element truss $e $i $j 0.001 1 -rho 7.85 }
mass 5 1.0 1.0; mass 6 1.0 1.0
set lam [eigen 3]

set f [open eigen.out w]
foreach l $lam { puts $f [format %.17g $l] }
close $f
set f [open periods.out w]
foreach l $lam { puts $f [format %.17g [expr 2.0*acos(-1.0)/sqrt($l)]] }
close $f
