# RC cantilever column, forceBeamColumn with beamIntegration HingeRadau (Scott & Fenves
# 2006): fiber hinges at both ends, elastic interior; gravity then a displacement-controlled
# push to about 3 % drift
wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 0.0 3.0
fix 1 1 1 1
uniaxialMaterial Concrete01 1 -30000.0 -0.002 -6000.0 -0.005
uniaxialMaterial Steel02 2 420000.0 200e6 0.01 18 0.925 0.15
section Fiber 1 {
    patch rect 1 10 1 -0.2 -0.2 0.2 0.2
    layer straight 2 3 0.000491 -0.16 0.16 -0.16 -0.16
    layer straight 2 3 0.000491 0.16 0.16 0.16 -0.16
}
section Fiber 2 {
    patch rect 1 10 1 -0.2 -0.2 0.2 0.2
    layer straight 2 3 0.000314 -0.16 0.16 -0.16 -0.16
    layer straight 2 3 0.000314 0.16 0.16 0.16 -0.16
}
section Elastic 3 27e6 0.16 0.0016
geomTransf Linear 1
beamIntegration HingeRadau 1 1 0.4 2 0.25 3
element forceBeamColumn 1 1 2 1 1
recorder Node -file top.out -time -precision 16 -node 2 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
recorder Element -file sec1.out -time -precision 16 -ele 1 section 1 deformation
recorder Element -file sec2.out -time -precision 16 -ele 1 section 2 force
set f [open points.out w]
puts $f [eleResponse 1 integrationPoints]
puts $f [eleResponse 1 integrationWeights]
close $f
timeSeries Linear 1
pattern Plain 1 1 { load 2 0 -500 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator LoadControl 0.25
analysis Static
analyze 4
loadConst -time 0.0
pattern Plain 2 1 { load 2 1 0 0 }
integrator DisplacementControl 2 1 0.003
analyze 30
