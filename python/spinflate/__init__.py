"""spinflate for Python: load a scenario, run it as `spinflate run` does, get numpy arrays.

    import spinflate
    s = spinflate.load_scenario("scenarios/free_tube.yaml", ["tube.mesh.axial=30"])
    r = spinflate.run(s, "free_tube.h5")
    r["modal"]["frequency_hz"]                       # numpy array, Hz
    frames = spinflate.read_transient("inflation.h5")  # a transient's frames (h5py)

Everything is in SI units (m, kg, s, Pa; rad, rad/s). docs/python.md has more.
"""
from ._core import (ScenarioError, Scenario, SolverStopped, __version__, load_scenario,  # noqa: F401
                    keep_freed_memory, load_scenario_string, run)


def read_transient(path):
    """The /transient group of a transient's file as a dict of numpy arrays, one per dataset
    (each frame a row; subgroups as "energy/strain", "modes/time"), plus the group's attributes
    under "attrs"; docs/output_format.md lists them."""
    import h5py
    out = {}
    with h5py.File(path, "r") as f:
        if "transient" not in f:
            raise ValueError(f"{path} has no /transient group (not a transient's file)")
        g = f["transient"]
        g.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
        out["attrs"] = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in g.attrs.items()}
    return out


def variants(path, overrides_list, output_pattern, **run_args):
    """Runs one scenario file once per list of overrides (a parameter study from Python);
    output_pattern is formatted with the index, e.g. "study_{}.h5". Returns the run results."""
    results = []
    for k, overrides in enumerate(overrides_list):
        results.append(run(load_scenario(path, list(overrides)), output_pattern.format(k), **run_args))
    return results
