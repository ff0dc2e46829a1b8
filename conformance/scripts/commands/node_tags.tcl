# getNodeTags / getEleTags, and nodeDisp without a dof (the node's list)
wipe
model basic -ndm 2 -ndf 3
node 5 0 0; node 2 0 3; node 9 4 3
fix 5 1 1 1
geomTransf Linear 1
element elasticBeamColumn 7 5 2 0.1 30e6 8e-4 1
element elasticBeamColumn 3 2 9 0.1 30e6 8e-4 1
timeSeries Linear 1
pattern Plain 1 1 { load 9 2.0 -5.0 0.0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
set f [open tags.out w]
puts $f [getNodeTags]
puts $f [getEleTags]
foreach n [getNodeTags] {
    set row {}
    foreach v [nodeDisp $n] { lappend row [format %.17g $v] }
    puts $f $row
}
close $f
