#!/usr/bin/python3
"""Draw an onset study (type: onset): each run's axis deflection over the ramped parameter (its
peak marked where the run passed one), and Southwell's plot (w/p against w, p = spin² for a spin
study) with the fitted lines, the modal critical point and the reference; for the wall's level
criteria (slack, buckling, wrinkle) the watched quantity over the parameter instead, with its
threshold and each run's crossing.

Sample runs:
    /usr/bin/python3 tools/plot_onset.py pressure_divergence.h5
    /usr/bin/python3 tools/plot_onset.py pressure_divergence.h5 -o onset.png --dpi 120

Input: the study's file (/onset, docs/output_format.md "Onset study") and the runs' transient
files it names (/onset/run_file, looked up beside the study's file when the stored path is not
found). Needs h5py, numpy and matplotlib (Debian: /usr/bin/python3 with python3-h5py,
python3-matplotlib).

Options
  H5                   the onset study's result file.
  -o, --output OUT.png the figure (default: the input name with "_onset.png", in its folder).
  --dpi N              resolution of the PNG (default 150).
  --window LOW HIGH    the Southwell window as fractions of the modal critical value (default:
                       0.3 0.9, the study's default); the fitted line is redrawn over it.

Exit codes: 0 written, 2 bad input (missing file, no /onset, a run file not found).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import fail, open_group, open_result, text  # noqa: E402  (tools/plot_common.py)

TOOL = "plot_onset"


def run_path(study_path, stored):
    if os.path.exists(stored):
        return stored
    beside = os.path.join(os.path.dirname(os.path.abspath(study_path)), os.path.basename(stored))
    if os.path.exists(beside):
        return beside
    fail(TOOL, f"run file not found: {stored} (nor {beside})")


def main(argv):
    ap = argparse.ArgumentParser(prog=TOOL, description=__doc__.split("\n\n")[0])
    ap.add_argument("h5", help="the onset study's result file")
    ap.add_argument("-o", "--output", help="the PNG (default: <input>_onset.png)")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    ap.add_argument("--window", type=float, nargs=2, default=(0.3, 0.9), metavar=("LOW", "HIGH"),
                    help="Southwell window, fractions of the modal critical value (default 0.3 0.9)")
    a = ap.parse_args(argv)
    f, o = open_group(TOOL, a.h5, "onset", "an onset study's file")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    unit = text(o.attrs["unit"])
    name = text(o.attrs["parameter"])
    modal = float(o["modal_critical"][()])
    seed = float(o["modal_critical_seed"][()])
    dyn = float(o["dynamic_onset"][()])
    ref = float(o["reference"][()]) if "reference" in o else float("nan")
    scale = modal if np.isfinite(modal) else None
    files = [text(s) for s in o["run_file"][()]]
    durations = o["ramp_duration"][()]
    onsets = o["run_onset"][()]
    nan = np.full(len(files), np.nan)
    peak_p = o["peak_parameter"][()] if "peak_parameter" in o else nan
    peak_w = o["peak_deflection"][()] if "peak_deflection" in o else nan

    criterion = text(o.attrs["criterion"])
    # The wall's level criteria: what each frame holds, its threshold, how it is drawn.
    levels = {"slack": ("min_membrane_stress_pa", 0.0, 1e-3, "most compressive membrane stress (kPa)"),
              "buckling": ("buckling_ratio", 1.0, 1.0, "buckling ratio (1: local buckling stress)"),
              "wrinkle": ("wrinkle_indicator", 1.0, 1.0, "wrinkle indicator (1: wrinkled)")}
    level = levels.get(criterion)
    static = "critical_from" in o.attrs and text(o.attrs["critical_from"]) == "static load path"
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5))
    key = "pressure_pa" if name == "pressure" else "spin_rate_rad_s"
    for k, path in enumerate(files):
        with open_result(TOOL, run_path(a.h5, path)) as r:
            if name in ("thrust", "load"):  # not in the frames: the ramp itself, from + (to − from)(3s² − 2s³)
                s = np.clip(r["transient/time"][()] / durations[k], 0.0, 1.0)
                p0, p1 = float(o["ramp_from"][()]), float(o["ramp_to"][()])
                p = p0 + (p1 - p0) * s * s * (3.0 - 2.0 * s)
            else:
                p = r["transient/" + key][()]
            w = r["transient/axis_deflection"][()]
            watched = r["transient/" + level[0]][()] if level else None
        w = w - w[0]
        line, = ax1.plot(p, w * 1e3, lw=1.4, label=f"ramp {durations[k]:g} s")
        c = line.get_color()
        if level:
            ax2.plot(p, watched * level[2], lw=1.4, color=c, label=f"ramp {durations[k]:g} s: {onsets[k]:.5g} {unit}")
            if np.isfinite(onsets[k]):
                ax2.plot([onsets[k]], [level[1] * level[2]], "o", color=c, ms=6, mfc="none")
            continue
        lo, hi = (a.window[0] * scale, a.window[1] * scale) if scale else (a.window[0] * p.max(), a.window[1] * p.max())
        sel = (p > 0) & (p >= lo) & (p <= hi)
        load = p * p if name == "spin" else p  # a spin's load is centrifugal, ∝ Ω² (as the study fits)
        ax2.plot(w[sel] * 1e3, w[sel] / load[sel] * 1e3, "o", ms=3, color=c,
                 label=f"ramp {durations[k]:g} s: p_cr = {onsets[k]:.5g} {unit}")
        if np.isfinite(peak_p[k]):
            ax1.plot([peak_p[k]], [peak_w[k] * 1e3], "v", color=c, ms=7)
        if sel.sum() >= 2 and np.isfinite(onsets[k]):
            slope, icpt = np.polyfit(w[sel], w[sel] / load[sel], 1)
            x = np.linspace(0, w[sel].max(), 20)
            ax2.plot(x * 1e3, (icpt + slope * x) * 1e3, "-", lw=0.8, color=c)
    for value, style, label in ((modal, "k--", "static path" if static else "modal (correct)"), (seed, "k:", "modal (seed)"),
                                (ref, "m-.", "reference"), (dyn, "r-", "dynamic onset")):
        if np.isfinite(value):
            ax1.axvline(value, color=style[0], ls=style[1:], lw=1.0, label=f"{label}: {value:.5g} {unit}")
    ax1.set_xlabel(f"{name} ({unit})")
    ax1.set_ylabel("added axis deflection w (mm)")
    ax1.set_title("response of each ramp")
    ax1.legend(fontsize=8)
    ax1.grid(alpha=0.3)
    ax2.set_xlabel("w (mm)")
    if level:
        ax2.axhline(level[1] * level[2], color="k", lw=0.8)
        for value, style in ((modal, "k--"), (dyn, "r-")):
            if np.isfinite(value):
                ax2.axvline(value, color=style[0], ls=style[1:], lw=1.0)
        ax2.set_xlabel(f"{name} ({unit})")
        ax2.set_ylabel(level[3])
        ax2.set_title(f"criterion {criterion}: first crossing per ramp")
    elif name == "spin":
        ax2.set_ylabel(f"w / spin² (mm / ({unit})²)")
        ax2.set_title("Southwell plot in spin²: slope 1 / Ω_cr²")
    else:
        ax2.set_ylabel(f"w / {name} (mm / {unit})")
        ax2.set_title("Southwell plot: slope 1 / p_cr")
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.suptitle(f"{os.path.basename(a.h5)}: onset in {name}")
    fig.tight_layout()
    out = a.output or os.path.splitext(a.h5)[0] + "_onset.png"
    fig.savefig(out, dpi=a.dpi)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
