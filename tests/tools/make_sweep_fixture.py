#!/usr/bin/python3
"""Write a small synthetic sweep result file (the /sweep layout that tools/plot_campbell.py reads).

    /usr/bin/python3 tests/tools/make_sweep_fixture.py OUT.h5

Spin sweep, linearization "correct", 2 lines (P = 2000 Pa and 5000 Pa), 12 points per line
(Ω = 0 .. 24 rad/s), 4 tracked modes:
  0 in_plane_bending      falls with Ω and diverges at Ω = 20.2 rad/s on line 0 (negative
                          "frequencies" −|r|/2π and Re r > 0 after it; one critical point)
  1 out_of_plane_bending  stiffens with Ω; crosses mode 0 on line 0 (one crossing event)
  2 torsion_breathing  \\  veer at Ω = 16 rad/s on line 0 (one veering event, gap 0.1 Hz):
  3 shell              /   the tracks exchange their character, so their point labels swap
A 3 × 4 node tube mesh (3 rings of 4 nodes along X, node index i·4 + j) with quads, and tracked
node displacements of the matching kind (bending in Y or Z, ring twist, ring ovalization).
"""

import sys

import h5py
import numpy as np

LABELS = ["in_plane_bending", "out_of_plane_bending", "torsion_breathing", "shell"]
AXIAL_RINGS, AROUND = 3, 4
X0, LENGTH, RADIUS = 0.3, 3.0, 0.05


def line_data(pressure, omega):
    """Frequencies [n, 4] (tracked), real parts, labels [n][4] and shape weights for one line."""
    n = len(omega)
    line0 = pressure < 3000
    f = np.zeros((n, 4))
    re = np.full((n, 4), 1e-13)
    labels = [[""] * 4 for _ in range(n)]
    # Mode 0: in-plane bending, softened by spin, diverging at omega_c on line 0.
    f_ip, omega_c = (1.0, 20.2) if line0 else (1.1, 26.0)
    s = 1.0 - (omega / omega_c) ** 2
    f[:, 0] = np.where(s >= 0, f_ip * np.sqrt(np.abs(s)), -f_ip * np.sqrt(np.abs(s)))
    re[:, 0] = np.where(s >= 0, 1e-13, 2 * np.pi * np.abs(f[:, 0]))
    # Mode 1: out-of-plane bending, stiffened (crosses mode 0 on line 0 only).
    f[:, 1] = (0.6 if line0 else 1.2) + 0.05 * omega
    # Modes 2, 3: a veering pair (line 0 at omega = 16, gap 2c = 0.1 Hz); out of range on line 1.
    a = (1.8 if line0 else 2.0) + 0.03 * omega
    b = (2.6 if line0 else 3.6) - 0.02 * omega
    c = 0.05
    mid, half = 0.5 * (a + b), np.sqrt((0.5 * (a - b)) ** 2 + c ** 2)
    f[:, 2], f[:, 3] = mid - half, mid + half
    # Share of the torsion shape in track 2 (1 before the veering, 0 after).
    torsion_share = 0.5 * (1 + (b - a) / (2 * half))
    for p in range(n):
        labels[p][0] = LABELS[0]
        labels[p][1] = LABELS[1]
        labels[p][2] = LABELS[2] if torsion_share[p] >= 0.5 else LABELS[3]
        labels[p][3] = LABELS[3] if torsion_share[p] >= 0.5 else LABELS[2]
    return f, re, labels, torsion_share


def mesh():
    nodes = np.zeros((AXIAL_RINGS * AROUND, 3))
    for i in range(AXIAL_RINGS):
        for j in range(AROUND):
            theta = -2 * np.pi * j / AROUND
            nodes[i * AROUND + j] = [X0 + LENGTH * i / (AXIAL_RINGS - 1),
                                     -RADIUS * np.sin(theta), RADIUS * np.cos(theta)]
    quads = []
    for i in range(AXIAL_RINGS - 1):
        for j in range(AROUND):
            jn = (j + 1) % AROUND
            quads.append([i * AROUND + j, (i + 1) * AROUND + j, (i + 1) * AROUND + jn,
                          i * AROUND + jn])
    return nodes, np.array(quads, dtype=np.int32)


def shapes(nodes, torsion_share):
    """Node displacements [4 modes, nodes, 3] at one point."""
    s = (nodes[:, 0] - X0) / LENGTH
    rel = nodes.copy()
    rel[:, 0] = 0.0
    radial = rel / np.linalg.norm(rel, axis=1)[:, None]
    tangent = np.cross([1.0, 0.0, 0.0], radial)
    theta = np.arctan2(radial[:, 1], radial[:, 2])
    u = np.zeros((4,) + nodes.shape)
    u[0, :, 1] = 0.02 * s ** 2                              # in-plane: Y
    u[1, :, 2] = 0.02 * s ** 2                              # out-of-plane: Z
    twist = 0.01 * s[:, None] * tangent                     # torsion: ring twist
    oval = 0.01 * np.sin(np.pi * s)[:, None] * np.cos(2 * theta)[:, None] * radial  # shell n=2
    w = np.clip(torsion_share, 0.0, 1.0)
    u[2] = np.sqrt(w) * twist + np.sqrt(1 - w) * oval
    u[3] = np.sqrt(1 - w) * twist - np.sqrt(w) * oval
    u[:, :, 0] += 0.001 * s[None, :]                        # a little axial motion everywhere
    return u


def dataset(group, name, data, units, dtype=None):
    ds = group.create_dataset(name, data=data, dtype=dtype)
    ds.attrs["units"] = units
    return ds


def main(argv):
    if len(argv) != 1:
        print("usage: make_sweep_fixture.py OUT.h5", file=sys.stderr)
        return 2
    omega = np.linspace(0.0, 24.0, 12)
    pressures = [2000.0, 5000.0]
    nodes, quads = mesh()
    spin, pres, line, freq, real, mac, plabel, disp = [], [], [], [], [], [], [], []
    for k, p in enumerate(pressures):
        f, re, labels, share = line_data(p, omega)
        spin.append(omega)
        pres.append(np.full_like(omega, p))
        line.append(np.full(len(omega), k, dtype=np.int32))
        freq.append(f)
        real.append(re)
        m = np.full_like(f, 0.995)
        m[0] = 1.0
        mac.append(m)
        plabel.extend(labels)
        disp.append(np.stack([shapes(nodes, share[i]) for i in range(len(omega))]))
    strings = h5py.string_dtype("utf-8")
    with h5py.File(argv[0], "w") as h5:
        h5.attrs["scenario_yaml"] = "scenario: sweep_fixture\n# synthetic data for the plot test\n"
        h5.attrs["version"] = "fixture"
        g = h5.create_group("mesh")
        g.attrs["coords_per_node"] = 9
        dataset(g, "nodes", nodes, "m")
        dataset(g, "quads", quads, "1")
        s = h5.create_group("sweep")
        s.attrs["parameter"] = "spin_rad_s"
        s.attrs["linearization"] = "correct"
        s.attrs["lines"] = len(pressures)
        s.attrs["modes"] = 4
        dataset(s, "spin_rad_s", np.concatenate(spin), "rad/s")
        dataset(s, "pressure_pa", np.concatenate(pres), "Pa")
        dataset(s, "line", np.concatenate(line), "1", dtype=np.int32)
        dataset(s, "frequency_hz", np.concatenate(freq), "Hz")
        dataset(s, "real_part", np.concatenate(real), "1/s")
        dataset(s, "mac", np.concatenate(mac), "1")
        dataset(s, "label", LABELS, "1", dtype=strings)
        dataset(s, "point_label", np.array(plabel, dtype=object), "1", dtype=strings)
        dataset(s, "node_displacement", np.concatenate(disp).astype(np.float32), "m")

        # Events on line 0: the crossing of modes 0 and 1, the veering of modes 2 and 3.
        f0 = freq[0]
        d = f0[:, 1] - f0[:, 0]
        i = int(np.flatnonzero(np.diff(np.sign(d)) != 0)[0])
        t = d[i] / (d[i] - d[i + 1])
        x_cross = omega[i] + t * (omega[i + 1] - omega[i])
        f_cross = f0[i, 0] + t * (f0[i + 1, 0] - f0[i, 0])
        e = s.create_group("events")
        dataset(e, "kind", ["crossing", "veering"], "1", dtype=strings)
        dataset(e, "mode_a", np.array([0, 2], dtype=np.int32), "1")
        dataset(e, "mode_b", np.array([1, 3], dtype=np.int32), "1")
        dataset(e, "line", np.array([0, 0], dtype=np.int32), "1")
        dataset(e, "parameter", np.array([x_cross, 16.0]), "rad/s")
        dataset(e, "frequency_hz", np.array([f_cross, 2.28]), "Hz")
        dataset(e, "gap_hz", np.array([0.0, 0.1]), "Hz")

        c = s.create_group("critical")
        dataset(c, "kind", ["divergence"], "1", dtype=strings)
        dataset(c, "mode", np.array([0], dtype=np.int32), "1")
        dataset(c, "line", np.array([0], dtype=np.int32), "1")
        dataset(c, "label", ["in_plane_bending"], "1", dtype=strings)
        dataset(c, "parameter", np.array([20.2]), "rad/s")
        dataset(c, "spin_rad_s", np.array([20.2]), "rad/s")
        dataset(c, "pressure_pa", np.array([2000.0]), "Pa")
        c.attrs["critical_1"] = ("divergence: mode 1 (in_plane_bending) becomes statically "
                                 "unstable at Ω = 20.2 rad/s, P = 2000 Pa")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
