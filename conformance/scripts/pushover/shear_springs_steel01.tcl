# three-story shear building of Steel01 zeroLength springs pushed by a triangular load
wipe
model basic -ndm 1 -ndf 1
for {set i 1} {$i <= 4} {incr i} { node $i 0.0 }
fix 1 1
uniaxialMaterial Steel01 1 300.0 20000.0 0.05
uniaxialMaterial Steel01 2 250.0 16000.0 0.05
uniaxialMaterial Steel01 3 180.0 12000.0 0.05
for {set i 1} {$i <= 3} {incr i} { element zeroLength $i $i [expr $i+1] -mat $i -dir 1 }
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0; load 3 2.0; load 4 3.0 }
recorder Node -file disp.out -time -precision 16 -node 2 3 4 -dof 1 disp
recorder Element -file spring.out -time -precision 16 -ele 1 2 3 force
constraints Plain
numberer Plain
system BandGeneral
test NormUnbalance 1e-9 30
algorithm Newton
integrator DisplacementControl 4 1 0.001
analysis Static
analyze 60
