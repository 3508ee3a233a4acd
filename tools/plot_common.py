"""What the plot tools share: one-line errors with exit code 2, opening a result file, and the
check that matplotlib is there. Each tool passes its own name for the messages."""
import importlib.util
import os
import sys


def fail(tool, message):
    print(f"{tool}: error: {message}", file=sys.stderr)
    sys.exit(2)


def open_result(tool, path):
    """The HDF5 file at `path`, read-only and without a lock (the writer takes none either);
    exits 2 with one line when it is missing, h5py is not installed or the file is not HDF5."""
    if not os.path.exists(path):
        fail(tool, f"no such file: {path}")
    try:
        import h5py
    except ImportError:
        fail(tool, "needs the Python package h5py (Debian: apt install python3-h5py)")
    try:
        try:
            return h5py.File(path, "r", locking=False)
        except TypeError:  # h5py < 3.5 has no `locking`
            return h5py.File(path, "r")
    except OSError as e:
        fail(tool, f"cannot open {path} as HDF5: {e}")


def require_matplotlib(tool):
    if importlib.util.find_spec("matplotlib") is None:
        fail(tool, "needs the Python package matplotlib (Debian: apt install python3-matplotlib)")


def open_group(tool, path, group, what):
    """The result file at `path` and its group `group` for a figure: exits 2 with one line when
    the file has no such group (it is not `what`) or matplotlib is missing."""
    f = open_result(tool, path)
    if group not in f:
        fail(tool, f"{path} has no /{group} group (not {what})")
    require_matplotlib(tool)
    return f, f[group]


def text(value):
    """An HDF5 string attribute or dataset element as str (h5py gives bytes or str)."""
    return value.decode() if isinstance(value, bytes) else str(value)
