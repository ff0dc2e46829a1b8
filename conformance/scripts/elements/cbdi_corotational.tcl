# forceBeamColumnCBDI with the Corotational transformation (N, mm): a steel fiber column,
# one element with 4 Legendre points, under axial load and a lateral pushover to a large
# drift, then unloading past zero.
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 4000
fix 1 1 1 1
uniaxialMaterial Steel02 1 350.0 200000.0 0.02 18 0.925 0.15
section Fiber 1 {
    patch rect 1 2 1 -150 -100 -135 100
    patch rect 1 6 1 -135 -5 135 5
    patch rect 1 2 1 135 -100 150 100
}
geomTransf Corotational 1
beamIntegration Legendre 1 1 4
element forceBeamColumnCBDI 1 1 2 1 1
recorder Node -file top.out -time -precision 16 -node 2 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
recorder Element -file basic.out -time -precision 16 -ele 1 basicDeformation
recorder Element -file stress.out -time -precision 16 -ele 1 section 1 fiber 140 0 stress
recorder Element -file strain.out -time -precision 16 -ele 1 section 1 fiber 140 0 strain
timeSeries Linear 1
pattern Plain 1 1 { load 2 0 -3e5 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-8 30
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
loadConst -time 0.0
pattern Plain 2 1 { load 2 1 0 0 }
integrator DisplacementControl 2 1 10.0
analyze 20
integrator DisplacementControl 2 1 -10.0
analyze 30
