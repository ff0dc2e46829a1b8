# recorder plot / recorder display: no window here, accepted, nothing written
wipe
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 0 3
fix 1 1 1 1
geomTransf Linear 1
element elasticBeamColumn 1 1 2 0.1 30e6 8e-4 1
recorder display "Model" 10 10 500 500 -wipe
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
recorder plot disp.out "Displacement" 10 10 400 400 -columns 1 2
timeSeries Linear 1
pattern Plain 1 1 { load 2 10.0 0.0 0.0 }
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 0.5
analysis Static
analyze 2
