#!/usr/bin/python3
"""Work–precision study of the transient spin-up: CPU time against accuracy for the IDAS
tolerance, the DAE formulation (index 3 / stabilized index 2), the frame (co-rotating /
inertial) and the mesh, on a short segment of scenarios/spinup.yaml.

Sample runs:
    /usr/bin/python3 tools/work_precision.py --spinflate build/release/tools/spinflate \\
        --markdown build/wp.md                        # the study in docs/performance.md
    /usr/bin/python3 tools/work_precision.py --quick  # smoke run: 2 s, two tolerances

What it runs (`spinflate run`, one process at a time, OMP_NUM_THREADS=1 unless --threads):
  * the scenario with `cross_check` and `modal_snapshots` removed (a temporary copy; they are
    modal post-processing, not time integration), duration --duration (20 s), output every 1 s;
  * the scenario's mesh (60x6), frame co_rotating: rtol in --rtols (1e-3 ... 1e-8) for both
    formulations, index3 and index2; atol_position = rtol x 0.1 m (velocity and multiplier
    tolerances follow from it, MultibodyDae::absolute_tolerances);
  * one inertial-frame run, index3 at rtol 1e-5;
  * the meshes --meshes (30x6, 60x6, 120x8), index3 at rtol 1e-5;
  * per mesh a reference, --ref-formulation (index3) at --ref-rtol (1e-10), and a setup-only run
    (duration 1 ms) that measures the fixed cost (initial statics, consistent initial values,
    file set-up). A reference that stops (index 3 at 1e-10 meets its Newton round-off floor at
    the load kink, ida_integrator.hpp) is replaced by one at 10 x its rtol, twice at most; the
    stopped one stays in the table as a check of its replacement up to where it got. index2
    cannot serve: from rtol 1e-7 it runs at order 1 with steps of ~1e-4 s (docs/performance.md);
  * with --ref-check FORM:RTOL,..., more runs of the main mesh compared with its reference, to
    bound the reference's own error (e.g. index3:1e-9).
IDAS's own first step after a fresh start (t = 0, a resumed file, and every restart at a load
kink) can be ~1e-11 s at tight tolerances, where the Newton iteration drowns in round-off
(IDA_CONV_FAIL with "last step h = 0"; ida_integrator.hpp). Such a run is continued from its last
saved frame with `--resume`, which starts IDAS with h0 = 1e-4 s (at most 8 times); the table's
note says where, the CPU time is that of all attempts. Any other stop is reported as
"stopped: reason" (a run past --timeout, 300 s: "timeout"; once a tolerance times out, the
tighter ones of that formulation are not run).

Error measures, against the reference of the same mesh (so the mesh rows hold the time
integration error only, not the discretization error):
  * spin: |Ω − Ω_ref| / |Ω_ref| at the final time (/transient/spin_rate_rad_s);
  * pos: max over the output times and the nodes of |r − r_ref| (m), both rotated into the
    inertial frame by their /transient/frame_angle_rad about Z;
  * energy: |balance_error| / kinetic energy at the final time (/transient/energy);
  * L_z: |angular_momentum_error| / |angular_momentum_z| at the final time.
Energy and L_z are the run's own balance errors (no reference needed).

CPU time: user + system time of the spinflate process (getrusage of the children); "total" is
spinflate's own wall-clock time of the transient (the `time:` line, which also gives the wall
time in the residual, the Jacobian, the KLU factorization and the KLU solves).

Options
  --spinflate PATH     the binary (default build/release/tools/spinflate).
  --scenario YAML      default scenarios/spinup.yaml.
  --workdir DIR        where the runs go (default build/work_precision); with --reuse, runs whose
                       result (DIR/NAME.json) is there are not run again.
  --duration S         simulated time (default 20; --quick: 2).
  --rtols LIST         comma-separated (default 1e-3,1e-4,1e-5,1e-6,1e-7,1e-8; --quick: 1e-4,1e-6).
  --meshes LIST        AxC,... (default 30x6,60x6,120x8; --quick: 30x6,60x6).
  --ref-formulation F  index3 (default) or index2.
  --ref-rtol X         default 1e-10 (--quick: 1e-8).
  --ref-check LIST     FORM:RTOL,... runs of the main mesh to check the reference against.
  --timeout S          per run, all attempts (default 300): a run past it is "stopped: timeout".
  --threads N          OMP_NUM_THREADS for spinflate (default 1, so that CPU time = work).
  --markdown FILE      also write the tables there.
  --plot PNG           default docs/images/work_precision.png ("" for none).
"""
import argparse
import json
import math
import os
import re
import resource
import shlex
import subprocess
import sys
import time

import h5py
import numpy as np

TRANSIENT_RE = re.compile(r"^transient: (\d+) frames to t = (\S+) s, (\d+) steps, (\d+) Jacobians, (\d+) frame re-bases")
TIME_RE = re.compile(r"time: total (\S+) s, residual (\S+) s, jacobian (\S+) s, factorization (\S+) s, solve (\S+) s")
PROGRESS_RE = re.compile(r"t = ([0-9.eE+-]+) s, h = (\S+) s, order \d+, (\d+) steps")
STOPPED_RE = re.compile(r"^spinflate: stopped: (.*)$", re.M)
MAX_RESUMES = 8
ERROR_RE = re.compile(r"^spinflate: error: (.*)$", re.M)


def strip_keys(text, keys):
    """The scenario text without the given keys of the analyses (a key's line and the more
    indented lines that continue it). PyYAML would lose the comments; the file is only read."""
    out, skip_indent = [], None
    for line in text.splitlines(keepends=True):
        stripped = line.lstrip(" ")
        indent = len(line) - len(stripped)
        if skip_indent is not None:
            if stripped.strip() == "" or indent > skip_indent:
                continue
            skip_indent = None
        m = re.match(r"([A-Za-z_]+)\s*:", stripped)
        if m and m.group(1) in keys and indent > 0:
            skip_indent = indent
            continue
        out.append(line)
    return "".join(out)


def scenario_mesh(text):
    m = re.search(r"mesh:\s*\{\s*axial:\s*(\d+)\s*,\s*circumferential:\s*(\d+)\s*\}", text)
    return (int(m.group(1)), int(m.group(2))) if m else (60, 6)


class Run:
    def __init__(self, name, group, mesh, formulation, frame, rtol, duration, setup=False):
        self.name, self.group, self.mesh = name, group, mesh
        self.formulation, self.frame, self.rtol, self.duration = formulation, frame, rtol, duration
        self.setup = setup
        self.result = {}

    @property
    def atol(self):
        return self.rtol * 0.1  # m

    def sets(self):
        interval = self.duration if self.setup else 1.0
        kv = {
            "analyses.0.duration": repr(self.duration),
            "analyses.0.output_interval": repr(interval),
            "analyses.0.rtol": f"{self.rtol:g}",
            "analyses.0.atol_position": f"{self.atol:g}",
            "analyses.0.formulation": self.formulation,
            "analyses.0.frame": self.frame,
            "tube.mesh.axial": str(self.mesh[0]),
            "tube.mesh.circumferential": str(self.mesh[1]),
        }
        args = []
        for k, v in kv.items():
            args += ["--set", f"{k}={v}"]
        return args


def run_once(binary, scenario, run, h5, extra, timeout, env, log_path):
    cmd = [binary, "run", scenario, "-o", h5] + extra + run.sets()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    with open(log_path, "a") as log:
        log.write("$ " + " ".join(shlex.quote(c) for c in cmd) + "\n")
        log.flush()
        try:
            p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=log, text=True, timeout=timeout, env=env)
            rc, stdout = p.returncode, p.stdout
        except subprocess.TimeoutExpired as e:
            rc = "timeout"
            stdout = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(log_path) as f:
        stderr_tail = f.read()[-4000:]
    return {"cmd": cmd, "rc": rc, "stdout": stdout, "stderr_tail": stderr_tail, "cpu": cpu, "wall": wall}


def parse_stdout(out):
    r = {}
    for line in out.splitlines():
        m = TRANSIENT_RE.match(line.strip())
        if m:
            r.update(frames=int(m.group(1)), end_time=float(m.group(2)), steps=int(m.group(3)),
                     jacobians=int(m.group(4)), rebases=int(m.group(5)))
        m = TIME_RE.search(line)
        if m:
            r.update(zip(["total", "residual", "jacobian", "factorization", "solve"], map(float, m.groups())))
    return r


def h5_status(h5):
    try:
        with h5py.File(h5, "r") as f:
            g = f["/transient"]
            status = g.attrs.get("status", "")
            status = status.decode() if isinstance(status, bytes) else str(status)
            return status, g["time"][:]
    except (OSError, KeyError) as e:
        return f"unreadable: {e}", np.zeros(0)


def short_reason(text):
    """IDAS's flag and the time from a stop message, not the whole text."""
    m = re.search(r"(IDA_[A-Z_]+|step size underflow|timeout)", text)
    t = re.search(r"At t = (\S+)", text) or re.search(r"t_n = (\S+)", text) or re.search(r"stopped at t = (\S+)", text)
    s = m.group(1) if m else text.strip()[:80]
    if t:
        s += f" at t = {t.group(1).rstrip(',')} s"
    return s


def execute(args, run, scenario, env):
    base = os.path.join(args.workdir, run.name)
    h5, js, log = base + ".h5", base + ".json", base + ".log"
    if args.reuse and os.path.exists(js) and os.path.exists(h5):
        with open(js) as f:
            run.result = json.load(f)
        run.result["h5"] = h5
        print(f"[reuse] {run.name}", file=sys.stderr)
        return
    for p in (h5, log, base + ".xmf"):
        if os.path.exists(p):
            os.remove(p)
    print(f"[run] {run.name} ...", file=sys.stderr, flush=True)
    attempts, resumed_at = [], []
    while True:
        left = args.timeout - sum(a["wall"] for a in attempts)
        a = run_once(args.spinflate, scenario, run, h5, ["--resume"] if attempts else [], max(left, 1.0), env, log)
        attempts.append(a)
        status, times = h5_status(h5)
        # IDAS's own first step after a fresh start (t = 0, or a restart at a load kink) can be ~1e-11 s at tight tolerances and fail in round-off (IDA_CONV_FAIL,
        # "last step h = 0"). Go on from the last saved frame with --resume, which starts IDAS
        # with h0 = 1e-4 s; the note says where.
        t_fail = re.search(r"At t = (\S+) and h", status)
        if (a["rc"] not in (0, "timeout") and "IDA_CONV_FAIL" in status and "last step h = 0," in status
                and t_fail and times.size and abs(float(t_fail.group(1)) - times[-1]) < 1e-6
                and len(resumed_at) < MAX_RESUMES):
            resumed_at.append(float(times[-1]))
            continue
        break
    res = {"h5": h5, "note": "", "cpu": sum(a["cpu"] for a in attempts), "wall": sum(a["wall"] for a in attempts)}
    res.update(parse_stdout(attempts[-1]["stdout"]))
    if resumed_at:
        res["resumed_at"] = resumed_at
        res["note"] = ("stopped: IDA_CONV_FAIL on IDAS's first step after a (re)start at t = "
                       + ", ".join(f"{t:g}" for t in resumed_at) + " s; resumed there (--resume, h0 = 1e-4 s); "
                       "CPU s of all attempts, steps/Jac./split of the last one")
    last = attempts[-1]
    res["rc"] = last["rc"]
    res["status"] = status
    res["t_end_file"] = float(times[-1]) if times.size else None
    if last["rc"] == "timeout":
        res["stopped"] = f"timeout after {args.timeout:.0f} s"
    elif last["rc"] != 0 or status != "complete":
        m = STOPPED_RE.search(last["stderr_tail"]) or ERROR_RE.search(last["stderr_tail"])
        reason = m.group(1) if m else (status or f"exit code {last['rc']}")
        res["stopped"] = short_reason(reason)
    if "stopped" in res and "steps" not in res:
        # How far it got: the last progress line of spinflate's log.
        prog = PROGRESS_RE.findall(last["stderr_tail"].replace("\r", "\n"))
        if prog:
            res["t_reached"], res["steps_reached"] = float(prog[-1][0]), int(prog[-1][2])
    res["cmd"] = " ".join(shlex.quote(c) for c in last["cmd"])
    run.result = res
    with open(js, "w") as f:
        json.dump(res, f, indent=1)
    state = res.get("stopped", "ok")
    print(f"[done] {run.name}: {state}, cpu {res['cpu']:.1f} s, steps {res.get('steps')}", file=sys.stderr, flush=True)


def load(h5):
    with h5py.File(h5, "r") as f:
        g = f["/transient"]
        d = {k: g[k][:] for k in ("time", "spin_rate_rad_s", "frame_angle_rad", "angular_momentum_error",
                                  "angular_momentum_z")}
        d["pos"] = g["node_position"][:]
        d["balance"] = g["energy/balance_error"][:]
        d["kinetic"] = g["energy/kinetic"][:]
    return d


def inertial_positions(d):
    c, s = np.cos(d["frame_angle_rad"]), np.sin(d["frame_angle_rad"])
    p = d["pos"]
    out = np.empty_like(p)
    out[..., 0] = c[:, None] * p[..., 0] - s[:, None] * p[..., 1]
    out[..., 1] = s[:, None] * p[..., 0] + c[:, None] * p[..., 1]
    out[..., 2] = p[..., 2]
    return out


def errors(run, ref):
    """The error measures of `run` against `ref` (None: only its own balance errors) over the
    output times both reached; "t_cmp" is the last of them (the final time unless one stopped)."""
    d = load(run.result["h5"])
    e = {"energy": abs(d["balance"][-1]) / abs(d["kinetic"][-1]) if d["kinetic"][-1] != 0 else float("nan"),
         "L": abs(d["angular_momentum_error"][-1]) / abs(d["angular_momentum_z"][-1])
         if d["angular_momentum_z"][-1] != 0 else float("nan"), "t_own": float(d["time"][-1])}
    if ref is None or not os.path.exists(ref.result.get("h5", "")):
        return e
    r = load(ref.result["h5"])
    # Frames at the same output times (both write every output_interval from t = 0).
    idx_r = {round(float(t), 9): j for j, t in enumerate(r["time"])}
    pairs = [(i, idx_r[round(float(t), 9)]) for i, t in enumerate(d["time"]) if round(float(t), 9) in idx_r]
    if len(pairs) < 2:
        return e
    i, j = map(np.array, zip(*pairs))
    e["t_cmp"] = float(d["time"][i[-1]])
    e["spin"] = abs(d["spin_rate_rad_s"][i[-1]] - r["spin_rate_rad_s"][j[-1]]) / abs(r["spin_rate_rad_s"][j[-1]])
    pd, pr = inertial_positions(d)[i], inertial_positions(r)[j]
    e["pos"] = float(np.max(np.linalg.norm(pd - pr, axis=-1)))
    return e


def fmt(x, spec=".2e"):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "—"
    return format(x, spec)


def mesh_text(m):
    return f"{m[0]}×{m[1]}"


def tables(runs, refs, setups, checks):
    lines = []
    lines.append("| run | mesh | form. | frame | rtol | steps | Jac. | CPU s | total s | spin err | max \\|Δr\\| m "
                 "| energy err / KE | \\|ΔL_z\\| / L_z | note |")
    lines.append("|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    rows = [r for r in runs] + refs + checks
    for r in rows:
        res, e = r.result, r.errors
        note = res.get("note", "")
        if r in refs:
            note = ("reference; " + note).rstrip("; ")
        if r in checks:
            ref = next(x for x in refs if x.mesh == r.mesh)
            note = (f"check of the reference (errors vs {ref.formulation} at rtol {ref.rtol:g}); "
                    + note).rstrip("; ")
        cut = ""
        if e.get("t_cmp") is not None and e["t_cmp"] < r.duration - 1e-9:
            cut = f"errors up to t = {e['t_cmp']:g} s"
        if "stopped" in res:
            reached = ""
            if "t_reached" in res:
                reached = f" (reached t = {res['t_reached']:g} s after {res['steps_reached']} steps)"
            what = res["stopped"] if res.get("skipped") else f"stopped: {res['stopped']}{reached}"
            note = "; ".join(x for x in (what, cut, note) if x)
        else:
            note = "; ".join(x for x in (cut, note) if x)
        lines.append(f"| {r.name} | {mesh_text(r.mesh)} | {r.formulation} | {r.frame} | {r.rtol:g} | "
                     f"{res.get('steps', '—')} | {res.get('jacobians', '—')} | {fmt(res.get('cpu'), '.1f')} | "
                     f"{fmt(res.get('total'), '.1f')} | {fmt(e.get('spin'))} | {fmt(e.get('pos'))} | "
                     f"{fmt(e.get('energy'))} | {fmt(e.get('L'))} | {note} |")
    lines.append("")
    lines.append("Time per step (ms, spinflate's wall clock). `setup`: the fixed cost (initial statics, consistent "
                 "initial values, file set-up), from a 1 ms run of the same mesh; `other` = total − setup − the four "
                 "parts: IDAS's own work, restarts, the output frames and the energy/angular-momentum quadrature. "
                 "The percentages are of total − setup:")
    lines.append("")
    lines.append("| run | steps | residual | Jacobian | factorization | solve | other | setup s | Jac. per step | "
                 "ms per Jac. + fact. | residual % | Jacobian % | fact. % | solve % | other % |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        res = r.result
        if "stopped" in res or not res.get("steps") or "total" not in res:
            continue
        n = res["steps"]
        setup = setups.get((tuple(r.mesh), r.frame))
        # The fixed cost: the setup run's total less its own few steps' residuals, Jacobians, solves.
        setup_s = 0.0
        if setup is not None and "stopped" not in setup.result and "total" in setup.result and not res.get("resumed_at"):
            sr = setup.result
            setup_s = sr["total"] - sr["residual"] - sr["jacobian"] - sr["factorization"] - sr["solve"]
        parts = [res["residual"], res["jacobian"], res["factorization"], res["solve"]]
        stepping = res["total"] - setup_s
        other = stepping - sum(parts)
        per = [1e3 * x / n for x in parts + [other]]
        pct = [100.0 * x / stepping for x in parts + [other]] if stepping > 0 else [float("nan")] * 5
        lines.append(f"| {r.name} | {n} | " + " | ".join(f"{x:.1f}" for x in per) + f" | {setup_s:.1f} | "
                     f"{res['jacobians'] / n:.2f} | "
                     f"{1e3 * (res['jacobian'] + res['factorization']) / max(res['jacobians'], 1):.0f} | " + " | ".join(f"{x:.0f}" for x in pct) + " |")
    return "\n".join(lines) + "\n"


def plot(runs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    measures = [("pos", "max |r − r_ref| over time (m)"), ("spin", "|Ω − Ω_ref| / Ω_ref at the end")]
    styles = {"index3": dict(marker="o", color="C0"), "index2": dict(marker="s", color="C1")}
    for ax, (key, label) in zip(axes, measures):
        for form, st in styles.items():
            pts = [(r.errors.get(key), r.result["cpu"], r.rtol) for r in runs
                   if r.group == "tolerance" and r.formulation == form and "stopped" not in r.result
                   and r.errors.get(key) is not None and r.errors.get(key) > 0]
            if pts:
                x, y, tol = zip(*pts)
                ax.plot(x, y, "-", label=f"{form}, 60×6, co-rotating", **st)
                for xi, yi, ti in pts:
                    ax.annotate(f"{ti:g}", (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7,
                                color=st["color"])
        for r in runs:
            e = r.errors.get(key)
            if "stopped" in r.result or e is None or e <= 0:
                continue
            if r.group == "inertial":
                ax.plot([e], [r.result["cpu"]], "^", color="C3", ms=8, label="index3, inertial frame, rtol 1e-5")
            elif r.group == "mesh":
                ax.plot([e], [r.result["cpu"]], "D", color="C2", ms=7,
                        label="index3, rtol 1e-5, other meshes (vs own reference)"
                        if not any(l.get_label().startswith("index3, rtol 1e-5, other") for l in ax.lines) else None)
                ax.annotate(mesh_text(r.mesh), (e, r.result["cpu"]), textcoords="offset points", xytext=(4, -10),
                            fontsize=8, color="C2")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("CPU time (s)")
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = [], []
    for ax in axes:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.suptitle("spin-up, first %g s: work–precision (labels: rtol; atol_position = 0.1 m × rtol; "
                 "errors vs a tight reference on the same mesh)" % runs[0].duration, fontsize=10)
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    fig.savefig(path, dpi=130)
    print(f"wrote {path}", file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spinflate", default="build/release/tools/spinflate")
    ap.add_argument("--scenario", default="scenarios/spinup.yaml")
    ap.add_argument("--workdir", default="build/work_precision")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--duration", type=float)
    ap.add_argument("--rtols")
    ap.add_argument("--meshes")
    ap.add_argument("--ref-formulation", default="index3", choices=["index3", "index2"])
    ap.add_argument("--ref-rtol", type=float)
    ap.add_argument("--ref-check", default="", help="FORM:RTOL,... extra runs of the main mesh compared with its "
                    "reference (e.g. index3:1e-9,index2:1e-9)")
    ap.add_argument("--timeout", type=float, default=300.0)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--markdown")
    ap.add_argument("--plot", default="docs/images/work_precision.png")
    args = ap.parse_args()
    duration = args.duration or (2.0 if args.quick else 20.0)
    rtols = sorted((float(x) for x in (args.rtols or ("1e-4,1e-6" if args.quick else "1e-3,1e-4,1e-5,1e-6,1e-7,1e-8"))
                    .split(",")), reverse=True)
    meshes = [tuple(int(v) for v in m.split("x")) for m in
              (args.meshes or ("30x6,60x6" if args.quick else "30x6,60x6,120x8")).split(",")]
    ref_rtol = args.ref_rtol or (1e-8 if args.quick else 1e-10)

    os.makedirs(args.workdir, exist_ok=True)
    with open(args.scenario) as f:
        text = f.read()
    main_mesh = scenario_mesh(text)
    m = re.search(r"^\s*max_order:\s*(\d+)", text, re.M)
    max_order = m.group(1) if m else "5 (IDAS default)"
    scenario = os.path.join(args.workdir, "scenario.yaml")
    with open(scenario, "w") as f:
        f.write(strip_keys(text, {"cross_check", "modal_snapshots"}))
    env = dict(os.environ, OMP_NUM_THREADS=str(args.threads))

    def name(mesh, form, frame, rtol):
        return f"{mesh[0]}x{mesh[1]}_{form}_{frame}_rtol{rtol:g}"

    runs = []
    for form in ("index3", "index2"):
        for rtol in rtols:
            runs.append(Run(name(main_mesh, form, "co_rotating", rtol), "tolerance", main_mesh, form, "co_rotating",
                            rtol, duration))
    runs.append(Run(name(main_mesh, "index3", "inertial", 1e-5), "inertial", main_mesh, "index3", "inertial", 1e-5,
                    duration))
    for mm in meshes:
        if mm != main_mesh:
            runs.append(Run(name(mm, "index3", "co_rotating", 1e-5), "mesh", mm, "index3", "co_rotating", 1e-5,
                            duration))
    ref_meshes = [main_mesh] + [mm for mm in meshes if mm != main_mesh]
    refs = [Run("ref_" + name(mm, args.ref_formulation, "co_rotating", ref_rtol), "reference", mm,
                args.ref_formulation, "co_rotating", ref_rtol, duration) for mm in ref_meshes]
    checks = []
    for item in filter(None, args.ref_check.split(",")):
        form, rtol = item.split(":")
        checks.append(Run("check_" + name(main_mesh, form, "co_rotating", float(rtol)), "check", main_mesh, form,
                          "co_rotating", float(rtol), duration))
    setups = {(mm, fr): Run(f"setup_{mm[0]}x{mm[1]}_{fr}", "setup", mm, "index3", fr, 1e-5, 1e-3, setup=True)
              for mm in ref_meshes for fr in ("co_rotating", "inertial") if fr == "co_rotating" or mm == main_mesh}

    for r in setups.values():
        execute(args, r, scenario, env)
    # A reference that stops (at tight tolerances the Newton iteration of index 3 meets its
    # round-off floor, ida_integrator.hpp) is replaced by one at 10 x its rtol, twice at most.
    failed_refs = []
    for k, r in enumerate(refs):
        execute(args, r, scenario, env)
        while "stopped" in r.result and len([f for f in failed_refs if f.mesh == r.mesh]) < 2:
            failed_refs.append(r)
            looser = Run("ref_" + name(r.mesh, r.formulation, "co_rotating", r.rtol * 10), "reference", r.mesh,
                         r.formulation, "co_rotating", r.rtol * 10, duration)
            execute(args, looser, scenario, env)
            looser.result["note"] = "; ".join(x for x in (f"rtol {r.rtol:g} stopped: {r.result['stopped']}",
                                                          looser.result.get("note", "")) if x)
            refs[k] = r = looser
    timed_out = {}  # formulation -> the rtol whose run went past --timeout
    for r in checks + runs:
        if r.group == "tolerance" and r.formulation in timed_out:
            # Tighter tolerances cost more: not run once a looser one went past the limit.
            r.result = {"stopped": f"not run: rtol {timed_out[r.formulation]:g} already went past the "
                                   f"{args.timeout:.0f} s limit", "cpu": float("nan"), "skipped": True}
            continue
        execute(args, r, scenario, env)
        if r.group == "tolerance" and str(r.result.get("stopped", "")).startswith("timeout"):
            timed_out[r.formulation] = r.rtol
    ref_of = {tuple(r.mesh): r for r in refs}
    checks = failed_refs + checks
    for r in runs + refs + checks:
        if r.result.get("skipped") or not os.path.exists(r.result.get("h5", "")) or h5_status(r.result["h5"])[1].size < 2:
            r.errors = {}
        elif r in refs:
            r.errors = errors(r, None)  # its own error: see the check rows
        else:
            r.errors = errors(r, ref_of.get(tuple(r.mesh)))

    total_cpu = sum(r.result.get("cpu", 0.0) for r in list(setups.values()) + refs + checks + runs
                    if not r.result.get("skipped"))
    header = (f"Study: {os.path.basename(args.scenario)}, first {duration:g} s (thrust ramp 0 → 2 N over 10 s, then "
              f"held), output every 1 s, atol_position = 0.1 m × rtol, BDF order ≤ {max_order}, "
              f"OMP_NUM_THREADS={args.threads}, per-run limit {args.timeout:.0f} s; references: "
              f"{args.ref_formulation} at rtol {ref_rtol:g} on the same mesh (a looser one where that stopped, see the notes). CPU time of all runs "
              f"{total_cpu / 60:.1f} min.\n\n")
    md = header + tables(runs, refs, setups, checks)
    print(md)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(md)
    if args.plot:
        plot(runs, args.plot)


if __name__ == "__main__":
    main()
