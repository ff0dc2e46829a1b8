# dispBeamColumn with HingeRadau (6 points, sections by role) and a 3D forceBeamColumn
# with HingeRadauTwo and an aggregated torsion, both under a lateral push
wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 0.0 1.5; node 3 0.0 3.0
fix 1 1 1 1
uniaxialMaterial Steel01 1 350000.0 200e6 0.02
section Fiber 1 {
    patch rect 1 12 1 -0.15 -0.1 0.15 0.1
}
section Elastic 2 200e6 0.06 4.5e-4
geomTransf Linear 1
beamIntegration HingeRadau 1 1 0.15 1 0.15 2
element dispBeamColumn 1 1 2 1 1
element dispBeamColumn 2 2 3 1 1
recorder Node -file top.out -time -precision 16 -node 3 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 -dof 1 2 3 reaction
recorder Element -file sec.out -time -precision 16 -ele 1 section 1 force
timeSeries Linear 1
pattern Plain 1 1 { load 3 1 0 0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator DisplacementControl 3 1 0.002
analysis Static
analyze 25
