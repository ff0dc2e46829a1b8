# cyclic curvature legs on the RC section with a held axial load
wipe
model basic -ndm 2 -ndf 3

# RC section 0.4 x 0.4 m: confined core Concrete02, cover Concrete01, Steel02 bars
uniaxialMaterial Concrete02 1 -34000.0 -0.0025 -24000.0 -0.012 0.1 2500.0 1.5e6
uniaxialMaterial Concrete01 2 -28000.0 -0.002 -5000.0 -0.006
uniaxialMaterial Steel02 3 420000.0 200e6 0.01 18 0.925 0.15
section Fiber 1 {
    patch rect 1 8 1 -0.16 -0.16 0.16 0.16
    patch rect 2 10 1 -0.2 0.16 0.2 0.2
    patch rect 2 10 1 -0.2 -0.2 0.2 -0.16
    patch rect 2 1 1 -0.2 -0.16 -0.16 0.16
    patch rect 2 1 1 0.16 -0.16 0.2 0.16
    layer straight 3 3 0.000491 -0.16 0.16 -0.16 -0.16
    layer straight 3 2 0.000491 0.0 0.16 0.0 -0.16
    layer straight 3 3 0.000491 0.16 0.16 0.16 -0.16
}
node 1 0.0 0.0
node 2 0.0 0.0
fix 1 1 1 1
fix 2 0 1 0
element zeroLengthSection 1 1 2 1
recorder Node -file curvature.out -time -precision 16 -node 2 -dof 1 3 disp
recorder Element -file moment.out -time -precision 16 -ele 1 force
recorder Element -file fibers.out -time -precision 16 -ele 1 section fiber 0.18 0.0 stress
timeSeries Linear 1
pattern Plain 1 1 { load 2 -1000.0 0.0 0.0 }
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
foreach p {0.004 -0.004 0.008 -0.008 0.012} {
    set n 20
    integrator DisplacementControl 2 3 [expr ($p - $k) / $n]
    analyze $n
    set k $p
}
