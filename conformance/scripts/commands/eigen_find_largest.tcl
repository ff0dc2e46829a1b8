# eigen -findLargest on a chain with every DOF massed
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0 -mass 1.0
node 3 0.0 -mass 2.0
node 4 0.0 -mass 1.5
node 5 0.0 -mass 1.0
fix 1 1
uniaxialMaterial Elastic 1 100.0
uniaxialMaterial Elastic 2 80.0
element zeroLength 1 1 2 -mat 1 -dir 1
element zeroLength 2 2 3 -mat 2 -dir 1
element zeroLength 3 3 4 -mat 1 -dir 1
element zeroLength 4 4 5 -mat 2 -dir 1
set f [open eigen.out w]
foreach l [eigen -findLargest 2] { puts $f [format %.17g $l] }
foreach l [eigen 2] { puts $f [format %.17g $l] }
close $f
