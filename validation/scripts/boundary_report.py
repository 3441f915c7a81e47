#!/usr/bin/env python3
"""The boundary-module comparison of issue 6, from `breach run` output directories.

    python3 boundary_report.py --out DIR --gate dbc=RUN mdbc=RUN ghost=RUN \
        --slump dbc=RUN mdbc=RUN ghost=RUN [--hydro dbc=RUN ...] [--hydro3d dbc=RUN ...]

(any module names; one row per MODULE=RUN)

gate  (cases/gate2d_water.toml, gate2d_viscous.toml, gate2d_carbopol.toml: --gate-water,
      --gate, --gate-carbopol), from snapshots (their interval is the time resolution):
      - first passage: the first snapshot holding a fluid particle beyond the gate's
        downstream face (DualSPHysics' measure in PHYSICS.md 11), and when 10 have passed;
        the opening then (0.17 m/s x t, in dp); for the viscous fluids beside it the
        slot-flow estimate (the centreline of plane Poiseuille flow through a slot of the
        gate's thickness under the initial head, PHYSICS.md 12.1, crossing the slot);
      - the flux under the gate per unit width, dp^2 times the rate of change of the number
        of particles downstream, against sluice-gate theory for water (Q = Cc a sqrt(2 g H),
        Cc = 0.61, H the head over the middle of the reservoir) and, for the viscous fluids,
        against the slot flow's flux (pressure drop rho g (H - h_downstream)) where that is
        below the sluice's inertial limit, else the sluice's; the table gives their ratio at
        openings of 6 and 10 dp;
      - the clearance: the empty band between the fluid under the plate and its lower edge
        (mean over openings of 3-10 dp), and the closest fluid to the plate (upstream face
        and underside) before the first passage, in dp;
      - pressure noise on the gate: the RMS residual of a linear fit in z to the pressure of
        the plate's first upstream particle layer below the fluid's surface, in units of
        rho g H0 (mean over snapshots after 0.02 s);
      - fluid carried up: the most fluid particles in a snapshot within 1.5 dp of the plate's
        faces, above its lower edge, rising faster than half the gate; and above the initial
        fill level + dp near the plate; and fluid particles inside the plate (must be 0).
      The `front` probe (kernel sum) of the 15.4 Pa s runs goes to the front figure.
slump (cases/slump2d_viscous.toml): the front at 1 s and 2 s against Huppert (1982),
      x_N = 1.411 (g A^3 t / (3 nu))^(1/5).
hydro, hydro3d (cases/hydrostatic2d.toml, hydrostatic3d.toml): the mean height of the lowest fluid layer (the gap; a
      wall at its surface gives 0.5 dp) and its pressure error against rho g (H - z), and
      the same error for the first wall layer under the bed (the wall's own pressure, as
      the snapshot holds it), and the side wall's first layer and its gap to the fluid.
Every run's wall time and particle-steps per second (summary.json) go beside its accuracy.
Writes DIR/boundaries_table.md, DIR/gate_table.md, DIR/boundaries.csv, DIR/boundaries.png and
DIR/gate.png.
"""
import argparse
import glob
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from read_snapshot import load  # noqa: E402

try:
    import tomllib
except ImportError:
    import tomli as tomllib


def pairs(items):
    return [tuple(s.split("=", 1)) for s in items or []]


def summary(run):
    return json.load(open(os.path.join(run, "summary.json")))


def contacts(sm):
    """How often the no-penetration clamp of mDBC and ghost walls moved a fluid particle
    (summary.json wall_contact; '-' where it is off, as with DBC)."""
    wc = sm.get("wall_contact")
    return str(wc["contacts"]) if wc else "-"


def scene(run):
    return tomllib.load(open(os.path.join(run, "scene.toml"), "rb"))


def series(path):
    a = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return a[:, 0], a[:, 1]


def fluid_kind(sc):
    """water (artificial viscosity), a Newtonian viscous fluid, or a yield-stress law."""
    m = sc["material"][0] if sc.get("material") else {}
    law = m.get("rheology", "newtonian")
    if law != "newtonian":
        return "carbopol" if law.startswith("herschel") else law
    if sc.get("physics", {}).get("viscosity", "artificial") == "artificial" or "viscosity" not in m:
        return "water"
    return "viscous"


def slot_law(sc):
    """(tau_y, K, n) of the scene's fluid for the slot-flow estimate (Pa, Pa s^n, -)."""
    m = sc["material"][0]
    if m.get("rheology", "newtonian") == "newtonian":
        return 0.0, m["viscosity"], 1.0
    return m.get("tau_y", 0.0), m["K"], m["n"]


def slot_flow(a, L, dpress, law):
    """Plane Poiseuille flow (PHYSICS.md 12.1) through the slot under the gate: height a (m),
    length L (the gate's thickness, m), pressure drop dpress (Pa), law (tau_y, K, n).
    Returns (flux per unit width m^2/s, centreline speed m/s); 0 where the fluid does not
    yield (tau_y / G >= a / 2). Ignores the entrance region and the flow converging into the
    slot: an estimate of the slot's own resistance, not of the whole reservoir's."""
    tau_y, K, n = law
    b = 0.5 * a
    if a <= 0 or dpress <= 0:
        return 0.0, 0.0
    G = dpress / L
    y0 = tau_y / G
    if y0 >= b:
        return 0.0, 0.0
    c, e = n / (n + 1) * (G / K) ** (1 / n), (n + 1) / n
    uc = c * (b - y0) ** e
    # flux = 2 [ y0 uc + int_{y0}^{b} c ((b - y0)^e - (y - y0)^e) dy ]
    q = 2 * (y0 * uc + uc * (b - y0) - c * (b - y0) ** (e + 1) / (e + 1))
    return q, uc


def gate(run):
    """Everything the gate table reports, from one run's snapshots (see main's doc)."""
    sc = scene(run)
    dp = sc["run"]["dp"]
    rho0 = sc["material"][0].get("density", 1000.0) if sc.get("material") else 1000.0
    g = 9.81
    v = sc["body"][0]["motion"][0]["velocity"][2]
    gx0, gx1 = sc["wall"][1]["min"][0], sc["wall"][1]["max"][0]
    H0 = sc["fluid"][0]["max"][2] - sc["fluid"][0]["min"][2]
    xr0 = sc["fluid"][0]["min"][0]
    t, x = series(os.path.join(run, "probes", "front.csv"))
    start = sc["probe"][0]["start"][0]
    passed = np.nonzero(x > start + 0.5 * dp)[0]
    t_probe = float(t[passed[0]]) if passed.size else float("nan")
    rows = []  # one per snapshot
    for path in sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5"))):
        s = load(path)
        tt = float(s["time"])
        zb = v * tt  # the gate's lower edge (the plate rests on the bed surface z = 0 at t = 0)
        f = s["code"] == 0
        p, u = s["position"][f], s["velocity"][f]
        down = p[:, 0] > gx1
        inside = int(((p[:, 0] > gx0) & (p[:, 0] < gx1) & (p[:, 2] > zb)).sum())
        # distance to the plate [gx0, gx1] x [zb, inf), of the fluid upstream of and under it
        dx = np.maximum(np.maximum(gx0 - p[:, 0], p[:, 0] - gx1), 0)
        dz = np.maximum(zb - p[:, 2], 0)
        d = np.sqrt(dx ** 2 + dz ** 2)
        near = p[:, 0] < gx1 + dp
        closest = float(d[near].min() / dp) if near.any() else float("nan")
        # clearance: the empty band between the fluid under the plate and its lower edge
        under = (p[:, 0] > gx0) & (p[:, 0] < gx1) & (p[:, 2] < zb)
        top_under = float(p[under, 2].max() + 0.5 * dp) if under.any() else 0.0
        clearance = max(zb - top_under, 0.0) / dp
        # upstream head: the free surface over the middle of the reservoir (column tops in
        # bins of dp, averaged); downstream depth just past the plate
        mid = (p[:, 0] > xr0 + 0.15 * (gx0 - xr0)) & (p[:, 0] < xr0 + 0.5 * (gx0 - xr0))
        if mid.any():
            bins = np.floor(p[mid, 0] / dp).astype(int)
            tops = [p[mid, 2][bins == k].max() for k in np.unique(bins)]
            H_up = float(np.mean(tops) + 0.5 * dp)
        else:
            H_up = 0.0
        dn = (p[:, 0] > gx1) & (p[:, 0] < gx1 + 5 * dp)
        h_down = float(p[dn, 2].max() + 0.5 * dp) if dn.any() else 0.0
        # fluid carried up: beside the plate, above its lower edge, rising with it
        beside = (((p[:, 0] > gx0 - 1.5 * dp) & (p[:, 0] < gx0)) | ((p[:, 0] > gx1) & (p[:, 0] < gx1 + 1.5 * dp))) \
            & (p[:, 2] > zb + dp) & (u[:, 2] > 0.5 * v)
        above_fill = int(((p[:, 0] > gx0 - 3 * dp) & (p[:, 0] < gx1 + 3 * dp) & (p[:, 2] > H0 + dp)).sum())
        # pressure noise on the plate's upstream face: its first particle layer, submerged
        # (2 dp below the head there, above the edge), the RMS residual of a linear fit in z,
        # in units of rho0 g H0
        noise = float("nan")
        b = s["code"] >= 2
        pb, prb = s["position"][b], s["pressure"][b]
        face = (pb[:, 0] > gx0) & (pb[:, 0] < gx0 + dp) & (pb[:, 2] > zb + dp)
        upnear = (p[:, 0] > gx0 - 3 * dp) & (p[:, 0] < gx0)
        if upnear.any():
            face &= pb[:, 2] < p[upnear, 2].max() - 2 * dp
        if face.sum() >= 4:
            zf, pf = pb[face, 2], prb[face]
            A = np.vstack([np.ones_like(zf), zf]).T
            coef, *_ = np.linalg.lstsq(A, pf, rcond=None)
            noise = float(np.sqrt(np.mean((pf - A @ coef) ** 2)) / (rho0 * g * H0))
        rows.append(dict(t=tt, a=zb, n_down=int(down.sum()), inside=inside, closest=closest,
                         clearance=clearance, H_up=H_up, h_down=h_down, carried=int(beside.sum()),
                         above_fill=above_fill, noise=noise))
    T = np.array([r["t"] for r in rows])
    N = np.array([r["n_down"] for r in rows], float)
    first = next((r for r in rows if r["n_down"] > 0), None)
    ten = next((r for r in rows if r["n_down"] >= 10), None)
    # flux under the gate per unit width (m^2/s): dp^2 per particle, centred differences
    # of the downstream count over the snapshot interval
    Q = np.gradient(N * dp * dp, T) if len(T) > 2 else np.zeros_like(T)
    kind = fluid_kind(sc)
    L = gx1 - gx0
    Qth = []
    Qsl = []
    for r in rows:
        Qsl.append(0.61 * r["a"] * np.sqrt(2 * g * r["H_up"]))  # sluice gate, Cc = 0.61
        if kind == "water":
            Qth.append(Qsl[-1])
        else:  # the slot's viscous resistance, bounded by the sluice's inertial limit
            Qth.append(min(Qsl[-1], slot_flow(r["a"], L, rho0 * g * max(r["H_up"] - r["h_down"], 0.0), slot_law(sc))[0]))
    Qth, Qsl = np.array(Qth), np.array(Qsl)
    # slot-flow first passage (viscous fluids): the centreline fluid crosses the slot,
    # int_0^t u_c(v t') dt' = L, with the initial head
    t_slot = float("nan")
    if kind != "water":
        tt, xx, dt = 0.0, 0.0, 1e-4
        while xx < L and tt < 2.0:
            tt += dt
            xx += slot_flow(v * tt, L, rho0 * g * H0, slot_law(sc))[1] * dt
        t_slot = tt if xx >= L else float("nan")
    before = [r for r in rows if r["t"] > 0 and (first is None or r["t"] < first["t"])]
    after = [r for r in rows if 3 * dp <= r["a"] <= 10 * dp]
    return dict(kind=kind, dp=dp, v=v, rows=rows, T=T, N=N, Q=Q, Qth=Qth, Qsl=Qsl, t_probe=t_probe, t_slot=t_slot,
                t_pass=first["t"] if first else float("nan"), t_ten=ten["t"] if ten else float("nan"),
                inside=max(r["inside"] for r in rows), gaps=[(r["t"], r["closest"]) for r in before],
                closest=min((r["closest"] for r in before), default=float("nan")),
                clearance=float(np.mean([r["clearance"] for r in after])) if after else float("nan"),
                noise=float(np.nanmean([r["noise"] for r in rows if r["t"] > 0.02])),
                carried=max(r["carried"] for r in rows), above_fill=max(r["above_fill"] for r in rows),
                t=t, x=x)


def flux_ratio(gt, a_dp):
    """Simulated over theoretical flux at the opening a_dp (in dp), from the snapshots nearest it."""
    a = gt["T"] * gt["v"] / gt["dp"]
    k = int(np.argmin(np.abs(a - a_dp)))
    if abs(a[k] - a_dp) > 0.5 or gt["Qth"][k] <= 0:
        return float("nan")
    return float(gt["Q"][k] / gt["Qth"][k])


def huppert(t, A, nu, g=9.81):
    return 1.411 * (g * A ** 3 * t / (3 * nu)) ** 0.2


def slump(run):
    sc = scene(run)
    f = sc["fluid"][0]
    A = (f["max"][0] - f["min"][0]) * (f["max"][2] - f["min"][2])
    m = sc["material"][0]
    nu = m["viscosity"] / m["density"]
    t, x = series(os.path.join(run, "probes", "front.csv"))
    out = dict(t=t, x=x, A=A, nu=nu)
    for tt in (1.0, 2.0):
        k = np.argmin(np.abs(t - tt))
        out[tt] = (float(x[k]), huppert(tt, A, nu)) if abs(t[k] - tt) < 0.02 else (float("nan"), huppert(tt, A, nu))
    return out


def hydro(run):
    """The hydrostatic tank, 2D (x-z) or 3D: the wall box from [0,0,0] to `max` of the scene's
    first wall. H is the still-water height of the scene (the fluid block's top: the column's
    weight over the bed area is rho0 g H exactly, whatever the compression; the highest
    particle + dp/2 sits about 0.5 % above it after settling). Errors are the
    largest |p - rho g (H - z)| / (rho g H) over the particles at least 2h from the side walls
    (bed) or from the bed, the free surface and the other walls (side walls)."""
    sc = scene(run)
    dp = sc["run"]["dp"]
    dim = sc["domain"].get("dim", 2)
    s = load(sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5")))[-1])
    f = s["code"] == 0
    p, pr = s["position"][f], s["pressure"][f]
    H = sc["fluid"][0]["max"][2] - sc["fluid"][0]["min"][2]
    L = sc["wall"][0]["max"]
    h = dp * np.sqrt(dim) * sc.get("physics", {}).get("coefh", 1.0)
    rgH = 1000 * 9.81 * H

    def away(q, axes):  # at least 2h from the walls normal to the given axes
        m = np.ones(len(q), bool)
        for a in axes:
            m &= (q[:, a] > 2 * h) & (q[:, a] < L[a] - 2 * h)
        return m

    horiz = [0, 1] if dim == 3 else [0]
    low = (p[:, 2] < p[:, 2].min() + 0.5 * dp) & away(p, horiz)
    e_low = (pr[low] - 1000 * 9.81 * (H - p[low, 2])) / rgH
    err = np.abs(e_low).max()
    w = s["code"] == 1
    pw, prw = s["position"][w], s["pressure"][w]
    first = (pw[:, 2] < 0) & (pw[:, 2] > -dp) & away(pw, horiz)
    werr = np.abs(prw[first] - 1000 * 9.81 * (H - pw[first, 2])).max() / rgH
    out = dict(gap_dp=float(p[low, 2].mean() / dp), p_err=float(err), p_mean=float(e_low.mean()), wall_err=float(werr))
    # The side wall at x = 0: its first layer behind the surface, from 2h above the bed to 2h
    # below the free surface (and 2h from the other walls in 3D); the fluid's gap to it.
    side = (pw[:, 0] < 0) & (pw[:, 0] > -dp) & (pw[:, 2] > 2 * h) & (pw[:, 2] < H - 2 * h)
    if dim == 3:
        side &= away(pw, [1])
    if side.any():
        out["side_err"] = float(np.abs(prw[side] - 1000 * 9.81 * (H - pw[side, 2])).max() / rgH)
        col = (p[:, 2] > 2 * h) & (p[:, 2] < H - 2 * h)
        out["side_gap_dp"] = float(p[col, 0].min() / dp)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--gate", nargs="*", help="the 15.4 Pa s Newtonian gate (cases/gate2d_viscous.toml)")
    ap.add_argument("--gate-water", nargs="*", help="cases/gate2d_water.toml")
    ap.add_argument("--gate-carbopol", nargs="*", help="cases/gate2d_carbopol.toml")
    ap.add_argument("--gate-thin", nargs="*", help="gate2d_viscous.toml with a thinner gate (table only)")
    ap.add_argument("--slump", nargs="*")
    ap.add_argument("--hydro", nargs="*")
    ap.add_argument("--hydro3d", nargs="*")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rows = ["| case | module | result | wall s | particle-steps/s | device | wall contacts |",
            "|---|---|---|---|---|---|---|"]
    csv = ["case,module,quantity,value,reference,wall_seconds,particle_steps_per_second,device"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    gate_rows = ["| fluid | module | first passage: t, opening | 10 particles past: t, opening | "
                 "flux / theory at 6, 10 dp | clearance under the edge (3-10 dp) | closest fluid before passage | "
                 "pressure noise on the gate | carried up: beside, above the fill | inside the plate | "
                 "wall s | particle-steps/s | device |",
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    gfig, gax = plt.subplots(2, 3, figsize=(14, 7), squeeze=False)
    fluids = ("water", "viscous", "carbopol")
    theory_drawn = set()
    for opt, plot in ((a.gate_water, True), (a.gate, True), (a.gate_carbopol, True), (a.gate_thin, False)):
        for mod, run in pairs(opt):
            g, sm = gate(run), summary(run)
            sc = scene(run)
            thick = sc["wall"][1]["max"][0] - sc["wall"][1]["min"][0]
            if not plot:
                g["kind"] += f", {1000 * thick:.0f} mm gate"
            dp = g["dp"]
            op = lambda tt: g["v"] * tt / dp  # noqa: E731
            slot = f" (slot flow {g['t_slot']:.3f} s)" if np.isfinite(g["t_slot"]) else ""
            gate_rows.append(
                f"| {g['kind']} | {mod} | {g['t_pass']:.3f} s, {op(g['t_pass']):.2f} dp{slot} | {g['t_ten']:.3f} s, "
                f"{op(g['t_ten']):.2f} dp | {flux_ratio(g, 6):.2f}, {flux_ratio(g, 10):.2f} | {g['clearance']:.2f} dp | "
                f"{g['closest']:.2f} dp | {100 * g['noise']:.2f} % | {g['carried']}, {g['above_fill']} | {g['inside']} | "
                f"{sm['wall_seconds']:.1f} | {sm['particle_steps_per_second']:.3g} | {sm['device']} |")
            tail = f"{sm['wall_seconds']:.2f},{sm['particle_steps_per_second']:.4g},{sm['device']}"
            key = f"gate_{g['kind']}"
            csv.append(f"{key},{mod},first_passage_s,{g['t_pass']:.5f},{g['t_slot']:.5f},{tail}")
            csv.append(f"{key},{mod},ten_particles_s,{g['t_ten']:.5f},,{tail}")
            for adp in (6, 10):
                csv.append(f"{key},{mod},flux_over_theory_at_{adp}dp,{flux_ratio(g, adp):.4f},1,{tail}")
            csv.append(f"{key},{mod},clearance_dp,{g['clearance']:.4f},0,{tail}")
            csv.append(f"{key},{mod},closest_before_passage_dp,{g['closest']:.4f},0.5,{tail}")
            csv.append(f"{key},{mod},gate_pressure_noise,{g['noise']:.5f},0,{tail}")
            csv.append(f"{key},{mod},carried_up,{g['carried']},0,{tail}")
            csv.append(f"{key},{mod},inside_plate,{g['inside']},0,{tail}")
            if not plot:
                continue
            col = fluids.index(g["kind"]) if g["kind"] in fluids else 2
            a_dp = g["T"] * g["v"] / dp
            line, = gax[0][col].plot(a_dp, g["Q"] * 1e3, label=mod)
            if g["kind"] not in theory_drawn:
                lab = "sluice, Cc = 0.61" if g["kind"] == "water" else "min(slot flow, sluice)"
                gax[0][col].plot(a_dp, g["Qth"] * 1e3, "k--", lw=1, label=lab)
                if g["kind"] != "water":
                    gax[0][col].plot(a_dp, g["Qsl"] * 1e3, "k:", lw=1, label="sluice, Cc = 0.61")
                theory_drawn.add(g["kind"])
            gax[1][col].plot(a_dp, [r["clearance"] for r in g["rows"]], color=line.get_color(), label=mod)
            gax[0][col].set_title(f"{g['kind']}: flux under the gate")
            gax[1][col].set_title(f"{g['kind']}: clearance under the gate's edge")
            if g["kind"] == "viscous":
                ax[0].plot(g["t"], g["x"], label=mod)
    for c in range(3):
        gax[0][c].set_ylabel("Q (10^-3 m^2/s, per unit width)")
        gax[1][c].set_ylabel("clearance (dp)")
        gax[1][c].set_xlabel("gate opening (dp)")
        for r in range(2):
            gax[r][c].set_xlim(0, 13)
            if gax[r][c].lines:
                gax[r][c].legend(fontsize=7)
    gfig.tight_layout()
    gfig.savefig(os.path.join(a.out, "gate.png"), dpi=110)
    open(os.path.join(a.out, "gate_table.md"), "w").write("\n".join(gate_rows) + "\n")
    for mod, run in pairs(a.slump):
        s, sm = slump(run), summary(run)
        (x1, h1), (x2, h2) = s[1.0], s[2.0]
        rows.append(f"| slump (Huppert) | {mod} | front {x1:.3f} m at 1 s ({100 * (x1 / h1 - 1):+.1f} %), {x2:.3f} m at 2 s "
                    f"({100 * (x2 / h2 - 1):+.1f} %); Huppert {h1:.3f}, {h2:.3f} m | {sm['wall_seconds']:.1f} | "
                    f"{sm['particle_steps_per_second']:.3g} | {sm['device']} | {contacts(sm)} |")
        for tt, (x, hx) in ((1.0, s[1.0]), (2.0, s[2.0])):
            csv.append(f"slump,{mod},front_m_at_{tt:g}s,{x:.5f},{hx:.5f},{sm['wall_seconds']:.2f},{sm['particle_steps_per_second']:.4g},{sm['device']}")
        ax[1].plot(s["t"], s["x"], label=mod)
        tt = np.linspace(0.2, s["t"].max(), 50)
        ax[1].plot(tt, huppert(tt, s["A"], s["nu"]), "k--", lw=1)
    for label, key, runs in (("hydrostatic 2D", "hydrostatic", a.hydro), ("hydrostatic 3D", "hydrostatic3d", a.hydro3d)):
        for mod, run in pairs(runs):
            hy, sm = hydro(run), summary(run)
            side = (f"; side wall's first layer within {100 * hy['side_err']:.2f} %, fluid {hy['side_gap_dp']:.3f} dp "
                    f"from it" if "side_err" in hy else "")
            rows.append(f"| {label} | {mod} | lowest layer {hy['gap_dp']:.3f} dp above the bed, its pressure within "
                        f"{100 * hy['p_err']:.2f} % of rho g H; first wall layer within {100 * hy['wall_err']:.2f} %{side} "
                        f"| {sm['wall_seconds']:.1f} | {sm['particle_steps_per_second']:.3g} | {sm['device']} | {contacts(sm)} |")
            tail = f"{sm['wall_seconds']:.2f},{sm['particle_steps_per_second']:.4g},{sm['device']}"
            csv.append(f"{key},{mod},gap_dp,{hy['gap_dp']:.4f},0.5,{tail}")
            csv.append(f"{key},{mod},bed_pressure_error,{hy['p_err']:.5f},0,{tail}")
            csv.append(f"{key},{mod},wall_pressure_error,{hy['wall_err']:.5f},0,{tail}")
            if "side_err" in hy:
                csv.append(f"{key},{mod},side_wall_pressure_error,{hy['side_err']:.5f},0,{tail}")
                csv.append(f"{key},{mod},side_gap_dp,{hy['side_gap_dp']:.4f},0.5,{tail}")
    ax[0].set_xlabel("t (s)"); ax[0].set_ylabel("front x (m)"); ax[0].set_title("gate, 15.4 Pa s: front downstream of the gate")
    ax[1].set_xlabel("t (s)"); ax[1].set_ylabel("front x (m)"); ax[1].set_title("viscous slump (dashed: Huppert 1982)")
    for x in ax:
        x.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "boundaries.png"), dpi=120)
    open(os.path.join(a.out, "boundaries_table.md"), "w").write("\n".join(rows) + "\n")
    open(os.path.join(a.out, "boundaries.csv"), "w").write("\n".join(csv) + "\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
