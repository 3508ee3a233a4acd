#!/usr/bin/python3
"""Draw a stability map (type: stability_map): the onset of each point in the plane of the held
parameter and the ramped one, with the modal critical curve of the perfect structure (both
linearizations) and the closed-form reference on top; beside it, the differences between them.

Sample runs:
    /usr/bin/python3 tools/plot_stability_map.py spinning_tube_map.h5
    /usr/bin/python3 tools/plot_stability_map.py spinning_tube_map.h5 -o map.png --dpi 120

Input: the map's file (/stability_map, docs/output_format.md "Stability map"). Needs h5py, numpy
and matplotlib (Debian: /usr/bin/python3 with python3-h5py, python3-matplotlib).

Options
  H5                   the stability map's result file.
  -o, --output OUT.png the figure (default: the input name with "_map.png", in its folder).
  --dpi N              resolution of the PNG (default 150).

Exit codes: 0 written, 2 bad input (missing file, no /stability_map, no point with a result).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import fail, open_group, text  # noqa: E402  (tools/plot_common.py)

TOOL = "plot_stability_map"


def main(argv):
    ap = argparse.ArgumentParser(prog=TOOL, description=__doc__.split("\n\n")[0])
    ap.add_argument("h5", help="the stability map's result file")
    ap.add_argument("-o", "--output", help="the PNG (default: <input>_map.png)")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    a = ap.parse_args(argv)
    f, g = open_group(TOOL, a.h5, "stability_map", "a stability map's file")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    name, unit = text(g.attrs["parameter"]), text(g.attrs["unit"])
    held, held_unit = text(g.attrs["held"]), text(g.attrs["held_unit"])
    x = g["held_value"][()]
    dyn = g["dynamic_onset"][()]
    modal = g["modal_critical"][()]
    seed = g["modal_critical_seed"][()]
    ref = g["reference"][()] if "reference" in g else None
    # A thrust's critical points come from a static load path, not from eigenvalues.
    static = "critical_from" in g.attrs and text(g.attrs["critical_from"]) == "static load path"
    critical = "static critical (load path)" if static else "modal critical (correct linearization)"
    status = [text(s) for s in g["point_status"][()]]
    if not (np.isfinite(dyn).any() or np.isfinite(modal).any()):
        fail(TOOL, f"{a.h5}: no point has an onset or a modal critical point (statuses: {', '.join(status)})")
    # Pressures read better in kPa, wall thicknesses in mm.
    if held_unit == "Pa":
        xs, xunit = x / 1e3, "kPa"
    elif held_unit == "m" and np.nanmax(np.abs(x)) < 0.1:
        xs, xunit = x * 1e3, "mm"
    else:
        xs, xunit = x, held_unit
    ys, yunit, yscale = (1e-3, "kPa", 1e3) if unit == "Pa" else (1.0, unit, 1.0)

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [3, 2]})
    ok = np.isfinite(modal)
    if ok.any():
        top = np.nanmax(np.concatenate([modal, dyn, ref if ref is not None else modal])) * 1.1 / yscale
        ax1.fill_between(xs[ok], modal[ok] / yscale, top, color="tab:red", alpha=0.08, lw=0)
        ax1.plot(xs[ok], modal[ok] / yscale, "k-", marker=".", lw=1.4, label=critical)
        ax1.text(xs[ok][0], top * 0.97, "  past the critical point", va="top", fontsize=9, color="tab:red")
        ax1.text(xs[ok][-1], 0.03 * top, "below: stable  ", ha="right", va="bottom", fontsize=9,
                 color="tab:green")
        ax1.set_ylim(0, top)
    if np.isfinite(seed).any():
        ax1.plot(xs, seed / yscale, "k:", lw=1.2, label="modal critical (seed linearization)")
    if ref is not None:
        ax1.plot(xs, ref / yscale, "m-.", lw=1.2, label="closed form")
    good = np.isfinite(dyn)
    ax1.plot(xs[good], dyn[good] / yscale, "o", color="tab:red", ms=7, mfc="none", mew=1.8,
             label="dynamic onset (ramps extrapolated to rest)")
    for k, s in enumerate(status):
        if s != "complete":
            ax1.annotate(s.split(":")[0], (xs[k], 0), textcoords="offset points", xytext=(0, 6), fontsize=8,
                         ha="center", color="gray")
    ax1.set_xlabel(f"{held} ({xunit}), held")
    ax1.set_ylabel(f"{name} ({yunit}), ramped")
    ax1.set_title("onset of each point over the " + ("static" if static else "modal") + " critical curve")
    ax1.legend(fontsize=8, loc="lower left")
    ax1.grid(alpha=0.3)

    def percent(p, q):
        with np.errstate(invalid="ignore", divide="ignore"):
            return 100.0 * (p - q) / q
    ax2.axhline(0.0, color="k", lw=0.8)
    ax2.plot(xs, percent(dyn, modal), "o-", color="tab:red", label="dynamic vs " + ("static" if static else "modal"))
    if ref is not None:
        ax2.plot(xs, percent(dyn, ref), "s--", color="tab:purple", label="dynamic vs closed form")
        ax2.plot(xs, percent(modal, ref), "^:", color="k", label=("static" if static else "modal") + " vs closed form")
    ax2.set_xlabel(f"{held} ({xunit})")
    ax2.set_ylabel("difference (%)")
    ax2.set_title("how far apart")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.suptitle(f"{os.path.basename(a.h5)}: stability map, {name} onset over {held} "
                 f"(criterion {text(g.attrs['criterion'])})")
    fig.tight_layout()
    out = a.output or os.path.splitext(a.h5)[0] + "_map.png"
    fig.savefig(out, dpi=a.dpi)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
