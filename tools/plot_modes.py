#!/usr/bin/python3
"""Draw the first elastic mode shapes stored in a spinflate result file.

Sample runs:
    /usr/bin/python3 tools/plot_modes.py free_tube.h5
    /usr/bin/python3 tools/plot_modes.py free_tube.h5 -o modes.png --modes 9 --scale 20
    /usr/bin/python3 tools/plot_modes.py free_tube.h5 --section on

Each mode gets a 3-D panel: the undeformed surface as a light grey wireframe and the
deformed surface (reference + scale * displacement) coloured by the displacement magnitude.
Shell modes (ovalization, breathing), whose motion lies in the cross-section rather than in a
translation of the rings, also get a panel with the cross-section at mid-length.

The file layout is described in docs/output_format.md. Needs h5py, numpy and matplotlib.
"""

import argparse
import os
import sys

import numpy as np

# Fraction of the tube length that the largest displacement of a beam-like mode is drawn as.
BEAM_MODE_FRACTION = 0.15
# Fraction of the tube radius that the largest displacement of a shell mode is drawn as:
# 15 % of the length would turn a 0.05 m ring into a star, and beyond about 20 % an
# ovalized ring already looks like a peanut.
SHELL_MODE_FRACTION = 0.15
# A mode is a shell mode when this share of its motion (RMS) is not a rigid translation of
# the rings: beam bending moves whole rings, ovalization deforms them.
SHELL_RESIDUAL_SHARE = 0.5


def fail(message):
    print(f"plot_modes: error: {message}", file=sys.stderr)
    sys.exit(2)


def parse_args(argv):
    p = argparse.ArgumentParser(description="Plot mode shapes from a spinflate HDF5 result file.")
    p.add_argument("h5", help="result file written by `spinflate run` (has a /modal group)")
    p.add_argument("-o", "--output", help="PNG file to write (default: <h5 name>_modes.png)")
    p.add_argument("--modes", type=int, default=6, help="number of elastic modes to draw (default 6)")
    p.add_argument("--scale", default="auto",
                   help="displacement scale factor, or 'auto' (largest displacement = 15%% of the "
                        "length for beam modes, 15%% of the radius for shell modes)")
    p.add_argument("--section", choices=("auto", "on", "off"), default="auto",
                   help="mid-length cross-section panels: auto = only when a shell mode is drawn")
    p.add_argument("--dpi", type=int, default=110)
    args = p.parse_args(argv)
    if args.modes < 1:
        p.error("--modes must be at least 1")
    if args.scale != "auto":
        try:
            args.scale = float(args.scale)
        except ValueError:
            p.error(f"--scale must be 'auto' or a number, got '{args.scale}'")
        if not np.isfinite(args.scale) or args.scale <= 0:
            p.error(f"--scale must be a positive finite number, got '{args.scale}'")
    return args


def require(f, name, path):
    if name not in f:
        fail(f"{path} has no '{name}' (was it written by a modal analysis? see docs/output_format.md)")
    return f[name]


def as_text(value):
    return value.decode("utf-8") if isinstance(value, bytes) else str(value)


def load(path, count):
    """Reference points [P,3], quads [Q,4], displacements [modes,P,3], frequencies, labels."""
    import h5py

    if not os.path.exists(path):
        fail(f"no such file: {path}")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail(f"cannot open {path} as HDF5: {e}")
    with f:
        require(f, "mesh", path)
        modal = require(f, "modal", path)
        freq = np.asarray(require(f, "modal/frequency_hz", path)[()], dtype=float)
        labels = [as_text(s) for s in modal["label"][()]] if "label" in modal else [""] * len(freq)
        if len(freq) == 0:
            fail(f"{path} holds no elastic modes")
        n = min(count, len(freq))
        if "vis_points" in f["mesh"] and "vis_displacement" in modal:
            points = f["mesh/vis_points"][()]
            quads = f["mesh/vis_quads"][()]
            disp = modal["vis_displacement"][:n]
        else:
            # The coarse mesh: node positions and the r part of each node's [r, r_x, r_y].
            points = require(f, "mesh/nodes", path)[()]
            quads = require(f, "mesh/quads", path)[()]
            per_node = int(f["mesh"].attrs.get("coords_per_node", 9))
            shape = require(f, "modal/shape", path)[:n]
            nodes = points.shape[0]
            cols = (per_node * np.arange(nodes)[:, None] + np.arange(3)[None, :]).ravel()
            disp = shape[:, cols].reshape(n, nodes, 3)
    return points, quads, disp, freq[:n], labels[:n]


def tube_frame(points):
    """Centre, unit axis (largest principal direction) and two unit vectors across it."""
    centre = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - centre, full_matrices=False)
    axis = vt[0]
    e1 = vt[1] - axis * (vt[1] @ axis)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    return centre, axis, e1, e2


def ring_ids(points, centre, axis):
    """Index of the ring (axial station) of every point."""
    s = (points - centre) @ axis
    span = max(s.max() - s.min(), 1e-300)
    keys = np.round((s - s.min()) / span * 1e6).astype(np.int64)
    _, ids = np.unique(keys, return_inverse=True)
    return ids, s


def shell_share(u, rings):
    """Share (RMS) of the displacement that is not the mean translation of its ring."""
    count = np.bincount(rings)
    mean = np.stack([np.bincount(rings, weights=u[:, c]) / count for c in range(3)], axis=1)
    residual = u - mean[rings]
    total = np.sqrt((u ** 2).sum())
    return 0.0 if total == 0 else float(np.sqrt((residual ** 2).sum()) / total)


def local_frame(centre, axis, e1, u):
    """Rows of a rotation into plotting coordinates: X along the tube, Z the direction in
    which this mode moves most (so bending is seen in the vertical plane), Y the third."""
    across = u - np.outer(u @ axis, axis)
    if np.abs(across).max() == 0:
        bend = e1
    else:
        _, _, vt = np.linalg.svd(across, full_matrices=False)
        bend = vt[0] - axis * (vt[0] @ axis)
        bend /= np.linalg.norm(bend)
    return np.stack([axis, np.cross(bend, axis), bend])


def set_equal_axes(ax, xyz):
    lo, hi = xyz.min(axis=0), xyz.max(axis=0)
    span = np.maximum(hi - lo, 1e-3 * (hi - lo).max())
    mid = 0.5 * (lo + hi)
    ax.set_xlim(mid[0] - span[0] / 2, mid[0] + span[0] / 2)
    ax.set_ylim(mid[1] - span[1] / 2, mid[1] + span[1] / 2)
    ax.set_zlim(mid[2] - span[2] / 2, mid[2] + span[2] / 2)
    ax.set_box_aspect(span)  # one metre is as long on every axis


def draw_3d(ax, points, quads, u, scale, title, shell):
    from mpl_toolkits.mplot3d.art3d import Line3DCollection, Poly3DCollection
    import matplotlib.cm as cm

    edges = points[quads[:, [0, 1, 1, 2, 2, 3, 3, 0]]].reshape(-1, 2, 3)
    ax.add_collection3d(Line3DCollection(edges, colors=(0.65, 0.65, 0.65, 0.35), linewidths=0.3))
    deformed = points + scale * u
    magnitude = np.linalg.norm(u, axis=1)
    face_value = magnitude[quads].mean(axis=1) / max(magnitude.max(), 1e-300)
    faces = Poly3DCollection(deformed[quads], facecolors=cm.viridis(face_value),
                             edgecolors="none", linewidths=0.0)
    ax.add_collection3d(faces)
    set_equal_axes(ax, np.vstack([points, deformed]))
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("along the tube (m)", fontsize=7, labelpad=-4)
    ax.set_yticks([])  # the depth axis is too short for readable ticks
    ax.tick_params(labelsize=6, pad=-2)
    # Beam modes: from the side, bending in the picture plane. Shell modes move within the
    # cross-section, too small to see at equal scaling: the section panel shows them.
    if shell:
        ax.view_init(elev=20, azim=-60)
    else:
        ax.view_init(elev=12, azim=-80)


def draw_section(ax, points, u, rings, s, centre, e1, e2, radius):
    """Mid-length ring: reference and deformed, in the cross-section plane."""
    mid = 0.5 * (s.min() + s.max())
    ring_s = np.array([s[rings == r].mean() for r in range(rings.max() + 1)])
    ring = np.argmin(np.abs(ring_s - mid))
    idx = np.flatnonzero(rings == ring)
    p = points[idx] - centre
    a, b = p @ e1, p @ e2
    order = np.argsort(np.arctan2(b, a))
    idx, a, b = idx[order], a[order], b[order]
    du = u[idx]
    peak = np.linalg.norm(du, axis=1).max()
    k = 0.0 if peak == 0 else SHELL_MODE_FRACTION * radius / peak
    da, db = a + k * (du @ e1), b + k * (du @ e2)
    close = lambda v: np.append(v, v[0])
    ax.plot(close(a), close(b), color="0.6", lw=1.0, ls="--", label="reference")
    ax.plot(close(da), close(db), color="tab:blue", lw=1.5, label="deformed")
    ax.set_aspect("equal")
    ax.set_title(f"cross-section at mid-length (x{k:.3g})", fontsize=8)
    ax.tick_params(labelsize=6)
    ax.legend(fontsize=6, loc="upper right")


def main(argv):
    args = parse_args(argv)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    points, quads, disp, freq, labels = load(args.h5, args.modes)
    centre, axis, e1, e2 = tube_frame(points)
    rings, s = ring_ids(points, centre, axis)
    length = s.max() - s.min()
    radius = float(np.median(np.linalg.norm((points - centre) - np.outer(s, axis), axis=1)))
    shell = [shell_share(u, rings) > SHELL_RESIDUAL_SHARE for u in disp]
    with_section = args.section == "on" or (args.section == "auto" and any(shell))

    n = len(freq)
    cols = min(3, n)
    rows = -(-n // cols)
    per_row = [2.6, 2.0] if with_section else [2.6]
    fig = plt.figure(figsize=(5.4 * cols, sum(per_row) * rows + 0.6))
    grid = fig.add_gridspec(rows * len(per_row), cols, height_ratios=per_row * rows)
    for k in range(n):
        rotation = local_frame(centre, axis, e1, disp[k])
        p, u = (points - centre) @ rotation.T, disp[k] @ rotation.T
        peak = np.linalg.norm(u, axis=1).max()
        if args.scale != "auto":
            scale = args.scale
        elif peak == 0:
            scale = 0.0
        else:
            target = SHELL_MODE_FRACTION * radius if shell[k] else BEAM_MODE_FRACTION * length
            scale = target / peak
        row, col = divmod(k, cols)
        ax = fig.add_subplot(grid[row * len(per_row), col], projection="3d")
        label = f" ({labels[k]})" if labels[k] else ""
        draw_3d(ax, p, quads, u, scale, f"mode {k + 1}: f = {freq[k]:.3f} Hz{label}\n"
                                         f"deformation x{scale:.3g}", shell[k])
        if with_section and (shell[k] or args.section == "on"):
            section = fig.add_subplot(grid[row * len(per_row) + 1, col])
            draw_section(section, points, disp[k], rings, s, centre, e1, e2, radius)
    fig.suptitle(f"{os.path.basename(args.h5)}: first {n} elastic modes "
                 f"(colour: |displacement| relative to the mode's largest; grey: undeformed;\n"
                 f"vertical: the direction in which the mode moves most; equal scale on all axes)", fontsize=11)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    out = args.output or os.path.splitext(args.h5)[0] + "_modes.png"
    try:
        fig.savefig(out, dpi=args.dpi)
    except OSError as e:
        fail(f"cannot write {out}: {e}")
    print(out)


if __name__ == "__main__":
    main(sys.argv[1:])
