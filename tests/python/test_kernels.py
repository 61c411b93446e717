# Every kernel of every module against its C++ twin (python_reference), bit for bit at 1000 configurations: called
# once per configuration, and once for all of them (through the _batch function where a --simd module has one);
# the batched results equal a Python loop over single calls; the modules list exactly the header's kernels (and
# then its closed-form IK kernels, which test_ik tests).
import numpy as np
import pytest

from conftest import MODULES, Reference, ik_kernels, joint_kernels, module, results, same_bits


def kernels(name):
    return module(name).kernels


@pytest.mark.parametrize("name", MODULES)
def test_kernels_is_the_headers_descriptor(name):
    m = module(name)
    listed = [(k["name"], k["target"], k["variant"], k["takes_velocity"], [(o["name"], o["rows"], o["cols"]) for o in k["outputs"]])
              for k in joint_kernels(m)]
    assert listed == Reference(m).descriptor
    # The closed-form IK kernels, outside the header's tables, after them.
    assert m.kernels == joint_kernels(m) + ik_kernels(m)


@pytest.mark.parametrize("name", MODULES)
def test_every_kernel_of_the_headers_tables_is_a_function_of_its_kind(name):
    m = module(name)
    by_name = {k["name"]: k for k in joint_kernels(m)}
    tables = Reference(m).tables
    assert sorted(name for _, name, _ in tables) == sorted(by_name)
    for kind, kernel, target in tables:
        assert (by_name[kernel]["kind"], by_name[kernel]["target"]) == (kind, target)
        assert callable(getattr(m, kernel))
    for k in m.kernels:
        for o in k["outputs"]:
            assert o["shape"] in ((o["rows"],), (o["rows"], o["cols"]))


def singles(m, reference, k):
    """The kernel called once per configuration, its results stacked: (N, *shape) each."""
    f = getattr(m, k["name"])
    calls = [results(k, f(*reference.arguments(k, i))) for i in range(len(reference.q))]
    return [np.array([c[j] for c in calls]) for j in range(len(calls[0]))]


@pytest.mark.parametrize("name", MODULES)
def test_single_calls_give_the_cpp_kernels_bits(name):
    m = module(name)
    reference = Reference(m)
    differing = [k["name"] for k in joint_kernels(m) if not all(map(same_bits, singles(m, reference, k), reference.results(k)))]
    assert differing == []


def batched_differing(name, expected):
    """The module's kernels whose results for all configurations at once are not expected(m, reference, k)."""
    m = module(name)
    reference = Reference(m)
    return [k["name"] for k in joint_kernels(m)
            if not all(map(same_bits, results(k, getattr(m, k["name"])(*reference.arguments(k))), expected(m, reference, k)))]


@pytest.mark.parametrize("name", MODULES)
def test_batched_calls_give_the_cpp_bits(name):
    """Without a _batch function, those of the kernel; with one, those of the C++ _batch function."""
    assert batched_differing(name, lambda m, reference, k: reference.results(k, batch=k["batch"] is not None)) == []


@pytest.mark.parametrize("name", MODULES)
def test_batched_calls_equal_a_python_loop(name):
    assert batched_differing(name, singles) == []


@pytest.mark.parametrize("name", [n for n in MODULES if n.endswith("_simd")])
def test_simd_modules_batch_through_the_batch_functions(name):
    m = module(name)
    batched = [k for k in m.kernels if k["batch"] is not None]
    assert batched, "a --simd module of a chain with joints has _batch functions"
    assert all(k["batch"] == k["name"] + "_batch" for k in batched)
    assert not any(k["batch"] for k in module(name[: -len("_simd")]).kernels)


@pytest.mark.parametrize("name", MODULES)
def test_results_are_c_contiguous_float64_and_new(name):
    m = module(name)
    reference = Reference(m)
    for k in joint_kernels(m):
        for arguments in (reference.arguments(k, 0), reference.arguments(k)):
            first, second = (results(k, getattr(m, k["name"])(*arguments)) for _ in range(2))
            for a, b in zip(first, second):
                if isinstance(a, np.ndarray):
                    assert a.flags["C_CONTIGUOUS"] and a.flags["OWNDATA"] and a.flags["WRITEABLE"]
                    assert a.dtype in (np.float64, np.bool_)
                    assert not np.shares_memory(a, b)
