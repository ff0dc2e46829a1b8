"""Bad commands raise (they are not only printed) in both programs."""
import json
import openseespy.opensees as ops

ops.wipe()
ops.model('basic', '-ndm', 2, '-ndf', 3)
ops.node(1, 0.0, 0.0)
ops.node(2, 1.0, 0.0)
raised = {}
for name, call in [
    ('element with a missing node', lambda: ops.element('elasticBeamColumn', 1, 1, 9, 1.0, 1.0, 1.0, 1)),
    ('unknown material', lambda: ops.uniaxialMaterial('NoSuchMaterial', 1, 1.0)),
    ('nodeDisp of a missing node', lambda: ops.nodeDisp(99, 1)),
    ('fix of a missing node', lambda: ops.fix(42, 1, 1, 1)),
]:
    try:
        call()
        raised[name] = False
    except Exception:
        raised[name] = True
print(json.dumps(dict(raised=raised)))
