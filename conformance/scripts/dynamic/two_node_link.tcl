# SDOF on a twoNodeLink of Steel01 with a vertical axis, mass on top
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 1.0
fix 1 1 1 1; fix 2 0 1 1
mass 2 50 50 0
uniaxialMaterial Steel01 1 60.0 8000.0 0.05
element twoNodeLink 1 1 2 -mat 1 -dir 2
timeSeries Path 1 -dt 0.01 -filePath motion.txt -factor 9.81
pattern UniformExcitation 1 1 -accel 1
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
recorder Element -file force.out -time -precision 16 -ele 1 force
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 30
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 300 0.01
