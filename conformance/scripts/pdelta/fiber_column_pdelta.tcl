# fiber column with PDelta under a large axial load, lateral push
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 2; node 3 0 4
fix 1 1 1 1
uniaxialMaterial Steel01 1 350000.0 200e6 0.01
section Fiber 1 {
    patch rect 1 10 1 -0.1 -0.1 0.1 0.1
}
geomTransf PDelta 1
beamIntegration Lobatto 1 1 5
element forceBeamColumn 1 1 2 1 1
element forceBeamColumn 2 2 3 1 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 0 -3000 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator LoadControl 0.25
analysis Static
analyze 4
loadConst -time 0.0
pattern Plain 2 1 { load 3 1 0 0 }
recorder Node -file top.out -time -precision 16 -node 3 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
integrator DisplacementControl 3 1 0.004
analyze 15
