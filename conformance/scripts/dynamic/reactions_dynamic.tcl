wipe
# reactions with and without inertia and Rayleigh damping: recorder reaction / reactionIncInertia, and nodeReaction after reactions / reactions -dynamic
model basic -ndm 2 -ndf 3
node 1 0 0; node 2 6 0; node 3 0 3.5; node 4 6 3.5; node 5 0 7; node 6 6 7
fix 1 1 1 1; fix 2 1 1 1
mass 3 40 40 0; mass 4 40 40 0; mass 5 30 30 0; mass 6 30 30 0
geomTransf Linear 1

foreach {e i j} {1 1 3 2 2 4 3 3 5 4 4 6} { element elasticBeamColumn $e $i $j 0.16 30e6 2.1e-3 1 }
element elasticBeamColumn 5 3 4 0.2 30e6 4e-3 1
element elasticBeamColumn 6 5 6 0.2 30e6 4e-3 1
timeSeries Path 1 -dt 0.01 -filePath motion.txt -factor 9.81
pattern UniformExcitation 1 1 -accel 1
rayleigh 0.4 0.0 0.0 0.003
recorder Node -file disp.out -time -precision 16 -node 3 5 -dof 1 2 3 disp
recorder Node -file reac.out -time -precision 16 -node 1 2 -dof 1 2 3 reaction
recorder Node -file reacdyn.out -time -precision 16 -node 1 2 -dof 1 2 3 reactionIncInertia
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
set fh [open nodereac.out w]
for {set k 0} {$k < 100} {incr k} {
    analyze 1 0.01
    reactions
    set r0 [nodeReaction 1 1]
    reactions -dynamic
    puts $fh "[getTime] $r0 [nodeReaction 1 1] [nodeReaction 2 2]"
}
close $fh
