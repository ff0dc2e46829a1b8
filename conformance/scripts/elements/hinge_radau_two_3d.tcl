# 3D cantilever: forceBeamColumn with HingeRadauTwo, fiber hinges with an aggregated
# torsion, elastic 3D interior section; biaxial push
wipe
model basic -ndm 3 -ndf 6
node 1 0.0 0.0 0.0; node 2 0.0 0.0 3.0
fix 1 1 1 1 1 1 1
uniaxialMaterial Steel01 1 350000.0 200e6 0.02
uniaxialMaterial Elastic 2 1.0e5
section Fiber 1 -GJ 1.0e4 {
    patch rect 1 8 8 -0.15 -0.1 0.15 0.1
}
section Elastic 2 200e6 0.06 4.5e-4 2.0e-4 80e6 3.0e-4
geomTransf Linear 1 1 0 0
beamIntegration HingeRadauTwo 1 1 0.3 1 0.3 2
element forceBeamColumn 1 1 2 1 1
recorder Node -file top.out -time -precision 16 -node 2 -dof 1 2 3 4 5 6 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 4 5 6 reaction
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0 0.6 0 0 0 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator DisplacementControl 2 1 0.002
analysis Static
analyze 25
