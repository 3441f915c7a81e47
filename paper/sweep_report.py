#!/usr/bin/env python3
"""Table and figures of the study's settings sweep (paper/sweep.sh).

    python3 paper/sweep_report.py --runs RUNS_DIR --out OUT_DIR [--modules dbc mdbc ghost]
        [--rows best fda fda_dsph artificial cubic symplectic walls_rest]
        [--reference front=CSV] [--reference sensor1=CSV] [--reference sensor2=CSV]

RUNS_DIR/<row>_<module> are `breach run`s of cases/gate3d_carbopol_study.toml. For each run
the script reads probes/front.csv (front position, m from the back wall, on a line 3 cm above
the bed), probes/tip.csv (the leading edge: the furthest gel particle with neighbours in the
channel's lowest 5 cm; runs before session 33 lack it), probes/sensor1_x615mm.csv and probes/sensor2_x725mm.csv (the free-surface height at
the study's two depth sensors, m) and summary.json (steps, wall seconds, device).

The study's metric is the mean relative error against its measurements (front, sensor 1,
sensor 2), which are not public. So, by default, each run is compared with the best setting
run behind the same walls ("vs best", the same metric with that run in place of the
measurement) and, for the best setting, each module with DBC, the study's walls ("vs DBC").
Those columns say how far an option moves the result, which is what the study's table
measured against the laboratory. Given measured series (--reference NAME=CSV, time_s and the
quantity in m, as in ../shared/data/), the table gets the MRE against them too.

Metric: at each sample time of the series compared against (the measurement, or the other
run's probe times) where it is positive, the run's value is interpolated linearly in time,
and |run - ref| / ref is averaged; a front counts from when the reference front has passed the
gate's downstream face (x > 0.34 m), a depth from when the reference depth is positive.

Writes OUT/sweep.csv, OUT/sweep.md, OUT/sweep_fronts.png, OUT/sweep_sensors.png,
OUT/sweep_boundaries.png (the boundary comparison: the best setting behind each module, and
its cost in wall time), and OUT/sweep_tips.png where runs have the tip probe.
--fronts-only leaves the depth sensors out: for runs made before session 32, whose height
probes took the dry start of a line on the bed for the surface (validation/probes.h).
Needs numpy and matplotlib.
"""
import argparse
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "validation", "scripts"))
from plot_series import read_csv  # noqa: E402
from gate_release import run_wall_s  # noqa: E402  (paper/, this script's folder)

# The study's rows and its errors against the laboratory (front, sensor 1, sensor 2 MRE, %),
# as ../shared/PHYSICS.md section 0 quotes them from the paper.
STUDY = {
    "best": ("best setting: Verlet, Wendland, laminar(+SPS), SPH shear rate, no DDT, bi-viscosity B = 0.005", (10, 12, 23)),
    "fda": ("FDA shear rate (Breach's, consistent)", (59, 36, 44)),
    "fda_dsph": ("FDA shear rate as DualSPHysics NN computes it", (59, 36, 44)),
    "artificial": ("artificial viscosity", (77, 39, 64)),
    "cubic": ("cubic spline kernel", (10, 13, 22)),
    "symplectic": ("Symplectic", (10, 12, 24)),
    # Every run of the study had its walls at rest in the viscous terms (DualSPHysics' NN fork,
    # paper/README.md), so the study's errors for its best setting are this row's as well.
    "walls_rest": ("best, walls at rest in the viscous terms (as DualSPHysics NN computes them)", (10, 12, 23)),
}
# Rows that run behind some modules only (paper/sweep.sh row_modules).
ROW_MODULES = {"walls_rest": ("dbc",)}
PROBES = {"front": "front", "tip": "tip", "sensor1": "sensor1_x615mm", "sensor2": "sensor2_x725mm"}
SHORT = {"front": "front", "tip": "tip", "sensor1": "s1", "sensor2": "s2"}
FRONT_START = 0.34  # m: the front probe's line starts just downstream of the gate
LABEL = {"dbc": "DBC", "mdbc": "mDBC", "ghost": "ghost"}


def series(run, probe):
    path = os.path.join(run, "probes", probe + ".csv")
    if not os.path.exists(path):
        return None
    _, _, t, v, _ = read_csv(path)
    return np.asarray(t, float), np.asarray(v, float)


def mre(run_s, ref_s, quantity):
    """Mean relative error (%) of run_s against ref_s at ref_s's times (module docstring)."""
    if run_s is None or ref_s is None:
        return None
    t_run, v_run = run_s
    t_ref, v_ref = ref_s
    keep = (t_ref <= t_run[-1]) & ((v_ref > FRONT_START) if quantity in ("front", "tip") else (v_ref > 0))
    if not keep.any():
        return None
    v = np.interp(t_ref[keep], t_run, v_run)
    return float(100.0 * np.mean(np.abs(v - v_ref[keep]) / v_ref[keep]))


def value_at(s, t):
    if s is None or t > s[0][-1] + 1e-9:
        return None
    return float(np.interp(t, s[0], s[1]))


def fmt(x, spec=".1f"):
    return "–" if x is None else format(x, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--modules", nargs="+", default=["dbc", "mdbc", "ghost"])
    ap.add_argument("--rows", nargs="+", default=list(STUDY))
    ap.add_argument("--fronts-only", action="store_true",
                    help="leave the depth sensors out (runs before session 32: their height probes read 0)")
    ap.add_argument("--reference", action="append", default=[], metavar="NAME=CSV",
                    help="a measured series: NAME is front, sensor1 or sensor2")
    a = ap.parse_args()
    if a.fronts_only:
        for k in ("sensor1", "sensor2"):
            PROBES.pop(k)
    refs = {}
    for item in a.reference:
        name, _, path = item.partition("=")
        if name not in PROBES or not path:
            ap.error(f"--reference {item!r}: expected NAME=CSV with NAME one of {', '.join(PROBES)}")
        _, _, t, v, _ = read_csv(path)
        refs[name] = (np.asarray(t, float), np.asarray(v, float))
    os.makedirs(a.out, exist_ok=True)

    runs = {}
    for m in a.modules:
        for r in a.rows:
            if m not in ROW_MODULES.get(r, a.modules):
                continue
            d = os.path.join(a.runs, f"{r}_{m}")
            sm_path = os.path.join(d, "summary.json")
            if not os.path.exists(sm_path):
                print(f"sweep_report: {d}: no summary.json, left out", file=sys.stderr)
                continue
            sm = json.load(open(sm_path))
            runs[(r, m)] = {"dir": d, "summary": sm, "s": {k: series(d, p) for k, p in PROBES.items()}}
    if not runs:
        sys.exit("sweep_report: no completed run under " + a.runs)

    rows_out = []
    # The cost panel's wall time of each run: a resumed run's is estimated (gate_release.run_wall_s).
    full_wall = {}
    for (r, m), run in runs.items():
        sm = run["summary"]
        full_wall[(r, m)] = run_wall_s(sm)
        if "resumed_from_time_s" in sm and "steps_this_run" not in sm:
            sm["particle_steps_per_second"] = None
        best = runs.get(("best", m))
        dbc = runs.get((r, "dbc"))
        rec = {
            "row": r, "module": m, "completed": sm.get("completed"),
            "particles": sm["particles"]["total"] if isinstance(sm.get("particles"), dict) else sm.get("particles"),
            "dp_m": sm.get("dp_m"), "steps": sm.get("steps"), "simulated_s": sm.get("simulated_time_s"),
            "wall_s": sm.get("wall_seconds"), "pps": sm.get("particle_steps_per_second"),
            # A run resumed from a checkpoint: its wall seconds are the resumed part's only, and
            # summaries before session 32 divided the whole run's steps by them.
            "resumed_from_s": sm.get("resumed_from_time_s"),
            "backend": sm.get("backend"), "device": sm.get("device"),
        }
        for t in (1.0, 2.0, 3.0):
            rec[f"front_{t:g}s_m"] = value_at(run["s"]["front"], t)
        for k in PROBES:
            rec[f"{k}_vs_best_pct"] = mre(run["s"][k], best["s"][k], k) if best and r != "best" else None
            rec[f"{k}_vs_dbc_pct"] = mre(run["s"][k], dbc["s"][k], k) if dbc and m != "dbc" else None
            # The laboratory's front is a camera's leading edge: the tip compares with it too.
            ref = refs.get(k) if k != "tip" else refs.get("tip", refs.get("front"))
            rec[f"{k}_vs_measured_pct"] = mre(run["s"][k], ref, k) if ref is not None else None
        rows_out.append(rec)

    keys = list(rows_out[0].keys())
    with open(os.path.join(a.out, "sweep.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows_out)

    def particles(rec):
        p = rec["particles"]
        return f"{p:,}" if isinstance(p, int) else str(p)

    lines = []
    q = " / ".join(SHORT[k] for k in PROBES)
    qs = " / ".join(SHORT[k] for k in PROBES if k != "tip")
    lines.append(f"| setting | walls | study's MRE vs lab, {qs} (%) | front at 1 / 2 / 3 s (m) "
                 f"| vs best, {q} (%) | vs DBC, {q} (%) "
                 + (f"| vs measured, {q} (%) " if refs else "")
                 + "| steps | wall s | particle-steps/s |")
    lines.append("|---|---|---|---|---|---|" + ("---|" if refs else "") + "---|---|---|")
    order = {r: i for i, r in enumerate(a.rows)}
    morder = {m: i for i, m in enumerate(a.modules)}
    for rec in sorted(rows_out, key=lambda x: (order[x["row"]], morder[x["module"]])):
        study = STUDY.get(rec["row"], (rec["row"], (None,) * 3))
        tri = lambda k: " / ".join(fmt(rec[f"{q}_{k}_pct"], ".2f") for q in PROBES)  # noqa: E731
        study_err = study[1] if "sensor1" in PROBES else study[1][:1]
        lines.append(
            f"| {study[0] if rec['module'] == a.modules[0] else '〃'} | {LABEL.get(rec['module'], rec['module'])} "
            f"| {' / '.join(fmt(x, 'd') if x is not None else '–' for x in study_err)} "
            f"| {' / '.join(fmt(rec[f'front_{t:g}s_m'], '.3f') for t in (1.0, 2.0, 3.0))} "
            f"| {tri('vs_best')} | {tri('vs_dbc')} " + (f"| {tri('vs_measured')} " if refs else "")
            + f"| {rec['steps']:,} | {fmt(rec['wall_s'])}{'†' if rec['resumed_from_s'] is not None else ''} "
            f"| {fmt(rec['pps'], '.3g')} |")
    devices = sorted({f"{r['backend']}: {r['device']}" for r in rows_out})
    parts = sorted({particles(r) for r in rows_out})
    with open(os.path.join(a.out, "sweep.md"), "w") as f:
        f.write(f"Runs: {a.runs}; dp {sorted({r['dp_m'] for r in rows_out})} m; particles {', '.join(parts)}; "
                f"{'; '.join(devices)}.\n\n")
        f.write("\n".join(lines) + "\n")
        resumed = [f"{r['row']}_{r['module']} (from {r['resumed_from_s']:.2f} s)" for r in rows_out
                   if r["resumed_from_s"] is not None]
        if resumed:
            f.write("\n† resumed from a checkpoint: the wall seconds are the resumed part's only: "
                    + ", ".join(resumed) + ".\n")
        missing = [f"{r}_{m}" for m in a.modules for r in a.rows
                   if (r, m) not in runs and m in ROW_MODULES.get(r, a.modules)]
        if missing:
            f.write("\nNot run (no summary.json): " + ", ".join(missing) + ".\n")

    # Figures: one panel per module, the rows as lines.
    colours = dict(zip(STUDY, ["0.6", "tab:blue", "tab:purple", "tab:red", "tab:green", "tab:orange", "tab:brown"]))

    def style(r):  # the best setting wide and beneath, so that the rows that match it show
        return {"lw": 3.5, "zorder": 1} if r == "best" else {"lw": 1.2, "zorder": 2}
    def edge_panels(key, title, ylabel, name):
        """One panel per module: the rows' series `key` (front or tip), the measured front."""
        fig, axes = plt.subplots(1, len(a.modules), figsize=(4.2 * len(a.modules), 3.6), sharey=True, squeeze=False)
        for ax, m in zip(axes[0], a.modules):
            for r in a.rows:
                run = runs.get((r, m))
                if run and run["s"][key] is not None:
                    ax.plot(*run["s"][key], color=colours.get(r), label=r, **style(r))
                if key == "tip" and r == "best" and run and run["s"]["front"] is not None:
                    ax.plot(*run["s"]["front"], color="k", ls=":", lw=1, label="best, front line")
            if "front" in refs:
                ax.plot(*refs["front"], "ko", ms=3, label="measured")
            ax.set_title(f"{title}, {LABEL.get(m, m)} walls")
            ax.set_xlabel("t (s)")
            ax.grid(alpha=0.3)
        axes[0][0].set_ylabel(ylabel)
        axes[0][0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, name), dpi=120)

    edge_panels("front", "front", "front x (m from the back wall)", "sweep_fronts.png")
    # The tip probe (the leading edge a camera sees) beside the front line, where runs have it.
    if any(run["s"]["tip"] is not None for run in runs.values()):
        edge_panels("tip", "tip", "leading edge x (m from the back wall)", "sweep_tips.png")

    boundary_figure(a, runs, rows_out, refs, full_wall)
    if "sensor1" not in PROBES:
        print(open(os.path.join(a.out, "sweep.md")).read())
        return
    fig, axes = plt.subplots(2, len(a.modules), figsize=(4.2 * len(a.modules), 6.0), sharex=True, sharey=True,
                             squeeze=False)
    for j, m in enumerate(a.modules):
        for i, k in enumerate(("sensor1", "sensor2")):
            ax = axes[i][j]
            for r in a.rows:
                run = runs.get((r, m))
                if run and run["s"][k] is not None:
                    t, h = run["s"][k]
                    ax.plot(t, 1000 * h, color=colours.get(r), label=r, **style(r))
            if k in refs:
                ax.plot(refs[k][0], 1000 * refs[k][1], "ko", ms=3, label="measured")
            ax.set_title(f"{'sensor 1, x = 615 mm' if k == 'sensor1' else 'sensor 2, x = 725 mm'}, {LABEL.get(m, m)}")
            ax.grid(alpha=0.3)
            if i == 1:
                ax.set_xlabel("t (s)")
            if j == 0:
                ax.set_ylabel("depth (mm)")
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sweep_sensors.png"), dpi=120)
    print(open(os.path.join(a.out, "sweep.md")).read())


def boundary_figure(a, runs, rows_out, refs, full_wall):
    """sweep_boundaries.png: the boundary comparison the study asked for. The best setting
    behind each module (and behind DBC with its walls at rest in the viscous terms, as the NN
    fork computes every run): the leading edge, the depths, and each run's difference from
    DBC's (or, given --reference, its error against the measurement) against its wall time."""
    best = [(m, runs[("best", m)]) for m in a.modules if ("best", m) in runs]
    if not best:
        return
    colour = {"dbc": "tab:blue", "mdbc": "tab:orange", "ghost": "tab:green"}
    edge = "tip" if any(run["s"]["tip"] is not None for _, run in best) else "front"
    rest = runs.get(("walls_rest", "dbc"))
    fig, axes = plt.subplots(1, 3, figsize=(14.0, 4.0), squeeze=False)
    ax = axes[0][0]
    for m, run in best:
        if run["s"][edge] is not None:
            ax.plot(*run["s"][edge], color=colour.get(m), label=LABEL.get(m, m))
    if rest and rest["s"][edge] is not None:
        ax.plot(*rest["s"][edge], color=colour["dbc"], ls="--", label="DBC, walls at rest")
    if "front" in refs:
        ax.plot(*refs["front"], "ko", ms=3, label="measured")
    ax.set_title(f"best setting: {'leading edge (tip probe)' if edge == 'tip' else 'front line'}")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("x (m from the back wall)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax = axes[0][1]
    for k, ls in (("sensor1", "-"), ("sensor2", "--")):
        if k not in PROBES:
            continue
        for m, run in best:
            if run["s"][k] is not None:
                t, h = run["s"][k]
                ax.plot(t, 1000 * h, color=colour.get(m), ls=ls, label=f"{LABEL.get(m, m)}, {SHORT[k]}")
        if k in refs:
            ax.plot(refs[k][0], 1000 * refs[k][1], "k" + ("o" if k == "sensor1" else "s"), ms=3,
                    label=f"measured, {SHORT[k]}")
    ax.set_title("best setting: depth, sensor 1 (solid), 2 (dashed)")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("depth (mm)")
    ax.grid(alpha=0.3)
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize=7, ncol=2)
    else:
        ax.text(0.5, 0.5, "no depth records in these runs" + (" (--fronts-only)" if a.fronts_only else ""),
                ha="center", va="center", transform=ax.transAxes)
    ax = axes[0][2]
    measured = any(rec[f"{edge}_vs_measured_pct"] is not None for rec in rows_out)
    for rec in rows_out:
        wall, estimated = full_wall[(rec["row"], rec["module"])]
        if rec["row"] not in ("best", "walls_rest") or wall != wall:  # nan: no estimate
            continue
        if measured:
            y = rec[f"{edge}_vs_measured_pct"]
        elif rec["row"] == "walls_rest":
            y = rec[f"{edge}_vs_best_pct"]
        else:
            y = 0.0 if rec["module"] == "dbc" else rec[f"{edge}_vs_dbc_pct"]
        if y is None:
            continue
        m = rec["module"]
        label = (LABEL.get(m, m) + (", walls at rest" if rec["row"] == "walls_rest" else "")
                 + (" (resumed: est.)" if estimated else ""))
        ax.plot(wall, y, "o" if rec["row"] == "best" else "D", color=colour.get(m), ms=7)
        ax.annotate(label, (wall, y), textcoords="offset points", xytext=(6, 4), fontsize=8)
    ax.set_title("what it costs" + (": error against the measurement" if measured else ": difference from DBC"))
    ax.set_xlabel("wall time of the run (s)")
    walls = [full_wall[(rec["row"], rec["module"])][0] for rec in rows_out if rec["row"] in ("best", "walls_rest")]
    ax.set_xlim(0, 1.25 * max([w for w in walls if w == w] + [1e-9]))
    ax.set_ylabel(f"{'tip' if edge == 'tip' else 'front'} MRE " + ("vs measured" if measured else "vs DBC's run")
                  + " (%)")
    ax.grid(alpha=0.3)
    devices = sorted({str(rec["device"]) for rec in rows_out})
    fig.suptitle(f"Boundary modules, the study's best setting (dp {rows_out[0]['dp_m']} m; {', '.join(devices)})",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "sweep_boundaries.png"), dpi=120)


if __name__ == "__main__":
    main()
