#!/usr/bin/env python3
"""Material-level references from real OpenSees for `materials/tests/opensees_materials.rs`.

Each case defines one or more uniaxialMaterials (the last is tested), drives it through a
piecewise-linear cyclic strain path with testUniaxialMaterial + setStrain (every increment
committed) and writes <case>.csv here: comment lines, then `strain,stress,tangent` rows.

Run with OpenSeesPy 3.7.x (its Linux wheel needs its bundled lib/ on LD_LIBRARY_PATH):
  export LD_LIBRARY_PATH=$(python -c 'import importlib.util,os;print(os.path.dirname(importlib.util.find_spec("openseespylinux").origin))')/lib
  python materials/tests/opensees/gen.py [case ...]
"""
import importlib.metadata
import os
import sys

import numpy as np
import openseespylinux.opensees as ops

HERE = os.path.dirname(os.path.abspath(__file__))
VERSION = importlib.metadata.version('openseespylinux')


def path(peaks, n):
    """Strain path 0 -> peaks[0] -> peaks[1] ..., about n increments in all, each leg evenly."""
    total = sum(abs(b - a) for a, b in zip([0.0] + peaks[:-1], peaks))
    step = total / n
    pts = [0.0]
    for p in peaks:
        a = pts[-1]
        k = max(1, int(np.ceil(abs(p - a) / step)))
        pts += list(np.linspace(a, p, k + 1)[1:])
    return pts


HYST_PEAKS = [0.001, -0.001, 0.004, -0.003, 0.012, -0.01, 0.006, 0.025, -0.03, -0.02, 0.04, -0.05, 0.0]

STEEL_PEAKS = [0.003, -0.003, 0.01, -0.006, 0.004, -0.002, 0.02, -0.012, 0.04, -0.02, 0.05, 0.0]
CONC_PEAKS = [0.0001, -0.001, 0.0002, -0.002, -0.001, -0.003, 0.0005, -0.004, -0.002, -0.007,
              0.001, -0.005, 0.0003]
IMK_PEAKS = [0.005, -0.005, 0.015, -0.015, 0.03, -0.03, 0.02, -0.01, 0.05, -0.05, 0.08, -0.1,
             0.0]

PINCH_PEAKS = [0.003, -0.003, 0.006, -0.004, 0.002, -0.001, 0.01, -0.008, 0.004, -0.002, 0.015,
               -0.015, 0.02, 0.01, 0.025, -0.03, -0.02, 0.03, -0.035, 0.01, -0.045, 0.0]
RS_PEAKS = [0.003, -0.002, 0.015, 0.008, 0.012, -0.01, -0.004, -0.008, 0.03, 0.02, 0.025, 0.01,
            0.028, -0.02, 0.04, -0.03, -0.025, -0.028, 0.06, 0.05, 0.055, -0.02, 0.0]
PINCH_BACKBONE = [250.0, 0.002, 400.0, 0.008, 450.0, 0.02, 100.0, 0.04,
                  -200.0, -0.0015, -350.0, -0.007, -400.0, -0.025, -80.0, -0.045]
PINCH_DAMAGE = [1.0, 0.2, 0.3, 0.2, 0.9, 0.5, 0.5, 2.0, 2.0, 0.5, 1.0, 0.0, 1.0, 1.0, 0.9, 10.0]
BW_PEAKS = [0.5, -0.5, 1.5, -1.0, 0.3, -0.2, 3.0, -3.0, 1.0, 2.0, -4.0, 0.0]
# ever smaller inner loops: branches 9 .. 20 of ReinforcingSteel and its wrap past the last rule
RS_NESTED = [0.03, 0.02, 0.026, 0.022, 0.025, 0.023, 0.0245, 0.0233, 0.0242, 0.0236, 0.0240,
             0.0237, 0.0239, 0.0238, 0.031, -0.02, -0.012, -0.018, -0.013, -0.017, -0.014, -0.016,
             -0.0145, -0.0155, -0.015, -0.0153, -0.0151, -0.025, 0.035, 0.01, 0.028, 0.015, 0.026,
             0.018, 0.033, -0.03, 0.0]
RS_BASE = ['ReinforcingSteel', 1, 60.0, 90.0, 29000.0, 1000.0, 0.008, 0.12]

# name: (list of uniaxialMaterial argument lists, the last one tested; strain peaks; increments)
CASES = {
    'hysteretic3': (
        [['Hysteretic', 1, 50.0, 0.002, 60.0, 0.01, 20.0, 0.03, -40.0, -0.0015, -55.0, -0.012,
          -15.0, -0.035, 0.8, 0.2, 0.01, 0.02, 0.3]],
        HYST_PEAKS, 600),
    'hysteretic3_zero': (
        [['Hysteretic', 1, 50.0, 0.002, 60.0, 0.01, -5.0, 0.03, -40.0, -0.0015, -50.0, -0.008,
          -4.0, -0.02, 0.5, 0.4, 0.0, 0.0]],
        HYST_PEAKS, 600),
    'hysteretic2': (
        [['Hysteretic', 1, 50.0, 0.002, 65.0, 0.03, -45.0, -0.002, -50.0, -0.04, 1.0, 1.0,
          0.0, 0.0, 0.5]],
        HYST_PEAKS, 500),
    'hysteretic2_pinch_soft': (
        [['Hysteretic', 1, 50.0, 0.002, 30.0, 0.03, -45.0, -0.002, -20.0, -0.04, 0.3, 0.1,
          0.05, 0.05]],
        HYST_PEAKS, 500),
    'minmax': (
        [['Steel01', 1, 50.0, 29000.0, 0.02], ['MinMax', 2, 1, '-min', -0.02, '-max', 0.03]],
        STEEL_PEAKS[:-3] + [0.035, -0.01], 500),
    'minmax_min': (
        [['Steel02', 1, 60.0, 29000.0, 0.01, 18.0, 0.925, 0.15], ['MinMax', 2, 1, '-min', -0.011]],
        STEEL_PEAKS, 500),
    'series_steel01': (
        [['Steel01', 1, 50.0, 29000.0, 0.02], ['Elastic', 2, 58000.0], ['Series', 3, 1, 2]],
        STEEL_PEAKS, 500),
    'series_steel02': (
        [['Steel02', 1, 60.0, 29000.0, 0.01, 18.0, 0.925, 0.15], ['Hysteretic', 2, 50.0, 0.002,
          65.0, 0.03, -45.0, -0.002, -50.0, -0.04, 0.8, 0.3, 0.0, 0.0], ['Series', 3, 1, 2]],
        STEEL_PEAKS, 700),
    'initstrain': (
        [['Steel01', 1, 50.0, 29000.0, 0.02], ['InitStrainMaterial', 2, 1, 0.001]],
        STEEL_PEAKS, 400),
    'initstrain_steel02': (
        [['Steel02', 1, 60.0, 29000.0, 0.01, 18.0, 0.925, 0.15], ['InitStrainMaterial', 2, 1, -0.003]],
        STEEL_PEAKS, 400),
    'multilinear': (
        [['MultiLinear', 1, 0.002, 50.0, 0.01, 60.0, 0.03, 62.0]],
        STEEL_PEAKS, 500),
    'multilinear_soft': (
        [['MultiLinear', 1, 0.002, 50.0, 0.005, 56.0, 0.01, 40.0, 0.03, 35.0]],
        STEEL_PEAKS, 500),
    'fatigue': (
        [['Steel01', 1, 50.0, 29000.0, 0.02], ['Fatigue', 2, 1, '-E0', 0.03, '-m', -0.5]],
        STEEL_PEAKS + [0.03, -0.03, 0.03, -0.03, 0.0], 600),
    'fatigue_defaults': (
        [['Steel02', 1, 60.0, 29000.0, 0.01, 18.0, 0.925, 0.15], ['Fatigue', 2, 1, '-max', 0.045]],
        STEEL_PEAKS, 500),
    'concrete04': (
        [['Concrete04', 1, -4.0, -0.002, -0.006, 3500.0]],
        CONC_PEAKS, 500),
    'concrete04_tension': (
        [['Concrete04', 1, -4.0, -0.002, -0.006, 3500.0, 0.4, 0.0008, 0.2]],
        CONC_PEAKS, 500),
    'concrete04_beta': (
        [['Concrete04', 1, -6.0, -0.0025, -0.012, 4000.0, 0.5, 0.001]],
        CONC_PEAKS, 500),
    'steelmpf': (
        [['SteelMPF', 1, 60.0, 65.0, 29000.0, 0.02, 0.015, 20.0, 0.925, 0.15]],
        STEEL_PEAKS, 600),
    # the path without its initial zero strain: OpenSees then counts the first loading as a
    # half cycle (SteelMPF's R at the first reversal differs)
    'steelmpf_nozero': (
        [['SteelMPF', 1, 60.0, 65.0, 29000.0, 0.02, 0.015, 20.0, 0.925, 0.15]],
        STEEL_PEAKS, 600),
    'fatigue_nozero': (
        [['Steel01', 1, 50.0, 29000.0, 0.02], ['Fatigue', 2, 1, '-E0', 0.03, '-m', -0.5]],
        STEEL_PEAKS + [0.03, -0.03, 0.03, -0.03, 0.0], 600),
    'modimk_nozero': (
        [['ModIMKPeakOriented', 1, 10000.0, 0.02, 0.04, 100.0, -80.0, 0.6, 0.8, 1.0, 0.7,
          1.2, 1.0, 1.1, 0.9, 0.02, 0.03, 0.06, 0.08, 0.3, 0.2, 0.09, 0.12, 1.0, 0.8]],
        IMK_PEAKS, 600),
    # unloading-stiffness factor NaN (negative ratio to the power 0.9): OpenSees then follows
    # the backbone on unloading
    'modimk_nan_nozero': (
        [['ModIMKPeakOriented', 1, 10000.0, 0.02, 0.04, 100.0, -80.0, 0.6, 0.8, 1.0, 0.7,
          1.2, 1.0, 1.1, 0.9, 0.02, 0.03, 0.06, 0.08, 0.3, 0.2, 0.09, 0.12, 1.0, 0.8]],
        [0.003, -0.003, 0.01, -0.006, 0.02, -0.012, 0.028, -0.02, 0.0], 225),
    'imkbilin_nozero': (
        [['IMKBilin', 1, 10000.0, 0.02, 0.06, 0.09, 100.0, 1.15, 0.3, 0.03, 0.08, 0.12, 80.0, 1.2,
          0.2, 0.6, 0.8, 0.7, 1.2, 1.0, 0.9, 1.0, 0.8]],
        IMK_PEAKS, 600),
    'steelmpf_iso': (
        [['SteelMPF', 1, 60.0, 55.0, 29000.0, 0.01, 0.02, 18.0, 0.9, 0.1, 0.02, 1.0, 0.03, 1.5]],
        STEEL_PEAKS, 600),
    'modimk': (
        [['ModIMKPeakOriented', 1, 10000.0, 0.03, 0.03, 100.0, -100.0, 1.5, 1.5, 1.5, 1.5,
          1.0, 1.0, 1.0, 1.0, 0.025, 0.025, 0.3, 0.3, 0.4, 0.4, 0.4, 0.4, 1.0, 1.0]],
        IMK_PEAKS, 600),
    'modimk_n': (
        [['ModIMKPeakOriented', 1, 10000.0, 0.02, 0.04, 100.0, -80.0, 0.6, 0.8, 1.0, 0.7,
          1.2, 1.0, 1.1, 0.9, 0.02, 0.03, 0.06, 0.08, 0.3, 0.2, 0.09, 0.12, 1.0, 0.8, 10.0]],
        IMK_PEAKS, 600),
    'imkbilin': (
        [['IMKBilin', 1, 10000.0, 0.025, 0.3, 0.4, 100.0, 1.1, 0.4, 0.025, 0.3, 0.4, 100.0, 1.1,
          0.4, 1.5, 1.5, 1.5, 1.0, 1.0, 1.0, 1.0, 1.0]],
        IMK_PEAKS, 600),
    'imkbilin_asym': (
        [['IMKBilin', 1, 10000.0, 0.02, 0.06, 0.09, 100.0, 1.15, 0.3, 0.03, 0.08, 0.12, 80.0, 1.2,
          0.2, 0.6, 0.8, 0.7, 1.2, 1.0, 0.9, 1.0, 0.8]],
        IMK_PEAKS, 600),
    'pinching4_energy': (
        [['Pinching4', 1] + PINCH_BACKBONE + [0.5, 0.25, 0.05, 0.4, 0.2, 0.1] + PINCH_DAMAGE
         + ['energy']],
        PINCH_PEAKS, 800),
    'pinching4_cycle': (
        [['Pinching4', 1] + PINCH_BACKBONE + [0.5, 0.25, 0.05, 0.4, 0.2, 0.1] + PINCH_DAMAGE
         + ['cycle']],
        PINCH_PEAKS, 800),
    # symmetric form, no damage, uForce above rForce (the rule without the 1e-8 gap)
    'pinching4_sym': (
        [['Pinching4', 1, 250.0, 0.002, 400.0, 0.008, 450.0, 0.02, 420.0, 0.04, 0.3, 0.2, 0.3]
         + [0.0] * 15 + [10.0, 'energy']],
        PINCH_PEAKS, 800),
    # symmetric form, damage by cycles, pinching points beyond the straight path
    'pinching4_sym_cycle': (
        [['Pinching4', 1, 100.0, 0.004, 160.0, 0.01, 180.0, 0.03, 60.0, 0.05, 0.8, 0.1, 0.0,
          0.6, 0.3, 1.0, 1.0, 0.8, 0.3, 0.2, 1.5, 1.5, 0.6, 0.4, 0.2, 1.0, 1.0, 0.7, 5.0, 'Cycle']],
        PINCH_PEAKS, 800),
    'reinforcing': (
        [RS_BASE], RS_PEAKS, 900),
    'reinforcing_gabuck': (
        [RS_BASE + ['-GABuck', 6.0, 1.0, 0.4, 0.5]], RS_PEAKS, 900),
    'reinforcing_dmbuck': (
        [RS_BASE + ['-DMBuck', 8.0, 0.9]], RS_PEAKS, 900),
    'reinforcing_fatigue': (
        [RS_BASE + ['-CMFatigue', 0.26, 0.506, 0.389]], RS_PEAKS + [0.05, -0.03] * 4 + [0.0],
        1400),
    'reinforcing_iso_mp': (
        [RS_BASE + ['-MPCurveParams', 0.3, 20.0, 3.0, '-IsoHard', 4.3, 0.01]], RS_PEAKS, 900),
    'boucwen': (
        [['BoucWen', 1, 0.1, 100.0, 1.0, 0.5, 0.5, 1.0, 0.0, 0.0, 0.0]], BW_PEAKS, 600),
    'boucwen_n3': (
        [['BoucWen', 1, 0.05, 80.0, 3.0, 0.3, 0.7, 1.0, 0.0, 0.0, 0.0, 1e-10, 30]], BW_PEAKS, 600),
    'boucwen_degrading': (
        [['BoucWen', 1, 0.1, 100.0, 1.5, 0.4, 0.6, 1.0, 0.02, 0.05, 0.04]], BW_PEAKS, 600),
    # fatigue strong enough to fail the bar within the history (zero stress thereafter)
    'reinforcing_fatigue_fail': (
        [RS_BASE + ['-CMFatigue', 0.12, 0.5, 0.2, '-DMBuck', 10.0, 0.75]],
        RS_PEAKS + [0.05, -0.03] * 4 + [0.0], 1400),
    'reinforcing_nested': ([RS_BASE], RS_NESTED, 1500),
    'reinforcing_nested_dmbuck': ([RS_BASE + ['-DMBuck', 8.0, 0.9]], RS_NESTED, 1500),
}


def run(name, mats, peaks, n):
    ops.wipe()
    ops.model('basic', '-ndm', 1, '-ndf', 1)
    for m in mats:
        ops.uniaxialMaterial(*m)
    ops.testUniaxialMaterial(mats[-1][1])
    rows = []
    strains = path(peaks, n)
    if name.endswith('_nozero'):
        strains = strains[1:]
    for e in strains:
        ops.setStrain(float(e))
        rows.append((e, ops.getStress(), ops.getTangent()))
    with open(os.path.join(HERE, name + '.csv'), 'w') as f:
        f.write('# produced by OpenSeesPy %s with materials/tests/opensees/gen.py\n' % VERSION)
        for m in mats:
            f.write('# uniaxialMaterial ' + ' '.join(str(x) for x in m) + '\n')
        f.write('strain,stress,tangent\n')
        for r in rows:
            f.write('%.17g,%.17g,%.17g\n' % r)
    print(name, len(rows), 'stress range', min(r[1] for r in rows), max(r[1] for r in rows))


for name in sys.argv[1:] or CASES:
    run(name, *CASES[name])
