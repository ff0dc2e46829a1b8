# SDOF with a Pinching4 spring (energy damage) under a growing sine force, Newmark average
# acceleration with Rayleigh mass damping
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0 -mass 1.0
fix 1 1
uniaxialMaterial Pinching4 1 250.0 0.002 400.0 0.008 450.0 0.02 100.0 0.04 -200.0 -0.0015 -350.0 -0.007 -400.0 -0.025 -80.0 -0.045 0.5 0.25 0.05 0.4 0.2 0.1 1.0 0.2 0.3 0.2 0.9 0.5 0.5 2.0 2.0 0.5 1.0 0.0 1.0 1.0 0.9 10.0 energy
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Path 1 -dt 0.01 -values {0.0 40.0 -80.0 120.0 -160.0 200.0 -240.0 280.0 -320.0 360.0 -360.0 300.0 -200.0 100.0 0.0} -factor 1.0
pattern Plain 1 1 { load 2 1.0 }
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
recorder Element -file force.out -time -precision 16 -ele 1 force
rayleigh 0.5 0.0 0.0 0.0
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 50
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 400 0.001
