# uniaxialMaterial ReinforcingSteel -GABuck -CMFatigue: cyclic deformation history on a zeroLength spring
wipe
model basic -ndm 1 -ndf 1
node 1 0.0
node 2 0.0
fix 1 1
uniaxialMaterial ReinforcingSteel 1 60.0 90.0 29000.0 1000.0 0.008 0.12 -GABuck 6.0 1.0 0.4 0.5 -CMFatigue 0.26 0.506 0.389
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
foreach p {0.003 -0.002 0.015 0.008 0.012 -0.01 -0.004 -0.008 0.03 0.02 0.026 0.022 0.025 0.023 0.0245 0.0233 0.0242 0.031 -0.02 -0.012 -0.018 -0.013 -0.017 0.04 -0.03 0.0} {
    set n [expr int(abs($p - $u) / 0.0002 + 0.5)]
    if {$n < 1} { set n 1 }
    integrator DisplacementControl 2 1 [expr ($p - $u) / $n]
    if {[analyze $n] != 0} { puts "analyze failed near $p"; exit 1 }
    set u $p
}
