#!/usr/bin/env python3
"""The table of benches/README.md "Scaling with model size" from the JSON lines that
scaling.sh (time_tcl.py --json) wrote, and the exponent p of time per step ~ DOF^p
(least squares on log-log) for each code and model kind.

    benches/opensees/scaling_table.py FILE.jsonl [FILE.jsonl ...]

For each kind and size the last run that timed OpenSees gives the same-run columns (else
the last run); "seisfe best" is the least time per step of every run of that size, and the
fits use the best of each code.
"""
import json
import math
import sys


def fit(points):
    """Slope and intercept of log t = p log dof + c (least squares)."""
    xs = [math.log(d) for d, _ in points]
    ys = [math.log(t) for _, t in points]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    p = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    return p, my - p * mx


def main():
    rows, best = {}, {}
    for path in sys.argv[1:]:
        for line in open(path):
            r = json.loads(line)
            v = dict(x.split("=", 1) for x in r["vars"])
            n, nz = int(v["NX"]), int(v["NZ"])
            dof = 6 * (n + 1) * (int(v["NY"]) + 1) * nz
            kind = v.get("KIND", "elastic")
            if kind == "fiber":
                kind += f" ({v.get('ELEMENT', 'forceBeamColumn')})"
            key = (kind, dof)
            for code, res in r["results"].items():
                if res:
                    b = best.setdefault((key, code), res[2][1])
                    best[(key, code)] = min(b, res[2][1])
            old = rows.get(key)
            if old is None or r["results"].get("opensees") or not old["results"].get("opensees"):
                rows[key] = dict(r, n=n, nz=nz)
    for kind in sorted({k for k, _ in rows}):
        print(f"\n{kind}\n")
        print("| n x n x 2n | free DOF | seisfe s/step | OpenSees s/step | ratio |"
              " seisfe best | memory seisfe / OpenSees (MB) | agreement | load (1 min) |")
        print("|---|---|---|---|---|---|---|---|---|")
        pts = {"seisfe": [], "opensees": []}
        for (k, dof), r in sorted(rows.items()):
            if k != kind:
                continue
            res = r["results"]
            s, o = res["seisfe"], res.get("opensees")
            sb = best[((k, dof), "seisfe")]
            pts["seisfe"].append((dof, sb))
            if o:
                pts["opensees"].append((dof, best[((k, dof), "opensees")]))
            os_t = f"{o[2][1]:.3g}" if o else "not run" if "opensees" not in res else "unfinished in 600 s"
            ratio = f"{o[2][1] / s[2][1]:.1f}x" if o else ""
            mem = f"{s[1] / 1024:.0f} / {o[1] / 1024:.0f}" if o else f"{s[1] / 1024:.0f} / -"
            print(f"| {r['n']} x {r['n']} x {r['nz']} | {dof:,} | {s[2][1]:.3g} | {os_t} |"
                  f" {ratio} | {sb:.3g} | {mem} | {r['agree'] or ''} | {r['load'][0]} |")
        for code, p in pts.items():
            if len(p) >= 2:
                e, _ = fit(p)
                big = [q for q in p if q[0] >= 1e4]
                tail = f", DOF >= 1e4: p = {fit(big)[0]:.2f}" if len(big) >= 2 else ""
                print(f"\n{kind} {code}: p = {e:.2f} over {len(p)} sizes"
                      f" ({p[0][0]:,}-{p[-1][0]:,} DOF){tail}")


if __name__ == "__main__":
    main()
