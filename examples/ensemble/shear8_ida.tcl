# One case of the IDA of plan.toml: the 8-story inelastic shear building of Table 2.2
# (examples/opensees/shear8.tcl; shared/reference/shear8/model.py), with or without the
# nonlinear viscous dampers of the same reference (Viscous C = 20000 kN (s/m)^0.5,
# alpha = 0.5, one per story), under one record scaled by `scale`.
#
# Variables set by `seisfe ensemble` before this script runs:
#   record, scale, dt, npts   the record (PEER AT2, accelerations in g), its scale factor,
#                             time step and number of points
#   dampers                   0 or 1 (a plan parameter)
#   duration                  seconds of the record analysed, 0 = all of it (a plan variable)
# Recorder files go to the case's folder. Units: m, kN, t, s.

# PEER AT2: 4 header lines, then the accelerations; the first npts values
proc readAT2 {path npts} {
    set f [open $path r]
    set lines [split [read $f] "\n"]
    close $f
    set values {}
    foreach line [lrange $lines 4 end] {
        foreach v $line { lappend values $v }
    }
    if {[llength $values] < $npts} {
        error "record $path: [llength $values] values, NPTS = $npts"
    }
    return [lrange $values 0 [expr {$npts - 1}]]
}

set g 9.81
set nStory 8
set mass 345.6
set k {3.4e5 3.2e5 2.85e5 2.69e5 2.43e5 2.07e5 1.69e5 1.37e5}
set yieldDrift 0.02
set b 0.1
set cDamper 20000.0
set alphaDamper 0.5

wipe
model basic -ndm 1 -ndf 1
for {set i 0} {$i <= $nStory} {incr i} {
    node $i 0.0
}
fix 0 1
for {set i 1} {$i <= $nStory} {incr i} {
    mass $i $mass
}
for {set i 1} {$i <= $nStory} {incr i} {
    set ki [lindex $k [expr {$i - 1}]]
    uniaxialMaterial Steel01 $i [expr {$ki * $yieldDrift}] $ki $b
    if {$dampers} {
        uniaxialMaterial Viscous [expr {100 + $i}] $cDamper $alphaDamper
        element zeroLength $i [expr {$i - 1}] $i -mat $i [expr {100 + $i}] -dir 1 1
    } else {
        element zeroLength $i [expr {$i - 1}] $i -mat $i -dir 1
    }
}

set nSteps $npts
if {$duration > 0} {
    set nSteps [expr {min($npts, int(round($duration / $dt)))}]
}
set accel [readAT2 $record $npts]
timeSeries Path 1 -dt $dt -values $accel -factor [expr {$g * $scale}]
pattern UniformExcitation 1 1 -accel 1

set floors {1 2 3 4 5 6 7 8}
recorder Node -file floor_disp.out -time -precision 12 -node {*}$floors -dof 1 disp
recorder Node -file floor_accel.out -time -precision 12 -timeSeries 1 -node {*}$floors -dof 1 accel
recorder Element -file base_shear.out -time -precision 12 -ele 1 force

constraints Plain
numberer Plain
system FullGeneral
test NormDispIncr 1.0e-10 50 0
# the dampers' tangent C alpha |v|^(alpha-1) is unbounded at v = 0: plain Newton stalls
# there, KrylovNewton does not (as in the OpenSees reference)
set algo [expr {$dampers ? "KrylovNewton" : "Newton"}]
algorithm $algo
integrator Newmark 0.5 0.25
analysis Transient

# the whole record in one call; if a step fails, the rest step by step with fallbacks
# (more iterations, line search, initial tangent, then ten substeps)
set ok [analyze $nSteps $dt]
set tEnd [expr {$nSteps * $dt}]
while {$ok != 0 || [getTime] < $tEnd - 0.5 * $dt} {
    if {$ok == 0} {
        set ok [analyze 1 $dt]
        continue
    }
    test NormDispIncr 1.0e-10 500 0
    foreach alg {{NewtonLineSearch 0.8} {ModifiedNewton -initial}} {
        algorithm {*}$alg
        set ok [analyze 1 $dt]
        if {$ok == 0} break
    }
    if {$ok != 0} {
        algorithm NewtonLineSearch 0.8
        set ok [analyze 10 [expr {$dt / 10.0}]]
    }
    test NormDispIncr 1.0e-10 50 0
    algorithm $algo
    if {$ok != 0} {
        # no convergence: the ensemble records the case as nonconvergence (a collapse)
        exit 1
    }
}
