# nodeEigenvector after eigen: mass-normalised shapes (sign fixed by the top node)
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 3} {incr i} { node [expr $i+1] 0.0 [expr $i*3.0] }
fix 1 1 1 1
for {set i 2} {$i <= 4} {incr i} { mass $i 10.0 10.0 0.05 }
geomTransf Linear 1
for {set i 1} {$i <= 3} {incr i} { element elasticBeamColumn $i $i [expr $i+1] 0.1 30e6 8e-4 1 }
set lam [eigen 3]
set f [open shapes.out w]
for {set m 1} {$m <= 3} {incr m} {
    set s [expr [nodeEigenvector 4 $m 1] < 0 ? -1.0 : 1.0]
    set row {}
    for {set n 2} {$n <= 4} {incr n} {
        foreach v [nodeEigenvector $n $m] { lappend row [format %.17g [expr $s*$v]] }
    }
    puts $f $row
}
close $f
