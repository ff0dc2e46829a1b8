# 3D cantilever of forceBeamColumn with a fiber section and -GJ, biaxial push
wipe
model basic -ndm 3 -ndf 6
node 1 0 0 0; node 2 0 0 3
fix 1 1 1 1 1 1 1
uniaxialMaterial Steel01 1 400000.0 200e6 0.01
uniaxialMaterial Concrete01 2 -30000.0 -0.002 -6000.0 -0.005
section Fiber 1 -GJ 1.0e5 {
    patch rect 2 8 8 -0.2 -0.2 0.2 0.2
    layer straight 1 3 0.0005 -0.16 0.16 0.16 0.16
    layer straight 1 3 0.0005 -0.16 -0.16 0.16 -0.16
}
geomTransf Linear 1 1 0 0
beamIntegration Lobatto 1 1 5
element forceBeamColumn 1 1 2 1 1
recorder Node -file top.out -time -precision 16 -node 2 -dof 1 2 3 4 5 6 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 4 5 6 reaction
timeSeries Linear 1
pattern Plain 1 1 { load 2 0 0 -500 0 0 0 }
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
loadConst -time 0.0
pattern Plain 2 1 { load 2 1.0 0.6 0 0 0 0.1 }
integrator DisplacementControl 2 1 0.002
analyze 15
