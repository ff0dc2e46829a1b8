# Soak: CYCLES times (default 1000) wipe, rebuild and analyze STEPS steps (default 200) of a
# yielding RC fiber cantilever (Concrete02 core, Concrete01 cover, Steel02 bars, two
# forceBeamColumn elements, P-Delta) pushed by displacement control with four recorders on.
# After every EVERY cycles (default 10) the resident memory (VmRSS, kB) is appended to
# RSS_FILE (default rss.txt beside the script) as "cycle kB".
# Run:  CYCLES=1000 RSS_FILE=/tmp/rss.txt seisfe run fiber_cycles.tcl --out DIR
proc env_or {name default} {
    if {[info exists ::env($name)]} { return $::env($name) }
    return $default
}
proc rss_kb {} {
    set f [open /proc/self/status r]
    set s [read $f]
    close $f
    regexp {VmRSS:\s+([0-9]+)} $s -> kb
    return $kb
}
set cycles [env_or CYCLES 1000]
set steps [env_or STEPS 200]
set every [env_or EVERY 10]
set log [open [env_or RSS_FILE rss.txt] w]
for {set c 1} {$c <= $cycles} {incr c} {
    wipe
    model basic -ndm 2 -ndf 3
    node 1 0 0; node 2 0 1.5; node 3 0 3.0
    fix 1 1 1 1
    uniaxialMaterial Concrete02 1 -34000.0 -0.0025 -24000.0 -0.012 0.1 2500.0 1.5e6
    uniaxialMaterial Concrete01 2 -28000.0 -0.002 -5000.0 -0.006
    uniaxialMaterial Steel02 3 420000.0 200e6 0.01 18 0.925 0.15
    section Fiber 1 {
        patch rect 1 8 1 -0.16 -0.16 0.16 0.16
        patch rect 2 10 1 -0.2 0.16 0.2 0.2
        patch rect 2 10 1 -0.2 -0.2 0.2 -0.16
        layer straight 3 3 0.000491 -0.16 0.16 -0.16 -0.16
        layer straight 3 3 0.000491 0.16 0.16 0.16 -0.16
    }
    geomTransf PDelta 1
    beamIntegration Lobatto 1 1 5
    element forceBeamColumn 1 1 2 1 1
    element forceBeamColumn 2 2 3 1 1
    recorder Node -file top.out -time -node 3 -dof 1 2 3 disp
    recorder Node -file base.out -time -node 1 -dof 1 2 3 reaction
    recorder Element -file sec.out -time -ele 1 section 1 force
    recorder EnvelopeNode -file env.out -node 3 -dof 1 disp
    timeSeries Linear 1
    pattern Plain 1 1 { load 3 0 -600 0 }
    constraints Plain
    numberer RCM
    system BandGeneral
    test NormDispIncr 1e-8 30
    algorithm Newton
    integrator LoadControl 0.25
    analysis Static
    analyze 4
    loadConst -time 0.0
    pattern Plain 2 1 { load 3 1 0 0 }
    integrator DisplacementControl 3 1 [expr {0.06 / $steps}]
    if {[analyze $steps] != 0} { error "cycle $c: the push failed" }
    if {$c % $every == 0} {
        puts $log "$c [rss_kb]"
        flush $log
    }
}
close $log
