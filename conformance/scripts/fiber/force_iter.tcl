# force_lobatto.tcl with the element iteration controls given: `-iter maxIter tol` (new syntax) and the old syntax with `-integration` and `-iter`
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 1.5; node 3 0 3.0
fix 1 1 1 1

# RC section 0.4 x 0.4 m: confined core Concrete02, cover Concrete01, Steel02 bars
uniaxialMaterial Concrete02 1 -34000.0 -0.0025 -24000.0 -0.012 0.1 2500.0 1.5e6
uniaxialMaterial Concrete01 2 -28000.0 -0.002 -5000.0 -0.006
uniaxialMaterial Steel02 3 420000.0 200e6 0.01 18 0.925 0.15
section Fiber 1 {
    patch rect 1 8 1 -0.16 -0.16 0.16 0.16
    patch rect 2 10 1 -0.2 0.16 0.2 0.2
    patch rect 2 10 1 -0.2 -0.2 0.2 -0.16
    patch rect 2 1 1 -0.2 -0.16 -0.16 0.16
    patch rect 2 1 1 0.16 -0.16 0.2 0.16
    layer straight 3 3 0.000491 -0.16 0.16 -0.16 -0.16
    layer straight 3 2 0.000491 0.0 0.16 0.0 -0.16
    layer straight 3 3 0.000491 0.16 0.16 0.16 -0.16
}
geomTransf Linear 1
beamIntegration Lobatto 1 1 5
element forceBeamColumn 1 1 2 1 1 -iter 25 1e-14
element forceBeamColumn 2 2 3 1 1 -iter 30 1e-13
recorder Node -file top.out -time -precision 16 -node 3 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
recorder Element -file secforce.out -time -precision 16 -ele 1 section 1 force
recorder Element -file secdef.out -time -precision 16 -ele 1 section 1 deformation
recorder Element -file steel.out -time -precision 16 -ele 1 section 1 fiber 0.16 0.16 stress
recorder Element -file conc.out -time -precision 16 -ele 1 section 1 fiber -0.18 0.0 strain
timeSeries Linear 1
pattern Plain 1 1 { load 3 0 -600 0 }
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
integrator DisplacementControl 3 1 0.002
analyze 20
