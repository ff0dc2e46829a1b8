wipe
model basic -ndm 2 -ndf 3

uniaxialMaterial Concrete02 1 -40000.0 -0.003 -30000.0 -0.015 0.1 3000.0 2e6
uniaxialMaterial Concrete02 2 -30000.0 -0.002 -6000.0 -0.005 0.1 2500.0 1.5e6
uniaxialMaterial Steel02 3 450000.0 200e6 0.008 20 0.925 0.15
section Fiber 1 {
    patch circ 1 12 4 0.0 0.0 0.0 0.25 0.0 360.0
    patch circ 2 12 1 0.0 0.0 0.25 0.3 0.0 360.0
    layer circ 3 10 0.0004 0.0 0.0 0.25
}
node 1 0.0 0.0
node 2 0.0 0.0
fix 1 1 1 1
fix 2 0 1 0
element zeroLengthSection 1 1 2 1
recorder Node -file curvature.out -time -precision 16 -node 2 -dof 1 3 disp
recorder Element -file moment.out -time -precision 16 -ele 1 force

timeSeries Linear 1
pattern Plain 1 1 { load 2 -1500.0 0.0 0.0 }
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
integrator DisplacementControl 2 3 0.0002
analyze 50
