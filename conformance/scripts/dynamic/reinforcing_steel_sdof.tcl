# SDOF with a ReinforcingSteel bar (Gomes-Appleton buckling) under a growing sine force,
# Newmark average acceleration
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0 -mass 0.01
fix 1 1
uniaxialMaterial ReinforcingSteel 1 60.0 90.0 29000.0 1000.0 0.008 0.12 -GABuck 6.0 1.0 0.4 0.5
element zeroLength 1 1 2 -mat 1 -dir 1
timeSeries Path 1 -dt 0.01 -values {0.0 20.0 -40.0 60.0 -70.0 75.0 -80.0 80.0 -60.0 40.0 0.0} -factor 1.0
pattern Plain 1 1 { load 2 1.0 }
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
recorder Element -file force.out -time -precision 16 -ele 1 force
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 50
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
analyze 100 0.001
