wipe
model basic -ndm 2 -ndf 3
section Elastic 1 30e6 0.16 2.13e-3
node 1 0.0 0.0
node 2 0.0 0.0
fix 1 1 1 1
fix 2 0 1 0
element zeroLengthSection 1 1 2 1
recorder Node -file curvature.out -time -precision 16 -node 2 -dof 1 3 disp
recorder Element -file moment.out -time -precision 16 -ele 1 force

timeSeries Linear 1
pattern Plain 1 1 { load 2 -500.0 0.0 0.0 }
constraints Plain
numberer Plain
system BandGeneral
test NormUnbalance 1e-9 30
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
loadConst -time 0.0
timeSeries Linear 2
pattern Plain 2 2 { load 2 0.0 0.0 1.0 }
integrator DisplacementControl 2 3 0.0001
analyze 10
