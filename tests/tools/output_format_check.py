"""docs/output_format.md against fresh files (issue: the doc and the files agree).

    /usr/bin/python3 tests/tools/output_format_check.py SPINFLATE SOURCE_DIR WORK_DIR

Writes one small file of each kind that is quick to make — modes with bodies, a spin sweep with
its shapes, a transient with modal snapshots and the cross-check, a static load path, an onset
study and its run — and checks every dataset and group attribute in them against the doc's
tables with tools/h5_layout.py --check (documented, same stored type, same units). Exit code 1
on any disagreement, with one line each.
"""
import os
import subprocess
import sys

BINARY, SOURCE, WORK = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
os.makedirs(WORK, exist_ok=True)

COARSE = "tube.mesh={axial: 10, circumferential: 6}"
RUNS = [  # small: about 10 s together on 2 cores
    ("coupled_tube.yaml", "modes.h5", []),
    ("spin_sweep.yaml", "sweep.h5", ["analyses.0.to=4.0", "analyses.0.points=3", "analyses.0.modes=4"]),
    ("spinup.yaml", "transient.h5", [COARSE, "analyses.0.duration=3.0", "analyses.0.output_interval=1.0",
                                     "analyses.0.cross_check={points: 2, to: 1.0}",
                                     "analyses.0.modal_snapshots={every: 2, modes: 4}", "output.vis_subdivision=1"]),
    ("onset/brazier_bending.yaml", "static.h5", ["tube.mesh.circumferential=8", "tube.mesh.axial=12",
                                                 "analyses.0.modal_every=8"]),
    ("onset/pressure_divergence.yaml", "onset.h5", ["analyses.0.ramp_durations=[2.0]", "analyses.0.to=5000",
                                                    "analyses.0.modal_points=2", "tube.mesh={axial: 8, circumferential: 6}"]),
    # an onset over thrust: /onset/static_* and the static path's own file
    ("onset/seed_thrust_slack.yaml", "thrust.h5", ["tube.mesh={axial: 10, circumferential: 8}", "analyses.0.to=0.2",
                                                   "analyses.0.ramp_durations=[10.0]", "analyses.0.stop_at=0"]),
    # loads on tube nodes, rings held to ground: /static/node_*
    ("benchmarks/pinched_cylinder.yaml", "pinched.h5", []),
    ("benchmarks/scordelis_lo_roof.yaml", "roof.h5", []),
]
files = []
for scenario, out, overrides in RUNS:
    command = [BINARY, "run", os.path.join(SOURCE, "scenarios", scenario), "-o", os.path.join(WORK, out)]
    for o in overrides:
        command += ["--set", o]
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        print(f"FAIL: {' '.join(command)} exited {r.returncode}: {r.stderr[-2000:]}")
        sys.exit(1)
    files.append(os.path.join(WORK, out))
files.append(os.path.join(WORK, "onset.ramp1.h5"))  # the onset study's run: a transient journal
files.append(os.path.join(WORK, "thrust.static.h5"))  # the thrust study's static path
check = [sys.executable, os.path.join(SOURCE, "tools", "h5_layout.py"), "--check",
         os.path.join(SOURCE, "docs", "output_format.md")] + files
sys.exit(subprocess.run(check).returncode)
