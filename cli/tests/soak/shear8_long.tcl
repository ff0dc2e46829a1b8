# Soak: the 8-story yielding shear building of examples/opensees/shear8.tcl (El Centro Array
# #5, 7875 steps) under its record repeated REPEAT times (default 10: 78,750 steps), with its
# three recorders on, analysed in REPEAT calls of one record's length; prints the resident
# memory (VmRSS, VmHWM, kB) after each, so that 1x and 10x the steps compare on the same
# model and data.
# Run:  REPEAT=10 seisfe run shear8_long.tcl --out DIR
proc rss {field} {
    set f [open /proc/self/status r]
    set s [read $f]
    close $f
    regexp "$field:\\s+(\[0-9\]+)" $s -> kb
    return $kb
}
set repeat [expr {[info exists ::env(REPEAT)] ? $::env(REPEAT) : 10}]
# the records live in SEISFE_DATA (default: the 'shared' folder beside the workspace)
if {[info exists ::env(SEISFE_DATA)]} {
    set dataDir $::env(SEISFE_DATA)
} else {
    set dataDir [file normalize [file join [pwd] .. .. .. .. shared]]
}
set record [file join $dataDir ground_motions RSN180_IMPVALL.H_H-E05140.AT2]

# PEER AT2: 4 header lines (NPTS and DT on the 4th), then accelerations in g
proc readAT2 {path dtVar} {
    upvar $dtVar dt
    set f [open $path r]
    set lines [split [read $f] "\n"]
    close $f
    set header [lindex $lines 3]
    if {![regexp -nocase {NPTS\s*=\s*([0-9]+)} $header -> npts] ||
        ![regexp -nocase {DT\s*=\s*([0-9.Ee+-]+)} $header -> dt]} {
        set tok [regexp -all -inline {[0-9.Ee+-]+} $header]
        set npts [expr {int([lindex $tok 0])}]
        set dt [lindex $tok 1]
    }
    set values {}
    foreach line [lrange $lines 4 end] {
        foreach v $line { lappend values $v }
    }
    return [lrange $values 0 [expr {$npts - 1}]]
}

set g 9.81
set nStory 8
set mass 345.6
set k {3.4e5 3.2e5 2.85e5 2.69e5 2.43e5 2.07e5 1.69e5 1.37e5}
set yieldDrift 0.02
set b 0.1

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
    element zeroLength $i [expr {$i - 1}] $i -mat $i -dir 1
}

set one [readAT2 $record dt]
set accel {}
for {set r 0} {$r < $repeat} {incr r} { lappend accel {*}$one }
set npts [llength $accel]
timeSeries Path 1 -dt $dt -values $accel -factor $g
pattern UniformExcitation 1 1 -accel 1

recorder Node -file floor_disp.out -time -precision 12 -node 1 2 3 4 5 6 7 8 -dof 1 disp
recorder EnvelopeNode -file floor_disp_env.out -node 1 2 3 4 5 6 7 8 -dof 1 disp
recorder Element -file story_force.out -time -ele 1 2 3 4 5 6 7 8 material 1 stress

constraints Plain
numberer Plain
system FullGeneral
test NormDispIncr 1.0e-10 50 0
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient


set n1 [llength $one]
for {set r 1} {$r <= $repeat} {incr r} {
    if {[analyze $n1 $dt] != 0} { error "analysis failed at t = [getTime]" }
    puts "steps [expr {$r * $n1}] VmRSS [rss VmRSS] kB VmHWM [rss VmHWM] kB"
}
