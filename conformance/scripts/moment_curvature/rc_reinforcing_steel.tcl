# cyclic curvature legs on an RC fiber section with ReinforcingSteel bars (Dhakal-Maekawa
# buckling) and Concrete02, under a held axial load
wipe
model basic -ndm 2 -ndf 3

uniaxialMaterial Concrete02 1 -5.0 -0.0025 -3.5 -0.012 0.1 0.5 300.0
uniaxialMaterial Concrete01 2 -4.0 -0.002 -1.0 -0.006
uniaxialMaterial ReinforcingSteel 3 60.0 90.0 29000.0 1000.0 0.008 0.12 -DMBuck 8.0 0.9
section Fiber 1 {
    patch rect 1 8 1 -8.0 -8.0 8.0 8.0
    patch rect 2 10 1 -10.0 8.0 10.0 10.0
    patch rect 2 10 1 -10.0 -10.0 10.0 -8.0
    patch rect 2 1 1 -10.0 -8.0 -8.0 8.0
    patch rect 2 1 1 8.0 -8.0 10.0 8.0
    layer straight 3 3 0.79 -8.0 8.0 -8.0 -8.0
    layer straight 3 2 0.79 0.0 8.0 0.0 -8.0
    layer straight 3 3 0.79 8.0 8.0 8.0 -8.0
}
node 1 0.0 0.0
node 2 0.0 0.0
fix 1 1 1 1
fix 2 0 1 0
element zeroLengthSection 1 1 2 1
recorder Node -file curvature.out -time -precision 16 -node 2 -dof 1 3 disp
recorder Element -file moment.out -time -precision 16 -ele 1 force
timeSeries Linear 1
pattern Plain 1 1 { load 2 -200.0 0.0 0.0 }
constraints Plain
numberer Plain
system BandGeneral
test NormUnbalance 1e-9 30
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
loadConst -time 0.0
timeSeries Linear 2
pattern Plain 2 2 { load 2 0.0 0.0 1.0 }
set k 0.0
foreach p {0.0005 -0.0005 0.001 -0.001 0.002 -0.002 0.003} {
    set n 20
    integrator DisplacementControl 2 3 [expr ($p - $k) / $n]
    if {[analyze $n] != 0} { puts "analyze failed near $p"; exit 1 }
    set k $p
}
