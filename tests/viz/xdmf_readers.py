"""ParaView's two XDMF readers open what spinflate writes (issue: ParaView that works).

Run by ctest under ParaView's `pvbatch` (tests/viz/CMakeLists.txt), which carries VTK's XDMF
readers (Debian's python3-vtk9 is built without them):
  pvbatch tests/viz/xdmf_readers.py SPINFLATE_BINARY SOURCE_DIR WORK_DIR

It runs three scenarios, small: the coupled tube's modes (a viewing surface with the bodies),
a spin sweep that keeps its shapes, and a short spin-up transient. Each .xmf is opened with
vtkXdmf3Reader (ParaView's default for .xmf) and vtkXdmfReader (the legacy "XDMF Reader"), both
given the file by its absolute path (Xdmf3 resolves a bare relative name against the wrong folder).
For each, against the .h5 read with h5py:
  * time steps: one per mode / sweep point / transient frame, with the stored times;
  * points and cells of two steps, the arrays the docs name (mode_shape; mode_1 ...;
    displacement) equal to the datasets, and the field data (frequency, label, spin);
  * transient physics: the surface is in the inertial frame (a node of the tube is its
    co-rotating position turned by frame_angle_rad) and the displacement is relative to the hub
    (the hub's own faces do not move in it).
Prints one line per check; exits 1 on the first failure.
"""
import math
import os
import subprocess
import sys

import h5py
import numpy as np
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline as SDDP
from vtkmodules.vtkIOXdmf2 import vtkXdmfReader
from vtkmodules.vtkIOXdmf3 import vtkXdmf3Reader
from vtkmodules.util.numpy_support import vtk_to_numpy

BINARY, SOURCE, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
READERS = (vtkXdmf3Reader, vtkXdmfReader)


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)
    print("ok:", message)


def run(scenario, out, *overrides):
    command = [BINARY, "run", os.path.join(SOURCE, "scenarios", scenario), "-o", os.path.join(WORK, out)]
    for o in overrides:
        command += ["--set", o]
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        fail(f"{' '.join(command)} exited {r.returncode}: {r.stderr[-2000:]}")


class Opened:
    """One reader on one .xmf: its time steps and the data set at a time."""

    def __init__(self, cls, xmf):
        self.name = cls.__name__
        self.reader = cls()
        self.reader.SetFileName(xmf)
        self.reader.UpdateInformation()
        info = self.reader.GetOutputInformation(0)
        self.steps = list(info.Get(SDDP.TIME_STEPS())) if info.Has(SDDP.TIME_STEPS()) else []

    def at(self, time):
        self.reader.UpdateTimeStep(time)
        data = self.reader.GetOutputDataObject(0)
        if data is None or data.GetNumberOfPoints() == 0:
            fail(f"{self.name}: no points at t = {time}")
        return data


def point_array(data, name, reader):
    a = data.GetPointData().GetArray(name)
    if a is None:
        names = [data.GetPointData().GetArrayName(i) for i in range(data.GetPointData().GetNumberOfArrays())]
        fail(f"{reader}: no point array '{name}' (has {names})")
    return vtk_to_numpy(a)


def field(data, name, reader):
    a = data.GetFieldData().GetAbstractArray(name)
    if a is None:
        fail(f"{reader}: no field data '{name}'")
    return vtk_to_numpy(a).ravel()


def cells_match(data, quads, reader, what):
    # Every cell is a quad with the stored corner indices.
    got = vtk_to_numpy(data.GetCells().GetConnectivityArray()).reshape(-1, 4)
    check(data.GetNumberOfCells() == len(quads) and np.array_equal(got, quads), f"{reader}: {what}: {len(quads)} quads as stored")


def modal(xmf, h5):
    with h5py.File(h5) as f:
        freq = f["modal/frequency_hz"][()]
        labels = [s.decode() if isinstance(s, bytes) else s for s in f["modal/label"][()]]
        points = f["mesh/vis_points"][()]
        quads = f["mesh/vis_quads"][()]
        shapes = f["modal/vis_displacement"][()]
    for cls in READERS:
        r = Opened(cls, xmf)
        check(r.steps == [float(k + 1) for k in range(len(freq))], f"{r.name}: modes: {len(freq)} steps, time = mode number")
        for k in (0, len(freq) - 1):
            d = r.at(float(k + 1))
            check(np.allclose(vtk_to_numpy(d.GetPoints().GetData()), points, rtol=0, atol=1e-12),
                  f"{r.name}: mode {k + 1}: {len(points)} viewing points (tube and bodies)")
            cells_match(d, quads, r.name, f"mode {k + 1}")
            check(np.array_equal(point_array(d, "mode_shape", r.name), shapes[k]), f"{r.name}: mode {k + 1}: mode_shape = /modal/vis_displacement[{k}]")
            check(field(d, "frequency_hz", r.name)[0] == freq[k], f"{r.name}: mode {k + 1}: frequency_hz = {freq[k]:.6g}")
            text = bytes(field(d, "label", r.name).astype(np.uint8)).decode()
            check(text == labels[k], f"{r.name}: mode {k + 1}: label '{text}'")


def sweep(xmf, h5):
    with h5py.File(h5) as f:
        spin = f["sweep/spin_rad_s"][()]
        freq = f["sweep/frequency_hz"][()]
        nodes = f["mesh/nodes"][()]
        quads = f["mesh/quads"][()]
        shapes = f["sweep/node_displacement"][()]  # [P, M, nodes, 3] f32
    for cls in READERS:
        r = Opened(cls, xmf)
        check(r.steps == [float(p) for p in range(len(spin))], f"{r.name}: sweep: {len(spin)} steps, time = point index")
        for p in (0, len(spin) - 1):
            d = r.at(float(p))
            check(d.GetNumberOfPoints() == len(nodes), f"{r.name}: point {p}: {len(nodes)} tube nodes")
            cells_match(d, quads, r.name, f"point {p}")
            for j in range(shapes.shape[1]):
                if not np.array_equal(point_array(d, f"mode_{j + 1}", r.name), shapes[p, j]):
                    fail(f"{r.name}: point {p}: mode_{j + 1} differs from /sweep/node_displacement[{p}, {j}]")
            print(f"ok: {r.name}: point {p}: mode_1 ... mode_{shapes.shape[1]} = /sweep/node_displacement[{p}]")
            check(field(d, "spin_rad_s", r.name)[0] == spin[p], f"{r.name}: point {p}: spin_rad_s = {spin[p]:.6g}")
            check(field(d, "frequency_hz_1", r.name)[0] == freq[p, 0], f"{r.name}: point {p}: frequency_hz_1")


def transient(xmf, h5):
    with h5py.File(h5) as f:
        t = f["transient/time"][()]
        angle = f["transient/frame_angle_rad"][()]
        spin = f["transient/spin_rate_rad_s"][()]
        node_position = f["transient/node_position"][()]
        points = f["mesh/vis_points"][()]
        quads = f["mesh/vis_quads"][()]
        tube_points = int(f["mesh"].attrs["tube_vis_points"])
        bodies = [b.split(":") for b in f["mesh"].attrs["bodies"].split(",")]
        tube_quads = f["mesh/quads"][()]
    hub_first = int(bodies[0][1])
    hub_last = int(bodies[1][1]) if len(bodies) > 1 else len(points)
    per = None  # viewing points per element
    for cls in READERS:
        r = Opened(cls, xmf)
        check(len(r.steps) == len(t) and np.allclose(r.steps, t, rtol=0, atol=0), f"{r.name}: transient: {len(t)} steps at the stored times")
        for k in (1, len(t) - 1):
            d = r.at(float(t[k]))
            x = vtk_to_numpy(d.GetPoints().GetData()).astype(float)
            check(len(x) == len(points), f"{r.name}: frame {k}: {len(points)} viewing points with the bodies")
            cells_match(d, quads, r.name, f"frame {k}")
            # Element 0's first viewing point is its first node: inertial = Rz(angle) · co-rotating.
            c, s = math.cos(angle[k]), math.sin(angle[k])
            n = node_position[k][tube_quads[0][0]]
            inertial = np.array([c * n[0] - s * n[1], s * n[0] + c * n[1], n[2]])
            scale = np.abs(node_position[k]).max()
            check(np.abs(x[0] - inertial).max() <= 1e-6 * scale + 1e-12,
                  f"{r.name}: frame {k}: surface in the inertial frame (turned by {angle[k]:.4f} rad)")
            u = point_array(d, "displacement", r.name).astype(float)
            hub = np.abs(u[hub_first:hub_last]).max()
            check(hub <= 1e-6 * np.abs(points).max(), f"{r.name}: frame {k}: the hub does not move relative to itself ({hub:.1e} m)")
            check(np.abs(u[:tube_points]).max() > 0.0, f"{r.name}: frame {k}: the tube does ({np.abs(u[:tube_points]).max():.2e} m)")
            check(field(d, "spin_rate_rad_s", r.name)[0] == spin[k], f"{r.name}: frame {k}: spin_rate_rad_s = {spin[k]:.6g}")


os.makedirs(WORK, exist_ok=True)
run("coupled_tube.yaml", "modes.h5")
modal(os.path.join(WORK, "modes.xmf"), os.path.join(WORK, "modes.h5"))
run("spin_sweep.yaml", "sweep.h5", "analyses.0.to=4.0", "analyses.0.points=3", "analyses.0.modes=4")
sweep(os.path.join(WORK, "sweep_sweep.xmf"), os.path.join(WORK, "sweep.h5"))
run("spinup.yaml", "spinup.h5", "tube.mesh={axial: 10, circumferential: 6}", "analyses.0.duration=12.0", "analyses.0.output_interval=4.0", "analyses.0.cross_check={points: 2, to: 1.0}",
    "analyses.0.modal_snapshots={every: 0, modes: 6}", "output.vis_subdivision=2")
transient(os.path.join(WORK, "spinup.xmf"), os.path.join(WORK, "spinup.h5"))
print("all XDMF reader checks passed")
