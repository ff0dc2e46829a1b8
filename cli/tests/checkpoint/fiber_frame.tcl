# The two-story fiber frame of conformance/scripts/dynamic/fiber_frame_rayleigh_committed.tcl
# (forceBeamColumn columns of Steel02 fibers, Rayleigh damping on the committed tangent)
# under a generated ground motion (a growing sine, 0.4 g peak), 1500 steps of 0.002 s.
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0; node 3 0 3.5; node 4 6 3.5; node 5 0 7; node 6 6 7
fix 1 1 1 1; fix 2 1 1 1
mass 3 40 40 0; mass 4 40 40 0; mass 5 30 30 0; mass 6 30 30 0
geomTransf Linear 1

uniaxialMaterial Steel02 1 350000.0 200e6 0.02 18 0.925 0.15
section Fiber 1 {
    patch rect 1 2 1 -0.15 -0.1 -0.135 0.1
    patch rect 1 6 1 -0.135 -0.005 0.135 0.005
    patch rect 1 2 1 0.135 -0.1 0.15 0.1
}
beamIntegration Lobatto 1 1 4
foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6} { element forceBeamColumn $e $i $j 1 1 }
element elasticBeamColumn 5 3 4 0.2 200e6 4e-4 1
element elasticBeamColumn 6 5 6 0.2 200e6 4e-4 1
set vals {}
for {set k 0} {$k <= 1501} {incr k} {
    lappend vals [expr {sin(2.0 * 3.14159265358979 * 1.5 * 0.002 * $k) * (0.2 + 0.8 * $k / 1500.0)}]
}
timeSeries Path 1 -dt 0.002 -values $vals -factor 3.924
pattern UniformExcitation 1 1 -accel 1
rayleigh 0.3 0.0 0.0 0.002
recorder Node -file disp.out -time -precision 17 -node 3 5 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 17 -node 1 2 -dof 1 2 3 reaction
recorder EnvelopeNode -file env.out -precision 17 -node 5 -dof 1 disp
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-12 20
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 1500 0.002
