# forceBeamColumnCBDI in a nonlinear dynamic run (N, mm, s, t): a two-storey steel fiber
# frame with distributed column mass (-mass), gravity load, Rayleigh damping and a ground
# motion (Newmark average acceleration), PDelta columns. No support reactions: under Rayleigh
# damping OpenSees's reaction recorder leaves out the damping forces (the known difference of
# elastic_frame_rayleigh.tcl).
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6000 0; node 3 0 3500; node 4 6000 3500; node 5 0 7000; node 6 6000 7000
fix 1 1 1 1; fix 2 1 1 1
mass 3 40 40 0; mass 4 40 40 0; mass 5 30 30 0; mass 6 30 30 0
geomTransf PDelta 1
geomTransf Linear 2
uniaxialMaterial Steel02 1 350.0 200000.0 0.02 18 0.925 0.15
section Fiber 1 {
    patch rect 1 2 1 -150 -100 -135 100
    patch rect 1 6 1 -135 -5 135 5
    patch rect 1 2 1 135 -100 150 100
}
beamIntegration Lobatto 1 1 4
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6} { element forceBeamColumnCBDI $e $i $j 1 1 -mass 5e-4 }
element elasticBeamColumn 5 3 4 2e5 200000.0 4e8 2
element elasticBeamColumn 6 5 6 2e5 200000.0 4e8 2
timeSeries Linear 1
pattern Plain 1 1 { foreach n {3 4 5 6} { load $n 0 -4e5 0 } }
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-8 20
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
loadConst -time 0.0
wipeAnalysis
timeSeries Path 2 -dt 0.01 -filePath motion.txt -factor 19620.0
pattern UniformExcitation 2 1 -accel 2
rayleigh 0.3 0.0 0.0 0.002
recorder Node -file disp.out -time -precision 16 -node 3 5 -dof 1 2 3 disp
recorder Element -file local.out -time -precision 16 -ele 1 3 localForce
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-8 20
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 250 0.01
