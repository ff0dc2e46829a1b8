wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3.0
fix 1 1 1 1
mass 2 50 50 0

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
element forceBeamColumn 1 1 2 1 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 0 -800 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 25
algorithm Newton
integrator LoadControl 0.1
analysis Static
analyze 10
loadConst -time 0.0

timeSeries Linear 2
pattern Plain 2 2 { load 2 1 0 0 }
recorder Node -file top.out -time -precision 16 -node 2 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction

test EnergyIncr 1e-16 100
algorithm Newton -initial
integrator DisplacementControl 2 1 0.003
analyze 15
