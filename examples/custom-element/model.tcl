# A node on the ground through this crate's components, used by name:
# GroundSpring (one node tied to the ground) with a CubicSpring material,
# force = k u + h u^3, loaded statically by P = 10 in 10 load-control steps.
# Run: cargo run -p seisfe-example-custom-element -- run examples/custom-element/model.tcl
# Each line printed is "lambda u"; the closed form is the real root of
# h u^3 + k u - lambda P = 0 (Cardano), checked in tests/tcl_model.rs.
set k 400.0
set h 4.0e5
set P 10.0

model basic -ndm 1 -ndf 1
node 1 0.0
uniaxialMaterial CubicSpring 1 $k $h
element GroundSpring 1 1 1 1

timeSeries Linear 1
pattern Plain 1 1 { load 1 $P }

constraints Plain
numberer Plain
system FullGeneral
test NormDispIncr 1e-14 30
algorithm Newton
integrator LoadControl 0.1
analysis Static

for {set i 1} {$i <= 10} {incr i} {
    if {[analyze 1] != 0} { exit 1 }
    puts "[getTime] [nodeDisp 1 1]"
}
