#!/usr/bin/python3
"""Write a small synthetic stability map (the /stability_map layout of
core/output/stability_map_writer.hpp) for tools/plot_stability_map.py.

    /usr/bin/python3 tests/tools/make_map_fixture.py OUT.h5

Critical speed Ω_cr = 10 √(1 − P/40 kPa) rad/s at five pressures; the dynamic onsets 1 % above,
the last point failed (NaN onset, its status shown on the plot).
"""
import sys

import h5py
import numpy as np


def main(path):
    p = np.array([0.0, 8e3, 16e3, 24e3, 32e3])
    w = 10.0 * np.sqrt(1.0 - p / 40e3)
    dyn = 1.01 * w
    dyn[-1] = np.nan
    with h5py.File(path, "w") as f:
        g = f.create_group("stability_map")
        for k, v in (("parameter", "spin"), ("unit", "rad/s"), ("held", "pressure"), ("held_unit", "Pa"),
                     ("criterion", "southwell")):
            g.attrs[k] = v
        g["held_value"] = p
        g["dynamic_onset"] = dyn
        g["modal_critical"] = w
        g["modal_critical_seed"] = w
        g["peak_quasi_static"] = np.full(p.size, np.nan)
        g["reference"] = 1.02 * w
        g["seconds"] = np.full(p.size, 30.0)
        g["point_file"] = np.array([f"map.point{k + 1}.h5" for k in range(p.size)], dtype=h5py.string_dtype())
        status = ["complete"] * (p.size - 1) + ["failed: the statics did not converge"]
        g["point_status"] = np.array(status, dtype=h5py.string_dtype())


if __name__ == "__main__":
    main(sys.argv[1])
