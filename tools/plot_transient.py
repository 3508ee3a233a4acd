#!/usr/bin/python3
"""Draw the time histories of a spinflate transient run (spin-up, inflation) and snapshots of
the deformed tube.

Sample runs:
    /usr/bin/python3 tools/plot_transient.py spinup.h5
    /usr/bin/python3 tools/plot_transient.py spinup.h5 -o spinup.png --snapshots 0 5 10 20
    /usr/bin/python3 tools/plot_transient.py spinup.h5 --snapshots 2 4 --frame inertial --scale 10

Input: a result file with a /transient group (core/output/transient_writer.hpp). The file may
still be being written (or left by a killed run): what was flushed is drawn, and the title
says "status: running". Needs h5py, numpy and matplotlib (Debian: /usr/bin/python3 with
python3-h5py, python3-matplotlib).

Options
  H5                    the transient result file.
  -o, --output OUT.png  the time-history figure (default: the input name with
                        "_transient.png", in the input's folder).
  --snapshots T [T ...] also draw the tube at these times (s; the nearest stored frame each)
                        into a second PNG, like the seed's Fig. 10.
  --snapshots-out PATH  where that figure goes (default: OUT with "_snapshots.png" in place of
                        ".png").
  --frame {rotating,inertial}
                        snapshots in the frame turning with the tube root (default: rotating,
                        so that the lag of a spinning-up tube shows as bending), or as stored.
  --scale K             snapshots: displacement from the reference (in the chosen frame)
                        magnified K times (default 1: true shape).
  --dpi N               resolution of the PNGs (default 150).
  --title TEXT          title of the time-history figure.

The time-history figure (-o): five panels over time t (s), six with modal snapshots:
  * spin rate Ω (rad/s) of the main satellite;
  * applied pressure (kPa);
  * energies (J): kinetic, strain, pressure work, external work, dissipated (if non-zero),
    balance error (dashed);
  * constraint norms, log scale: |Φ| (m) and |Φ_q v| (m/s) (zeros are left out);
  * constraint norms also carry the relative angular-momentum balance error |H_z − H_z(0) −
    ∫torque| / max H_z when stored and the run spins (without spin H_z is round-off);
  * wrinkle indicator with the threshold 1 (dashed; above it shaded: wrinkled), and the
    most compressive membrane stress over the local buckling stress (buckling_ratio);
  * modal snapshots (/transient/modes): the lowest frequencies about the computed states.
  Events (/transient/events) are dotted vertical lines through all panels, labelled in the last.

The snapshot figure (--snapshots): a top view (X–Y, the spin plane) and a side view (X–Z) of
the tube: its centreline (mean of each ring's nodes) and outline (each ring's extreme nodes
across the centreline) at each time, coloured by time; the reference shape (/mesh/nodes) grey.
In the rotating frame every frame is turned back about Z by the angle the tube root turned
(the root ring's centre about the Z axis, or the root's direction when the root sits on it).

File layout read: /transient/time [S]; spin_rate_rad_s, pressure_pa, energy/{kinetic, strain,
pressure_work, external_work, dissipated, balance_error}, constraint_norm,
velocity_constraint_norm, wrinkle_indicator [S] (each optional but time); node_position
[S, N, 3] (or else q [S, C], 9 per node); events/{name, time, value} [E]; /transient attributes
status, restarts; /mesh/nodes [N, 3], /mesh/quads, /mesh attribute circumferential.

Exit codes: 0 done (the PNG paths are printed); 2 a missing or unreadable file, no /transient,
no frames, or snapshots without node positions.
"""

import argparse
import os
import sys

import numpy as np

import plot_common  # tools/plot_common.py

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

ENERGY_STYLES = [
    ("kinetic", "kinetic", "#1f77b4", "-"),
    ("strain", "strain", "#ff7f0e", "-"),
    ("pressure_work", "pressure work", "#2ca02c", (0, (4, 2))),  # dashed: it often equals the strain energy
    ("external_work", "external work", "#9467bd", "-"),
    ("dissipated", "dissipated", "#8c564b", "-"),
    ("balance_error", "balance error", "#d62728", (0, (5, 2))),
]
EVENT_COLOUR = "#6a3d9a"
WRINKLE_COLOUR = "#d62728"


def fail(message):
    plot_common.fail("plot_transient", message)


def parse_args(argv):
    p = argparse.ArgumentParser(
        description="Time histories and snapshots of a spinflate transient result file.")
    p.add_argument("h5", help="transient result file (has a /transient group)")
    p.add_argument("-o", "--output", help="PNG to write (default: <h5 name>_transient.png)")
    p.add_argument("--snapshots", type=float, nargs="+", metavar="T",
                   help="also draw the tube at these times (s)")
    p.add_argument("--snapshots-out", help="PNG of the snapshots (default: <output>_snapshots.png)")
    p.add_argument("--frame", choices=["rotating", "inertial"], default="rotating",
                   help="snapshots in the frame q is written in (rotating, the default) or turned back "
                        "by /transient/frame_angle_rad into inertial axes")
    p.add_argument("--scale", type=float, default=1.0,
                   help="factor on the displacement from the reference in the snapshots (default 1: true scale)")
    p.add_argument("--dpi", type=int, default=150, help="resolution of the PNGs (default 150)")
    p.add_argument("--title", help="the histories figure's title (default: file name and status)")
    return p.parse_args(argv)   # argparse exits with 2 on a bad option


def as_text(value):
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray):
        return as_text(value.ravel()[0]) if value.size else ""
    return str(value)


class Transient:
    """The /transient group of a file, read at once (what was flushed)."""

    def __init__(self, path):
        self.path = path
        f = plot_common.open_result("plot_transient", path)
        with f:
            if "transient" not in f or "time" not in f["transient"]:
                fail(f"{path}: no /transient group with a time dataset (not a transient result)")
            g = f["transient"]
            self.time = np.asarray(g["time"][()], dtype=float)
            self.frames = len(self.time)
            if self.frames == 0:
                fail(f"{path}: /transient holds no frames yet")
            self.status = as_text(g.attrs.get("status", "unknown"))
            self.restarts = int(np.asarray(g.attrs.get("restarts", 0)).ravel()[0])
            self.series = {}
            for name in ["spin_rate_rad_s", "pressure_pa", "constraint_norm",
                         "velocity_constraint_norm", "wrinkle_indicator", "step_size",
                         "buckling_ratio", "angular_momentum_z", "angular_momentum_error",
                         "frame_angle_rad"]:
                self.series[name] = self._series(g, name)
            for name, *_ in ENERGY_STYLES:
                self.series["energy/" + name] = self._series(g, "energy/" + name)
            self.events = []
            if "events" in g and all(k in g["events"] for k in ("name", "time")):
                names = [as_text(n) for n in g["events/name"][()]]
                times = np.asarray(g["events/time"][()], dtype=float)
                values = (np.asarray(g["events/value"][()], dtype=float)
                          if "value" in g["events"] else np.full(len(times), np.nan))
                n = min(len(names), len(times), len(values))
                self.events = list(zip(names[:n], times[:n], values[:n]))
            self.modes = None
            if "modes" in g and all(k in g["modes"] for k in ("time", "frequency_hz")):
                self.modes = (np.asarray(g["modes/time"][()], dtype=float),
                              np.asarray(g["modes/frequency_hz"][()], dtype=float))
            mesh = f["mesh"] if "mesh" in f else None
            self.ref = (np.asarray(mesh["nodes"][()], dtype=float)
                        if mesh is not None and "nodes" in mesh else None)
            if self.ref is not None and len(self.ref) == 0:
                self.ref = None   # rigid bodies alone: no tube to draw or to take rings of
            self.ring = None
            if self.ref is not None:
                from plot_campbell import rings_of   # tools/plot_campbell.py
                self.ring = rings_of(mesh, self.ref)
            self._positions = None
            if "node_position" in g and g["node_position"].ndim == 3:
                self._positions = ("node_position", None)
            elif "q" in g and self.ref is not None:
                self._positions = ("q", int(np.asarray(g.attrs.get("coords_per_node", 9)).ravel()[0]))

    def _series(self, g, name):
        if name not in g:
            return None
        v = np.asarray(g[name][()], dtype=float)
        # A crash between flushes may leave datasets of different lengths: the shortest counts.
        n = min(len(v), self.frames)
        return v[:n]

    def positions(self, frames):
        """Node positions [len(frames), N, 3] of the given frame indices."""
        kind, per_node = self._positions
        with plot_common.open_result("plot_transient", self.path) as f:
            ds = f["transient/" + kind]
            out = []
            for k in frames:
                if kind == "node_position":
                    out.append(np.asarray(ds[k], dtype=float))
                else:
                    q = np.asarray(ds[k], dtype=float)
                    n = len(self.ref)
                    out.append(q[:per_node * n].reshape(n, per_node)[:, :3])
        x = np.stack(out)
        # Stored in the frame of the run (co-rotating or rotating runs): turned by the frame's
        # angle about Z into the inertial frame.
        a = self.series.get("frame_angle_rad")
        if a is not None:
            for i, k in enumerate(frames):
                if k < len(a) and a[k] != 0.0:
                    x[i] = rotate_z(x[i], a[k])
        return x


def add_events(axes, events, label_ax):
    for name, t, _value in events:
        for ax in axes:
            ax.axvline(t, color=EVENT_COLOUR, lw=0.8, ls=(0, (1.5, 2.0)), zorder=1)
        label_ax.annotate(name.replace("_", " "), (t, 1.0), xycoords=("data", "axes fraction"),
                          xytext=(3, -3), textcoords="offset points", rotation=90, va="top",
                          ha="left", fontsize=7, color=EVENT_COLOUR)


def draw_histories(tr, args, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"font.size": 9})
    has_modes = tr.modes is not None and len(tr.modes[0]) > 0
    rows = 6 if has_modes else 5
    fig, axes = plt.subplots(rows, 1, figsize=(9.5, 2.5 * rows), sharex=True,
                             gridspec_kw=dict(hspace=0.12, left=0.1, right=0.8, top=0.94,
                                              bottom=0.05))
    t = tr.time

    def plot(ax, name, **kw):
        v = tr.series.get(name)
        if v is None or len(v) == 0:
            return False
        ax.plot(t[:len(v)], v, **kw)
        return True

    ax = axes[0]
    if not plot(ax, "spin_rate_rad_s", color="#1f77b4", lw=1.6):
        ax.text(0.5, 0.5, "no spin_rate_rad_s", transform=ax.transAxes, ha="center")
    spin = tr.series.get("spin_rate_rad_s")
    spinning = spin is not None and len(spin) and float(np.nanmax(np.abs(spin))) > 1e-6
    if spin is not None and len(spin) and not spinning:
        # a non-spinning run: Ω is round-off (~1e-14); don't let the axis zoom onto it
        ax.set_ylim(-1.0, 1.0)
        ax.text(0.02, 0.85, "not spinning (|Ω| < 1e-6 rad/s)", transform=ax.transAxes, fontsize=8)
    ax.set_ylabel("spin rate Ω (rad/s)")

    ax = axes[1]
    p = tr.series.get("pressure_pa")
    if p is not None and len(p):
        ax.plot(t[:len(p)], p / 1e3, color="#2ca02c", lw=1.6)
    else:
        ax.text(0.5, 0.5, "no pressure_pa", transform=ax.transAxes, ha="center")
    ax.set_ylabel("pressure (kPa)")

    ax = axes[2]
    for name, label, colour, style in ENERGY_STYLES:
        v = tr.series.get("energy/" + name)
        if v is None or (name == "dissipated" and not np.any(v)):
            continue
        ax.plot(t[:len(v)], v, color=colour, ls=style, lw=1.4, label=label)
    ax.axhline(0.0, color="0.6", lw=0.6)
    ax.set_ylabel("energy (J)")
    if ax.get_legend_handles_labels()[0]:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)

    ax = axes[3]
    drawn = False
    for name, label, colour in [("constraint_norm", "|Φ| (m)", "#1f77b4"),
                                ("velocity_constraint_norm", "|Φ_q v| (m/s)", "#ff7f0e")]:
        v = tr.series.get(name)
        if v is None:
            continue
        mask = v > 0
        if mask.any():
            ax.semilogy(t[:len(v)][mask], v[mask], color=colour, lw=1.3, label=label)
            drawn = True
    if drawn:
        ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    else:
        ax.text(0.5, 0.5, "constraint norms all zero (or not stored)", transform=ax.transAxes,
                ha="center", va="center", color="0.4")
    ax.set_ylabel("constraint norm")

    ax = axes[4]
    w = tr.series.get("wrinkle_indicator")
    if w is not None and len(w):
        tw = t[:len(w)]
        ax.plot(tw, w, color="#333333", lw=1.5, label="wrinkle indicator")
        ax.fill_between(tw, 1.0, w, where=w >= 1.0, color=WRINKLE_COLOUR, alpha=0.25, lw=0,
                        label="wrinkled (≥ 1)")
        ax.set_ylim(0.0, max(1.25, 1.1 * float(np.nanmax(w))))
    b = tr.series.get("buckling_ratio")
    if b is not None and len(b):
        ax.plot(t[:len(b)], b, color="#9467bd", lw=1.2, ls="--",
                label="membrane stress / local\nbuckling stress")
        top = max(ax.get_ylim()[1], 1.1 * float(np.nanmax(b)))
        ax.set_ylim(0.0, top)
    ax.axhline(1.0, color=WRINKLE_COLOUR, lw=1.0, ls=(0, (5, 2)), label="threshold 1")
    ax.set_ylabel("wrinkle / buckling")
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    h_err = tr.series.get("angular_momentum_error")
    h = tr.series.get("angular_momentum_z")
    if h_err is not None and h is not None and np.any(h) and spinning:  # H_z is round-off without spin
        # relative angular momentum balance error beside the constraint norms
        rel = np.abs(h_err) / max(float(np.nanmax(np.abs(h))), 1e-300)
        mask = rel > 0
        if mask.any():
            axes[3].semilogy(t[:len(rel)][mask], rel[mask], color="#2ca02c", lw=1.1,
                             label="|H_z error| / max H_z")
            axes[3].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    if has_modes:
        ax = axes[5]
        tm, fm = tr.modes
        for k in range(fm.shape[1]):
            ax.plot(tm, fm[:, k], marker="o", ms=3, lw=1.0)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_ylabel("modal snapshot\nfrequency (Hz)")
        ax.text(1.01, 0.5, "about the computed\nstates (< 0: real\npair, −|r|/2π)",
                transform=ax.transAxes, fontsize=8, va="center")
    axes[-1].set_xlabel("time t (s)")

    add_events(axes, tr.events, axes[4])
    for a in axes:
        a.grid(True, color="0.92", lw=0.5)
    if len(t) > 1:
        axes[0].set_xlim(t[0], t[-1])
    restarts = f", {tr.restarts} restart{'s' if tr.restarts != 1 else ''}" if tr.restarts else ""
    title = args.title or (f"{os.path.basename(tr.path)} — {tr.frames} frames, t = {t[0]:.4g} … "
                           f"{t[-1]:.4g} s, status: {tr.status}{restarts}")
    fig.suptitle(title, fontsize=11, x=0.1, ha="left")
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)


# ----------------------------------------------------------------------------------------------
# Snapshots


def ring_means(ring, x):
    counts = np.bincount(ring).astype(float)
    return np.stack([np.bincount(ring, x[:, c]) / counts for c in range(3)], axis=1)


def root_angle(centres, length):
    """Angle about Z of the tube root: of the root ring's centre when it sits off the axis,
    else of the root's direction (first to second ring) in the X–Y plane."""
    c0 = centres[0]
    if np.hypot(c0[0], c0[1]) > 0.01 * length or len(centres) < 2:
        return float(np.arctan2(c0[1], c0[0]))
    d = centres[1] - centres[0]
    return float(np.arctan2(d[1], d[0]))


def rotate_z(x, angle):
    c, s = np.cos(angle), np.sin(angle)
    out = x.copy()
    out[..., 0] = c * x[..., 0] - s * x[..., 1]
    out[..., 1] = s * x[..., 0] + c * x[..., 1]
    return out


def outline(ring, x, centres, ia, ib):
    """Both edges of the tube in the (ia, ib) view: per ring, the nodes farthest either side
    of the centreline (across its local direction in that plane)."""
    c2 = centres[:, [ia, ib]]
    tangent = np.gradient(c2, axis=0) if len(c2) > 1 else np.array([[1.0, 0.0]])
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-300)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], axis=1)
    p2 = x[:, [ia, ib]]
    s = np.einsum("ij,ij->i", p2 - c2[ring], normal[ring])
    rings = ring.max() + 1
    hi = np.full(rings, -np.inf)
    lo = np.full(rings, np.inf)
    np.maximum.at(hi, ring, s)
    np.minimum.at(lo, ring, s)
    return c2 + hi[:, None] * normal, c2 + lo[:, None] * normal


def draw_snapshots(tr, args, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if tr.ref is None or tr._positions is None:
        fail(f"{tr.path}: --snapshots needs /mesh/nodes and /transient/node_position (or q)")
    frames = [int(np.argmin(np.abs(tr.time - ts))) for ts in args.snapshots]
    x = tr.positions(frames)
    n = x.shape[1]
    ref = tr.ref[:n]
    ring = tr.ring[:n]
    ref_c = ring_means(ring, ref)
    length = float(np.linalg.norm(ref_c[-1] - ref_c[0])) or float(np.ptp(ref, axis=0).max()) or 1.0
    angle0 = root_angle(ref_c, length)

    plt.rcParams.update({"font.size": 9})
    fig, axes = plt.subplots(2, 1, figsize=(10, 8.2),
                             gridspec_kw=dict(hspace=0.3, left=0.09, right=0.8, top=0.9,
                                              bottom=0.07))
    views = [("top view (X–Y, spin plane)", 0, 1, "Y (m)"), ("side view (X–Z)", 0, 2, "Z (m)")]
    cmap = plt.get_cmap("viridis")
    t_lo, t_hi = tr.time[frames].min(), tr.time[frames].max()
    for ax, (name, ia, ib, ylab) in zip(axes, views):
        hi, lo = outline(ring, ref, ref_c, ia, ib)
        ax.plot(ref_c[:, ia], ref_c[:, ib], color="0.6", lw=1.2, ls=(0, (4, 2)), zorder=2,
                label="reference")
        ax.fill(np.concatenate([hi[:, 0], lo[::-1, 0]]), np.concatenate([hi[:, 1], lo[::-1, 1]]),
                color="0.9", zorder=1)
        for j, k in enumerate(frames):
            xk = x[j]
            ck = ring_means(ring, xk)
            if args.frame == "rotating":
                turn = root_angle(ck, length) - angle0
                xk = rotate_z(xk, -turn)
                ck = rotate_z(ck, -turn)
            if args.scale != 1.0:
                xk = ref + args.scale * (xk - ref)
                ck = ref_c + args.scale * (ck - ref_c)
            colour = cmap(0.0 if t_hi == t_lo else 0.9 * (tr.time[k] - t_lo) / (t_hi - t_lo))
            hi, lo = outline(ring, xk, ck, ia, ib)
            ax.plot(ck[:, ia], ck[:, ib], color=colour, lw=1.8, zorder=3,
                    label=f"t = {tr.time[k]:.4g} s")
            ax.plot(hi[:, 0], hi[:, 1], color=colour, lw=0.7, zorder=3)
            ax.plot(lo[:, 0], lo[:, 1], color=colour, lw=0.7, zorder=3)
        ax.set_title(name, fontsize=9, loc="left", color="0.3")
        ax.set_xlabel("X (m)")
        ax.set_ylabel(ylab)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, color="0.92", lw=0.5)
        if ib == 1 and abs(ref[:, 0].min()) < 0.3 * length:
            ax.plot(0, 0, marker="o", ms=6, mfc="white", mec="0.3", zorder=4)
            ax.annotate("spin axis", (0, 0), xytext=(5, 5), textcoords="offset points",
                        fontsize=7, color="0.35")
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, fontsize=8)
    frame_text = ("rotating with the tube root" if args.frame == "rotating" else "inertial")
    scale_text = f", displacement ×{args.scale:g}" if args.scale != 1.0 else ""
    fig.suptitle(f"Tube shape at {len(frames)} times ({frame_text}{scale_text}) — "
                 f"{os.path.basename(tr.path)}", fontsize=11, x=0.09, ha="left")
    fig.savefig(out, dpi=args.dpi)
    plt.close(fig)


def main(argv):
    args = parse_args(argv)
    plot_common.require_matplotlib("plot_transient")
    tr = Transient(args.h5)
    out = args.output or os.path.splitext(args.h5)[0] + "_transient.png"
    draw_histories(tr, args, out)
    print(out)
    if args.snapshots:
        snap = args.snapshots_out or (out[:-4] if out.lower().endswith(".png") else out) \
            + "_snapshots.png"
        draw_snapshots(tr, args, snap)
        print(snap)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
