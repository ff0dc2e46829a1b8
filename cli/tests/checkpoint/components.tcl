# Components of the checkpoint tests (cli/tests/checkpoint_resume.rs): each procedure adds
# one independent sub-structure `i` of a 2D model (ndm 2, ndf 3) with its own nodes
# (tags 100 i + 1..), elements and materials (tags 100 i + 10..), its top node `100 i + 2`
# driven through the prescribed displacement `sp` of pattern 2 (series 2, a growing sine)
# or shaken by the ground motion of pattern 1 (the same sine, in g), and a recorder of its
# displacements and base reactions.

# the material `name` under tag `t` (sub-materials t + 1, t + 2) and the amplitude of the
# deformation that drives it well past its elastic range
proc material {name t} {
    set a [expr {$t + 1}]
    set b [expr {$t + 2}]
    switch -- $name {
        Elastic { uniaxialMaterial Elastic $t 1000.0 2.0; return 0.01 }
        ElasticPP { uniaxialMaterial ElasticPP $t 1000.0 0.002; return 0.006 }
        ElasticPPGap { uniaxialMaterial ElasticPPGap $t 1000.0 10.0 0.002 0.01 damage; return 0.03 }
        Steel01 { uniaxialMaterial Steel01 $t 10.0 1000.0 0.05; return 0.03 }
        Steel02 { uniaxialMaterial Steel02 $t 10.0 1000.0 0.05 18 0.925 0.15; return 0.03 }
        Concrete01 { uniaxialMaterial Concrete01 $t -30.0 -0.002 -6.0 -0.005; return 0.004 }
        Concrete02 { uniaxialMaterial Concrete02 $t -30.0 -0.002 -6.0 -0.006 0.1 3.0 300.0; return 0.004 }
        Concrete04 { uniaxialMaterial Concrete04 $t -30.0 -0.002 -0.006 25000.0 3.0 0.0002; return 0.004 }
        ENT { uniaxialMaterial ENT $t 1000.0; return 0.01 }
        Viscous { uniaxialMaterial Viscous $t 10.0 0.5; return 0.01 }
        ElasticBilin { uniaxialMaterial ElasticBilin $t 1000.0 200.0 0.005; return 0.02 }
        ElasticMultiLinear {
            uniaxialMaterial ElasticMultiLinear $t 0.0 -strain -0.03 -0.01 0.0 0.01 0.03 -stress -30.0 -20.0 0.0 20.0 30.0
            return 0.025
        }
        Hysteretic {
            uniaxialMaterial Hysteretic $t 10.0 0.01 15.0 0.05 -10.0 -0.01 -15.0 -0.05 0.8 0.2 0.01 0.01 0.0
            return 0.04
        }
        MultiLinear { uniaxialMaterial MultiLinear $t 0.01 10.0 0.03 15.0 0.1 18.0; return 0.05 }
        SteelMPF { uniaxialMaterial SteelMPF $t 10.0 10.0 1000.0 0.02 0.02 20.0 0.925 0.15; return 0.03 }
        ModIMKPeakOriented {
            uniaxialMaterial ModIMKPeakOriented $t 1000.0 0.02 0.02 10.0 -10.0 10.0 10.0 10.0 10.0 1.0 1.0 1.0 1.0 0.02 0.02 0.06 0.06 0.3 0.3 0.1 0.1 1.0 1.0
            return 0.05
        }
        IMKBilin {
            uniaxialMaterial IMKBilin $t 1000.0 0.02 0.06 0.1 10.0 1.15 0.3 0.02 0.06 0.1 10.0 1.15 0.3 10.0 10.0 10.0 1.0 1.0 1.0 1.0 1.0
            return 0.05
        }
        Pinching4 {
            uniaxialMaterial Pinching4 $t 250.0 0.002 400.0 0.008 450.0 0.02 100.0 0.04 -200.0 -0.0015 -350.0 -0.007 -400.0 -0.025 -80.0 -0.045 0.5 0.25 0.05 0.4 0.2 0.1 1.0 0.2 0.3 0.2 0.9 0.5 0.5 2.0 2.0 0.5 1.0 0.0 1.0 1.0 0.9 10.0 energy
            return 0.03
        }
        ReinforcingSteel { uniaxialMaterial ReinforcingSteel $t 60.0 90.0 29000.0 1000.0 0.008 0.12; return 0.01 }
        BoucWen { uniaxialMaterial BoucWen $t 0.1 2000.0 1.0 1.0 0.5 0.5 1.0 0.0 0.0 0.0; return 0.02 }
        Parallel {
            uniaxialMaterial Elastic $a 100.0
            uniaxialMaterial Steel01 $b 10.0 1000.0 0.05
            uniaxialMaterial Parallel $t $a $b
            return 0.03
        }
        Series {
            uniaxialMaterial Elastic $a 2000.0
            uniaxialMaterial Steel01 $b 10.0 1000.0 0.05
            uniaxialMaterial Series $t $a $b
            return 0.03
        }
        MinMax {
            uniaxialMaterial Steel01 $a 10.0 1000.0 0.05
            uniaxialMaterial MinMax $t $a -min -0.05 -max 0.035
            return 0.03
        }
        InitStrainMaterial {
            uniaxialMaterial Steel01 $a 10.0 1000.0 0.05
            uniaxialMaterial InitStrainMaterial $t $a 0.002
            return 0.03
        }
        Fatigue {
            uniaxialMaterial Steel01 $a 10.0 1000.0 0.05
            uniaxialMaterial Fatigue $t $a -E0 0.05 -m -0.5
            return 0.03
        }
        default { error "no test material $name" }
    }
}

# every material `material` knows
set ::materials {Elastic ElasticPP ElasticPPGap Steel01 Steel02 Concrete01 Concrete02 Concrete04
    ENT Viscous ElasticBilin ElasticMultiLinear Hysteretic MultiLinear SteelMPF ModIMKPeakOriented
    IMKBilin Pinching4 ReinforcingSteel BoucWen Parallel Series MinMax InitStrainMaterial Fatigue}

proc nodes {i args} {
    set x [expr {10.0 * $i}]
    foreach {k y} $args { node [expr {100 * $i + $k}] $x $y }
}

proc drive {i amp} {
    lappend ::drives [list [expr {100 * $i + 2}] $amp]
}

proc record {i} {
    set b [expr {100 * $i + 1}]
    set t [expr {100 * $i + 2}]
    recorder Node -file disp$i.out -time -precision 17 -node $t -dof 1 2 3 disp
    recorder Node -file reac$i.out -precision 17 -node $b -dof 1 2 3 reaction
}

# a zeroLength spring of material `name` between a fixed node and the driven one
proc spring {i name} {
    nodes $i 1 0.0 2 0.0
    fix [expr {100 * $i + 1}] 1 1 1
    fix [expr {100 * $i + 2}] 0 1 1
    mass [expr {100 * $i + 2}] 1.0 1.0 0.0
    set amp [material $name [expr {100 * $i + 10}]]
    element zeroLength [expr {100 * $i + 1}] [expr {100 * $i + 1}] [expr {100 * $i + 2}] -mat [expr {100 * $i + 10}] -dir 1
    drive $i $amp
    record $i
}

# a fiber section `s`: Steel02 flanges and a Concrete02 web (materials s + 1, s + 2)
proc fiber_section {s} {
    uniaxialMaterial Concrete02 [expr {$s + 1}] -30000.0 -0.002 -6000.0 -0.006 0.1 3000.0 300000.0
    uniaxialMaterial Steel02 [expr {$s + 2}] 350000.0 200e6 0.02 18 0.925 0.15
    section Fiber $s {
        patch rect [expr {$s + 2}] 2 1 -0.15 -0.1 -0.135 0.1
        patch rect [expr {$s + 2}] 6 1 -0.135 -0.005 0.135 0.005
        patch rect [expr {$s + 1}] 2 1 -0.05 -0.05 0.05 0.05
        patch rect [expr {$s + 2}] 2 1 0.135 -0.1 0.15 0.1
    }
}

# a column of two `kind` elements (forceBeamColumn, dispBeamColumn, elasticBeamColumn,
# ElasticTimoshenkoBeam) on a `transf` transformation, free masses at mid height and at the
# top, shaken by the ground motion of pattern 1
proc column {i kind transf} {
    nodes $i 1 0.0 3 1.5 2 3.0
    set b [expr {100 * $i + 1}]
    set m [expr {100 * $i + 3}]
    set t [expr {100 * $i + 2}]
    fix $b 1 1 1
    mass $m 40.0 40.0 0.0
    mass $t 40.0 40.0 0.0
    geomTransf $transf [expr {100 * $i + 1}]
    set tr [expr {100 * $i + 1}]
    set s [expr {100 * $i + 10}]
    foreach {e from to} [list [expr {100 * $i + 1}] $b $m [expr {100 * $i + 2}] $m $t] {
        switch -- $kind {
            forceBeamColumn - dispBeamColumn {
                if {$e % 100 == 1} {
                    fiber_section $s
                    beamIntegration Lobatto $s $s 4
                }
                element $kind $e $from $to $tr $s
            }
            elasticBeamColumn { element elasticBeamColumn $e $from $to 0.09 30e6 6.75e-4 $tr }
            ElasticTimoshenkoBeam { element ElasticTimoshenkoBeam $e $from $to 30e6 12.5e6 0.09 6.75e-4 0.075 $tr }
        }
    }
    record $i
}

# two trusses (linear and corotational, Steel02) meeting at the driven node
proc trusses {i} {
    nodes $i 1 0.0 2 2.0
    node [expr {100 * $i + 3}] [expr {10.0 * $i + 2.0}] 0.0
    fix [expr {100 * $i + 1}] 1 1 1
    fix [expr {100 * $i + 3}] 1 1 1
    fix [expr {100 * $i + 2}] 0 0 1
    mass [expr {100 * $i + 2}] 5.0 5.0 0.0
    uniaxialMaterial Steel02 [expr {100 * $i + 10}] 300.0 200000.0 0.02
    element truss [expr {100 * $i + 1}] [expr {100 * $i + 1}] [expr {100 * $i + 2}] 0.01 [expr {100 * $i + 10}]
    element corotTruss [expr {100 * $i + 2}] [expr {100 * $i + 3}] [expr {100 * $i + 2}] 0.01 [expr {100 * $i + 10}]
    drive $i 0.02
    record $i
}

# a zeroLengthSection of an elastic section aggregated with a yielding shear spring
proc section_spring {i} {
    nodes $i 1 0.0 2 0.0
    fix [expr {100 * $i + 1}] 1 1 1
    mass [expr {100 * $i + 2}] 1.0 1.0 0.1
    set s [expr {100 * $i + 10}]
    section Elastic [expr {$s + 1}] 1000.0 1.0 1.0
    uniaxialMaterial Steel01 [expr {$s + 2}] 10.0 1000.0 0.05
    section Aggregator $s [expr {$s + 2}] Vy -section [expr {$s + 1}]
    element zeroLengthSection [expr {100 * $i + 1}] [expr {100 * $i + 1}] [expr {100 * $i + 2}] $s
    drive $i 0.03
    record $i
}

# a twoNodeLink with a Steel01 shear and an elastic axial spring
proc link {i} {
    nodes $i 1 0.0 2 1.0
    fix [expr {100 * $i + 1}] 1 1 1
    fix [expr {100 * $i + 2}] 0 0 1
    mass [expr {100 * $i + 2}] 1.0 1.0 0.0
    uniaxialMaterial Steel01 [expr {100 * $i + 10}] 10.0 1000.0 0.05
    uniaxialMaterial Elastic [expr {100 * $i + 11}] 5000.0
    element twoNodeLink [expr {100 * $i + 1}] [expr {100 * $i + 1}] [expr {100 * $i + 2}] -mat [expr {100 * $i + 10}] [expr {100 * $i + 11}] -dir 2 1
    drive $i 0.03
    record $i
}

# the MR damper beside an elastic spring, and an elastomeric bearing
proc devices {i} {
    nodes $i 1 0.0 2 0.0
    node [expr {100 * $i + 3}] [expr {10.0 * $i}] 0.0
    fix [expr {100 * $i + 1}] 1 1 1
    fix [expr {100 * $i + 2}] 0 1 1
    fix [expr {100 * $i + 3}] 0 0 1
    mass [expr {100 * $i + 2}] 1.0 0.0 0.0
    mass [expr {100 * $i + 3}] 1.0 1.0 0.0
    uniaxialMaterial Elastic [expr {100 * $i + 10}] 1000.0
    element seisfeMRDamper [expr {100 * $i + 1}] [expr {100 * $i + 1}] [expr {100 * $i + 2}] -dir 1 -spencer1997 -voltage 1.5
    element zeroLength [expr {100 * $i + 2}] [expr {100 * $i + 1}] [expr {100 * $i + 2}] -mat [expr {100 * $i + 10}] -dir 1
    element seisfeElastomericBearing [expr {100 * $i + 3}] [expr {100 * $i + 2}] [expr {100 * $i + 3}] -bilinear 1000.0 0.005 0.1 -axial 1e5 -shearDir 1 -axialDir 2
    drive $i 0.01
    record $i
}

# pattern 2 (the prescribed displacements) and the analysis: `integrator` its words,
# `rayleigh` 0 none, 1 current tangent, 2 committed tangent
proc run_analysis {steps integrator rayleigh} {
    set vals {}
    for {set k 0} {$k <= $steps + 1} {incr k} {
        lappend vals [expr {sin(0.3 * $k) * (0.5 + 2.0 * $k / $steps)}]
    }
    timeSeries Path 2 -dt 0.01 -values $vals
    pattern Plain 2 2 {
        foreach d $::drives { sp [lindex $d 0] 1 [lindex $d 1] }
    }
    timeSeries Path 3 -dt 0.01 -values $vals -factor 9.81
    pattern UniformExcitation 1 1 -accel 3
    switch -- $rayleigh {
        1 { rayleigh 0.1 0.0005 0.0 0.0 }
        2 { rayleigh 0.1 0.0 0.0 0.0005 }
    }
    constraints Transformation
    numberer RCM
    system BandGeneral
    test NormDispIncr 1e-10 40
    algorithm Newton
    integrator {*}$integrator
    analysis Transient
}
set ::drives {}
