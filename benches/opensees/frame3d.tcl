# 3D elastic moment frame of NX x NY bays and NZ stories (elasticBeamColumn, Linear
# transformation), gravity in 10 load steps, then 100 Newmark steps under a horizontal
# sine base acceleration. Sizes from the environment (NX NY NZ, default 10 10 20) and the
# linear system from SYSTEM (default UmfPack), so OpenSees and seisfe run the same file.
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
set E 3.0e7
set G 1.25e7
set Ac 0.25; set Jc 0.0088; set Ic 0.0052
set Ab 0.18; set Jb 0.0040; set Ib 0.0054
set e 0
for {set k 1} {$k <= $nz} {incr k} {
    for {set j 0} {$j <= $ny} {incr j} {
        for {set i 0} {$i <= $nx} {incr i} {
            element elasticBeamColumn [incr e] [nid $i $j [expr {$k - 1}]] [nid $i $j $k] $Ac $E $G $Jc $Ic $Ic 1
            if {$i < $nx} {
                element elasticBeamColumn [incr e] [nid $i $j $k] [nid [expr {$i + 1}] $j $k] $Ab $E $G $Jb $Ib $Ib 2
            }
            if {$j < $ny} {
                element elasticBeamColumn [incr e] [nid $i $j $k] [nid $i [expr {$j + 1}] $k] $Ab $E $G $Jb $Ib $Ib 2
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
integrator LoadControl 0.1
analysis Static
analyze 10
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
analyze $steps 0.01
