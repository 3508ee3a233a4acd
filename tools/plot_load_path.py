#!/usr/bin/python3
"""Draw a static load path (type: static): the load against the first loaded body's rotation (or,
with loads on tube nodes only, the first loaded node's displacement along its load), with
the limit point and where the lowest frequency passes through zero; beside it the lowest frequency
(a real root drawn negative) and the wall's most compressive membrane stress against the load.

Sample runs:
    /usr/bin/python3 tools/plot_load_path.py brazier_bending.h5
    /usr/bin/python3 tools/plot_load_path.py brazier_bending.h5 -o path.png --dpi 120

Input: the file of a `type: static` run (/static, docs/output_format.md "Static load path"). Needs
h5py, numpy and matplotlib (Debian: /usr/bin/python3 with python3-h5py, python3-matplotlib).

Options
  H5                   the load path's result file.
  -o, --output OUT.png the figure (default: the input name with "_path.png", in its folder).
  --dpi N              resolution of the PNG (default 150).

Exit codes: 0 written, 2 bad input (missing file, no /static, fewer than two path points).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_common import fail, open_group, text  # noqa: E402  (tools/plot_common.py)

TOOL = "plot_load_path"


def main(argv):
    ap = argparse.ArgumentParser(prog=TOOL, description=__doc__.split("\n\n")[0])
    ap.add_argument("h5", help="the load path's result file (type: static)")
    ap.add_argument("-o", "--output", help="the PNG (default: <input>_path.png)")
    ap.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    a = ap.parse_args(argv)
    f, g = open_group(TOOL, a.h5, "static", "a static load path's file")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    mu = g["load_factor"][()]
    if mu.size < 2:
        fail(TOOL, f"{a.h5}: the path has {mu.size} point(s); nothing to draw")
    if "load_body" in g:
        torque, force = g["load_torque"][0], g["load_force"][0]
        if np.linalg.norm(torque) > 0:
            size, what, unit = np.linalg.norm(torque), "moment", "N m"
        else:
            size, what, unit = np.linalg.norm(force), "force", "N"
        body = text(g["load_body"][0])
        rot = g["body_rotation"][:, 0]
        xlabel = f"rotation of {body} about the load's axis (rad)"
    elif "node_load_force" in g:  # loads on tube nodes only: the first node's displacement along its load
        force = g["node_load_force"][0]
        size, what, unit = np.linalg.norm(force), "force", "N"
        body = f"node {int(g['node_load_node'][0])}"
        rot = g["node_displacement"][:, 0, :] @ (force / size)
        xlabel = f"displacement of {body} along its load (m)"
    elif "gravity" in g and "probe_displacement" in g:  # own weight only: the first probe along gravity
        grav = g["gravity"][()]
        size, what, unit = 1.0, "load factor", "1 = the weight at gravity"
        body = "the structure"
        rot = g["probe_displacement"][:, 0, :] @ (grav / np.linalg.norm(grav))
        xlabel = f"displacement of node {int(g['probe_node'][0])} along gravity (m)"
    else:
        fail(TOOL, f"{a.h5}: the path has no loaded body or node, and no probe to draw (add `probes` to the analysis)")
    load = mu * size
    lim, mlim = g["limit_factor"][()], g["modal_limit_factor"][()]
    ref = g["reference"][()] if "reference" in g else None
    freq = g["lowest_frequency_hz"][:, 0]
    span = g["span_min_membrane_stress"][()]
    whole = g["min_membrane_stress"][()]

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 5), gridspec_kw={"width_ratios": [3, 2]})
    ax1.plot(rot, load, "k.-", lw=1.4, label="equilibrium path")
    if np.isfinite(lim):
        ax1.axhline(lim * size, color="tab:red", ls="--", lw=1.0,
                    label=f"limit point {lim * size:.4g} {unit} (load factor {lim:.4f})")
    if np.isfinite(mlim):
        ax1.axhline(mlim * size, color="tab:blue", ls=":", lw=1.2,
                    label=f"lowest frequency through zero {mlim * size:.4g} {unit}")
    if ref is not None:
        ax1.axhline(ref * size, color="m", ls="-.", lw=1.0, label=f"reference {ref * size:.4g} {unit}")
    ax1.set_xlabel(xlabel)
    ax1.set_ylabel(f"{what} on {body} ({unit})")
    ax1.set_title(f"load path ({text(g.attrs['status'])})")
    ax1.legend(fontsize=8, loc="lower right")
    ax1.grid(alpha=0.3)

    ok = np.isfinite(freq)
    if ok.any():
        ax2.plot(load[ok], freq[ok], "o-", color="tab:blue", ms=4, label="lowest frequency (Hz; < 0: real root)")
        ax2.axhline(0.0, color="k", lw=0.8)
        ax2.set_ylabel("lowest frequency (Hz)")
    ax2.set_xlabel(f"{what} ({unit})")
    ax3 = ax2.twinx()
    ax3.plot(load, whole / 1e6, "-", color="tab:orange", lw=1.2, label="σ_min, whole wall (MPa)")
    ax3.plot(load, span / 1e6, "--", color="tab:green", lw=1.2, label="σ_min, middle of the span (MPa)")
    ax3.set_ylabel("most compressive membrane stress (MPa)")
    h1, l1 = ax2.get_legend_handles_labels()
    h2, l2 = ax3.get_legend_handles_labels()
    ax2.legend(h1 + h2, l1 + l2, fontsize=8, loc="lower left")
    ax2.set_title("stiffness and wall stress along the path")
    ax2.grid(alpha=0.3)
    fig.suptitle(f"{os.path.basename(a.h5)}: static load path, spin {g['spin'][()]:g} rad/s, "
                 f"pressure {g['pressure'][()]:g} Pa")
    fig.tight_layout()
    out = a.output or os.path.splitext(a.h5)[0] + "_path.png"
    fig.savefig(out, dpi=a.dpi)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
