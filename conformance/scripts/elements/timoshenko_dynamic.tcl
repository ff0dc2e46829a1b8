# Timoshenko cantilevers with the lumped and the consistent mass (-cMass), eigen and a
# Rayleigh-damped transient run
wipe
model basic -ndm 2 -ndf 3
for {set i 0} {$i <= 4} {incr i} { node [expr $i+1] 0.0 [expr $i*0.75]; node [expr $i+11] 2.0 [expr $i*0.75] }
fix 1 1 1 1; fix 11 1 1 1
geomTransf Linear 1
for {set i 1} {$i <= 4} {incr i} {
    element ElasticTimoshenkoBeam $i $i [expr $i+1] 30e6 12.5e6 0.3 0.009 0.25 1 -mass 0.75
    element ElasticTimoshenkoBeam [expr $i+10] [expr $i+10] [expr $i+11] 30e6 12.5e6 0.3 0.009 0.25 1 -mass 0.75 -cMass
}
set f [open eigen.out w]
foreach l [eigen -fullGenLapack 6] { puts $f [format %.17g $l] }
close $f
rayleigh 0.2 0.0 0.002 0.0
timeSeries Trig 1 0.0 0.4 0.2 -factor 50.0
pattern Plain 1 1 { load 5 1.0 0.0 0.0; load 15 1.0 0.0 0.0 }
recorder Node -file disp.out -time -precision 16 -node 5 15 -dof 1 2 3 disp
recorder Node -file accel.out -time -precision 16 -node 5 15 -dof 1 accel
recorder Element -file force.out -time -precision 16 -ele 1 11 localForce
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 150 0.005
