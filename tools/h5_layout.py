#!/usr/bin/env python3
"""The layout of a spinflate result file, and whether docs/output_format.md says the same.

    /usr/bin/python3 tools/h5_layout.py OUT.h5                   # a Markdown table of the file
    /usr/bin/python3 tools/h5_layout.py --check docs/output_format.md A.h5 B.h5 ...

Without --check it prints one row per object of the file, in the columns of the doc's tables
(object | shape | type | units): every dataset with its shape, stored type (f64, f32, i32,
string) and `units` attribute, and every attribute of the root and of the groups. Numbered
families (/modal/view/mode_1 ... mode_10, /transient/surface/position_0 ...) are folded into one
row with the number written <k> (<p>, <j> for /sweep/view), as the doc writes them.

With --check it reads the doc's tables (rows whose first cell starts with a backticked path) and
compares each object of the given files with its row: the object must be documented, with the
same type, and with units that agree (the doc's cell names the file's units: exactly, or as one
of the alternatives it gives, e.g. `rad/s or Pa`, `parameter's unit`, or positionally in a row
that names several objects). Each disagreement is one line; exit code 1 if there is any, 0 if
the doc and the files agree, 2 for a file that cannot be read. Objects the doc describes that
none of the files holds are listed as a note (they may need an option the files did not use).
Needs h5py (Debian's /usr/bin/python3).
"""
import argparse
import re
import sys

import h5py
import numpy as np

# A doc cell that stands for the unit of a swept or held parameter.
PARAMETER_UNITS = {"rad/s", "Pa", "N", "1"}


def fail(message, code=2):
    print(f"h5_layout.py: {message}", file=sys.stderr)
    sys.exit(code)


def generic(path):
    """Folds the numbered names into the doc's placeholders."""
    path = re.sub(r"/view/point_\d+_mode_\d+$", "/view/point_<p>_mode_<j>", path)
    path = re.sub(r"/view/mode_\d+$", "/view/mode_<k>", path)
    path = re.sub(r"/surface/(position|displacement)_\d+$", r"/surface/\1_<k>", path)
    path = re.sub(r"@critical_\d+$", "@critical_<k>", path)
    return path


def type_name(dtype):
    if h5py.check_string_dtype(dtype) is not None or dtype.kind in ("S", "U", "O"):
        return "string"
    return {("f", 8): "f64", ("f", 4): "f32", ("i", 4): "i32", ("i", 8): "i64", ("u", 1): "u8"}.get(
        (dtype.kind, dtype.itemsize), str(dtype))


def text(value):
    if isinstance(value, bytes):
        return value.decode()
    if isinstance(value, np.ndarray) and value.shape == ():
        return text(value[()])
    return str(value)


def layout(path):
    """{generic path: (shape, type, units)} of the file's datasets and group attributes."""
    rows = {}
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        fail(f"cannot read {path}: {e}")
    with f:
        def attributes(name, obj):
            for a in obj.attrs:
                key = generic(("/" if name == "/" else "/" + name) + "@" + a)
                value = obj.attrs[a]
                kind = "string" if isinstance(value, (str, bytes)) or (
                    isinstance(value, np.ndarray) and value.dtype.kind in "SUO") else "int"
                rows.setdefault(key, ("–", kind, "–"))

        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                units = text(obj.attrs["units"]) if "units" in obj.attrs else "(none)"
                rows.setdefault(generic("/" + name), (list(obj.shape), type_name(obj.dtype), units))
            else:
                attributes(name, obj)

        attributes("/", f)
        f.visititems(visit)
    return rows


def print_table(rows):
    print("| object | shape | type | units |")
    print("| --- | --- | --- | --- |")
    for key in sorted(rows):
        shape, kind, units = rows[key]
        print(f"| `{key}` | {shape} | {kind} | {units} |")


def doc_rows(doc_path):
    """{generic path: (type cell, units cell, position, names in the row)} from the doc's tables."""
    try:
        lines = open(doc_path, encoding="utf-8").read().splitlines()
    except OSError as e:
        fail(f"cannot read {doc_path}: {e}")
    documented = {}
    for line in lines:
        if not line.startswith("| `/"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 4:
            continue
        first, kind, units = cells[0], cells[2], cells[3]
        names = re.findall(r"`([^`]+)`", first)
        base = names[0]
        keys = []
        if " attribute" in first:  # `/g` attribute(s) `a`, `b`
            group = base.rstrip("/")
            keys = [(group or "/") + "@" + n for n in names[1:]]
        else:
            group = base.rsplit("@", 1)[0] if "@" in base else base.rsplit("/", 1)[0]
            for n in names:
                if n.startswith("/"):
                    keys.append(n)
                elif n.startswith("@"):  # `/g@a`, `@b`
                    keys.append(base.rsplit("@", 1)[0] + n)
                else:  # `/g/a`, `b`: a sibling
                    keys.append(group + "/" + n)
        for i, k in enumerate(keys):
            documented[generic(k)] = (kind, units, i, len(keys))
    return documented


def units_agree(file_units, cell, position, count):
    cell = cell.replace("½", "1/2")
    if file_units == "(none)":
        return cell in ("–", "-", "")
    # A row naming several objects may give their units in order: "rad/s, Pa".
    parts = [p.strip() for p in cell.split(",")]
    if count > 1 and len(parts) == count:
        cell = parts[position]
    if file_units == cell or cell.startswith(file_units + " ") or cell.startswith(file_units + ";"):
        return True
    alternatives = [a.strip() for a in re.split(r"\bor\b", cell)]
    if file_units in alternatives:
        return True
    if ("parameter's unit" in cell or "held unit" in cell) and file_units in PARAMETER_UNITS:
        return True
    if cell in ("–", "-") and file_units == "1":
        return True
    return False


def check(doc_path, files):
    documented = doc_rows(doc_path)
    problems, seen = [], set()
    for path in files:
        for key, (shape, kind, units) in sorted(layout(path).items()):
            seen.add(key)
            if key not in documented:
                problems.append(f"{path}: {key} ({kind}, units {units}) is not in {doc_path}")
                continue
            doc_kind, doc_units, position, count = documented[key]
            if "@" in key:
                if doc_kind not in (kind, "string" if kind == "string" else "int"):
                    problems.append(f"{path}: {key} is {kind}, {doc_path} says {doc_kind}")
                continue
            if doc_kind != kind:
                problems.append(f"{path}: {key} is {kind}, {doc_path} says {doc_kind}")
            if not units_agree(units, doc_units, position, count):
                problems.append(f"{path}: {key} has units '{units}', {doc_path} says '{doc_units}'")
    for p in problems:
        print(p)
    unseen = sorted(k for k in documented if k not in seen)
    if unseen:
        print(f"note: {len(unseen)} documented objects are in none of these files (options they did not use): "
              + ", ".join(unseen))
    checked = len(seen)
    print(f"{checked} objects checked against {doc_path}: "
          + ("they agree" if not problems else f"{len(problems)} disagreements"))
    return 1 if problems else 0


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    p.add_argument("files", nargs="+", help="result files (.h5)")
    p.add_argument("--check", metavar="DOC", help="compare the files with this doc's tables")
    a = p.parse_args()
    if a.check:
        sys.exit(check(a.check, a.files))
    for path in a.files:
        if len(a.files) > 1:
            print(f"\n{path}:\n")
        print_table(layout(path))


if __name__ == "__main__":
    main()
