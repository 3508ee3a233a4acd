#!/usr/bin/python3
"""Compare two spinflate result files (HDF5) dataset by dataset.

Used to show that a refactoring leaves results unchanged: run the same scenario with the old and
the new binary and compare the files. Every numeric dataset present in either file is compared
with a relative tolerance scaled by the dataset's largest magnitude,
    max |a - b| <= rtol * max(|a|, |b|)   (elementwise max over the dataset),
so that entries at round-off level next to O(1) entries do not dominate. String datasets must be
equal. Attributes are compared too, except the run's provenance and timings (command, time,
seconds, ...), which differ between any two runs.

Usage: /usr/bin/python3 tools/compare_results.py OLD.h5 NEW.h5 [--rtol 1e-10] [--ignore PATH ...]
Exit status 0 when the files agree, 1 when they differ (each difference on one line), 2 on bad input.
"""
import argparse
import sys

import h5py
import numpy as np

# Attributes that record when, how fast or by which command a run was made.
PROVENANCE = {"command", "seconds", "time", "timing", "wall_seconds", "started", "finished", "version",
              "hostname", "build", "git_revision"}


def walk(f):
    """All datasets of a file as {path: dataset}, and all attributes as {(path, name): value}."""
    datasets, attributes = {}, {}

    def visit(name, obj):
        if isinstance(obj, h5py.Dataset):
            datasets[name] = obj
        for key, value in obj.attrs.items():
            attributes[(name, key)] = value

    for key, value in f.attrs.items():
        attributes[("/", key)] = value
    f.visititems(visit)
    return datasets, attributes


def differs(a, b, rtol):
    """None when a and b agree, else a short description of the worst difference."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape:
        return f"shape {a.shape} vs {b.shape}"
    if a.dtype.kind in "SUO" or b.dtype.kind in "SUO":
        return None if np.array_equal(a, b) else "text differs"
    if a.size == 0:
        return None
    a64, b64 = a.astype(np.float64), b.astype(np.float64)
    if not (np.array_equal(np.isnan(a64), np.isnan(b64))):
        return "NaN pattern differs"
    ok = ~np.isnan(a64)
    if not ok.any():
        return None
    scale = max(np.max(np.abs(a64[ok])), np.max(np.abs(b64[ok])))
    worst = np.max(np.abs(a64[ok] - b64[ok]))
    if worst <= rtol * scale:
        return None
    return f"max |diff| {worst:.3e} = {worst / scale:.3e} of max |value| {scale:.3e}"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("old", help="reference result file (.h5)")
    p.add_argument("new", help="result file to check (.h5)")
    p.add_argument("--rtol", type=float, default=1e-10, help="relative tolerance per dataset (default 1e-10)")
    p.add_argument("--ignore", nargs="*", default=[], help="dataset or group paths to leave out (prefix match)")
    args = p.parse_args()
    try:
        fa, fb = h5py.File(args.old, "r"), h5py.File(args.new, "r")
    except OSError as e:
        print(f"compare_results: cannot open: {e}", file=sys.stderr)
        return 2
    da, aa = walk(fa)
    db, ab = walk(fb)
    skip = lambda path: any(path.startswith(i.lstrip("/")) for i in args.ignore)
    problems = []
    for path in sorted(set(da) | set(db)):
        if skip(path):
            continue
        if path not in da or path not in db:
            problems.append(f"{path}: only in {'new' if path in db else 'old'}")
            continue
        d = differs(da[path][()], db[path][()], args.rtol)
        if d:
            problems.append(f"{path}: {d}")
    for key in sorted(set(aa) | set(ab), key=str):
        path, name = key
        if name in PROVENANCE or skip(path):
            continue
        if key not in aa or key not in ab:
            problems.append(f"{path}@{name}: only in {'new' if key in ab else 'old'}")
            continue
        d = differs(aa[key], ab[key], args.rtol)
        if d:
            problems.append(f"{path}@{name}: {d}")
    for line in problems:
        print(line)
    print(f"{args.old} vs {args.new}: {len(da)} datasets, {'agree' if not problems else f'{len(problems)} differ'}"
          f" (rtol {args.rtol:g})")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
