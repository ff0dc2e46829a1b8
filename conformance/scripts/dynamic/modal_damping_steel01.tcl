# Yielding 3-story shear building with 5 % modal damping in all modes of `eigen 3`
# (OpenSees modalDamping) under the ground motion, through Newton iterations.
wipe
model basic -ndm 1 -ndf 1
for {set i 1} {$i <= 4} {incr i} { node $i 0.0 }
fix 1 1
mass 2 100.0; mass 3 100.0; mass 4 80.0
uniaxialMaterial Steel01 1 120.0 40000.0 0.02
uniaxialMaterial Steel01 2 100.0 32000.0 0.02
uniaxialMaterial Steel01 3 80.0 24000.0 0.02
for {set i 1} {$i <= 3} {incr i} { element zeroLength $i $i [expr $i+1] -mat $i -dir 1 }
set lambda [eigen -fullGenLapack 3]
modalDamping 0.05
timeSeries Path 1 -dt 0.01 -filePath motion.txt -factor 9.81
pattern UniformExcitation 1 1 -accel 1

recorder Node -file disp.out -time -precision 16 -node 2 3 4 -dof 1 disp
recorder Node -file vel.out -time -precision 16 -node 2 3 4 -dof 1 vel
recorder Element -file force.out -time -precision 16 -ele 1 2 3 force

constraints Plain
numberer Plain
system FullGeneral
test NormDispIncr 1e-12 50
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 300 0.01
