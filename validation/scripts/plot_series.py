#!/usr/bin/env python3
"""Plot one or more probe series (CSV: time_s,<quantity>) against an optional reference.

    python3 plot_series.py runs/a/front.csv runs/b/front.csv \
        --reference validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv \
        -o front.png [--title "Dam break, front"] [--labels dx=10mm dx=5mm]

CSV files: lines starting with '#' are skipped (provenance), the first other line is the
header, the first two columns are plotted. Axis units come from the header names' suffixes
(time_s -> s, xmax_m -> m, p_Pa -> Pa, u_m_s -> m/s, ...); a name without a known suffix is
taken as dimensionless. Needs numpy and matplotlib (Debian: python3-matplotlib).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Header-name suffix -> unit, longest first so that "_m_s" wins over "_s".
UNIT_SUFFIXES = [
    ("_kg_m3", "kg/m^3"),
    ("_m3_s", "m^3/s"),
    ("_m2_s", "m^2/s"),
    ("_m_s2", "m/s^2"),
    ("_m_s", "m/s"),
    ("_Pa_s", "Pa s"),
    ("_kPa", "kPa"),
    ("_Pa", "Pa"),
    ("_kg", "kg"),
    ("_mm", "mm"),
    ("_rad", "rad"),
    ("_deg", "deg"),
    ("_N", "N"),
    ("_J", "J"),
    ("_W", "W"),
    ("_m", "m"),
    ("_s", "s"),
]


def split_unit(name):
    """'xmax_m' -> ('xmax', 'm'); 'Z' -> ('Z', '')."""
    for suffix, unit in UNIT_SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)], unit
    return name, ""


def axis_label(name):
    base, unit = split_unit(name)
    return f"{base} ({unit})" if unit else f"{base} (-)"


def read_csv(path):
    """Return (t_name, v_name, t, v, provenance) of a two-or-more-column CSV."""
    t, v, prov = [], [], []
    header = None
    with open(path, encoding="utf-8") as f:
        for lineno, raw in enumerate(f, 1):
            line = raw.strip()
            if not line:
                continue
            if line.startswith("#"):
                prov.append(line)
                continue
            cells = [c.strip() for c in line.split(",")]
            if header is None:
                if len(cells) < 2:
                    raise ValueError(f"{path}:{lineno}: expected a header with two or more columns")
                header = cells[:2]
                continue
            try:
                t.append(float(cells[0]))
                v.append(float(cells[1]))
            except (ValueError, IndexError):
                raise ValueError(f"{path}:{lineno}: non-numeric row '{line}'") from None
    if header is None:
        raise ValueError(f"{path}: no header")
    return header[0], header[1], t, v, prov


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("series", nargs="+", help="probe CSV files (time_s,<quantity>)")
    ap.add_argument("--reference", help="reference CSV (e.g. validation/data/...csv), drawn as markers")
    ap.add_argument("--reference-label", default=None, help="legend label of the reference")
    ap.add_argument("--labels", nargs="*", default=None, help="legend labels of the series, in order")
    ap.add_argument("--title", default=None)
    ap.add_argument("-o", "--output", default="series.png", help="PNG file to write (default series.png)")
    args = ap.parse_args(argv)
    if args.labels is not None and len(args.labels) != len(args.series):
        ap.error(f"--labels has {len(args.labels)} entries for {len(args.series)} series")

    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=120)
    t_name = v_name = None
    for k, path in enumerate(args.series):
        tn, vn, t, v, _ = read_csv(path)
        t_name, v_name = t_name or tn, v_name or vn
        label = args.labels[k] if args.labels else os.path.basename(os.path.dirname(os.path.abspath(path))) + "/" + os.path.basename(path)
        ax.plot(t, v, "-", lw=1.5, label=label)
    if args.reference:
        tn, vn, t, v, _ = read_csv(args.reference)
        if split_unit(tn)[1] != split_unit(t_name)[1] or split_unit(vn)[1] != split_unit(v_name)[1]:
            print(f"warning: reference columns '{tn},{vn}' have other units than '{t_name},{v_name}'", file=sys.stderr)
        ax.plot(t, v, "ko", ms=4, mfc="none", label=args.reference_label or os.path.basename(args.reference))
    ax.set_xlabel(axis_label(t_name))
    ax.set_ylabel(axis_label(v_name))
    if args.title:
        ax.set_title(args.title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
