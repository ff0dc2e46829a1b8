"""The OpenSeesPy scripts of the data folder's ``reference/*/model.py``, run unchanged through
``python -m seisfe.opensees`` (their ``import openseespylinux.opensees as ops`` resolved to
seisfe.opensees), against the stored OpenSees 3.7.1 results, at the tolerances of their Tcl
twins (cli/tests/shear8.rs, cli/tests/reference_scripts.rs,
validation/tests/frame_modal_pdelta.rs). Each script runs a subset of its variants (env
``VARIANTS``), as the Tcl twins do."""

import json

import numpy as np

from conftest import column, data_path, max_diff, read_csv, run_case


def report(case, what, d, peak):
    """Prints the agreement (pytest -s shows it; python/README.md quotes it)."""
    print(f"{case}: {what}: max |seisfe - OpenSees| = {d:.3e} ({d / peak:.2e} of the peak {peak:.4g})")


def load(path):
    with open(path) as f:
        return json.load(f)


def test_shear8_peak_drifts_and_periods_match_opensees(tmp_path):
    gm = data_path("ground_motions/RSN180_IMPVALL.H_H-E05140.AT2")
    ref = load(data_path("reference/shear8/summary.json"))
    work = run_case("shear8", tmp_path, [gm], env={"VARIANTS": "a_dt1,b_dt1"})
    ours = load(work / "summary.json")
    np.testing.assert_allclose(ours["periods_s_opensees"], ref["periods_s_opensees"], rtol=1e-6)
    for v in ("a_dt1", "b_dt1"):
        a, b = ours["variants"][v], ref["variants"][v]
        assert a["completed"] and a["nsteps"] == b["nsteps"] == 7875
        # cli/tests/shear8.rs: peak story drifts within 1 %
        np.testing.assert_allclose(a["peak_drift_cm"], b["peak_drift_cm"], rtol=0.01)
        h, r = read_csv(data_path(f"reference/shear8/out/{v}_floor_disp.csv"))
        h2, r2 = read_csv(work / "out" / f"{v}_floor_disp.csv")
        assert h == h2 and r.shape == r2.shape
        d, peak = max_diff(r2[:, 1:], r[:, 1:])
        report(f"shear8 {v}", "floor displacements", d, peak)
        rel = np.max(np.abs(np.array(a["peak_drift_cm"]) / np.array(b["peak_drift_cm"]) - 1))
        print(f"shear8 {v}: peak story drifts within {rel:.2e}")
        assert d < 0.01 * peak, f"{v}: floor displacement off by {d} (peak {peak})"


def test_rock_sm_rotation_matches_opensees(tmp_path):
    h, ref = read_csv(data_path("reference/rock_sm/out/opensees_sm.csv"))
    work = run_case("rock_sm", tmp_path, files=("model.py", "rigid_ref.py"))
    h2, ours = read_csv(work / "out" / "opensees_sm.csv")
    assert h2 == h and ours.shape == ref.shape
    d, _ = max_diff(column(h2, ours, "time"), column(h, ref, "time"))
    assert d < 1e-9
    # cli/tests/reference_scripts.rs: rotation and spring moment within 1 % of the peak
    for name in ("theta_base", "M_spring"):
        d, peak = max_diff(column(h2, ours, name), column(h, ref, name))
        report("rock_sm", name, d, peak)
        assert d < 0.01 * peak, f"{name} off by {d} (peak {peak})"


def test_rock_drb_rotation_matches_opensees_to_first_impact(tmp_path):
    v = "pulse_nel5_newmark_dt1e-3"
    h, ref = read_csv(data_path(f"reference/rock_drb/out/{v}.csv"))
    t_impact = load(data_path("reference/rock_drb/summary.json"))[
        "housner_reference_pulse"]["first_impacts"][0][0]
    gm = data_path("ground_motions/H-E12140.AT2")
    work = run_case("rock_drb", tmp_path, [gm], env={"VARIANTS": v},
                    files=("model.py", "rigid_ref.py"))
    h2, ours = read_csv(work / "out" / f"{v}.csv")
    assert h2 == h
    window = column(h, ref, "time") <= t_impact
    assert window.sum() > 1000
    d, _ = max_diff(column(h2, ours, "time")[window], column(h, ref, "time")[window])
    assert d < 1e-9
    # cli/tests/reference_scripts.rs: rotation and uplift within 1 % of the peak to the impact
    for name in ("theta_base", "v_base"):
        d, peak = max_diff(column(h2, ours, name)[window], column(h, ref, name)[window])
        report(f"rock_drb {v} to the first impact", name, d, peak)
        assert d < 0.01 * peak, f"{name} off by {d} (peak {peak})"


def test_frame_modal_pdelta_periods_and_roof_match_opensees(tmp_path):
    v = "elastic_pdelta_sf1"
    gm = data_path("ground_motions/elCentro.AT2")
    ref = load(data_path("reference/frame_modal_pdelta/summary.json"))["variants"][v]
    work = run_case("frame_modal_pdelta", tmp_path, [gm], env={"VARIANTS": v})
    ours = load(work / "summary.json")["variants"][v]
    # validation/tests/frame_modal_pdelta.rs: periods within 1e-6, roof within 1 % of peak
    for k in ("periods_pre_gravity", "periods_post_gravity"):
        np.testing.assert_allclose(ours[k], ref[k], rtol=1e-6)
    h, r = read_csv(data_path(f"reference/frame_modal_pdelta/out/{v}.csv"))
    h2, r2 = read_csv(work / "out" / f"{v}.csv")
    assert h2 == h and r2.shape == r.shape
    d, peak = max_diff(column(h2, r2, "u_roof"), column(h, r, "u_roof"))
    report(f"frame_modal_pdelta {v}", "roof displacement", d, peak)
    assert d < 0.01 * peak, f"roof off by {d} (peak {peak})"
    # the single analyze(2000) call ends where the loop ends
    assert abs(ours["single_call"]["roof_disp_end"] - ours["roof_disp_end"]) < 1e-9


def test_fiber_cyclic_base_shear_matches_opensees(tmp_path):
    variants = ("force", "disp_legendre3")
    work = run_case("fiber_cyclic", tmp_path, env={"VARIANTS": ",".join(variants)})
    for v in variants:
        h, ref = read_csv(data_path(f"reference/fiber_cyclic/out/{v}_cyclic.csv"))
        h2, ours = read_csv(work / "out" / f"{v}_cyclic.csv")
        assert h2 == h and ours.shape == ref.shape, v
        d, _ = max_diff(column(h2, ours, "u_top_in"), column(h, ref, "u_top_in"))
        assert d < 1e-9, f"{v}: top displacement differs from the protocol by {d}"
        # cli/tests/reference_scripts.rs: base shear within 2 % of the peak at every step
        d, peak = max_diff(column(h2, ours, "base_shear_kip"), column(h, ref, "base_shear_kip"))
        report(f"fiber_cyclic {v}", "base shear", d, peak)
        assert d < 0.02 * peak, f"{v}: base shear off by {d} (peak {peak})"
        # the lateral load (getLoadFactor of the DisplacementControl pattern) equals the base
        # shear to < 1e-3 kip, as in OpenSees (reference/README.md)
        d, _ = max_diff(column(h2, ours, "lateral_load_kip"), column(h2, ours, "base_shear_kip"))
        assert d < 1e-3, f"{v}: load factor and base shear differ by {d} kip"


# materials/tests/opensees_reference.rs: stress and tangent relative to their peaks
MATERIAL_TOL = {"steel01": 1e-9, "elasticpp": 1e-9, "steel02_no5": 1e-6, "steel02_no11": 1e-6,
                "steel02_iso": 1e-6, "concrete02_confined": 1e-6, "concrete02_unconfined": 1e-6}


def test_materials_match_opensees(tmp_path):
    work = run_case("materials", tmp_path)
    for name, tol in MATERIAL_TOL.items():
        _, ref = read_csv(data_path(f"reference/materials/out/{name}.csv"))
        _, ours = read_csv(work / "out" / f"{name}.csv")
        assert ours.shape == ref.shape, name
        assert np.max(np.abs(ours[:, 0] - ref[:, 0])) < 1e-15
        for j, what in ((1, "stress"), (2, "tangent")):
            d, peak = max_diff(ours[:, j], ref[:, j])
            report(f"materials {name}", what, d, peak)
            assert d <= tol * peak, f"{name}: {what} off by {d / peak:e} of the peak"
