# forceBeamColumnCBDI: RC fiber cantilever (N, mm) under constant axial load and a lateral
# displacement-controlled pushover, Linear transformation: the element-level P-small-delta
# of the curvature-based displacement interpolation is the only geometric effect.
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 1500; node 3 0 3000
fix 1 1 1 1
uniaxialMaterial Concrete02 1 -34.0 -0.0025 -24.0 -0.012 0.1 2.5 1500.0
uniaxialMaterial Concrete01 2 -28.0 -0.002 -5.0 -0.006
uniaxialMaterial Steel02 3 420.0 200000.0 0.01 18 0.925 0.15
section Fiber 1 {
    patch rect 1 8 1 -160 -160 160 160
    patch rect 2 2 1 -200 -200 -160 200
    patch rect 2 2 1 160 -200 200 200
    layer straight 3 3 491 -160 160 -160 -160
    layer straight 3 3 491 160 160 160 -160
}
geomTransf Linear 1
beamIntegration Lobatto 1 1 5
element forceBeamColumnCBDI 1 1 2 1 1
element forceBeamColumnCBDI 2 2 3 1 1
recorder Node -file top.out -time -precision 16 -node 3 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
recorder Element -file local.out -time -precision 16 -ele 1 localForce
recorder Element -file secforce.out -time -precision 16 -ele 1 section 1 force
recorder Element -file secdef.out -time -precision 16 -ele 1 section 3 deformation
timeSeries Linear 1
pattern Plain 1 1 { load 3 0 -1.2e6 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-8 30
algorithm Newton
integrator LoadControl 0.25
analysis Static
analyze 4
loadConst -time 0.0
pattern Plain 2 1 { load 3 1 0 0 }
integrator DisplacementControl 3 1 2.0
analyze 14
