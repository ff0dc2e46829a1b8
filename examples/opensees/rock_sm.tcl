# Spring model (Vassiliou 2014) of a rigid rocking block under a one-sine pulse:
# shared/reference/rock_sm/model.py in Tcl. Units: m, kN, t, s, rad.
# Block 2b x 2h = 2 x 8 m, 1 m thick, density 2.5 t/m^3 (m = 40 t). Interface: a zeroLength
# rotational spring, ElasticBilin (nonlinear elastic rigid-plastic, My = m g R sin(alpha))
# in parallel with a linear Viscous damper. Column: 10 quasi-rigid elasticBeamColumn with a
# Corotational transformation, lumped masses, rotational inertia dI spread over the nodes.
# Gravity first, then ag = 0.45 g sin(2 pi t / Tp), Tp = 1 s; Newmark(0.5, 0.25), dt 1e-3 s.
# T_END (env) shortens the 10 s window.   Run:  seisfe run rock_sm.tcl --out results

set g 9.81
set H2 8.0
set h [expr {$H2 / 2.0}]
set b [expr {0.25 * $h}]
set R [expr {hypot($b, $h)}]
set alpha [expr {atan($b / $h)}]
set m [expr {2.5 * 2.0 * $b * $H2 * 1.0}]
set My [expr {$m * $g * $R * sin($alpha)}]
set c [expr {0.02 * pow($alpha / 0.1, 2) * $m * sqrt($g) * pow($R, 1.5)}]
set dI [expr {4.0 / 3.0 * $m * $R * $R * (1.0 - pow(cos($alpha), 2))}]
set nel 10
set thetaY 1.0e-5
set Tp 1.0
set dt 1.0e-3
set tEnd 10.0
if {[info exists ::env(T_END)]} { set tEnd $::env(T_END) }

wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0
fix 1 1 1 1
for {set k 0} {$k <= $nel} {incr k} {
    node [expr {$k + 2}] 0.0 [expr {$H2 * $k / $nel}]
}
fix 2 1 1 0
for {set k 0} {$k <= $nel} {incr k} {
    set mt($k) [expr {($k == 0 || $k == $nel) ? $m / (2.0 * $nel) : $m / $nel}]
    mass [expr {$k + 2}] $mt($k) $mt($k) [expr {$dI / ($nel + 1)}]
}
uniaxialMaterial ElasticBilin 1 [expr {$My / $thetaY}] 0.0 $thetaY
uniaxialMaterial Viscous 2 $c 1.0
element zeroLength 1 1 2 -mat 1 2 -dir 3 3
geomTransf Corotational 1
for {set e 0} {$e < $nel} {incr e} {
    element elasticBeamColumn [expr {10 + $e}] [expr {$e + 2}] [expr {$e + 3}] \
        [expr {2.0 * $b}] 3.0e10 [expr {pow(2.0 * $b, 3) / 12.0}] 1
}

# gravity
timeSeries Linear 1
pattern Plain 1 1 {
    for {set k 0} {$k <= $nel} {incr k} {
        load [expr {$k + 2}] 0.0 [expr {-$mt($k) * $g}] 0.0
    }
}
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1.0e-12 50 0
algorithm Newton
integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { puts stderr "gravity failed"; exit 1 }
loadConst -time 0.0

# pulse
wipeAnalysis
timeSeries Trig 2 0.0 $Tp $Tp -factor [expr {0.45 * $g}]
pattern UniformExcitation 2 1 -accel 2
set top [expr {$nel + 2}]
recorder Node -file rock_sm_base.out -time -precision 12 -node 2 -dof 3 disp
recorder Node -file rock_sm_base_vel.out -time -precision 12 -node 2 -dof 3 vel
recorder Node -file rock_sm_top.out -time -precision 12 -node $top -dof 1 3 disp
recorder Element -file rock_sm_spring.out -time -precision 12 -ele 1 material 1 stress
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1.0e-10 50 0
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient

set nsteps [expr {int(round($tEnd / $dt))}]
for {set s 1} {$s <= $nsteps} {incr s} {
    if {[analyze 1 $dt] == 0} { continue }
    # fallbacks of model.py
    foreach alg {KrylovNewton {NewtonLineSearch 0.8} {ModifiedNewton -initial}} {
        test NormDispIncr 1.0e-10 500 0
        algorithm {*}$alg
        set ok [analyze 1 $dt]
        if {$ok == 0} { break }
    }
    test NormDispIncr 1.0e-10 50 0
    algorithm Newton
    if {$ok != 0} { puts stderr "failed at t = [getTime]"; exit 1 }
}
puts "done: t = [getTime] s, base rotation [nodeDisp 2 3] rad"
