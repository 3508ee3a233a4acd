#!/usr/bin/python3
"""Write a small synthetic onset study (the /onset layout of core/output/onset_writer.hpp) and its
two run files (only the /transient series tools/plot_onset.py reads).

    /usr/bin/python3 tests/tools/make_onset_fixture.py OUT_DIR

Southwell's hyperbola w = d0 (p/pc)/(1 - p/pc) with pc = 1000 Pa, d0 = 1 mm, p ramped to 1200 Pa
(past pc the deflection saturates at 50 mm); the runs' file names are stored without a folder, so
the tool must find them beside the study's file.
"""
import os
import sys

import h5py
import numpy as np


def main(out_dir):
    pc, d0 = 1000.0, 1e-3
    names = []
    for k, duration in enumerate((30.0, 60.0)):
        name = f"study.ramp{k + 1}.h5"
        names.append(name)
        p = np.linspace(0.0, 1200.0, int(duration * 2) + 1)
        r = np.minimum(p / pc, 0.98)
        w = d0 + d0 * r / (1.0 - r)
        with h5py.File(os.path.join(out_dir, name), "w") as f:
            f["transient/time"] = np.linspace(0.0, duration, p.size)
            f["transient/pressure_pa"] = p
            f["transient/axis_deflection"] = w
    with h5py.File(os.path.join(out_dir, "study.h5"), "w") as f:
        o = f.create_group("onset")
        o.attrs["parameter"] = "pressure"
        o.attrs["unit"] = "Pa"
        o.attrs["criterion"] = "southwell"
        o["dynamic_onset"] = 1000.0
        o["modal_critical"] = 1000.0
        o["modal_critical_seed"] = float("nan")
        o["reference"] = 1010.0
        o["ramp_duration"] = np.array([30.0, 60.0])
        o["ramp_rate"] = np.array([40.0, 20.0])
        o["run_onset"] = np.array([1000.0, 1000.0])
        o["southwell_imperfection"] = np.array([d0, d0])
        o["run_file"] = np.array(names, dtype=h5py.string_dtype())
        o["run_status"] = np.array(["complete", "complete"], dtype=h5py.string_dtype())


if __name__ == "__main__":
    main(sys.argv[1])
