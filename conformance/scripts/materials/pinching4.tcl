# uniaxialMaterial Pinching4 (asymmetric backbone, energy damage): cyclic deformation history on a zeroLength spring
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0
fix 1 1
uniaxialMaterial Pinching4 1 250.0 0.002 400.0 0.008 450.0 0.02 100.0 0.04 -200.0 -0.0015 -350.0 -0.007 -400.0 -0.025 -80.0 -0.045 0.5 0.25 0.05 0.4 0.2 0.1 1.0 0.2 0.3 0.2 0.9 0.5 0.5 2.0 2.0 0.5 1.0 0.0 1.0 1.0 0.9 10.0 energy
uniaxialMaterial Elastic 99 1.0
element zeroLength 1 1 2 -mat 1 -dir 1
element zeroLength 2 1 2 -mat 99 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0 }
recorder Node -file disp.out -time -precision 16 -node 2 -dof 1 disp
recorder Element -file stress.out -time -precision 16 -ele 1 material 1 stress
recorder Element -file strain.out -precision 16 -ele 1 material 1 strain
recorder Element -file tangent.out -precision 16 -ele 1 material 1 tangent
recorder Element -file force.out -precision 16 -ele 1 2 force
constraints Plain
numberer Plain
system BandGeneral
test NormDispIncr 1e-10 50
algorithm Newton
analysis Static
set u 0.0
foreach p {0.003 -0.003 0.006 -0.004 0.002 -0.001 0.01 -0.008 0.004 -0.002 0.015 -0.015 0.02 0.01 0.025 -0.03 -0.02 0.03 -0.035 0.0} {
    set n [expr int(abs($p - $u) / 0.00023 + 0.5)]
    if {$n < 1} { set n 1 }
    integrator DisplacementControl 2 1 [expr ($p - $u) / $n]
    if {[analyze $n] != 0} { puts "analyze failed near $p"; exit 1 }
    set u $p
}
