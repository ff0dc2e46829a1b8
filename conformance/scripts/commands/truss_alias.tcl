# element Truss (capitalised) as some scripts write it
wipe
model basic -ndm 2 -ndf 2
node 1 0 0; node 2 3 0; node 3 1.5 2
fix 1 1 1; fix 2 1 1
uniaxialMaterial Elastic 1 200e6
element Truss 1 1 3 0.001 1
element Truss 2 2 3 0.002 1
timeSeries Linear 1
pattern Plain 1 1 { load 3 10 -40 }
recorder Node -file disp.out -time -precision 16 -node 3 -dof 1 2 disp
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
