# `analyze 1` in a Tcl loop with fallback logic: Newton with 3 iterations, then
# ModifiedNewton with 100, then Newton with 40 (the replay of a resumed run must take the
# same path: every `analyze` reply and `nodeDisp` / `getTime` result comes from the log).
source components.tcl
model basic -ndm 2 -ndf 3
spring 1 Steel02
spring 2 BoucWen
column 3 forceBeamColumn Corotational
run_analysis 80 {Newmark 0.5 0.25} 1
test NormDispIncr 1e-10 3
set fallbacks 0
for {set k 0} {$k < 80} {incr k} {
    set ok [analyze 1 0.01]
    if {$ok != 0} {
        incr fallbacks
        test NormDispIncr 1e-10 100
        algorithm ModifiedNewton
        set ok [analyze 1 0.01]
        if {$ok != 0} {
            incr fallbacks 100
            algorithm Newton
            test NormDispIncr 1e-10 40
            set ok [analyze 1 0.01]
        }
        algorithm Newton
        test NormDispIncr 1e-10 3
    }
    if {$ok != 0} { error "step $k failed" }
    set u [nodeDisp 302 1]
}
puts "fallbacks $fallbacks t [getTime] u $u"
