#!/usr/bin/python3
"""Exit 0 if two result files hold the same /sweep and /mesh (every dataset equal bit for bit,
every attribute equal); print the first difference and exit 1 otherwise.

    compare_sweeps.py A.h5 B.h5                       /sweep and /mesh
    compare_sweeps.py A.h5 B.h5 stability_map         /stability_map and /mesh; its wall times
                                                      and the point files' folders may differ"""
import sys

import h5py
import numpy as np


def walk(g, prefix=""):
    for k, v in g.items():
        path = f"{prefix}/{k}"
        yield path, v
        if isinstance(v, h5py.Group):
            yield from walk(v, path)


def same(a, b):
    if a.dtype.kind in "OSU" or b.dtype.kind in "OSU":
        return a.shape == b.shape and [str(x) for x in a.ravel()] == [str(x) for x in b.ravel()]
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")


# Datasets that legitimately differ between two runs of a stability map: wall times, and file
# names that carry the output's own name (compared by their point suffix).
SKIP = {"/stability_map/seconds"}
SUFFIX = {"/stability_map/point_file"}


def main(pa, pb, group="sweep"):
    with h5py.File(pa, "r") as fa, h5py.File(pb, "r") as fb:
        for top in (group, "mesh"):
            items_a, items_b = dict(walk(fa[top], "/" + top)), dict(walk(fb[top], "/" + top))
            if set(items_a) != set(items_b):
                print(f"objects differ: {sorted(set(items_a) ^ set(items_b))}")
                return 1
            for path, va in items_a.items():
                vb = items_b[path]
                for name in set(va.attrs) | set(vb.attrs):
                    if name not in va.attrs or name not in vb.attrs or str(va.attrs[name]) != str(vb.attrs[name]):
                        print(f"{path} attribute {name} differs")
                        return 1
                if path in SKIP:
                    continue
                if path in SUFFIX:
                    ends = lambda d: [str(x).rsplit(".point", 1)[-1] for x in d[()].ravel()]  # noqa: E731
                    if ends(va) != ends(vb):
                        print(f"{path} differs")
                        return 1
                    continue
                if isinstance(va, h5py.Dataset) and not same(va[()], vb[()]):
                    print(f"{path} differs")
                    return 1
            for name in set(fa[top].attrs) | set(fb[top].attrs):
                if str(fa[top].attrs.get(name)) != str(fb[top].attrs.get(name)):
                    print(f"/{top} attribute {name} differs")
                    return 1
        if group == "sweep":
            print(f"identical: /sweep ({fa['sweep/frequency_hz'].shape[0]} points, {fa['sweep'].attrs['lines']} lines) and /mesh")
        else:
            print(f"identical: /{group} and /mesh")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
