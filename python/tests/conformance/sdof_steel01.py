"""SDOF zeroLength Steel01 under a sine ground motion (Path -values), Newmark, a Python
loop of analyze(1, dt) reading the state each step."""
import json
import math
import openseespy.opensees as ops

ops.wipe()
ops.model('basic', '-ndm', 1, '-ndf', 1)
ops.node(1, 0.0)
ops.node(2, 0.0)
ops.fix(1, 1)
ops.mass(2, 2.0)
ops.uniaxialMaterial('Steel01', 1, 30.0, 1000.0, 0.05)
ops.element('zeroLength', 1, 1, 2, '-mat', 1, '-dir', 1)
dt = 0.01
values = [8.0 * math.sin(2 * math.pi * 1.5 * i * dt) for i in range(301)]
ops.timeSeries('Path', 1, '-dt', dt, '-values', *values, '-factor', 1.0)
ops.pattern('UniformExcitation', 1, 1, '-accel', 1)
ops.rayleigh(0.1, 0.0, 0.0, 0.0)
ops.system('FullGeneral')
ops.numberer('Plain')
ops.constraints('Plain')
ops.test('NormDispIncr', 1e-12, 25)
ops.algorithm('Newton')
ops.integrator('Newmark', 0.5, 0.25)
ops.analysis('Transient')
rows = []
for _ in range(400):
    ok = ops.analyze(1, dt)
    rows.append([ok, ops.getTime(), ops.nodeDisp(2, 1), ops.nodeVel(2, 1), ops.nodeAccel(2, 1),
                 ops.eleResponse(1, 'material', 1, 'stress')[0], ops.testIter()])
print(json.dumps(dict(rows=rows)))
