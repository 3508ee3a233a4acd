#!/usr/bin/python3
"""Write a golden reference: chosen datasets of a spinflate result file, as text.

A golden reference pins what a shipped scenario computes at a reviewed commit, so that a
refactoring that should not change results is shown not to (tests/golden/test_golden.cpp reruns
the scenario and compares). Each dataset is written with the tolerance it is to be compared at,
    max |a - b| <= rtol * max(|a|, |b|)   over the dataset,
the criterion of tools/compare_results.py. Numbers are written with 17 significant digits, so the
file holds the doubles exactly.

Usage:
  /usr/bin/python3 tools/golden_reference.py RESULT.h5 --scenario scenarios/X.yaml \\
      --numbers /modal/frequency_hz all 1e-9 --strings /modal/label all -o tests/golden/X.golden
The selection `all` takes the whole dataset, `last` its last row (a transient's final frame),
`change` the last row less the first (a transient's displacement, compared at its own scale).
tests/golden/make_references.sh lists what each shipped scenario keeps.
"""
import argparse
import subprocess
import sys

import h5py
import numpy as np


def selected(dataset, which):
    data = dataset[()]
    if which == "last":
        if data.ndim == 0 or data.shape[0] == 0:
            raise ValueError(f"{dataset.name}: no rows to take the last of")
        data = data[-1]
    elif which == "change":
        if data.ndim == 0 or data.shape[0] == 0:
            raise ValueError(f"{dataset.name}: no rows to take the change of")
        data = data[-1] - data[0]
    elif which != "all":
        raise ValueError(f"selection '{which}': use all, last or change")
    return np.asarray(data).reshape(-1)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("result", help="result file (.h5)")
    p.add_argument("--scenario", required=True, help="the scenario file, relative to the repository")
    p.add_argument("--set", action="append", default=[], help="an override the run used (KEY=VALUE)")
    p.add_argument("--numbers", nargs=3, action="append", default=[], metavar=("PATH", "SELECTION", "RTOL"))
    p.add_argument("--strings", nargs=2, action="append", default=[], metavar=("PATH", "SELECTION"))
    p.add_argument("--why", action="append", default=[], help="a comment line on the tolerances")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args()
    try:
        revision = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                                  check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        revision = "unknown"
    lines = [f"# Golden reference of {a.scenario}, written at commit {revision} by tools/golden_reference.py",
             "# (tests/golden/make_references.sh). Compared by tests/golden/test_golden.cpp:",
             "# max |a - b| <= rtol * max(|a|, |b|) over each dataset; strings must be equal."]
    lines += [f"# {w}" for w in a.why]
    lines.append(f"scenario {a.scenario}")
    for s in a.set:
        lines.append(f"set {s}")
    with h5py.File(a.result, "r") as f:
        for path, which, rtol in a.numbers:
            v = selected(f[path], which).astype(np.float64)
            lines.append(f"numbers {path} {which} {float(rtol):.1e} {v.size}")
            lines += [f"{x:.17g}" for x in v]
        for path, which in a.strings:
            v = selected(f[path], which)
            lines.append(f"strings {path} {which} {v.size}")
            for x in v:
                t = x.decode() if isinstance(x, bytes) else str(x)
                if not t or any(c.isspace() for c in t):
                    raise ValueError(f"{path}: '{t}' cannot be written as one word")
                lines.append(t)
    with open(a.output, "w") as out:
        out.write("\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (OSError, KeyError, ValueError) as e:
        print(f"golden_reference: {e}", file=sys.stderr)
        sys.exit(2)
