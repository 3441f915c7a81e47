#!/usr/bin/env python3
"""The 3D hydrostatic tank's bed-row and first-wall-layer pressure errors per snapshot, with the
selection of hydro() in boundary_report.py (at least 2h from the side walls): mean and largest
(p - rho g (H - z)) / (rho g H). Usage: python3 validation/scripts/hydro_series.py RUN_DIR"""
import glob
import os
import sys

import numpy as np
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import boundary_report as br
run = sys.argv[1]
print(br.hydro(run))
sc = br.scene(run); dp = sc["run"]["dp"]; H = sc["fluid"][0]["max"][2]; L = sc["wall"][0]["max"]; h = dp*np.sqrt(3)
for f in sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5")))[1:]:
    s = br.load(f); m = s["code"] == 0; p = s["position"][m]; pr = s["pressure"][m]
    away = np.ones(len(p), bool)
    for a in (0, 1): away &= (p[:, a] > 2*h) & (p[:, a] < L[a] - 2*h)
    low = (p[:, 2] < p[:, 2].min() + 0.5*dp) & away
    e = (pr[low] - 1000*9.81*(H - p[low, 2]))/(1000*9.81*H)
    w = s["code"] == 1; pw = s["position"][w]; prw = s["pressure"][w]
    awayw = np.ones(len(pw), bool)
    for a in (0, 1): awayw &= (pw[:, a] > 2*h) & (pw[:, a] < L[a] - 2*h)
    first = (pw[:, 2] < 0) & (pw[:, 2] > -dp) & awayw
    ew = (prw[first] - 1000*9.81*(H - pw[first, 2]))/(1000*9.81*H)
    print(os.path.basename(f), f"bed row n={low.sum()} mean {100*e.mean():+.3f} % max|.| {100*abs(e).max():.3f} %; first wall layer n={first.sum()} mean {100*ew.mean():+.3f} % max {100*abs(ew).max():.3f} %")
