"""Wall time of each reference model.py (data folder's reference/*/model.py, the variants of
the pytest suite) run unchanged on seisfe (``python -m seisfe.opensees``) and on real
OpenSeesPy, on the same machine in the same session:
``OPENSEESPY_PYTHON=/path/to/venv/bin/python python benches/reference_models.py``.
Prints per case the script's total wall time and the analysis wall times the script itself
records in its summary.json (``wall_s_analysis`` of each variant)."""

import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

DATA = Path(os.environ.get("SEISFE_DATA", Path(__file__).resolve().parents[2].parent / "shared"))
GM = DATA / "ground_motions"
CASES = [  # case, args, VARIANTS, extra files
    ("shear8", [GM / "RSN180_IMPVALL.H_H-E05140.AT2"], "a_dt1,b_dt1", ()),
    ("rock_sm", [], None, ("rigid_ref.py",)),
    ("rock_drb", [GM / "H-E12140.AT2"], "pulse_nel5_newmark_dt1e-3", ("rigid_ref.py",)),
    ("fiber_cyclic", [], "force,disp_legendre3", ()),
    ("frame_modal_pdelta", [GM / "elCentro.AT2"], "elastic_pdelta_sf1,fiber_sf1", ()),
    ("materials", [], None, ()),
]


def openseespy_env(python):
    lib = subprocess.run(
        [python, "-c", "import importlib.util,os;print(os.path.dirname(importlib.util.find_spec('openseespylinux').origin))"],
        capture_output=True, text=True, check=True).stdout.strip()
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = os.path.join(lib, "lib")
    return env


def run(cmd, case, args, variants, files, env):
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp) / case
        work.mkdir()
        for f in ("model.py", *files):
            shutil.copy(DATA / "reference" / case / f, work / f)
        e = dict(env)
        if variants:
            e["VARIANTS"] = variants
        start = time.perf_counter()
        subprocess.run([*cmd, str(work / "model.py"), *map(str, args)], cwd=work, env=e,
                       check=True, capture_output=True)
        total = time.perf_counter() - start
        summary = work / "summary.json"
        walls = {}
        if summary.exists():
            for k, v in json.loads(summary.read_text()).get("variants", {}).items():
                if "wall_s_analysis" in v:
                    walls[k] = v["wall_s_analysis"]
        return total, walls


def main():
    osp = os.environ.get("OPENSEESPY_PYTHON", sys.executable)
    env_os = openseespy_env(osp)
    print("| case | variants | seisfe script (s) | OpenSeesPy script (s) | analysis loops seisfe / OpenSeesPy (s) |")
    print("|---|---|---|---|---|")
    for case, args, variants, files in CASES:
        ts, ws = run([sys.executable, "-m", "seisfe.opensees"], case, args, variants, files,
                     dict(os.environ))
        to, wo = run([osp], case, args, variants, files, env_os)
        loops = ", ".join(f"{k} {ws[k]:.2f} / {wo.get(k, float('nan')):.2f}" for k in ws)
        print(f"| {case} | {variants or 'all'} | {ts:.2f} | {to:.2f} | {loops} |", flush=True)


if __name__ == "__main__":
    main()
