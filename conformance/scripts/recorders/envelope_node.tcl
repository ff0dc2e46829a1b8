wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 2; node 3 0 4; node 4 4 4; node 5 4 0
fix 1 1 1 1; fix 5 1 1 1
mass 3 10 10 0; mass 4 10 10 0
uniaxialMaterial Steel01 1 350000.0 200e6 0.01
section Fiber 1 {
    patch rect 1 10 1 -0.1 -0.1 0.1 0.1
}
geomTransf Linear 1
beamIntegration Lobatto 1 1 3
element forceBeamColumn 1 1 2 1 1
element forceBeamColumn 2 2 3 1 1
element elasticBeamColumn 3 3 4 0.04 200e6 1.3e-4 1
element elasticBeamColumn 4 5 4 0.04 200e6 1.3e-4 1
timeSeries Trig 1 0.0 1.0 0.5 -factor 400.0
pattern Plain 1 1 { load 3 1 0 0 }

recorder EnvelopeNode -file env_disp.out -precision 16 -node 2 3 4 -dof 1 2 3 disp
recorder EnvelopeNode -file env_accel.out -precision 16 -node 3 4 -dof 1 accel

constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 20
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 100 0.01
