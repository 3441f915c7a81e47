#!/usr/bin/env python3
"""The 3D hydrostatic tank against resolution, per boundary module (validation/tank_resolution.sh).

Usage: tank_resolution.py --out DIR MODULE:DP_MM=RUN_DIR ...

For each run, hydro() of boundary_report.py at the last snapshot (the report's definitions:
the largest |p - rho g (H - z)| / (rho g H) over a layer at least 2h from the other walls, H the
fluid block's top), and the run's cost from summary.json. Writes DIR/tank_resolution.md and
DIR/tank_resolution.csv and prints the table. Issue 6 asks of mDBC and ghost walls a wall
pressure error <= 1 % and a fluid-wall gap <= 0.6 dp."""
import argparse
import datetime
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import boundary_report as br  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+", help="MODULE:DP_MM=RUN_DIR")
    a = ap.parse_args()
    rows, csv = [], ["module,dp_mm,particles,steps,bed_row_max,bed_row_mean,first_wall_layer_max,"
                     "side_wall_layer_max,bed_gap_dp,side_gap_dp,wall_seconds,particle_steps_per_second,device"]
    for item in a.runs:
        key, run = item.split("=", 1)
        mod, mm = key.split(":")
        if not os.path.exists(os.path.join(run, "summary.json")):
            sys.exit(f"tank_resolution.py: {run}: no summary.json (did the run fail?)")
        hy, sm = br.hydro(run), br.summary(run)
        n = sm["particles"]["total"]
        # issue 6's point: the walls' pressure (first wall layer under the bed, side wall's first
        # layer) within 1 % and the fluid within 0.6 dp of the wall surfaces
        ok = (hy["wall_err"] <= 0.01 and hy.get("side_err", 0) <= 0.01 and hy["gap_dp"] <= 0.6
              and hy.get("side_gap_dp", 0) <= 0.6)
        rows.append(f"| {mod} | {mm} mm | {n:,} | {100 * hy['p_err']:.2f} % "
                    f"({100 * hy['p_mean']:+.2f} %) | {100 * hy['wall_err']:.2f} % | {100 * hy.get('side_err', float('nan')):.2f} % "
                    f"| {hy['gap_dp']:.3f} | {hy.get('side_gap_dp', float('nan')):.3f} | {'yes' if ok else 'no'} "
                    f"| {sm['wall_seconds']:.0f} | {sm['particle_steps_per_second']:.3g} | {sm['device']} |")
        csv.append(f"{mod},{mm},{n},{sm['steps']},{hy['p_err']:.5f},{hy['p_mean']:.5f},{hy['wall_err']:.5f},"
                   f"{hy.get('side_err', float('nan')):.5f},{hy['gap_dp']:.4f},{hy.get('side_gap_dp', float('nan')):.4f},"
                   f"{sm['wall_seconds']:.2f},{sm['particle_steps_per_second']:.4g},{sm['device']}")
    head = ["| module | dp | particles | bed row, largest (mean) | first wall layer | side wall layer "
            "| bed gap (dp) | side gap (dp) | walls within 1 %, gaps within 0.6 dp | wall s | particle-steps/s | device |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    os.makedirs(a.out, exist_ok=True)
    # where and when the runs were made, for a report that includes this table later
    rev = os.environ.get("BREACH_COMMIT", "")  # where the tree travels without .git (the device machine)
    try:
        rev = rev or subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                             cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip() or "unknown commit"
    except OSError:
        rev = "unknown commit"
    devices = sorted({br.summary(item.split("=", 1)[1])["device"] for item in a.runs})
    prov = f"Runs of {datetime.date.today().isoformat()}, {rev}, on {'; '.join(devices)}.\n\n"
    open(os.path.join(a.out, "tank_resolution.md"), "w").write(prov + "\n".join(head + rows) + "\n")
    open(os.path.join(a.out, "tank_resolution.csv"), "w").write("\n".join(csv) + "\n")
    print("\n".join(head + rows))


if __name__ == "__main__":
    main()
