# Deformable rocking body (Vassiliou et al. 2017) of a free-standing 4 m x 12 m block:
# shared/reference/rock_drb/model.py in Tcl. Units: m, kN, t, s, rad.
# Interface: zeroLengthSection (local x vertical) with a fiber section of 101 ENT fibers
# (tributary areas, so fiber stress = contact pressure); base node fixed horizontally
# (no sliding). Block: NEL quasi-rigid elasticBeamColumn, Corotational, lumped masses.
# Gravity, then either the one-sine pulse 0.5 g, Tp = 1.5 s (INPUT=pulse, default, 10 s) or
# H-E12140.AT2 x 5 (INPUT=record, read with a Tcl procedure into Path -values).
# Env: NEL (5 or 10, default 5), INTEGRATOR (newmark, hht09; default newmark), DT (1e-3),
# T_END (shortens the window), SEISFE_DATA (folder holding ground_motions/).
#   Run:  seisfe run rock_drb.tcl --out results

set g 9.81
set input pulse
if {[info exists ::env(INPUT)]} { set input $::env(INPUT) }
set nel 5
if {[info exists ::env(NEL)]} { set nel $::env(NEL) }
set integ newmark
if {[info exists ::env(INTEGRATOR)]} { set integ $::env(INTEGRATOR) }
set dt 1.0e-3
if {[info exists ::env(DT)]} { set dt $::env(DT) }

set b 2.0
set h 6.0
set R [expr {hypot($b, $h)}]
set alpha [expr {atan($b / $h)}]
set m [expr {25.0 * 2.0 * $b * 2.0 * $h}]
set dI [expr {$m * $R * $R * (1.0 - pow(cos($alpha), 2)) / 3.0}]
set nf 101
set tol 1.0e-10

wipe
model basic -ndm 2 -ndf 3
node 1 0.0 0.0
fix 1 1 1 1
for {set k 0} {$k <= $nel} {incr k} {
    node [expr {$k + 2}] 0.0 [expr {2.0 * $h * $k / $nel}]
}
fix 2 1 0 0
for {set k 0} {$k <= $nel} {incr k} {
    set mt($k) [expr {($k == 0 || $k == $nel) ? $m / (2.0 * $nel) : $m / $nel}]
    mass [expr {$k + 2}] $mt($k) $mt($k) [expr {$dI / ($nel + 1)}]
}
uniaxialMaterial ENT 1 30.0e9
set d [expr {2.0 * $b / ($nf - 1)}]
section Fiber 1 {
    for {set i 0} {$i < $nf} {incr i} {
        set A [expr {($i == 0 || $i == $nf - 1) ? 0.5 * $d : $d}]
        fiber [expr {-$b + $i * $d}] 0.0 $A 1
    }
}
element zeroLengthSection 1 1 2 1 -orient 0 1 0 -1 0 0
geomTransf Corotational 1
for {set e 0} {$e < $nel} {incr e} {
    element elasticBeamColumn [expr {10 + $e}] [expr {$e + 2}] [expr {$e + 3}] \
        [expr {2.0 * $b}] 30.0e9 [expr {pow(2.0 * $b, 3) / 12.0}] 1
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

# PEER AT2: 4 header lines (NPTS and DT on the 4th), then accelerations in g
proc readAT2 {path dtVar} {
    upvar $dtVar dtRec
    set f [open $path r]
    set lines [split [read $f] "\n"]
    close $f
    set header [lindex $lines 3]
    if {![regexp -nocase {NPTS\s*=\s*([0-9]+)} $header -> npts] ||
        ![regexp -nocase {DT\s*=\s*([0-9.Ee+-]+)} $header -> dtRec]} {
        set tok [regexp -all -inline {[0-9.Ee+-]+} $header]
        set npts [expr {int([lindex $tok 0])}]
        set dtRec [lindex $tok 1]
    }
    set values {}
    foreach line [lrange $lines 4 end] {
        foreach v $line { lappend values $v }
    }
    return [lrange $values 0 [expr {$npts - 1}]]
}

wipeAnalysis
if {$input eq "record"} {
    if {[info exists ::env(SEISFE_DATA)]} {
        set dataDir $::env(SEISFE_DATA)
    } else {
        set dataDir [file normalize [file join [pwd] .. .. .. shared]]
    }
    set accel [readAT2 [file join $dataDir ground_motions H-E12140.AT2] dtRec]
    timeSeries Path 2 -dt $dtRec -values $accel -factor [expr {5.0 * $g}]
    set tEnd [expr {[llength $accel] * $dtRec}]
} else {
    timeSeries Trig 2 0.0 1.5 1.5 -factor [expr {0.5 * $g}]
    set tEnd 10.0
}
if {[info exists ::env(T_END)]} { set tEnd $::env(T_END) }
pattern UniformExcitation 2 1 -accel 2
set top [expr {$nel + 2}]
recorder Node -file rock_drb_base.out -time -precision 12 -node 2 -dof 2 3 disp
recorder Node -file rock_drb_top.out -time -precision 12 -node $top -dof 1 2 3 disp
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr $tol 50 0
algorithm Newton
switch -- $integ {
    newmark { integrator Newmark 0.5 0.25 }
    hht09   { integrator HHT 0.9 }
    default { error "unknown INTEGRATOR '$integ' (newmark, hht09)" }
}
analysis Transient

set nsteps [expr {int(round($tEnd / $dt))}]
for {set s 1} {$s <= $nsteps} {incr s} {
    if {[analyze 1 $dt] == 0} { continue }
    # fallbacks of model.py
    foreach alg {KrylovNewton {NewtonLineSearch 0.8} {ModifiedNewton -initial}} {
        test NormDispIncr $tol 500 0
        algorithm {*}$alg
        set ok [analyze 1 $dt]
        if {$ok == 0} { break }
    }
    if {$ok != 0} {
        test NormDispIncr $tol 100 0
        algorithm Newton
        set ok [analyze 10 [expr {$dt / 10.0}]]
    }
    test NormDispIncr $tol 50 0
    algorithm Newton
    if {$ok != 0} { puts stderr "failed at t = [getTime]"; exit 1 }
}
puts "done: t = [getTime] s, base rotation [nodeDisp 2 3] rad"
