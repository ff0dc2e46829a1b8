# steel portal frame, Steel01 fiber I-sections, dispBeamColumn, pushover
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 5 0; node 3 0 3.5; node 4 5 3.5
fix 1 1 1 1; fix 2 1 1 1
uniaxialMaterial Steel01 1 355000.0 210e6 0.02
section Fiber 1 {
    patch rect 1 2 1 -0.15 -0.1 -0.135 0.1
    patch rect 1 8 1 -0.135 -0.005 0.135 0.005
    patch rect 1 2 1 0.135 -0.1 0.15 0.1
}
section Fiber 2 {
    patch rect 1 2 1 -0.2 -0.1 -0.185 0.1
    patch rect 1 8 1 -0.185 -0.006 0.185 0.006
    patch rect 1 2 1 0.185 -0.1 0.2 0.1
}
geomTransf Linear 1
beamIntegration Lobatto 1 1 4
beamIntegration Lobatto 2 2 4
element dispBeamColumn 1 1 3 1 1
element dispBeamColumn 2 2 4 1 1
element dispBeamColumn 3 3 4 1 2
timeSeries Linear 1
pattern Plain 1 1 { load 3 0 -100 0; load 4 0 -100 0 }
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-10 30
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
loadConst -time 0.0
pattern Plain 2 1 { load 3 1 0 0 }
recorder Node -file top.out -time -precision 16 -node 3 4 -dof 1 2 3 disp
recorder Node -file base.out -time -precision 16 -node 1 2 -dof 1 2 3 reaction
recorder Element -file sec.out -time -precision 16 -ele 1 section 1 force
integrator DisplacementControl 3 1 0.002
analyze 50
