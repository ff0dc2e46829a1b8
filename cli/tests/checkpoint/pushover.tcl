# Gravity in load-controlled steps (adaptive LoadControl), loadConst -time 0, then a
# pushover under DisplacementControl with an adaptive increment in a Tcl loop (`analyze 1`
# until a target drift, ModifiedNewton -initial as fallback).
source components.tcl
model basic -ndm 2 -ndf 3
column 1 forceBeamColumn PDelta
column 2 dispBeamColumn Corotational
# gravity in 10 load-controlled steps, held constant
timeSeries Linear 5
pattern Plain 5 5 { load 102 0.0 -200.0 0.0; load 202 0.0 -200.0 0.0 }
constraints Plain
numberer RCM
system BandGeneral
test NormDispIncr 1e-10 40
algorithm Newton
integrator LoadControl 0.1 4 0.05 0.2
analysis Static
if {[analyze 10] != 0} { error "gravity failed" }
loadConst -time 0.0
# pushover of the top of column 1 with an adaptive displacement increment
timeSeries Linear 6
pattern Plain 6 6 { load 102 1.0 0.0 0.0; load 202 1.0 0.0 0.0 }
integrator DisplacementControl 102 1 0.001 3 0.0002 0.002
analysis Static
set ok 0
while {$ok == 0 && [nodeDisp 102 1] < 0.06} {
    set ok [analyze 1]
    if {$ok != 0} {
        algorithm ModifiedNewton -initial
        set ok [analyze 1]
        algorithm Newton
    }
}
if {$ok != 0} { error "pushover failed" }
