#!/usr/bin/python3
"""Write a small synthetic transient result file (the /transient layout of
core/output/transient_writer.hpp that tools/plot_transient.py reads).

    /usr/bin/python3 tests/tools/make_transient_fixture.py OUT.h5

A spin-up: a tube of 6 rings × 8 nodes along X (x = 0.5 .. 5.5 m, radius 0.1 m, node index
i·8 + j) on a hub; Ω ramps from 0 to 2 rad/s over 0 .. 5 s and then holds, to 8 s (81 frames).
The tube turns with the hub (angle ∫Ω dt) and lags behind it by a tip deflection of 0.2 m
during the ramp (cubic along the tube). Pressure 5 kPa; energies, constraint norms with a few
exact zeros (left out on the log scale), a wrinkle indicator crossing 1 at t = 3 s (an event
"wrinkle_onset") and an event "ramp_end" at 5 s; status "complete", one restart.
"""

import sys

import h5py
import numpy as np

RINGS, AROUND = 6, 8
X0, LENGTH, RADIUS = 0.5, 5.0, 0.1


def main(path):
    theta = np.linspace(0, 2 * np.pi, AROUND, endpoint=False)
    x = X0 + np.linspace(0, LENGTH, RINGS)
    nodes = np.array([[xi, RADIUS * np.cos(a), RADIUS * np.sin(a)] for xi in x for a in theta])
    quads = np.array([[i * AROUND + j, (i + 1) * AROUND + j, (i + 1) * AROUND + (j + 1) % AROUND,
                       i * AROUND + (j + 1) % AROUND] for i in range(RINGS - 1) for j in range(AROUND)],
                     dtype=np.int32)
    t = np.linspace(0.0, 8.0, 81)
    omega = np.where(t < 5.0, 2.0 * t / 5.0, 2.0)
    angle = np.where(t < 5.0, t ** 2 / 5.0, 5.0 + 2.0 * (t - 5.0))
    lag = np.where(t < 5.0, 0.2 * np.sin(np.pi * t / 5.0), 0.0)
    n, c = len(nodes), 9 * len(nodes) + 12
    s = (nodes[:, 0] - X0) / LENGTH
    positions = np.zeros((len(t), n, 3))
    for k in range(len(t)):
        p = nodes.copy()
        p[:, 1] -= lag[k] * s ** 2 * (3 - s) / 2        # lags behind the turn (−Y in the body frame)
        ca, sa = np.cos(angle[k]), np.sin(angle[k])
        positions[k] = np.stack([ca * p[:, 0] - sa * p[:, 1], sa * p[:, 0] + ca * p[:, 1], p[:, 2]], 1)
    q = np.zeros((len(t), c))
    q[:, :9 * n] = np.tile(np.tile([0, 0, 0, 1, 0, 0, 0, 1, 0], n), (len(t), 1))
    q[:, :9 * n].reshape(len(t), n, 9)[:, :, :3] = positions
    v = np.gradient(q, t, axis=0)
    with h5py.File(path, "w") as f:
        f.attrs["scenario_yaml"] = "analysis: {type: transient}\n"
        f.attrs["version"] = "0.1.0-fixture"
        f.attrs["command"] = "make_transient_fixture.py"
        m = f.create_group("mesh")
        m.attrs["coords_per_node"] = np.int32(9)
        m.attrs["circumferential"] = np.int32(AROUND)
        m.create_dataset("nodes", data=nodes).attrs["units"] = "m"
        m.create_dataset("quads", data=quads).attrs["units"] = "1"
        g = f.create_group("transient")
        g.attrs["status"] = "complete"
        g.attrs["restarts"] = np.int32(1)
        g.attrs["n_coordinates"] = np.int32(c)
        g.attrs["nodes"] = np.int32(n)
        g.attrs["coords_per_node"] = np.int32(9)

        def put(name, data, units):
            d = g.create_dataset(name, data=data, maxshape=(None,) + np.shape(data)[1:],
                                 chunks=(16,) + np.shape(data)[1:])
            d.attrs["units"] = units

        put("time", t, "s")
        put("q", q, "m, 1")
        put("v", v, "m/s, 1/s")
        put("node_position", positions, "m")
        put("spin_rate_rad_s", omega, "rad/s")
        put("pressure_pa", np.full_like(t, 5e3), "Pa")
        kinetic = 0.5 * 40.0 * omega ** 2
        strain = 50.0 * lag ** 2 + 1.0
        put("energy/kinetic", kinetic, "J")
        put("energy/strain", strain, "J")
        put("energy/pressure_work", np.full_like(t, 1.0), "J")
        put("energy/external_work", kinetic + strain - 1.0, "J")
        put("energy/dissipated", np.zeros_like(t), "J")
        put("energy/balance_error", 1e-6 * np.sin(t), "J")
        cn = 1e-10 * (1 + t)
        cn[::10] = 0.0
        put("constraint_norm", cn, "m")
        put("velocity_constraint_norm", 1e-8 * (1 + omega), "m/s")
        put("wrinkle_indicator", 0.4 + 0.2 * t, "1")
        put("step_size", np.full_like(t, 0.01), "s")
        put("order", np.full(len(t), 2, dtype=np.int32), "1")
        e = g.create_group("events")
        names = ["wrinkle_onset", "ramp_end"]
        e.create_dataset("name", data=names, dtype=h5py.string_dtype(), maxshape=(None,)).attrs["units"] = "1"
        e.create_dataset("time", data=[3.0, 5.0], maxshape=(None,)).attrs["units"] = "s"
        e.create_dataset("value", data=[1.0, 2.0], maxshape=(None,)).attrs["units"] = "1"


if __name__ == "__main__":
    main(sys.argv[1])
