"""2D portal frame, elasticBeamColumn (Linear), eigen then a static lateral push."""
import json
import openseespy.opensees as ops

ops.wipe()
ops.model('basic', '-ndm', 2, '-ndf', 3)
for tag, x, y in [(1, 0.0, 0.0), (2, 6.0, 0.0), (3, 0.0, 3.5), (4, 6.0, 3.5)]:
    ops.node(tag, x, y)
ops.fix(1, 1, 1, 1)
ops.fix(2, 1, 1, 1)
ops.mass(3, 10.0, 10.0, 0.0)
ops.mass(4, 10.0, 10.0, 0.0)
ops.geomTransf('Linear', 1)
ops.element('elasticBeamColumn', 1, 1, 3, 0.02, 2.0e8, 4.0e-4, 1)
ops.element('elasticBeamColumn', 2, 2, 4, 0.02, 2.0e8, 4.0e-4, 1)
ops.element('elasticBeamColumn', 3, 3, 4, 0.03, 2.0e8, 8.0e-4, 1)
lam = ops.eigen('-fullGenLapack', 2)
ops.timeSeries('Linear', 1)
ops.pattern('Plain', 1, 1)
ops.load(3, 10.0, -5.0, 0.0)
ops.load(4, 0.0, -5.0, 0.0)
ops.system('BandGeneral')
ops.numberer('RCM')
ops.constraints('Plain')
ops.test('NormDispIncr', 1e-12, 10)
ops.algorithm('Newton')
ops.integrator('LoadControl', 0.25)
ops.analysis('Static')
ok = ops.analyze(4)
ops.reactions()
print(json.dumps(dict(
    ok=ok, lam=lam, time=ops.getTime(), u3=ops.nodeDisp(3), u4x=ops.nodeDisp(4, 1),
    r1=ops.nodeReaction(1), f3=ops.eleResponse(3, 'force'), nodes=ops.getNodeTags(),
    eles=ops.getEleTags(), coord=ops.nodeCoord(4), iters=ops.testIter())))
