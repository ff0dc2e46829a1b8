# One zeroLength spring per material of cli/src/commands/material_more.rs under cyclic
# DisplacementControl (Newton); node displacement and element force recorded per case.
# Run by OpenSees (gen.sh) and by seisfe (cli/tests/materials_tcl.rs).
set defs {
  {Hysteretic 11 50.0 0.002 60.0 0.01 20.0 0.03 -40.0 -0.0015 -55.0 -0.012 -15.0 -0.035 0.8 0.2 0.01 0.02 0.3}
  {Hysteretic 11 50.0 0.002 30.0 0.03 -45.0 -0.002 -20.0 -0.04 0.3 0.1 0.05 0.05}
  {MinMax 11 1 -min -0.02 -max 0.03}
  {Series 11 1 2}
  {MultiLinear 11 0.002 50.0 0.005 56.0 0.01 40.0 0.03 35.0}
  {SteelMPF 11 60.0 55.0 29000.0 0.01 0.02 18.0 0.9 0.1 0.02 1.0 0.03 1.5}
  {ModIMKPeakOriented 11 10000.0 0.02 0.04 100.0 -80.0 0.6 0.8 1.0 0.7 1.2 1.0 1.1 0.9 0.02 0.03 0.06 0.08 0.3 0.2 0.09 0.12 1.0 0.8}
}
set case 0
foreach def $defs {
  incr case
  wipe
  model basic -ndm 1 -ndf 1
  uniaxialMaterial Steel01 1 50.0 29000.0 0.02
  uniaxialMaterial Elastic 2 58000.0
  uniaxialMaterial {*}$def
  node 1 0.0
  node 2 0.0
  fix 1 1
  element zeroLength 1 1 2 -mat 11 -dir 1
  timeSeries Linear 1
  pattern Plain 1 1 { load 2 1.0 }
  recorder Node -file disp_$case.txt -precision 17 -node 2 -dof 1 disp
  recorder Element -file force_$case.txt -precision 17 -ele 1 force
  constraints Plain
  numberer Plain
  system FullGeneral
  test NormDispIncr 1e-12 50 0
  algorithm Newton
  set u 0.0
  foreach peak {0.003 -0.003 0.01 -0.006 0.02 -0.012 0.028 -0.02 0.0} {
    set n 25
    set du [expr {($peak - $u) / $n}]
    integrator DisplacementControl 2 1 $du
    analysis Static
    for {set k 0} {$k < $n} {incr k} {
      if {[analyze 1] != 0} { exit 3 }
    }
    set u $peak
  }
}
