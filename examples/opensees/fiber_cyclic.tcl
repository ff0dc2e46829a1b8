# Cantilever RC wall, fiber section (Concrete02 + Steel02), cyclic displacement-controlled
# pushover: shared/reference/fiber_cyclic/model.py in Tcl. Units: kip, inch, s (ksi).
# Wall 120 in long (section local y) x 6 in thick, 144 in tall. Boundary elements y in
# [40, 60] and [-60, -40]: confined core (19 fibers), 1 in unconfined cover; web y in
# [-40, 40] unconfined (80 fibers); 4 #11 bars per boundary element, #5 at 12 in in the web.
# Axial load 0.1 f'c Ag = 360 kip, then 0.25/0.5/1/1.5/2 % drift, two cycles each, steps of
# at most 0.01 in, DisplacementControl of the top node.
#
# Variant (env VARIANT): force (3 forceBeamColumn, Lobatto 5; default), disp (6
# dispBeamColumn, Lobatto 5), disp_legendre3 (6 dispBeamColumn, Legendre 3, written in the
# old element syntax).
# STEPS (env) stops after that many lateral steps (default: the whole protocol).
#   Run:  seisfe run fiber_cyclic.tcl --out results

set variant force
if {[info exists ::env(VARIANT)]} { set variant $::env(VARIANT) }
set maxSteps -1
if {[info exists ::env(STEPS)]} { set maxSteps $::env(STEPS) }

set Hw 144.0
set P [expr {0.1 * 5.0 * 120.0 * 6.0}]
set tol 1.0e-8

wipe
model basic -ndm 2 -ndf 3
uniaxialMaterial Concrete02 1 -7.5 -0.00372 -1.5 -0.0186 0.1 0.5 416.667
uniaxialMaterial Concrete02 2 -5.0 -0.00248 -1.0 -0.00496 0.1 0.5 416.667
uniaxialMaterial Steel02 3 70.0 29000.0 0.01 18.0 0.925 0.15
uniaxialMaterial Steel02 4 65.0 29000.0 0.01 15.0 0.925 0.15

section Fiber 1 {
    foreach s {1 -1} {
        set y0 [expr {min($s * 40.0, $s * 59.0)}]
        set y1 [expr {max($s * 40.0, $s * 59.0)}]
        patch rect 1 19 1 $y0 -2.0 $y1 2.0   ;# confined core
        patch rect 2 19 1 $y0 2.0 $y1 3.0    ;# face covers
        patch rect 2 19 1 $y0 -3.0 $y1 -2.0
        set y0 [expr {min($s * 59.0, $s * 60.0)}]
        set y1 [expr {max($s * 59.0, $s * 60.0)}]
        patch rect 2 1 1 $y0 -3.0 $y1 3.0    ;# end cover
    }
    patch rect 2 80 1 -40.0 -3.0 40.0 3.0    ;# web
    foreach s {1 -1} {
        foreach yb {57.5 47.5} {
            foreach zb {-1.5 1.5} { fiber [expr {$s * $yb}] $zb 1.56 3 }
        }
    }
    for {set yb -36} {$yb <= 36} {incr yb 12} {
        foreach zb {-1.5 1.5} { fiber $yb $zb 0.31 4 }
    }
}

geomTransf Corotational 1
switch -- $variant {
    force          { set nel 3; beamIntegration Lobatto 1 1 5; set eleType forceBeamColumn }
    disp           { set nel 6; beamIntegration Lobatto 1 1 5; set eleType dispBeamColumn }
    disp_legendre3 { set nel 6; set eleType dispBeamColumn }
    default        { error "unknown VARIANT '$variant' (force, disp, disp_legendre3)" }
}
for {set k 0} {$k <= $nel} {incr k} {
    node [expr {$k + 1}] 0.0 [expr {$Hw * $k / $nel}]
}
fix 1 1 1 1
for {set k 1} {$k <= $nel} {incr k} {
    if {$variant eq "disp_legendre3"} {
        # the old syntax (nIP secTag transfTag -integration): the same element as
        # beamIntegration Legendre 1 1 3 with the new one
        element $eleType $k $k [expr {$k + 1}] 3 1 1 -integration Legendre
    } else {
        element $eleType $k $k [expr {$k + 1}] 1 1
    }
}
set top [expr {$nel + 1}]

# axial load
timeSeries Linear 1
pattern Plain 1 1 {
    load $top 0.0 [expr {-$P}] 0.0
}
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr $tol 100 0
algorithm Newton
integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { puts stderr "gravity failed"; exit 1 }
loadConst -time 0.0

# lateral reference load, cyclic protocol
timeSeries Linear 2
pattern Plain 2 2 {
    load $top 1.0 0.0 0.0
}
recorder Node -file fiber_cyclic_top.out -precision 12 -node $top -dof 1 2 disp
recorder Node -file fiber_cyclic_base.out -precision 12 -node 1 -dof 1 3 reaction
wipeAnalysis
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr $tol 100 0
algorithm Newton

set points {0.0}
foreach drift {0.25 0.5 1.0 1.5 2.0} {
    set A [expr {$drift / 100.0 * $Hw}]
    lappend points $A [expr {-$A}] $A [expr {-$A}]
}
lappend points 0.0

# one step; on failure the fallbacks of model.py: Newton -initial, NewtonLineSearch 0.8,
# KrylovNewton (1000 iterations), then 10 sub-steps
proc step {top du tol} {
    if {[analyze 1] == 0} { return 0 }
    foreach alg {{Newton -initial} {NewtonLineSearch 0.8} {KrylovNewton}} {
        test NormDispIncr $tol 1000 0
        algorithm {*}$alg
        set ok [analyze 1]
        if {$ok == 0} { break }
    }
    if {$ok != 0} {
        test NormDispIncr $tol 100 0
        algorithm Newton
        integrator DisplacementControl $top 1 [expr {$du / 10.0}]
        set ok [analyze 10]
        integrator DisplacementControl $top 1 $du
    }
    test NormDispIncr $tol 100 0
    algorithm Newton
    return $ok
}

set nsteps 0
for {set leg 0} {$leg < [llength $points] - 1} {incr leg} {
    set a [lindex $points $leg]
    set b [lindex $points [expr {$leg + 1}]]
    set n [expr {int(ceil(abs($b - $a) / 0.01 - 1e-9))}]
    set du [expr {($b - $a) / $n}]
    integrator DisplacementControl $top 1 $du
    analysis Static
    for {set k 0} {$k < $n} {incr k} {
        if {$maxSteps >= 0 && $nsteps >= $maxSteps} { break }
        if {[step $top $du $tol] != 0} {
            puts stderr "failed at u = [nodeDisp $top 1]"
            exit 1
        }
        incr nsteps
    }
}
puts "done: $nsteps steps, u = [nodeDisp $top 1] in"
