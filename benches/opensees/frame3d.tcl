# 3D moment frame of NX x NY bays and NZ stories, gravity in GRAV load steps (default 10),
# then STEPS Newmark steps (default 100) under a horizontal sine base acceleration. Sizes
# from the environment (NX NY NZ, default 10 10 20), the linear system from SYSTEM (default
# UmfPack) and the members from KIND, so OpenSees and seisfe run the same file:
#   KIND=elastic (default): elasticBeamColumn, Linear transformation;
#   KIND=fiber: ELEMENT (forceBeamColumn, the default, or dispBeamColumn), Lobatto NIP
#     points (default 5) of a steel W section of Steel02 fibers (two flanges and a web, NF
#     fibers per plate, default 6; torsion -GJ), Linear transformation.
# The transient phase is timed in the script (`clock microseconds`): the file TIMING (none
# when unset; seisfe opens files relative to the script's folder, OpenSees relative to the
# working directory, so time_tcl.py passes an absolute path) gets
# "first_step_s later_steps later_s", i.e. the first step (which factors the matrix once
# in seisfe's linear path) and the STEPS-1 steps after it, so time per step excludes the
# model building and gravity.
proc env_or {name default} {
    global env
    if {[info exists env($name)]} { return $env($name) }
    return $default
}
set nx [env_or NX 10]
set ny [env_or NY 10]
set nz [env_or NZ 20]
set system [env_or SYSTEM UmfPack]
set steps [env_or STEPS 100]
set kind [env_or KIND elastic]
set grav [env_or GRAV 10]
set nip [env_or NIP 5]
set nf [env_or NF 6]
set element [env_or ELEMENT forceBeamColumn]

wipe
model BasicBuilder -ndm 3 -ndf 6
set bay 6.0
set h 3.5
proc nid {i j k} {
    global nx ny
    return [expr {1 + $i + ($nx + 1) * ($j + ($ny + 1) * $k)}]
}
for {set k 0} {$k <= $nz} {incr k} {
    for {set j 0} {$j <= $ny} {incr j} {
        for {set i 0} {$i <= $nx} {incr i} {
            set n [nid $i $j $k]
            node $n [expr {$i * $bay}] [expr {$j * $bay}] [expr {$k * $h}]
            if {$k == 0} {
                fix $n 1 1 1 1 1 1
            } else {
                mass $n 20.0 20.0 20.0 0.0 0.0 0.0
            }
        }
    }
}
# columns along Z; beams along X and Y
geomTransf Linear 1 1 0 0
geomTransf Linear 2 0 0 1
if {$kind eq "elastic"} {
    set E 3.0e7
    set G 1.25e7
    set Ac 0.25; set Jc 0.0088; set Ic 0.0052
    set Ab 0.18; set Jb 0.0040; set Ib 0.0054
    proc member {e i j sec transf} {
        global E G Ac Jc Ic Ab Jb Ib
        if {$sec == 1} {
            element elasticBeamColumn $e $i $j $Ac $E $G $Jc $Ic $Ic $transf
        } else {
            element elasticBeamColumn $e $i $j $Ab $E $G $Jb $Ib $Ib $transf
        }
    }
} elseif {$kind eq "fiber"} {
    # steel: Fy 350 MPa, E 200 GPa, 1 % hardening (kN, m)
    uniaxialMaterial Steel02 1 3.5e5 2.0e8 0.01 18.0 0.925 0.15
    set G 7.7e7
    # W section of depth d, flange width bf, flange and web thicknesses tf tw: NF fibers
    # across each flange and NF through the web; GJ of the open section, sum b t^3 / 3
    proc wsection {tag d bf tf tw} {
        global G nf
        set hw [expr {$d / 2.0 - $tf}]
        set gj [expr {$G * (2.0 * $bf * pow($tf, 3) + 2.0 * $hw * pow($tw, 3)) / 3.0}]
        section Fiber $tag -GJ $gj {
            patch rect 1 1 $nf $hw [expr {-$bf / 2.0}] [expr {$d / 2.0}] [expr {$bf / 2.0}]
            patch rect 1 1 $nf [expr {-$d / 2.0}] [expr {-$bf / 2.0}] [expr {-$hw}] [expr {$bf / 2.0}]
            patch rect 1 $nf 1 [expr {-$hw}] [expr {-$tw / 2.0}] $hw [expr {$tw / 2.0}]
        }
    }
    wsection 1 0.45 0.40 0.05 0.03
    wsection 2 0.60 0.25 0.025 0.015
    beamIntegration Lobatto 1 1 $nip
    beamIntegration Lobatto 2 2 $nip
    proc member {e i j sec transf} {
        global element
        element $element $e $i $j $transf $sec
    }
} else {
    error "KIND must be elastic or fiber, not $kind"
}
set e 0
for {set k 1} {$k <= $nz} {incr k} {
    for {set j 0} {$j <= $ny} {incr j} {
        for {set i 0} {$i <= $nx} {incr i} {
            member [incr e] [nid $i $j [expr {$k - 1}]] [nid $i $j $k] 1 1
            if {$i < $nx} {
                member [incr e] [nid $i $j $k] [nid [expr {$i + 1}] $j $k] 2 2
            }
            if {$j < $ny} {
                member [incr e] [nid $i $j $k] [nid $i [expr {$j + 1}] $k] 2 2
            }
        }
    }
}
set top [nid $nx $ny $nz]
recorder Node -file roof.out -precision 16 -time -node $top -dof 1 2 3 disp

timeSeries Linear 1
pattern Plain 1 1 {
    for {set k 1} {$k <= $nz} {incr k} {
        for {set j 0} {$j <= $ny} {incr j} {
            for {set i 0} {$i <= $nx} {incr i} {
                load [nid $i $j $k] 0.0 0.0 -196.2 0.0 0.0 0.0
            }
        }
    }
}
constraints Plain
numberer RCM
system $system
test NormDispIncr 1.0e-8 10
algorithm Newton
integrator LoadControl [expr {1.0 / $grav}]
analysis Static
analyze $grav
loadConst -time 0.0

timeSeries Sine 2 0.0 10.0 0.5 -factor 2.94
pattern UniformExcitation 2 1 -accel 2
rayleigh 0.2 0.0 0.002 0.0
wipeAnalysis
constraints Plain
numberer RCM
system $system
test NormDispIncr 1.0e-8 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
set t0 [clock microseconds]
analyze 1 0.01
set t1 [clock microseconds]
if {$steps > 1} { analyze [expr {$steps - 1}] 0.01 }
set t2 [clock microseconds]
set timing [env_or TIMING ""]
if {$timing ne ""} {
    set f [open $timing w]
    puts $f "[expr {($t1 - $t0) * 1e-6}] [expr {$steps - 1}] [expr {($t2 - $t1) * 1e-6}]"
    close $f
}
