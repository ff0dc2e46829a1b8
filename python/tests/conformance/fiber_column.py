"""Fiber section (patch rect, layer straight; Concrete02, Steel02), dispBeamColumn with
Lobatto, axial load then cyclic DisplacementControl."""
import json
import openseespy.opensees as ops

ops.wipe()
ops.model('basic', '-ndm', 2, '-ndf', 3)
ops.node(1, 0.0, 0.0)
ops.node(2, 0.0, 100.0)
ops.fix(1, 1, 1, 1)
ops.uniaxialMaterial('Concrete02', 1, -4.0, -0.002, -0.8, -0.006, 0.1, 0.4, 200.0)
ops.uniaxialMaterial('Steel02', 2, 60.0, 29000.0, 0.01, 18.0, 0.925, 0.15)
ops.section('Fiber', 1)
ops.patch('rect', 1, 8, 2, -10.0, -6.0, 10.0, 6.0)
ops.layer('straight', 2, 3, 0.6, 8.0, -4.0, 8.0, 4.0)
ops.layer('straight', 2, 3, 0.6, -8.0, -4.0, -8.0, 4.0)
ops.geomTransf('Linear', 1)
ops.beamIntegration('Lobatto', 1, 1, 4)
ops.element('dispBeamColumn', 1, 1, 2, 1, 1)
ops.timeSeries('Linear', 1)
ops.pattern('Plain', 1, 1)
ops.load(2, 0.0, -100.0, 0.0)
ops.system('BandGeneral')
ops.numberer('RCM')
ops.constraints('Plain')
ops.test('NormDispIncr', 1e-10, 50)
ops.algorithm('Newton')
ops.integrator('LoadControl', 0.1)
ops.analysis('Static')
ops.analyze(10)
ops.loadConst('-time', 0.0)
ops.timeSeries('Linear', 2)
ops.pattern('Plain', 2, 2)
ops.load(2, 1.0, 0.0, 0.0)
rows = []
for target in (0.5, -0.5, 1.0):
    u = ops.nodeDisp(2, 1)
    n = 20
    ops.integrator('DisplacementControl', 2, 1, (target - u) / n)
    for _ in range(n):
        ok = ops.analyze(1)
        ops.reactions()
        rows.append([ok, ops.nodeDisp(2, 1), -ops.nodeReaction(1, 1), ops.nodeReaction(1, 3)])
print(json.dumps(dict(rows=rows)))
