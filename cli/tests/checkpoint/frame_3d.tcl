# A 3D frame: a fiber forceBeamColumn (Steel02 and Concrete01, -GJ) on a corotational
# transformation, a dispBeamColumn of an elastic section, an elasticBeamColumn on P-Delta,
# an ElasticTimoshenkoBeam and a truss, under two horizontal ground-motion components,
# GeneralizedAlpha with Rayleigh damping on the committed tangent.
model basic -ndm 3 -ndf 6
node 1 0 0 0; node 2 0 0 3; node 3 4 0 0; node 4 4 0 3; node 5 8 0 0; node 6 8 0 3
fix 1 1 1 1 1 1 1; fix 3 1 1 1 1 1 1; fix 5 1 1 1 1 1 1
mass 2 10 10 10 0 0 0; mass 4 10 10 10 0 0 0; mass 6 10 10 10 0 0 0
uniaxialMaterial Steel02 1 350000.0 200e6 0.02 18 0.925 0.15
uniaxialMaterial Concrete01 2 -30000.0 -0.002 -6000.0 -0.005
section Fiber 1 -GJ 1e5 {
    patch rect 1 2 2 -0.15 -0.1 -0.135 0.1
    patch rect 2 4 2 -0.135 -0.1 0.135 0.1
    patch rect 1 2 2 0.135 -0.1 0.15 0.1
}
section Elastic 2 200e6 0.01 1e-4 1e-4 80e6 2e-4
geomTransf Corotational 1 1 0 0
geomTransf PDelta 2 1 0 0
geomTransf Linear 3 1 0 0
geomTransf Linear 4 0 0 1
beamIntegration Lobatto 1 1 4
beamIntegration Legendre 2 2 3
element forceBeamColumn 1 1 2 1 1
element dispBeamColumn 2 3 4 3 2
element elasticBeamColumn 3 5 6 0.01 200e6 80e6 2e-4 1e-4 1e-4 2
element ElasticTimoshenkoBeam 4 2 4 200e6 80e6 0.01 2e-4 1e-4 1e-4 0.008 0.008 4
element truss 5 4 6 0.001 1
set vals {}
for {set k 0} {$k <= 61} {incr k} { lappend vals [expr {sin(0.3 * $k) * (0.5 + 2.0 * $k / 60.0)}] }
timeSeries Path 1 -dt 0.01 -values $vals -factor 9.81
pattern UniformExcitation 1 1 -accel 1
pattern UniformExcitation 2 2 -accel 1 -fact 0.5
rayleigh 0.2 0.0 0.0 0.001
recorder Node -file disp.out -time -precision 17 -node 2 4 6 -dof 1 2 3 4 5 6 disp
recorder Node -file reac.out -precision 17 -node 1 3 5 -dof 1 2 3 4 5 6 reaction
constraints Transformation
numberer RCM
system BandGeneral
test NormDispIncr 1e-10 40
algorithm Newton
integrator GeneralizedAlpha 0.9 0.8
analysis Transient
if {[analyze 60 0.01] != 0} { error "analysis failed" }
