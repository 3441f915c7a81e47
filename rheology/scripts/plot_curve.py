#!/usr/bin/env python3
"""Plot a `breach rheology curve` table: apparent viscosity and stress against shear rate.

    /usr/bin/python3 plot_curve.py DIR/curve.csv -o DIR/curve.png [--title TEXT]

curve.csv: lines starting with '#' are provenance, then a header
shear_rate_1_s,eta_<variant>_Pa_s,stress_<variant>_Pa,... Two log-log panels. Needs
matplotlib (Debian: python3-matplotlib).
"""
import argparse
import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith("#") and line.strip())]
    header, data = rows[0], rows[1:]
    cols = {name: [float(r[k]) for r in data] for k, name in enumerate(header)}
    return header, cols


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    header, cols = read(a.csv)
    rate = cols[header[0]]
    variants = [h[len("eta_"):-len("_Pa_s")] for h in header if h.startswith("eta_") and h.endswith("_Pa_s")]
    fig, (ax_eta, ax_tau) = plt.subplots(1, 2, figsize=(12, 5))
    for k, v in enumerate(variants):
        style = dict(lw=2.2 if k == 0 else 1.2, ls="-" if k == 0 else ("--" if "clamped" in v else "-"))
        eta, tau = cols[f"eta_{v}_Pa_s"], cols[f"stress_{v}_Pa"]
        ax_eta.loglog(rate, eta, label=v, **style)
        pos = [(g, t) for g, t in zip(rate, tau) if t > 0]
        if pos:
            ax_tau.loglog([p[0] for p in pos], [p[1] for p in pos], label=v, **style)
    ax_eta.set_xlabel("shear rate sqrt(2 D:D) [1/s]")
    ax_eta.set_ylabel("apparent viscosity eta [Pa s]")
    ax_tau.set_xlabel("shear rate sqrt(2 D:D) [1/s]")
    ax_tau.set_ylabel("shear stress eta * rate [Pa]")
    for ax in (ax_eta, ax_tau):
        ax.grid(True, which="both", alpha=0.3)
    ax_tau.legend(fontsize=7)
    if a.title:
        fig.suptitle(a.title)
    fig.tight_layout()
    fig.savefig(a.output, dpi=120)


if __name__ == "__main__":
    main()
