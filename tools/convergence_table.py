#!/usr/bin/python3
"""Mesh and quadrature convergence of a modal scenario: runs `spinflate run` over a grid of
meshes (axial x circumferential) and quadrature orders, and prints a Markdown table of the
first frequencies, their error against a reference run, and the wall time of each stage.

Sample runs (the tables in docs/performance.md and docs/validation.md):
  /usr/bin/python3 tools/convergence_table.py scenarios/free_tube.yaml \
      --meshes 20x4,60x4,10x8,60x8,20x6,60x6,120x6,60x12,60x16 --orders 3,4,5 --reference 120x32:4
  /usr/bin/python3 tools/convergence_table.py scenarios/spin_sweep.yaml --analysis "spin: 20.0, pressure: 2000.0" \
      --meshes 30x6,60x6,60x8,120x6 --orders 3,4 --reference 120x8:3
  /usr/bin/python3 tools/convergence_table.py scenarios/spin_sweep.yaml --analysis "spin: 10.0, pressure: 2000.0" \
      --meshes 20x6 --orders 3 --solvers krylov,dense,null_space --reference 20x6:3
(--analysis: extra keys of the modal analysis that replaces the scenario's analyses; --solvers: one
row per eigensolver.)
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

import h5py


def run(binary, scenario, mesh, order, modes, workdir, extra="", solver="krylov"):
    na, nc = mesh
    out = os.path.join(workdir, f"run_{na}x{nc}_q{order}_{solver}.h5")
    keys = f"type: modal, modes: {modes}, solver: {solver}" + (f", {extra}" if extra else "")
    cmd = [binary, "run", scenario, "-o", out,
           "--set", f"tube.mesh.axial={na}", "--set", f"tube.mesh.circumferential={nc}",
           "--set", f"element={{quadrature: {order}}}", "--set", f"analyses=[{{{keys}}}]",
           "--set", "output={xdmf: false, vis_subdivision: 1}"]
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"convergence_table: {' '.join(cmd)} failed:\n{p.stderr}")
    asm = re.search(r"assembled .* in ([0-9.]+) s", p.stderr)
    eig = re.search(r"eigensolve in ([0-9.]+) s", p.stderr)
    with h5py.File(out, "r") as f:
        freqs = f["/modal/frequency_hz"][...]
        labels = [s.decode() if isinstance(s, bytes) else str(s) for s in f["/modal/label"][...]]
        ncoords = f["/modal/shape"].shape[1]
    os.remove(out)
    return dict(freqs=freqs, labels=labels, wall=wall, ncoords=ncoords,
                assembly=float(asm.group(1)) if asm else float("nan"),
                eigen=float(eig.group(1)) if eig else float("nan"))


def parse_mesh(text):
    na, nc = text.lower().split("x")
    return int(na), int(nc)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--meshes", default="20x4,60x6,60x8,60x16")
    ap.add_argument("--orders", default="3,4")
    ap.add_argument("--modes", type=int, default=5, help="frequencies shown per run")
    ap.add_argument("--reference", default="120x32:4", help="AXIALxCIRC:ORDER of the reference run")
    ap.add_argument("--analysis", default="", help="extra modal-analysis keys, e.g. 'spin: 10.0, pressure: 2000.0'")
    ap.add_argument("--solvers", default="krylov", help="comma-separated: krylov, dense, null_space")
    ap.add_argument("--digits", type=int, default=4, help="decimals of the frequencies (the error gets digits - 2)")
    ap.add_argument("--binary", default=os.path.join(os.path.dirname(__file__), "..", "build", "release", "tools", "spinflate"))
    args = ap.parse_args()
    if not os.path.exists(args.binary):
        sys.exit(f"convergence_table: no spinflate binary at {args.binary} (build first, or pass --binary)")

    with tempfile.TemporaryDirectory() as work:
        ref_mesh, ref_order = args.reference.split(":")
        ref = run(args.binary, args.scenario, parse_mesh(ref_mesh), int(ref_order), args.modes, work, args.analysis)
        print(f"Reference: {ref_mesh}, {ref_order}x{ref_order} Gauss: "
              + ", ".join(f"{f:.4f} Hz ({l})" for f, l in zip(ref["freqs"], ref["labels"])) + "\n")
        head = "| mesh | elements | coords | Gauss | solver | " + " | ".join(f"f{i + 1} Hz (err %)" for i in range(args.modes))
        head += " | assembly s | eigen s | total s |"
        print(head)
        print("|" + "---|" * (head.count("|") - 1))
        for mesh_text in args.meshes.split(","):
            mesh = parse_mesh(mesh_text)
            for order in (int(o) for o in args.orders.split(",")):
                for solver in args.solvers.split(","):
                    r = run(args.binary, args.scenario, mesh, order, args.modes, work, args.analysis, solver)
                    d = args.digits
                    cells = [f"{f:.{d}f} ({100 * (f / fr - 1):+.{max(d - 2, 1)}f})" for f, fr in zip(r["freqs"], ref["freqs"])]
                    print(f"| {mesh[0]}x{mesh[1]} | {mesh[0] * mesh[1]} | {r['ncoords']} | {order}x{order} | {solver} | "
                          + " | ".join(cells) + f" | {r['assembly']:.3f} | {r['eigen']:.3f} | {r['wall']:.2f} |", flush=True)


if __name__ == "__main__":
    main()
