wipe
model basic -ndm 2 -ndf 3

uniaxialMaterial Concrete01 1 -30000.0 -0.002 -6000.0 -0.005
uniaxialMaterial Steel01 2 400000.0 200e6 0.015
section Fiber 1 {
    patch quad 1 12 1 -0.25 -0.15 0.25 -0.15 0.25 0.15 -0.25 0.15
    layer straight 2 4 0.0005 -0.21 0.11 -0.21 -0.11
    layer straight 2 4 0.0005 0.21 0.11 0.21 -0.11
}
node 1 0.0 0.0
node 2 0.0 0.0
fix 1 1 1 1
fix 2 0 1 0
element zeroLengthSection 1 1 2 1
recorder Node -file curvature.out -time -precision 16 -node 2 -dof 1 3 disp
recorder Element -file moment.out -time -precision 16 -ele 1 force

timeSeries Linear 1
pattern Plain 1 1 { load 2 -900.0 0.0 0.0 }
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
integrator DisplacementControl 2 3 0.00015
analyze 50
