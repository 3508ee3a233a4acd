"""Pictures of spinflate's results made by ParaView itself, as docs/visualization.md describes.

Run it with ParaView's batch interpreter under a virtual display (Debian's ParaView is built for
GLX; `--force-offscreen-rendering` aborts there):

  xvfb-run -a pvbatch tools/paraview_pictures.py --modes coupled_tube.xmf \
      --sweep spin_sweep_sweep.xmf --transient spinup.xmf --out docs/images

Each input is optional; each gives one PNG in --out:
  --modes      paraview_modes.png      four mode shapes (Warp By Vector on `mode_shape`, the
                                        scale from the rule in docs/visualization.md), coloured
                                        by |mode_shape|, with mode number, frequency and label
  --sweep      paraview_sweep.png      one tracked shape at the first and last sweep points
  --transient  paraview_transient.png  four frames of the run seen along the spin axis, in the
                                        inertial frame, coloured by the displacement relative
                                        to the hub

Options: --mode-list 1,3,5,7 (which modes), --track 1 (which sweep track), --size 640x420 (pixels
per panel). Needs ParaView (paraview, python3-paraview), xvfb, numpy and matplotlib (to set the
panels side by side). Exit code 2 for a missing file or a file without what it needs.
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np


def fail(message):
    print(f"paraview_pictures.py: {message}", file=sys.stderr)
    sys.exit(2)


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("--modes", help="the .xmf of a modal analysis (Time = mode number)")
    p.add_argument("--sweep", help="the _sweep.xmf of a sweep that kept its shapes")
    p.add_argument("--transient", help="the .xmf of a transient run")
    p.add_argument("--out", default=".", help="folder for the PNG files (default: .)")
    p.add_argument("--mode-list", default="1,3,5,7", help="modes to draw, comma-separated (default 1,3,5,7)")
    p.add_argument("--track", type=int, default=1, help="the sweep track to draw, from 1 (default 1)")
    p.add_argument("--size", default="640x420", help="pixels per panel, WxH (default 640x420)")
    a = p.parse_args()
    for name in ("modes", "sweep", "transient"):
        path = getattr(a, name)
        if path is not None and not os.path.isfile(path):
            fail(f"--{name} {path}: no such file")
    if not (a.modes or a.sweep or a.transient):
        fail("nothing to draw: give --modes, --sweep and/or --transient")
    try:
        a.size = [int(v) for v in a.size.lower().split("x")]
        a.mode_list = [int(v) for v in a.mode_list.split(",")]
    except ValueError:
        fail("--size is WxH in pixels and --mode-list integers separated by commas")
    return a


def main():
    a = parse()
    # Imported here so that --help works without ParaView.
    from paraview import simple as pv
    from paraview import servermanager as sm
    from vtkmodules.util.numpy_support import vtk_to_numpy
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(a.out, exist_ok=True)
    scratch = tempfile.mkdtemp(prefix="spinflate_pv_")

    def reader(path):
        # The legacy reader and Xdmf3ReaderS read the same; Xdmf3 needs the absolute path.
        r = pv.Xdmf3ReaderS(FileName=[os.path.abspath(path)])
        r.UpdatePipelineInformation()
        return r

    def fetch(source, time):
        source.UpdatePipeline(time)
        return sm.Fetch(source)

    def field(data, name):
        arr = data.GetFieldData().GetAbstractArray(name)
        return None if arr is None else vtk_to_numpy(arr).ravel()

    def view():
        v = pv.CreateRenderView()
        v.ViewSize = a.size
        v.OrientationAxesVisibility = 1
        v.Background = [1.0, 1.0, 1.0]
        try:
            v.UseColorPaletteForBackground = 0
        except AttributeError:
            pass
        return v

    def place(v, camera):
        # After Show: the first Show into a view resets its camera to the data.
        v.CameraPosition, v.CameraFocalPoint, v.CameraViewUp = camera
        v.CameraViewAngle = 30.0

    def snapshot(v, name):
        path = os.path.join(scratch, name)
        pv.SaveScreenshot(path, v, ImageResolution=a.size)
        pv.Delete(v)
        return path

    def colour(display, v, array, title):
        pv.ColorBy(display, ("POINTS", array, "Magnitude"))
        display.RescaleTransferFunctionToDataRange(True, False)
        lut = pv.GetColorTransferFunction(array)
        lut.ApplyPreset("Cool to Warm", True)
        display.SetScalarBarVisibility(v, True)
        bar = pv.GetScalarBar(lut, v)
        bar.Title = title
        bar.ComponentTitle = ""
        bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]

    def label(v, text):
        t = pv.Text(Text=text)
        d = pv.Show(t, v)
        d.FontSize = 14
        d.Color = [0.1, 0.1, 0.1]
        d.WindowLocation = "Upper Center"

    def montage(panels, columns, out_name, title):
        rows = math.ceil(len(panels) / columns)
        fig, axes = plt.subplots(rows, columns, figsize=(columns * a.size[0] / 100, rows * a.size[1] / 100 + 0.4), dpi=100)
        for ax in np.atleast_1d(axes).ravel():
            ax.axis("off")
        for ax, path in zip(np.atleast_1d(axes).ravel(), panels):
            ax.imshow(plt.imread(path))
        fig.suptitle(title)
        fig.tight_layout()
        out = os.path.join(a.out, out_name)
        fig.savefig(out)
        plt.close(fig)
        print(f"wrote {out}")

    def bounds_camera(data, along):
        b = data.GetBounds()
        c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        size = max(b[1] - b[0], b[3] - b[2], b[5] - b[4])
        eye = [c[i] + 2.2 * size * along[i] for i in range(3)]
        up = [0, 0, 1] if abs(along[2]) < 0.9 else [0, 1, 0]
        return eye, c, up, size

    def warped(r, data, time, array, caption):
        """A view of `array` warped by the scale rule of docs/visualization.md (0.15 x size /
        largest displacement), coloured by its magnitude, captioned with caption(scale)."""
        shape = vtk_to_numpy(data.GetPointData().GetArray(array))
        eye, focus, up, size = bounds_camera(data, [0.35, -0.75, 0.55])
        scale = 0.15 * size / max(np.abs(shape).max(), 1e-30)
        v = view()
        v.ViewTime = time
        d = pv.Show(pv.WarpByVector(Input=r, Vectors=["POINTS", array], ScaleFactor=scale), v)
        place(v, (eye, focus, up))
        colour(d, v, array, f"|{array}|")
        label(v, caption(scale))
        pv.Render(v)
        return v

    if a.modes:
        r = reader(a.modes)
        times = list(r.TimestepValues)
        panels = []
        for k in a.mode_list:
            if float(k) not in times:
                fail(f"{a.modes} has modes 1 ... {len(times)}, not {k}")
            data = fetch(r, float(k))
            if data.GetPointData().GetArray("mode_shape") is None:
                fail(f"{a.modes}: no mode_shape array (an .xmf of an older spinflate? run it again)")
            text = bytes(field(data, "label").astype(np.uint8)).decode() if field(data, "label") is not None else ""
            caption = lambda scale: f"mode {k}: {field(data, 'frequency_hz')[0]:.4g} Hz  {text}  (scale {scale:.3g})"
            v = warped(r, data, float(k), "mode_shape", caption)
            panels.append(snapshot(v, f"mode_{k}.png"))
        montage(panels, 2, "paraview_modes.png", f"{os.path.basename(a.modes)}: Xdmf3ReaderS, Warp By Vector on mode_shape")

    if a.sweep:
        r = reader(a.sweep)
        times = list(r.TimestepValues)
        name = f"mode_{a.track}"
        panels = []
        for t in (times[0], times[-1]):
            data = fetch(r, t)
            if data.GetPointData().GetArray(name) is None:
                fail(f"{a.sweep}: no array {name} (tracks 1 ... {data.GetPointData().GetNumberOfArrays()})")
            f = field(data, f"frequency_hz_{a.track}")[0]
            caption = lambda scale: (f"point {int(t)}: spin {field(data, 'spin_rad_s')[0]:.3g} rad/s, "
                                     f"P {field(data, 'pressure_pa')[0]:.4g} Pa, track {a.track}: {f:.4g} Hz")
            v = warped(r, data, t, name, caption)
            panels.append(snapshot(v, f"sweep_{int(t)}.png"))
        montage(panels, 2, "paraview_sweep.png", f"{os.path.basename(a.sweep)}: tracked shape {a.track}, first and last point")

    if a.transient:
        r = reader(a.transient)
        times = list(r.TimestepValues)
        if not times:
            fail(f"{a.transient} lists no frames yet")
        picks = sorted(set(times[int(round(i * (len(times) - 1) / 3))] for i in range(4)))
        last = fetch(r, times[-1])
        if last.GetPointData().GetArray("displacement") is None:
            fail(f"{a.transient}: no displacement array (a run without a viewing surface)")
        # One camera for every frame, along the spin axis, framing the whole sweep of the arm.
        reach = max(np.abs(vtk_to_numpy(last.GetPoints().GetData())).max(), 1e-3)
        camera = ([0, 0, 4.2 * reach], [0, 0, 0], [0, 1, 0])
        top = max(np.abs(vtk_to_numpy(last.GetPointData().GetArray("displacement"))).max(), 1e-12)
        panels = []
        for t in picks:
            data = fetch(r, t)
            v = view()
            v.ViewTime = t
            d = pv.Show(r, v)
            place(v, camera)
            colour(d, v, "displacement", "|displacement| (m)")
            pv.GetColorTransferFunction("displacement").RescaleTransferFunction(0.0, top)
            label(v, f"t = {t:.4g} s, spin {field(data, 'spin_rate_rad_s')[0]:.3g} rad/s, "
                     f"wrinkle {field(data, 'wrinkle_indicator')[0]:.2g}")
            pv.Render(v)
            panels.append(snapshot(v, f"frame_{len(panels)}.png"))
        montage(panels, 2, "paraview_transient.png", f"{os.path.basename(a.transient)}: inertial frame, seen along the spin axis")


if __name__ == "__main__":
    main()
