#!/usr/bin/python3
"""Draw Campbell diagrams (tracked frequencies over spin or pressure) from a spinflate sweep file.

Sample runs:
    /usr/bin/python3 tools/plot_campbell.py spin_sweep.h5
    /usr/bin/python3 tools/plot_campbell.py spin_sweep.h5 -o campbell.png --seed-claims --excitation 1 2
    /usr/bin/python3 tools/plot_campbell.py spin_sweep.h5 --compare spin_sweep_seed.h5 --line 0
    /usr/bin/python3 tools/plot_campbell.py spin_sweep.h5 --shapes-at 10 --shape-modes 6
    /usr/bin/python3 tools/plot_campbell.py pressure_sweep.h5 --seed-claims --shapes-at 2e5

Input: a result file with a /sweep group (layout below). Needs h5py, numpy and matplotlib
(Debian: /usr/bin/python3 with python3-h5py, python3-matplotlib).

Options
  H5                   the sweep result file.
  -o, --output OUT.png the Campbell figure (default: the input name with "_campbell.png",
                       e.g. spin_sweep.h5 -> spin_sweep_campbell.png, in the input's folder).
  --line K             draw only line K (the value of /sweep/line, 0-based); default: every
                       line, one panel each. Also picks the line for --shapes-at.
  --seed-claims        overlay the seed paper's stated points as vertical dotted purple lines
                       with small labels: spin sweeps 3.0 rad/s "seed: switch IP/OOP",
                       6.9 rad/s "seed: OOP/torsion", 20.2 rad/s "seed: IP → 0"; pressure
                       sweeps 195 kPa "seed: IP/torsion switch", 220 kPa "seed: OOP → 0".
                       Claims outside the swept range are left out (and listed on stdout).
  --excitation K [K ...]
                       spin sweeps only: draw the engine-order lines f = k·Ω/2π for each k
                       (thin grey dash-dot, labelled "k×Ω"). Ignored, with a note, for pressure.
  --compare OTHER.h5   overlay a second sweep of the same parameter (e.g. the same sweep with
                       the seed's linearization): thin short-dashed lines in the same label
                       colours, its growth rate dashed grey. Its lines are matched to ours by
                       the nearest fixed value of the other parameter. The legend says which
                       linearization (/sweep attribute "linearization") each file used.
  --shapes-at VALUE    also draw the tracked mode shapes at the point nearest to VALUE of the
                       swept parameter, in SI units (rad/s, or Pa; "195kPa" is accepted too),
                       on line --line (default: the first line).
  --shapes-out PATH    where that figure goes (default: OUT with "_shapes.png" in place of
                       ".png", e.g. spin_sweep_campbell_shapes.png).
  --shape-modes N      how many tracked modes the shape figure shows (default 6).
  --dpi N              resolution of both PNGs (default 150).
  --title TEXT         the main figure's title (default: file, swept parameter, linearization).

The Campbell figure (-o)
  One panel per line of the sweep (a grid sweep has several lines, each with a fixed value of
  the other parameter, which titles the panel: "P = 2000 Pa", "Ω = 0.5 rad/s"); panels side
  by side, up to three per row. Each panel has two parts sharing the x axis (Ω in rad/s, or P
  in kPa):
  * top: frequency (Hz) of every tracked mode (column j of /sweep/frequency_hz is one physical
    mode along a line). Colour = the mode's label at that point (/sweep/point_label), fixed per
    label: in-plane bending blue, out-of-plane bending orange, torsion/breathing green, axial
    purple, shell brown (lone-tube labels bending, torsion, breathing, shell_n2 get their own);
    where a track's label changes (a veering exchanges the characters) the colour changes
    half-way between the two points. Line style = which mode of its label (at the first point,
    /sweep/label) the track is: 1st solid, 2nd long-dashed, 3rd dash-dot, 4th dotted, ...
    The track number (1-based) is written at the end of each curve; dots mark the computed
    points (lines of up to 60 points). Real roots (divergence; stored as −|r|/2π) are drawn
    below f = 0 in a red dashed line over a pale red band "real roots": the curve that reaches
    zero is continued there, never drawn as a normal frequency. Events (/sweep/events):
    crossing = black dot, veering = open diamond with the minimum gap "Δf = ... Hz", switch =
    grey ×. Critical points (/sweep/critical) = red star (at f = 0 for divergence and
    zero_frequency, on the mode's curve for flutter) with "divergence 20.2 rad/s
    (in_plane_bending)". The sentences of the critical_k attributes are printed on stdout.
  * bottom: growth rate, the largest Re r over the tracked modes (1/s; /sweep/real_part), with
    the zero line dashed and Re r > 0 shaded red, so that flutter and divergence stand out.
    When all |Re r| are round-off small the scale is held at ±10⁻³ of the largest 2π·f.
  The legend (right of the panels) lists the labels, the line styles, the markers and, with
  --compare, which file / linearization is solid and which dashed.

The shape figure (--shapes-at)
  One row per tracked mode (the first --shape-modes), titled "mode k · f = X Hz · label" (the
  label at that point; a real root is titled "real root |r|/2π = X Hz"), with a top view
  (X–Y, the spin plane: in-plane bending shows here) and a side view (X–Z: out-of-plane
  bending) of the tube centreline (the mean of each ring's nodes): reference grey, displaced in
  the label's colour, thin grey lines joining them. Scale: the mode's largest node displacement
  is drawn at 8 % of the tube length (factor in the panel). Where the centreline hardly moves
  (torsion, breathing, shell modes) the panel says so. The spin axis (X = Y = 0) is marked
  when it lies near the tube root. Rings come from the /mesh attribute "circumferential", else
  from /mesh/quads (node index i·circumferential + j), else from the node positions.

File layout read (all arrays C order, each dataset with a string attribute "units")
  /sweep attributes parameter ("spin_rad_s" | "pressure_pa"), linearization ("correct" |
  "seed"), lines, modes; /sweep/spin_rad_s, /sweep/pressure_pa, /sweep/line [points];
  /sweep/frequency_hz, /sweep/real_part, /sweep/mac [points, modes]; /sweep/label [modes];
  /sweep/point_label [points, modes]; /sweep/node_displacement [points, modes, nodes, 3]
  (optional; with /mesh/nodes, /mesh/quads); /sweep/events/{kind, mode_a, mode_b, line,
  parameter, frequency_hz, gap_hz} (optional); /sweep/critical/{kind, mode, line, label,
  parameter, spin_rad_s, pressure_pa} and attributes critical_1, ... (optional). Track indices
  (mode, mode_a, mode_b) are 0-based.

Exit codes: 0 done (the PNG paths are printed); 2 a missing or unreadable file, no /sweep, an
inconsistent layout, a bad option, or --compare of a different parameter.
"""

import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plot_common  # noqa: E402  (tools/plot_common.py)
from plot_common import open_result, require_matplotlib  # noqa: E402
from plot_modes import Tube, as_text  # noqa: E402  (tools/plot_modes.py, the mode-shape plotter)

# Fixed colour per label (structure labels first, then the lone tube's).
LABEL_COLOURS = {
    "in_plane_bending": "#1f77b4",
    "out_of_plane_bending": "#ff7f0e",
    "torsion_breathing": "#2ca02c",
    "axial": "#9467bd",
    "shell": "#8c564b",
    "bending": "#17becf",
    "torsion": "#bcbd22",
    "breathing": "#e377c2",
    "shell_n2": "#7f7f7f",
}
EXTRA_COLOURS = ["#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd"]
# Line style of the n-th mode of one label (wraps around).
MODE_STYLES = ["-", (0, (7, 2.5)), (0, (6, 1.8, 1.5, 1.8)), (0, (1.2, 1.6)),
               (0, (7, 1.8, 1.5, 1.8, 1.5, 1.8))]
ORDINALS = ["1st", "2nd", "3rd", "4th", "5th"]
REAL_ROOT_COLOUR = "#d62728"
SEED_COLOUR = "#6a3d9a"
SEED_CLAIMS = {
    "spin_rad_s": [(3.0, "seed: switch IP/OOP"), (6.9, "seed: OOP/torsion"),
                   (20.2, "seed: IP → 0")],
    "pressure_pa": [(1.95e5, "seed: IP/torsion switch"), (2.2e5, "seed: OOP → 0")],
}
# Shape views: the largest node displacement is drawn as this fraction of the tube length.
SHAPE_FRACTION = 0.08
# A centreline moving less than this share of the largest node displacement is "hardly moving".
CENTRELINE_SHARE = 0.2
# Curves get point markers up to this many points per line.
MARKER_POINTS = 60


def fail(message):
    plot_common.fail("plot_campbell", message)


def parameter_value(text):
    t = text.strip().replace(" ", "")
    scale = 1.0
    for suffix, factor in (("kPa", 1e3), ("MPa", 1e6), ("Pa", 1.0), ("rad/s", 1.0)):
        if t.endswith(suffix):
            t, scale = t[:-len(suffix)], factor
            break
    try:
        v = float(t) * scale
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a parameter value: '{text}'")
    if not np.isfinite(v):
        raise argparse.ArgumentTypeError(f"not a finite value: '{text}'")
    return v


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Draw Campbell diagrams from a spinflate sweep result file (HDF5 with "
                    "/sweep). See the docstring of tools/plot_campbell.py for the figures.")
    p.add_argument("h5", help="sweep result file (has a /sweep group)")
    p.add_argument("-o", "--output", help="PNG to write (default: <h5 name>_campbell.png)")
    p.add_argument("--line", type=int, help="draw only this line (0-based /sweep/line value)")
    p.add_argument("--seed-claims", action="store_true",
                   help="overlay the seed paper's stated switch / zero-frequency points")
    p.add_argument("--excitation", type=float, nargs="+", metavar="K",
                   help="engine-order lines f = k·Ω/2π (spin sweeps)")
    p.add_argument("--compare", metavar="OTHER.h5",
                   help="overlay a second sweep (e.g. seed linearization) in thin dashed lines")
    p.add_argument("--shapes-at", type=parameter_value, metavar="VALUE",
                   help="also draw the mode shapes at the point nearest this parameter value "
                        "(rad/s or Pa; '195kPa' accepted)")
    p.add_argument("--shapes-out", help="PNG of the shapes (default: <output>_shapes.png)")
    p.add_argument("--shape-modes", type=int, default=6,
                   help="tracked modes in the shape figure (default 6)")
    p.add_argument("--fmax", type=float, metavar="HZ",
                   help="upper end of the frequency axis (zoom on the lowest modes; curves above are clipped)")
    p.add_argument("--dpi", type=int, default=150, help="resolution of the PNG (default 150)")
    p.add_argument("--title", help="title of the Campbell figure")
    args = p.parse_args(argv)
    if args.fmax is not None and not (args.fmax > 0):
        p.error("--fmax must be > 0")
    if args.dpi < 10:
        p.error("--dpi must be at least 10")
    if args.shape_modes < 1:
        p.error("--shape-modes must be at least 1")
    if args.excitation and not all(np.isfinite(k) and k > 0 for k in args.excitation):
        p.error("--excitation orders must be positive numbers")
    return args


# ----------------------------------------------------------------------------------------------
# Reading


def strings(ds):
    """A string dataset (variable- or fixed-length, UTF-8 or ASCII) as a numpy object array."""
    try:
        values = ds.asstr()[()]
    except (TypeError, AttributeError, ValueError):
        values = ds[()]
    arr = np.asarray(values, dtype=object)
    return np.vectorize(as_text, otypes=[object])(arr) if arr.size else arr


class Sweep:
    """Everything drawn from one file's /sweep (node displacements are read when needed)."""

    def __init__(self, path):
        self.path = path
        f = open_result("plot_campbell", path)
        import h5py
        with f:
            if "sweep" not in f or not isinstance(f["sweep"], h5py.Group):
                fail(f"{path} has no /sweep group (not a sweep result; see docs/output_format.md)")
            g = f["sweep"]
            self.scenario = as_text(f.attrs.get("scenario_yaml", ""))

            def need(name):
                if name not in g:
                    fail(f"{path}: /sweep has no '{name}'")
                return g[name]

            self.spin = np.asarray(need("spin_rad_s")[()], dtype=float).ravel()
            self.pressure = np.asarray(need("pressure_pa")[()], dtype=float).ravel()
            self.freq = np.asarray(need("frequency_hz")[()], dtype=float)
            npts = len(self.spin)
            if self.freq.ndim == 1:
                self.freq = self.freq.reshape(npts, -1)
            if npts == 0:
                fail(f"{path}: the sweep has no points")
            if len(self.pressure) != npts or self.freq.ndim != 2 or self.freq.shape[0] != npts:
                fail(f"{path}: /sweep/spin_rad_s {self.spin.shape}, pressure_pa "
                     f"{self.pressure.shape} and frequency_hz {self.freq.shape} do not agree")
            self.modes = self.freq.shape[1]
            if self.modes == 0:
                fail(f"{path}: the sweep tracks no modes")
            self.line = (np.asarray(g["line"][()], dtype=np.int64).ravel() if "line" in g
                         else np.zeros(npts, dtype=np.int64))
            if len(self.line) != npts:
                fail(f"{path}: /sweep/line has {len(self.line)} entries for {npts} points")

            def matrix(name, default):
                if name not in g:
                    return np.full((npts, self.modes), default)
                a = np.asarray(g[name][()], dtype=float)
                if a.shape != (npts, self.modes):
                    fail(f"{path}: /sweep/{name} has shape {a.shape}, expected "
                         f"{(npts, self.modes)}")
                return a

            self.real = matrix("real_part", 0.0)
            self.has_real = "real_part" in g
            self.mac = matrix("mac", np.nan)

            self.parameter = as_text(g.attrs.get("parameter", "")).strip()
            if self.parameter not in ("spin_rad_s", "pressure_pa"):
                # Not stated: the one that varies within the lines.
                spread = [np.ptp(v) if len(v) else 0.0 for v in (self.spin, self.pressure / 1e4)]
                self.parameter = "spin_rad_s" if spread[0] >= spread[1] else "pressure_pa"
            self.linearization = as_text(g.attrs.get("linearization", "")).strip() or "unknown"

            self.label = (list(strings(g["label"]).ravel()) if "label" in g else [])
            self.label = (self.label + [""] * self.modes)[:self.modes]
            if "point_label" in g:
                pl = strings(g["point_label"])
                if pl.shape != (npts, self.modes):
                    fail(f"{path}: /sweep/point_label has shape {pl.shape}, expected "
                         f"{(npts, self.modes)}")
                self.point_label = pl
            else:
                self.point_label = np.array([self.label] * npts, dtype=object)

            self.has_shapes = "node_displacement" in g
            self.events = self.table(g, "events", ("kind", "mode_a", "mode_b", "line",
                                                   "parameter", "frequency_hz", "gap_hz"))
            self.critical = self.table(g, "critical", ("kind", "mode", "line", "label",
                                                       "parameter", "spin_rad_s", "pressure_pa"))
            self.sentences = []
            if "critical" in g:
                keys = [k for k in g["critical"].attrs if k.startswith("critical_")]
                keys.sort(key=lambda k: int(k.split("_")[1]) if k.split("_")[1].isdigit() else 0)
                self.sentences = [as_text(g["critical"].attrs[k]) for k in keys]

        self.other = "pressure_pa" if self.parameter == "spin_rad_s" else "spin_rad_s"
        self.x_si = self.spin if self.parameter == "spin_rad_s" else self.pressure
        self.fixed_si = self.pressure if self.parameter == "spin_rad_s" else self.spin
        self.line_ids = sorted(set(int(v) for v in self.line))
        # Track order within each label (at the first point), for the line styles.
        self.rank = np.zeros(self.modes, dtype=int)
        seen = {}
        for j, lab in enumerate(self.label):
            self.rank[j] = seen.get(lab, 0)
            seen[lab] = self.rank[j] + 1

    def table(self, g, name, columns):
        """Rows of a table group (events, critical) as dicts; [] when absent or empty."""
        if name not in g:
            return []
        t = g[name]
        cols = {}
        for c in columns:
            if c not in t:
                continue
            ds = t[c]
            if ds.dtype.kind in "OSU":
                cols[c] = list(strings(ds).ravel())
            else:
                cols[c] = list(np.asarray(ds[()]).ravel())
        n = min((len(v) for v in cols.values()), default=0)
        rows = [{c: v[i] for c, v in cols.items()} for i in range(n)]
        # Track indices are 0-based; tolerate 1-based files (an index = modes and none 0).
        idx = [r[k] for r in rows for k in ("mode", "mode_a", "mode_b") if k in r]
        shift = 1 if idx and min(idx) >= 1 and max(idx) >= self.modes else 0
        for r in rows:
            for k in ("mode", "mode_a", "mode_b", "line"):
                if k in r:
                    r[k] = int(r[k]) - (shift if k != "line" else 0)
            for k in ("parameter", "frequency_hz", "gap_hz", "spin_rad_s", "pressure_pa"):
                if k in r:
                    r[k] = float(r[k])
            r["kind"] = as_text(r.get("kind", "")).strip()
        return rows

    def points(self, line):
        return np.flatnonzero(self.line == line)

    def fixed_value(self, line):
        idx = self.points(line)
        return float(np.median(self.fixed_si[idx])) if len(idx) else np.nan


# ----------------------------------------------------------------------------------------------
# Formatting


def x_of(parameter, si):
    """Plot coordinate of a swept value: rad/s as is, Pa in kPa."""
    return np.asarray(si, dtype=float) / (1e3 if parameter == "pressure_pa" else 1.0)


def x_label(parameter):
    return "spin rate Ω (rad/s)" if parameter == "spin_rad_s" else "pressure P (kPa)"


def fmt_num(v, digits=3):
    if v == 0 or not np.isfinite(v):
        return f"{v:g}"
    s = f"{v:.{digits}g}"
    if "e" in s:   # 2e+05 -> 200000 when it is short enough
        s = f"{v:.0f}" if abs(v) < 1e7 and float(f"{v:.{digits}g}") == round(v) else s
    return s


def fmt_parameter(parameter, si):
    if parameter == "spin_rad_s":
        return f"{fmt_num(si)} rad/s"
    return f"{fmt_num(si / 1e3)} kPa" if abs(si) >= 1e4 else f"{fmt_num(si)} Pa"


def line_title(sweep, line):
    v = sweep.fixed_value(line)
    return (f"P = {fmt_parameter('pressure_pa', v)}" if sweep.parameter == "spin_rad_s"
            else f"Ω = {fmt_parameter('spin_rad_s', v)}")


class Colours:
    def __init__(self):
        self.extra = {}

    def __call__(self, label):
        if label in LABEL_COLOURS:
            return LABEL_COLOURS[label]
        if label not in self.extra:
            self.extra[label] = EXTRA_COLOURS[len(self.extra) % len(EXTRA_COLOURS)]
        return self.extra[label]


def pretty(label):
    return label.replace("_", " ") if label else "(no label)"


# ----------------------------------------------------------------------------------------------
# Curves


def track_pieces(x, f, labels):
    """Split one track into polylines: ('mode', label, xs, ys) for f >= 0 and ('real', None, xs,
    ys) for the real roots (f < 0), with the zero passage interpolated and a label change split
    half-way between the points."""
    segs = []
    for i in range(len(x) - 1):
        x0, x1, y0, y1 = x[i], x[i + 1], f[i], f[i + 1]
        l0, l1 = labels[i], labels[i + 1]
        if y0 >= 0 and y1 >= 0:
            if l0 == l1:
                segs.append((("mode", l0), (x0, y0), (x1, y1)))
            else:
                xm, ym = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
                segs.append((("mode", l0), (x0, y0), (xm, ym)))
                segs.append((("mode", l1), (xm, ym), (x1, y1)))
        elif y0 < 0 and y1 < 0:
            segs.append((("real", None), (x0, y0), (x1, y1)))
        else:   # passes through zero
            t = y0 / (y0 - y1)
            xz = x0 + t * (x1 - x0)
            if y0 >= 0:
                segs.append((("mode", l0), (x0, y0), (xz, 0.0)))
                segs.append((("real", None), (xz, 0.0), (x1, y1)))
            else:
                segs.append((("real", None), (x0, y0), (xz, 0.0)))
                segs.append((("mode", l1), (xz, 0.0), (x1, y1)))
    pieces = []
    for key, a, b in segs:
        if pieces and pieces[-1][0] == key and pieces[-1][1][-1] == a:
            pieces[-1][1].append(b)
        else:
            pieces.append((key, [a, b]))
    return [(k[0], k[1], np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))
            for k, pts in pieces]


def repel(values, gap):
    """Move sorted-by-value positions apart to at least `gap` (keeps their mean)."""
    order = np.argsort(values)
    v = np.asarray(values, dtype=float)[order].copy()
    for _ in range(50):
        moved = False
        for i in range(1, len(v)):
            if v[i] - v[i - 1] < gap:
                d = 0.5 * (gap - (v[i] - v[i - 1]))
                v[i - 1] -= d
                v[i] += d
                moved = True
        if not moved:
            break
    out = np.empty_like(v)
    out[order] = v
    return out


def draw_sweep_line(ax, sweep, line, colours, compare=False):
    """Frequency curves of one line; returns (x range, y values drawn, end points of tracks)."""
    idx = sweep.points(line)
    x = x_of(sweep.parameter, sweep.x_si[idx])
    lw = 0.9 if compare else 1.6
    alpha = 0.65 if compare else 1.0
    ends = []
    markers = not compare and len(idx) <= MARKER_POINTS
    for j in range(sweep.modes):
        f = sweep.freq[idx, j]
        labs = list(sweep.point_label[idx, j])
        style = (0, (2.2, 1.8)) if compare else MODE_STYLES[sweep.rank[j] % len(MODE_STYLES)]
        for kind, lab, xs, ys in track_pieces(x, f, labs):
            if kind == "mode":
                ax.plot(xs, ys, color=colours(lab), lw=lw, ls=style, alpha=alpha, zorder=3,
                        solid_capstyle="round", dash_capstyle="round")
            else:
                ax.plot(xs, ys, color=REAL_ROOT_COLOUR, lw=0.8 if compare else 1.3,
                        ls=(0, (1.5, 1.5)) if compare else (0, (4, 2)), alpha=alpha, zorder=3)
        if markers or len(idx) == 1:
            pos = f >= 0
            cols = [colours(lab) for lab in labs]
            ax.scatter(x[pos], f[pos], s=9 if len(idx) > 1 else 22,
                       c=[c for c, p in zip(cols, pos) if p], zorder=4, linewidths=0)
            if (~pos).any():
                ax.scatter(x[~pos], f[~pos], s=10, marker="v", color=REAL_ROOT_COLOUR, zorder=4,
                           linewidths=0)
        if not compare:
            ends.append((x[-1], f[-1], j))
    return x, sweep.freq[idx].ravel(), ends


def interpolate_track(sweep, line, mode, value_si):
    idx = sweep.points(line)
    if not len(idx) or not 0 <= mode < sweep.modes:
        return np.nan
    xs = sweep.x_si[idx]
    order = np.argsort(xs)
    return float(np.interp(value_si, xs[order], sweep.freq[idx, mode][order]))


# ----------------------------------------------------------------------------------------------
# The Campbell figure


def growth_limits(values, freq_scale):
    span = np.abs(values).max() if len(values) else 0.0
    floor = 1e-3 * max(2 * np.pi * freq_scale, 1e-12)
    if span < floor:
        return -floor, floor, True
    lo, hi = min(values.min(), 0.0), max(values.max(), 0.0)
    pad = 0.12 * (hi - lo)
    return lo - pad, hi + pad, False


def draw_campbell(sweep, compare, args, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch
    import matplotlib.transforms as mtransforms

    plt.rcParams.update({"font.size": 9.5, "axes.titlesize": 11, "axes.labelsize": 10,
                         "xtick.labelsize": 9, "ytick.labelsize": 9, "legend.fontsize": 8.8})
    colours = Colours()
    if args.line is not None:
        if args.line not in sweep.line_ids:
            fail(f"{sweep.path}: no line {args.line} (lines: "
                 f"{', '.join(map(str, sweep.line_ids))})")
        lines = [args.line]
    else:
        lines = sweep.line_ids
    n = len(lines)
    ncols = 1 if n == 1 else 2 if n in (2, 4) else 3
    nrows = -(-n // ncols)
    cell_w, cell_h, legend_w = 6.0, 5.6, 2.7
    fig_w, fig_h = ncols * cell_w + legend_w, nrows * cell_h + 0.8
    fig = plt.figure(figsize=(fig_w, fig_h))
    top = 1 - 0.7 / fig_h
    outer = fig.add_gridspec(nrows, ncols + 1, width_ratios=[cell_w] * ncols + [legend_w],
                             left=0.75 / fig_w, right=1 - 0.1 / fig_w, top=top,
                             bottom=0.6 / fig_h, wspace=0.22, hspace=0.3)
    compare_lines = {}
    if compare is not None:
        for line in lines:
            fixed = sweep.fixed_value(line)
            cands = [(abs(compare.fixed_value(c) - fixed), c) for c in compare.line_ids]
            if cands:
                compare_lines[line] = min(cands)[1]

    used_labels, used_ranks = set(), set()
    present = {"crossing": False, "veering": False, "switch": False, "critical": False,
               "real": False, "seed": False, "excitation": False, "growth": False}
    skipped_claims = set()
    freq_scale = max(np.abs(sweep.freq).max(), 1e-9)
    for pos, line in enumerate(lines):
        r, c = divmod(pos, ncols)
        inner = outer[r, c].subgridspec(2, 1, height_ratios=[3.3, 1.0], hspace=0.07)
        ax = fig.add_subplot(inner[0])
        axg = fig.add_subplot(inner[1], sharex=ax)
        idx = sweep.points(line)
        used_labels.update(sweep.point_label[idx].ravel())
        used_ranks.update(sweep.rank)

        x, yvals, ends = draw_sweep_line(ax, sweep, line, colours)
        cmp_idx = None
        if line in compare_lines:
            cl = compare_lines[line]
            cx, cy, _ = draw_sweep_line(ax, compare, cl, colours, compare=True)
            cmp_idx = compare.points(cl)
            used_labels.update(compare.point_label[cmp_idx].ravel())
            yvals = np.concatenate([yvals, cy])
            x = np.concatenate([x, cx])

        # Axis ranges from the data (before the excitation lines, which must not widen them).
        xlo, xhi = float(x.min()), float(x.max())
        if xhi - xlo <= 0:
            w = max(abs(xlo) * 0.1, 1.0 if sweep.parameter == "spin_rad_s" else 1.0)
            xlo, xhi = xlo - w, xhi + w
        xpad = 0.03 * (xhi - xlo)
        ymax = max(float(yvals.max()), 0.0)
        ymin = min(float(yvals.min()), 0.0)
        if ymax <= 0:
            ymax = max(abs(ymin), 1.0)
        negative = ymin < 0
        yspan = ymax - ymin
        ylo = ymin - 0.06 * yspan if negative else 0.0
        yhi = ymax + 0.1 * yspan
        if args.fmax is not None:
            yhi = args.fmax
            if negative:
                ylo = max(ylo, -0.25 * args.fmax)
        ax.set_xlim(xlo - xpad, xhi + 0.06 * (xhi - xlo) + xpad)
        ax.set_ylim(ylo, yhi)
        if negative:
            present["real"] = True
            ax.axhspan(ylo, 0.0, color=REAL_ROOT_COLOUR, alpha=0.06, lw=0, zorder=0)
            ax.axhline(0.0, color="0.35", lw=0.8, zorder=1)
            ax.text(0.012, 0.012, "real roots: −|r|/2π (divergence)", transform=ax.transAxes,
                    ha="left", va="bottom", fontsize=7.5, color=REAL_ROOT_COLOUR, zorder=6)

        # Track numbers at the curve ends, pushed apart so that they stay readable.
        if ends:
            to_pts = ax.transData
            ys_disp = np.array([to_pts.transform((ex, ey))[1] for ex, ey, _ in ends])
            moved = repel(ys_disp, 9.5 * fig.dpi / 72)
            inv = to_pts.inverted()
            for (ex, ey, j), yd in zip(ends, moved):
                yy = inv.transform((to_pts.transform((ex, ey))[0], yd))[1]
                shift = mtransforms.ScaledTranslation(4 / 72, 0, fig.dpi_scale_trans)
                ax.text(ex, yy, str(j + 1), transform=ax.transData + shift, fontsize=7.5,
                        color="0.2", ha="left", va="center", zorder=6,
                        bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none", alpha=0.7))

        # Engine orders.
        if args.excitation and sweep.parameter == "spin_rad_s":
            present["excitation"] = True
            xx = np.linspace(max(xlo - xpad, 0.0), xhi + xpad, 50)
            for k in args.excitation:
                yy = k * xx / (2 * np.pi)
                ax.plot(xx, yy, color="0.45", lw=0.8, ls=(0, (5, 1.5, 1, 1.5)), zorder=2)
                inside = np.flatnonzero(yy <= yhi - 0.05 * (yhi - ylo))
                if len(inside):
                    # Part-way along the visible line, not at its end: the track numbers sit at
                    # the right edge, where a line leaving the plot sideways would put its label.
                    i = inside[int(0.6 * (len(inside) - 1))]
                    ax.text(xx[i], yy[i], f"{fmt_num(k)}×Ω ", fontsize=7.5, color="0.35",
                            ha="right", va="bottom", zorder=5, clip_on=True,
                            bbox=dict(boxstyle="square,pad=0.05", fc="white", ec="none",
                                      alpha=0.7))

        # Events of this line.
        for e in sweep.events:
            if e.get("line", 0) != line or "parameter" not in e:
                continue
            ex = float(x_of(sweep.parameter, e["parameter"]))
            ey = e.get("frequency_hz", np.nan)
            if not np.isfinite(ey):
                ey = interpolate_track(sweep, line, e.get("mode_a", -1), e["parameter"])
            kind = e["kind"]
            if kind == "crossing":
                ax.plot(ex, ey, "o", ms=6, color="k", zorder=7)
            elif kind == "veering":
                ax.plot(ex, ey, "D", ms=7, mfc="white", mec="k", mew=1.2, zorder=7)
                ax.annotate(f"Δf = {fmt_num(e.get('gap_hz', np.nan), 2)} Hz", xy=(ex, ey),
                            xytext=(7, -11), textcoords="offset points", fontsize=7.5,
                            zorder=7, bbox=dict(boxstyle="round,pad=0.15", fc="white",
                                                ec="none", alpha=0.8))
            elif kind == "switch":
                ax.plot(ex, ey, "x", ms=7, mew=1.6, color="0.5", zorder=7)
            else:
                ax.plot(ex, ey, "s", ms=5, mfc="none", mec="0.3", zorder=7)
            if kind in present:
                present[kind] = True

        # Critical points of this line.
        crit = [cp for cp in sweep.critical if cp.get("line", 0) == line and "parameter" in cp]
        for k, cp in enumerate(sorted(crit, key=lambda c: c["parameter"])):
            present["critical"] = True
            cx_ = float(x_of(sweep.parameter, cp["parameter"]))
            cy_ = (0.0 if cp["kind"] in ("divergence", "zero_frequency")
                   else max(interpolate_track(sweep, line, cp.get("mode", -1), cp["parameter"]),
                            0.0))
            if not np.isfinite(cy_):
                cy_ = 0.0
            ax.plot(cx_, cy_, "*", ms=13, color=REAL_ROOT_COLOUR, mec="#7a0000", mew=0.6,
                    zorder=8)
            label = cp.get("label", "")
            text = f"{cp['kind'].replace('_', ' ')} {fmt_parameter(sweep.parameter, cp['parameter'])}"
            if label:
                text += f"\n({label})"
            right_half = (cx_ - ax.get_xlim()[0]) / np.ptp(ax.get_xlim()) > 0.55
            ax.annotate(text, xy=(cx_, cy_), xytext=(-10 if right_half else 10, 16 + 24 * k),
                        textcoords="offset points", ha="right" if right_half else "left",
                        va="bottom", fontsize=8, color="#8b0000", zorder=9,
                        arrowprops=dict(arrowstyle="-", color="#8b0000", lw=0.7,
                                        shrinkA=0, shrinkB=5),
                        bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="#e8a0a0",
                                  lw=0.6, alpha=0.92))
            axg.axvline(cx_, color=REAL_ROOT_COLOUR, lw=0.8, ls=(0, (1, 1.5)), zorder=2)

        # Seed paper's claims.
        if args.seed_claims:
            trans = mtransforms.blended_transform_factory(ax.transData, ax.transAxes)
            lo_, hi_ = ax.get_xlim()
            for value, text in SEED_CLAIMS[sweep.parameter]:
                xv = float(x_of(sweep.parameter, value))
                if not lo_ <= xv <= hi_:
                    skipped_claims.add(text)
                    continue
                present["seed"] = True
                for a in (ax, axg):
                    a.axvline(xv, color=SEED_COLOUR, lw=1.0, ls=(0, (1, 2)), zorder=1.5)
                ax.text(xv, 0.985, text + " ", transform=trans, rotation=90, ha="right",
                        va="top", fontsize=7.2, color=SEED_COLOUR, zorder=5,
                        bbox=dict(boxstyle="square,pad=0.1", fc="white", ec="none", alpha=0.75))

        ax.set_title(line_title(sweep, line) + (f"  (line {line})" if n > 1 else ""),
                     loc="left", fontsize=11)
        ax.set_ylabel("frequency (Hz)")
        ax.grid(True, color="0.9", lw=0.6, zorder=0)
        ax.tick_params(labelbottom=False)
        if len(idx) == 1:
            ax.text(0.5, 0.5, "one point only", transform=ax.transAxes, ha="center",
                    color="0.5", fontsize=9)

        # Growth rate panel.
        g = sweep.real[idx].max(axis=1)
        gx = x_of(sweep.parameter, sweep.x_si[idx])
        gvals = g
        if cmp_idx is not None:
            cg = compare.real[cmp_idx].max(axis=1)
            gvals = np.concatenate([g, cg])
        lo, hi, tiny = growth_limits(gvals, freq_scale)
        present["growth"] |= bool(not tiny and (g > 0).any())
        axg.axhline(0.0, color="0.35", lw=0.8, ls=(0, (4, 2)), zorder=2)
        if sweep.has_real:
            axg.fill_between(gx, 0.0, g, where=g > 0, interpolate=True, color=REAL_ROOT_COLOUR,
                             alpha=0.25, lw=0, zorder=2)
            axg.plot(gx, g, color="k", lw=1.2,
                     marker="o" if len(idx) <= MARKER_POINTS else None, ms=2.5, zorder=3)
        if cmp_idx is not None:
            cgx = x_of(compare.parameter, compare.x_si[cmp_idx])
            axg.plot(cgx, cg, color="0.45", lw=0.9, ls=(0, (2.2, 1.8)), zorder=3)
        axg.set_ylim(lo, hi)
        if not sweep.has_real:
            axg.text(0.5, 0.5, "no /sweep/real_part in the file", transform=axg.transAxes,
                     ha="center", va="center", fontsize=8, color="0.4")
        elif tiny:
            axg.text(0.01, 0.93, f"no growth (|Re r| ≤ {np.abs(gvals).max():.1e} 1/s)",
                     transform=axg.transAxes, ha="left", va="top", fontsize=7.5, color="0.35")
        axg.set_ylabel("max Re r (1/s)", fontsize=8.5)
        axg.set_xlabel(x_label(sweep.parameter))
        axg.grid(True, color="0.9", lw=0.6, zorder=0)
        axg.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
        axg.yaxis.get_offset_text().set_fontsize(7.5)

    # Legend column.
    lax = fig.add_subplot(outer[:, -1])
    lax.axis("off")
    order = [lab for lab in LABEL_COLOURS if lab in used_labels]
    order += sorted(lab for lab in used_labels if lab not in LABEL_COLOURS)
    groups = []
    groups.append(("mode label (colour)",
                   [Line2D([], [], color=colours(lab), lw=2.4) for lab in order],
                   [pretty(lab) for lab in order]))
    ranks = sorted(used_ranks)
    if len(ranks) > 1:
        groups.append(("n-th mode of its label (style)",
                       [Line2D([], [], color="0.25", lw=1.6,
                               ls=MODE_STYLES[rk % len(MODE_STYLES)]) for rk in ranks],
                       [ORDINALS[rk] if rk < len(ORDINALS) else f"{rk + 1}th" for rk in ranks]))
    marks, names = [], []
    if present["real"]:
        marks.append(Line2D([], [], color=REAL_ROOT_COLOUR, lw=1.3, ls=(0, (4, 2))))
        names.append("real root −|r|/2π")
    if present["crossing"]:
        marks.append(Line2D([], [], ls="none", marker="o", ms=6, color="k"))
        names.append("crossing")
    if present["veering"]:
        marks.append(Line2D([], [], ls="none", marker="D", ms=6, mfc="white", mec="k", mew=1.2))
        names.append("veering (min. gap Δf)")
    if present["switch"]:
        marks.append(Line2D([], [], ls="none", marker="x", ms=7, mew=1.6, color="0.5"))
        names.append("switch (order change)")
    if present["critical"]:
        marks.append(Line2D([], [], ls="none", marker="*", ms=12, color=REAL_ROOT_COLOUR,
                            mec="#7a0000", mew=0.6))
        names.append("critical point")
    if present["seed"]:
        marks.append(Line2D([], [], color=SEED_COLOUR, lw=1.0, ls=(0, (1, 2))))
        names.append("seed paper's claim")
    if present["excitation"]:
        marks.append(Line2D([], [], color="0.45", lw=0.8, ls=(0, (5, 1.5, 1, 1.5))))
        names.append("engine order k·Ω/2π")
    if present["growth"]:
        marks.append(Patch(fc=REAL_ROOT_COLOUR, alpha=0.25, lw=0))
        names.append("growth Re r > 0")
    groups.append(("markers", marks, names))
    if compare is not None:
        groups.append(("files",
                       [Line2D([], [], color="0.2", lw=1.6),
                        Line2D([], [], color="0.45", lw=0.9, ls=(0, (2.2, 1.8)))],
                       [f"linearization: {sweep.linearization}\n({os.path.basename(sweep.path)})",
                        f"linearization: {compare.linearization}\n"
                        f"({os.path.basename(compare.path)})"]))
    stack_legends(fig, lax, groups)

    param_name = "spin" if sweep.parameter == "spin_rad_s" else "pressure"
    title = args.title or (f"Campbell diagram — {param_name} sweep, linearization "
                           f"{sweep.linearization} — {os.path.basename(sweep.path)}")
    fig.suptitle(title, x=0.75 / fig_w, ha="left", y=1 - 0.12 / fig_h, va="top", fontsize=12.5)
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)
    if skipped_claims:
        print("plot_campbell: seed claims outside the swept range: "
              + "; ".join(sorted(skipped_claims)))


def stack_legends(fig, ax, groups):
    """Legends one below the other in the (empty) legend axes, from its top."""
    renderer = fig.canvas.get_renderer()
    y = 1.0
    for title, handles, names in groups:
        if not handles:
            continue
        leg = ax.legend(handles, names, title=title, loc="upper left", bbox_to_anchor=(0.0, y),
                        frameon=False, alignment="left", handlelength=2.8, borderaxespad=0.0,
                        title_fontproperties={"weight": "bold", "size": 9})
        ax.add_artist(leg)
        box = leg.get_window_extent(renderer).transformed(ax.transAxes.inverted())
        y = box.y0 - 0.025


# ----------------------------------------------------------------------------------------------
# The shape figure


def rings_of(mesh, nodes):
    """Ring index of every node: /mesh attribute columns (nodes per ring), else circumferential
    (older files, closed tubes), else /mesh/quads (node index i·circumferential + j), else the
    geometry (tools/plot_modes.py Tube)."""
    n = len(nodes)
    c = None
    if mesh is not None:
        c = mesh.attrs.get("columns", mesh.attrs.get("circumferential"))
    try:
        c = int(np.asarray(c).ravel()[0]) if c is not None else None
    except (TypeError, ValueError, IndexError):
        c = None
    if c and c >= 3 and n % c == 0:
        return np.arange(n) // c
    if mesh is not None and "quads" in mesh:
        q = np.asarray(mesh["quads"][()], dtype=np.int64)
        if q.ndim == 2 and q.shape[1] == 4 and len(q):
            d = q[:, 1] - q[:, 0]
            c = int(d[0])
            if c >= 3 and n % c == 0 and (d == c).all() and q.max() < n:
                return np.arange(n) // c
    tube = Tube(nodes)
    return tube.ring


def draw_shapes(sweep, args, out):
    import h5py
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not sweep.has_shapes:
        fail(f"{sweep.path}: --shapes-at needs /sweep/node_displacement, which the file lacks")
    line = args.line if args.line is not None else sweep.line_ids[0]
    idx = sweep.points(line)
    xs = sweep.x_si[idx]
    p = int(idx[np.argmin(np.abs(xs - args.shapes_at))])
    count = min(args.shape_modes, sweep.modes)
    with h5py.File(sweep.path, "r") as f:
        if "mesh" not in f or "nodes" not in f["mesh"]:
            fail(f"{sweep.path}: --shapes-at needs /mesh/nodes")
        mesh = f["mesh"]
        nodes = np.asarray(mesh["nodes"][()], dtype=float)
        ds = f["sweep/node_displacement"]
        if ds.ndim != 4 or ds.shape[:2] != (len(sweep.spin), sweep.modes) or ds.shape[3] != 3:
            fail(f"{sweep.path}: /sweep/node_displacement has shape {ds.shape}, expected "
                 f"[{len(sweep.spin)}, {sweep.modes}, nodes, 3]")
        if ds.shape[2] != len(nodes):
            if ds.shape[2] < len(nodes):
                nodes = nodes[:ds.shape[2]]   # the tube's nodes come first
            else:
                fail(f"{sweep.path}: node_displacement has {ds.shape[2]} nodes, /mesh/nodes "
                     f"{len(nodes)}")
        u = np.asarray(ds[p, :count], dtype=float)
        ring = rings_of(mesh, nodes)
    counts = np.bincount(ring).astype(float)
    ref = np.stack([np.bincount(ring, nodes[:, c]) / counts for c in range(3)], axis=1)
    axis_dir = ref[-1] - ref[0]
    length = float(np.linalg.norm(axis_dir)) or float(np.ptp(nodes, axis=0).max()) or 1.0

    plt.rcParams.update({"font.size": 9})
    colours = Colours()
    row_h, width = 1.95, 11.0
    head = 0.55
    fig = plt.figure(figsize=(width, count * row_h + head))
    sub = fig.subfigures(count + 1, 1, hspace=0.0, height_ratios=[head] + [row_h] * count)
    title_fig, sub = sub[0], sub[1:]
    views = [("top view (X–Y, spin plane)", 0, 1, "Y (m)"), ("side view (X–Z)", 0, 2, "Z (m)")]
    x_all = ref[:, 0]
    near_axis = x_all.min() > 0 and x_all.min() < 0.3 * length
    for k in range(count):
        uk = u[k]
        cu = np.stack([np.bincount(ring, uk[:, c]) / counts for c in range(3)], axis=1)
        peak = float(np.linalg.norm(uk, axis=1).max())
        scale = SHAPE_FRACTION * length / peak if peak > 0 else 0.0
        cpeak = float(np.linalg.norm(cu, axis=1).max())
        fk = sweep.freq[p, k]
        label = sweep.point_label[p, k]
        ftext = (f"f = {fk:.4g} Hz" if fk >= 0 else f"real root |r|/2π = {abs(fk):.4g} Hz")
        sf = sub[k]
        sf.suptitle(f"mode {k + 1} · {ftext} · {pretty(label)}", x=0.06, ha="left",
                    fontsize=10, y=0.97)
        axes = sf.subplots(1, 2, gridspec_kw=dict(left=0.06, right=0.99, bottom=0.2, top=0.8,
                                                  wspace=0.14))
        colour = colours(label)
        lim = 0.0
        for ax, (name, ia, ib, ylab) in zip(axes, views):
            rx, ry = ref[:, ia], ref[:, ib]
            dx, dy = rx + scale * cu[:, ia], ry + scale * cu[:, ib]
            ax.plot(rx, ry, color="0.7", lw=3.2, solid_capstyle="round", zorder=2)
            for a, b, c_, d in zip(rx, ry, dx, dy):
                ax.plot([a, c_], [b, d], color="0.6", lw=0.6, zorder=2)
            ax.plot(dx, dy, color=colour, lw=1.9, marker="o", ms=3, zorder=3)
            lim = max(lim, float(np.abs(dy - ry.mean()).max()), float(np.abs(ry - ry.mean()).max()))
            ax.set_title(name, fontsize=8.5, loc="left", color="0.3", pad=2)
            ax.set_ylabel(ylab, fontsize=8, labelpad=1)
            ax.tick_params(labelsize=7.5, length=2.5)
            ax.grid(True, color="0.92", lw=0.5)
        lim = max(1.25 * lim, 0.1 * length)
        for ax, (name, ia, ib, ylab) in zip(axes, views):
            mid = ref[:, ib].mean()
            ax.set_ylim(mid - lim, mid + lim)
            xlo, xhi = x_all.min(), x_all.max()
            if near_axis:
                xlo = 0.0
            pad = 0.04 * (xhi - xlo)
            ax.set_xlim(xlo - pad, xhi + pad)
            if near_axis:
                if ib == 1:
                    ax.plot(0, 0, marker="o", ms=7, mfc="white", mec="0.3", zorder=4)
                    ax.plot(0, 0, marker=".", ms=4, color="0.3", zorder=5)
                    ax.annotate("spin axis", (0, 0), xytext=(5, 5), textcoords="offset points",
                                fontsize=7, color="0.35")
                else:
                    ax.axvline(0.0, color="0.45", lw=0.8, ls=(0, (6, 2, 1, 2)))
            ax.text(0.995, 0.04, f"displ. ×{scale:.3g}", transform=ax.transAxes, ha="right",
                    va="bottom", fontsize=7, color="0.35")
        axes[0].set_xlabel("")
        for ax in axes:
            ax.set_xlabel("X (m)", fontsize=8, labelpad=1)
        note = ""
        if peak > 0 and cpeak < CENTRELINE_SHARE * peak:
            note = (f"centreline moves little ({100 * cpeak / peak:.0f} % of the largest node "
                    "displacement): the rings deform (torsion / breathing / shell)")
        elif peak == 0:
            note = "no displacement stored"
        if note:
            sf.text(0.99, 0.97, note, ha="right", va="top", fontsize=7.8, color="0.35")
    at = fmt_parameter(sweep.parameter, sweep.x_si[p])
    fixed = line_title(sweep, line)
    title_fig.suptitle(f"Tracked mode shapes at {'Ω' if sweep.parameter == 'spin_rad_s' else 'P'}"
                       f" = {at}, {fixed} (point nearest "
                       f"{fmt_parameter(sweep.parameter, args.shapes_at)}) — "
                       f"{os.path.basename(sweep.path)}", fontsize=11.5, x=0.06, ha="left",
                       y=0.5, va="center")
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)


# ----------------------------------------------------------------------------------------------


def main(argv):
    args = parse_args(argv)
    require_matplotlib("plot_campbell")
    sweep = Sweep(args.h5)
    compare = None
    if args.compare:
        compare = Sweep(args.compare)
        if compare.parameter != sweep.parameter:
            fail(f"--compare: {args.compare} sweeps {compare.parameter}, {args.h5} sweeps "
                 f"{sweep.parameter}")
    if args.excitation and sweep.parameter != "spin_rad_s":
        print("plot_campbell: --excitation applies to spin sweeps only; ignored")
    out = args.output or os.path.splitext(args.h5)[0] + "_campbell.png"
    draw_campbell(sweep, compare, args, out)
    print(out)
    for s in sweep.sentences:
        print(f"  critical: {s}")
    if args.shapes_at is not None:
        shapes_out = args.shapes_out or (out[:-4] if out.lower().endswith(".png") else out) \
            + "_shapes.png"
        draw_shapes(sweep, args, shapes_out)
        print(shapes_out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
