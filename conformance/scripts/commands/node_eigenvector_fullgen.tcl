# nodeEigenvector after eigen -fullGenLapack: shapes scaled to a largest component of 1
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0 -mass 1.0
node 3 0.0 -mass 2.0
node 4 0.0 -mass 1.5
fix 1 1
uniaxialMaterial Elastic 1 100.0
element zeroLength 1 1 2 -mat 1 -dir 1
element zeroLength 2 2 3 -mat 1 -dir 1
element zeroLength 3 3 4 -mat 1 -dir 1
set lam [eigen -fullGenLapack 3]
set f [open shapes.out w]
for {set m 1} {$m <= 3} {incr m} {
    set row {}
    foreach n {2 3 4} { lappend row [format %.17g [expr abs([nodeEigenvector $n $m 1])]] }
    puts $f $row
}
close $f
