#!/usr/bin/env python3
"""The gate's share of the early flow, per boundary module (paper/README.md, "The gate").

    python3 paper/gate_release.py --runs RUNS_DIR --out OUT_DIR
        [--runs-list best_dbc best_mdbc best_ghost walls_rest_dbc] [--base best_dbc]

RUNS_DIR/<name> are `breach run`s of cases/gate3d_carbopol_study.toml (paper/sweep.sh makes
them) with its volume probe probes/passed_gate.csv (the gel downstream of the gate's
downstream face x = 0.33 m, as the volume it fills at rest density, m^3; m^2 per metre in 2D,
cases/gate2d_carbopol_study.toml) and its tip probe
probes/tip.csv (the leading edge, m from the back wall). summary.json gives the fill's volume
(fluid particles x dp^3, or dp^2 in 2D) and the wall time.

The study blamed its early-flow mismatch on the moving gate's boundary particles. A wall
module can slow the front in two ways: by holding gel back at the gate (less has passed by a
given time) or by braking it on the bed (as much has passed, but it has gone less far). For
each run against the base run (DBC, the study's walls) at the times in TIMES, the script
splits the tip's lag dX = X_run(t) - X_base(t) into:
  release  X_base(t*) - X_base(t), where t* is when the base run had passed the volume the
           run has passed at t: how far the base run's tip was behind when it had released as
           little (the gate's share);
  channel  the rest, dX - release: the lag at equal released volume (the bed's share).
Where the base run's release has nearly stopped at t* (under MIN_RATE of the fill per second),
t* is ill-defined and the split is left out. Values past a run's last probe time are left out.

Writes OUT/gate_release.md, OUT/gate_release.csv and OUT/gate_release.png (passed volume
against time, the tip against time, the tip against the passed volume). Needs numpy and
matplotlib.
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

TIMES = (0.5, 1.0, 1.5, 2.0, 3.0)  # s; the gate rises until 1.4 s
LEVELS = (0.1, 0.25, 0.5)          # fractions of the fill passed
MIN_RATE = 0.01                    # 1/s: the base run's release rate below which t* is not used
LABEL = {"best_dbc": "DBC", "best_mdbc": "mDBC", "best_ghost": "ghost", "walls_rest_dbc": "DBC, walls at rest"}


def load(runs_dir, name):
    d = os.path.join(runs_dir, name)
    try:
        sm = json.load(open(os.path.join(d, "summary.json")))
        _, v_name, tv, vv, _ = read_csv(os.path.join(d, "probes", "passed_gate.csv"))
        _, _, tt, xt, _ = read_csv(os.path.join(d, "probes", "tip.csv"))
    except OSError as e:
        print(f"gate_release: {d}: {e.strerror} ({e.filename}), left out", file=sys.stderr)
        return None
    # The fill: m / rho0 = dp^dim a particle (volume_m2, per metre of depth, in 2D).
    fill = sm["particles"]["fluid"] * sm["dp_m"] ** (2 if v_name.endswith("_m2") else 3)
    return {"summary": sm, "fill": fill, "t": np.asarray(tv, float), "f": np.asarray(vv, float) / fill,
            "tt": np.asarray(tt, float), "x": np.asarray(xt, float)}


def at(t, ts, vs):
    """vs at time t, linear between samples; nan past the series' end (a run stopped early)."""
    return float(np.interp(t, ts, vs)) if len(ts) and t <= ts[-1] + 1e-9 else float("nan")


def first_time(t, f, level):
    """First time the passed fraction f(t) reaches level (linear between samples); nan if never."""
    k = np.nonzero(f >= level)[0]
    if len(k) == 0:
        return float("nan")
    k = k[0]
    if k == 0:
        return float(t[0])
    return float(t[k - 1] + (level - f[k - 1]) / (f[k] - f[k - 1]) * (t[k] - t[k - 1]))


def run_wall_s(summary):
    """The run's wall seconds, and whether they are an estimate. A run resumed from a checkpoint
    reports the resumed part's wall seconds only; its whole cost is estimated as that part's
    seconds per step times all the run's steps."""
    w, s0 = summary["wall_seconds"], summary.get("resumed_from_step")
    if "resumed_from_time_s" not in summary:
        return w, 0
    if s0 is None or summary["steps"] <= s0:  # no step count of the resumed part, or no steps in it
        return float("nan"), 1
    return w * summary["steps"] / (summary["steps"] - s0), 1


def fmt(v, spec=".3f"):
    return "–" if v != v else format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--runs-list", nargs="+", default=list(LABEL))
    ap.add_argument("--base", default="best_dbc")
    a = ap.parse_args()
    runs = {n: r for n in a.runs_list if (r := load(a.runs, n)) is not None}
    if a.base not in runs:
        sys.exit(f"gate_release: the base run {a.base} is missing under {a.runs}")
    os.makedirs(a.out, exist_ok=True)
    base = runs[a.base]
    # The base run's tip as a function of its passed fraction: the fraction rises (gel flows
    # back only in splashes), so its running maximum maps each fraction to its first time.
    # Where the base run's release has nearly stopped (below MIN_RATE), t* is ill-defined: the
    # split is left out (nan) there.
    fb = np.fmax.accumulate(base["f"])

    def base_tip_at_fraction(frac):
        t_star = first_time(base["t"], fb, frac)
        if t_star != t_star:
            return float("nan")
        rate = (at(t_star + 0.05, base["t"], fb) - at(max(t_star - 0.05, 0.0), base["t"], fb)) / 0.1
        if not rate >= MIN_RATE:
            return float("nan")
        return at(t_star, base["tt"], base["x"])

    rows = []
    for n, r in runs.items():
        rec = {"run": n, "label": LABEL.get(n, n), "dp_m": r["summary"]["dp_m"], "fill_m3": r["fill"],
               "wall_s": run_wall_s(r["summary"])[0], "wall_estimated": run_wall_s(r["summary"])[1],
               "steps": r["summary"]["steps"],
               "device": r["summary"].get("device", "?")}
        for lev in LEVELS:
            rec[f"t_{int(lev * 100)}pct_s"] = first_time(r["t"], np.fmax.accumulate(r["f"]), lev)
        for t in TIMES:
            f = at(t, r["t"], r["f"])
            x = at(t, r["tt"], r["x"])
            xb = at(t, base["tt"], base["x"])
            rel = base_tip_at_fraction(f) - xb if n != a.base else 0.0
            rec[f"passed_{t:g}s"] = f
            rec[f"tip_{t:g}s_m"] = x
            rec[f"lag_{t:g}s_m"] = x - xb
            rec[f"release_{t:g}s_m"] = rel
            rec[f"channel_{t:g}s_m"] = (x - xb) - rel
        rows.append(rec)

    with open(os.path.join(a.out, "gate_release.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)

    dev = base["summary"].get("device", "?")
    dp = base["summary"]["dp_m"]
    md = [f"# The gate's share of the early flow (dp = {dp * 1000:g} mm, {dev})", "",
          f"Made by `python3 paper/gate_release.py --runs {a.runs} --out OUT` from the runs' "
          "probes/passed_gate.csv (the gel past the gate's downstream face x = 0.33 m) and probes/tip.csv. "
          "Fractions are of the fill (fluid particles x dp^dim). The gate rises at 0.17 m/s until 1.4 s.", "",
          "## Gel passed under the gate (fraction of the fill), and when", "",
          "| run | " + " | ".join(f"{t:g} s" for t in TIMES) + " | " +
          " | ".join(f"t({int(lev * 100)} %)" for lev in LEVELS) + " | wall s |",
          "|---" * (1 + len(TIMES) + len(LEVELS) + 1) + "|"]
    for rec in rows:
        md.append(f"| {rec['label']} | " + " | ".join(fmt(rec[f'passed_{t:g}s']) for t in TIMES) + " | " +
                  " | ".join(fmt(rec[f't_{int(lev * 100)}pct_s'], ".2f") for lev in LEVELS) +
                  f" | {'≈' if rec['wall_estimated'] else ''}{fmt(rec['wall_s'], '.1f')} |")
    if any(rec["wall_estimated"] for rec in rows):
        md += ["", "≈ resumed from a checkpoint: the resumed part's seconds per step times all the run's steps "
               "(an estimate of an uninterrupted run's wall time)."]
    others = [rec for rec in rows if rec["run"] != a.base]
    if others:  # nothing to split where the base run is the only one
        md += ["", f"## The tip's lag behind {LABEL.get(a.base, a.base)}, split into the gate's share and the channel's (mm)", "",
               "lag = X_run(t) - X_base(t); release = X_base(t*) - X_base(t) with t* the time the base run had passed "
               "as much gel as the run at t; channel = lag - release, the lag at equal released volume.", "",
               "| run | " + " | ".join(f"{t:g} s: lag / release / channel" for t in TIMES) + " |",
               "|---" * (1 + len(TIMES)) + "|"]
    for rec in others:
        md.append(f"| {rec['label']} | " + " | ".join(
            " / ".join(fmt(1000 * rec[f"{k}_{t:g}s{'_m'}"], ".0f") for k in ("lag", "release", "channel"))
            for t in TIMES) + " |")
    md.append("")
    with open(os.path.join(a.out, "gate_release.md"), "w") as fh:
        fh.write("\n".join(md))

    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
    for n, r in runs.items():
        ls = "--" if n.startswith("walls_rest") else "-"
        ax[0].plot(r["t"], r["f"], ls, label=LABEL.get(n, n))
        ax[1].plot(r["tt"], r["x"], ls, label=LABEL.get(n, n))
        ax[2].plot(np.interp(r["tt"], r["t"], r["f"]), r["x"], ls, label=LABEL.get(n, n))
    for k in (0, 1):
        ax[k].axvline(1.4, color="0.7", lw=0.8)
        ax[k].set_xlabel("time (s)")
    ax[0].set_ylabel("gel past the gate (fraction of the fill)")
    ax[1].set_ylabel("tip x (m from the back wall)")
    ax[2].set_xlabel("gel past the gate (fraction of the fill)")
    ax[2].set_ylabel("tip x (m from the back wall)")
    ax[0].set_title("released under the gate")
    ax[1].set_title("leading edge")
    ax[2].set_title("leading edge at equal released volume")
    ax[0].legend()
    fig.suptitle(f"the gate's share: dp = {dp * 1000:g} mm, {dev} (grey: the gate stops)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "gate_release.png"), dpi=120)
    print("\n".join(md))


if __name__ == "__main__":
    main()
