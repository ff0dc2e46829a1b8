# pset, getPID, getNP and initialize as parallel-ready scripts use them
wipe
pset E 30e6
pset P -50.0
set pid [getPID]
set np [getNP]
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3
fix 1 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 $E 8e-4 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 10.0 $P 0.0 }
if {$pid == 0} {
    recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 2 3 disp
}
set f [open procs.out w]
puts $f "$pid $np"
close $f
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl [expr 1.0/$np/4.0]
analysis Static
initialize
analyze 4
