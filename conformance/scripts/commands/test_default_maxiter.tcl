# test NormUnbalance tol with no maxIter: OpenSees's default of 10 iterations
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0
fix 1 1
uniaxialMaterial Steel02 1 1.0 100.0 0.01
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0 }
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
constraints Plain
numberer Plain
system BandGeneral
test NormUnbalance 1e-300
algorithm ModifiedNewton -initial
integrator LoadControl 1.05
analysis Static
set ok [analyze 1]
set f [open result.out w]
puts $f "$ok"
close $f
test NormDispIncr 1e-12
algorithm Newton
set ok [analyze 1]
set f [open result2.out w]
puts $f "$ok"
close $f
