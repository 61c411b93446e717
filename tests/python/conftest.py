# What the tests of the generated Python modules share: the modules (KINGEN_PYTHON_MODULES, importable through
# PYTHONPATH) and the C++ reference results python_reference wrote for them (KINGEN_PYTHON_REFERENCE), read as NumPy
# arrays in the modules' own shapes.
import importlib
import os
import pathlib

import numpy as np

MODULES = os.environ["KINGEN_PYTHON_MODULES"].split(",")
REFERENCE = pathlib.Path(os.environ["KINGEN_PYTHON_REFERENCE"])
MODULES_DIR = pathlib.Path(os.environ["PYTHONPATH"].split(os.pathsep)[0])
CONFIGURATIONS = 1000  # reference_writer.hpp's


def module(name):
    return importlib.import_module(name)


IK = "ik"  # the kind of the closed-form IK kernels, which take a pose H instead of q


def joint_kernels(m):
    """The module's kernels that take q (and qd): the header's descriptor."""
    return [k for k in m.kernels if k["kind"] != IK]


def ik_kernels(m):
    return [k for k in m.kernels if k["kind"] == IK]


def same_bits(a, b):
    """Equal shapes and identical bits, NaN included."""
    a, b = np.ascontiguousarray(a), np.ascontiguousarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


class Reference:
    """python_reference's results for one module: q, qd, and each kernel's results at every configuration."""

    def __init__(self, m):
        self.module = m
        self.dir = REFERENCE / m.__name__
        self.q = self._configurations("q")
        self.qd = self._configurations("qd")
        # Every kernel of the header's tables: (kind, name, target) in table order.
        self.tables = [tuple((line + " ").split(" ")[:3]) for line in (self.dir / "tables.txt").read_text().splitlines()]
        # The header's descriptor: (name, target, variant, takes_velocity, [(output, rows, cols)]) in its order.
        self.descriptor = []
        for line in (self.dir / "descriptor.txt").read_text().splitlines():
            name, target, variant, velocity, *outputs = line.split("\t")
            shapes = [(o.split()[0], int(o.split()[1]), int(o.split()[2])) for o in outputs]
            self.descriptor.append((name, target, variant, velocity == "1", shapes))

    def _configurations(self, name):
        values = np.fromfile(self.dir / f"{name}.f64")
        assert values.size == CONFIGURATIONS * self.module.dof
        return values.reshape(CONFIGURATIONS, self.module.dof)

    def results(self, kernel, batch=False):
        """The kernel's outputs as the module returns them for all configurations: (N, *shape) each, and the
        singular flags (N,) where it reports them. batch: those of its _batch function."""
        values = np.fromfile(self.dir / f"{kernel['name']}{'.batch' if batch else ''}.f64")
        sizes = [o["rows"] * o["cols"] for o in kernel["outputs"]]
        values = values.reshape(CONFIGURATIONS, sum(sizes))
        out, at = [], 0
        for o, size in zip(kernel["outputs"], sizes):
            column_major = values[:, at:at + size].reshape(CONFIGURATIONS, o["cols"], o["rows"])
            out.append(np.ascontiguousarray(column_major.transpose(0, 2, 1)).reshape((CONFIGURATIONS,) + o["shape"]))
            at += size
        if kernel["reports_singular"]:
            out.append(np.fromfile(self.dir / f"{kernel['name']}.singular.u8", dtype=np.uint8).astype(bool))
        return out

    def arguments(self, kernel, i=None):
        """The kernel's joint arguments: configuration i, or all of them."""
        rows = slice(None) if i is None else i
        return (self.q[rows], self.qd[rows]) if kernel["takes_velocity"] else (self.q[rows],)


def results(kernel, value):
    """A call's results as a list: the array, or the tuple's items."""
    return list(value) if isinstance(value, tuple) else [value]
