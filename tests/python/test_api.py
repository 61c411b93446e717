# The modules' API apart from the kernels' values: the constants from the header, Params, the docstrings (the C++
# comments' text) and the stubs, and what bad calls do: wrong shapes and types raise ValueError and TypeError
# naming the expected shape; what NumPy casts to float64 safely, strided and unaligned arrays are converted; NaN
# propagates; a Params of another module is refused; N configurations are computed without the GIL.
import ast
import inspect
import math
import re
import sys
import threading
import time

import numpy as np
import pytest

from conftest import IK, MODULES, MODULES_DIR, Reference, joint_kernels, module, results, same_bits

PARAMETRISED = [n for n in ("two_link_arm", "tower_crane") if n in MODULES]  # specs with parameters


def stub(name):
    return ast.parse((MODULES_DIR / f"{name}.pyi").read_text())


def stub_functions(name):
    return {node.name: node for node in stub(name).body if isinstance(node, ast.FunctionDef)}


def stub_params(name):
    """The stub's Params.__init__: {attribute: default}."""
    params = next(node for node in stub(name).body if isinstance(node, ast.ClassDef) and node.name == "Params")
    init = next(node for node in params.body if isinstance(node, ast.FunctionDef) and node.name == "__init__")
    return {a.arg: ast.literal_eval(d) for a, d in zip(init.args.kwonlyargs, init.args.kw_defaults)}


@pytest.mark.parametrize("name", MODULES)
def test_constants_are_the_headers(name):
    m = module(name)
    reference = Reference(m)
    assert m.dof == reference.q.shape[1]
    assert m.joint_names == tuple((reference.dir / "joint_names.txt").read_text(errors="replace").splitlines())
    limits = np.fromfile(reference.dir / "limits.f64").reshape(3, m.dof)
    for values, expected in zip((m.lower_limits, m.upper_limits, m.velocity_limits), limits):
        assert same_bits(values, expected)
        assert not values.flags["WRITEABLE"]
        with pytest.raises(ValueError):
            values[...] = 0
    mimics = [line.split() for line in (reference.dir / "mimic_joints.txt").read_text().splitlines()]
    assert [(j["name"], j["master"], j["multiplier"], j["offset"]) for j in m.mimic_joints] == [
        (n, int(master), float(multiplier), float(offset)) for n, master, multiplier, offset in mimics]
    loops = [k for k in m.kernels if k["kind"] == "constraints"]
    assert m.constraint_count == (loops[0]["outputs"][0]["rows"] if loops else 0)


@pytest.mark.parametrize("name", MODULES)
def test_the_stub_declares_what_the_module_has(name):
    m = module(name)
    functions = stub_functions(name)
    assert list(functions) == [k["name"] for k in m.kernels]
    for k in m.kernels:
        f = functions[k["name"]]
        if k["kind"] == IK:
            expected = ["H", "free", "p"] if k["free"] else ["H", "p"]
        else:
            expected = ["q", "qd", "p"] if k["takes_velocity"] else ["q", "p"]
        assert [a.arg for a in f.args.args] == expected
        assert ast.get_docstring(f) == inspect.cleandoc(getattr(m, k["name"]).__doc__)
    declared = {node.target.id for node in stub(name).body if isinstance(node, ast.AnnAssign)} | {"Params"}
    public = {a for a in dir(m) if not a.startswith("_")} - set(functions)
    assert declared == public
    assert ast.get_docstring(stub(name)) == inspect.cleandoc(m.__doc__)
    assert set(stub_params(name)) == {a for a in dir(m.Params()) if not a.startswith("_")}


@pytest.mark.parametrize("name", MODULES)
def test_params_default_to_the_spec(name):
    m = module(name)
    p = m.Params()
    for attribute, default in stub_params(name).items():
        assert getattr(p, attribute) == default
    assert repr(p) == f"{name}.Params(" + ", ".join(f"{a}={getattr(p, a)!r}" for a in stub_params(name)) + ")"


def header_comment(name, kernel):
    """The comment above the kernel's function in the C++ header, its ops line left out, as one line."""
    lines = (MODULES_DIR / f"{name}.hpp").read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if re.search(rf"\b{kernel}\(", line) and lines[i - 1].startswith("template"))
    comment = []
    for line in reversed(lines[:at - 1]):
        if not line.startswith("//"):
            break
        comment.insert(0, line[3:])
    return " ".join(line for line in comment if not line.startswith("ops:"))


@pytest.mark.parametrize("name", MODULES)
def test_docstrings_say_what_the_cpp_comments_say(name):
    """An IK kernel's summary is the C++ comment's first paragraph but for what it writes: all solutions, q's rows."""
    m = module(name)
    cpp_writes = "Writes at most N solutions and returns how many:"
    for k in m.kernels:
        call, summary, arguments = getattr(m, k["name"]).__doc__.split("\n\n")
        summary, arguments = " ".join(summary.split()), " ".join(arguments.split())
        comment = header_comment(name, k["name"])
        if k["kind"] == IK:
            assert call == k["name"] + ("(H, free, p=None)" if k["free"] else "(H, p=None)") + " -> (q, singular)"
            comment = comment.split(" Derivation (")[0]
            assert cpp_writes in comment
            assert summary == comment.replace(cpp_writes, "Returns them all as the rows of q:")
            assert f"q (n, {m.dof})" in arguments and f"at most {k['max_solutions']}" in arguments
            assert all(f"the value of {j}" in arguments for j in k["free"])
        else:
            assert call.startswith(k["name"] + "(q") and summary == comment
            for o in k["outputs"]:
                assert f"{o['name']} {o['shape']}" in arguments


@pytest.mark.parametrize("name", PARAMETRISED)
def test_params_are_attributes_set_by_name_and_read_by_the_kernels(name):
    m = module(name)
    defaults = stub_params(name)
    changed = {a: v + 0.5 for a, v in defaults.items()}
    p = m.Params(**changed)
    assert {a: getattr(p, a) for a in defaults} == changed
    assert repr(eval(repr(p), {name: m})) == repr(p)
    p2 = m.Params()
    for a, v in changed.items():
        setattr(p2, a, v)
    assert repr(p2) == repr(p)
    reference = Reference(m)
    k = next(k for k in m.kernels if k["kind"] == "pose" and not same_bits(
        getattr(m, k["name"])(reference.q[:8]), getattr(m, k["name"])(reference.q[:8], p)))
    assert same_bits(getattr(m, k["name"])(reference.q[:8], m.Params()), getattr(m, k["name"])(reference.q[:8]))
    assert same_bits(getattr(m, k["name"])(reference.q[:8], p),
                     np.array([getattr(m, k["name"])(q, p) for q in reference.q[:8]]))


def test_params_of_the_two_link_arm_move_its_tip():
    if "two_link_arm" not in MODULES:
        pytest.skip("no two_link_arm module")
    m = module("two_link_arm")
    q = np.array([0.3, -1.1])
    H = m.pose_tip(q, m.Params(l1=2.0, l2=0.5))
    assert math.isclose(H[1, 3], 2.0 * math.cos(0.3) + 0.5 * math.cos(0.3 - 1.1), abs_tol=1e-15)
    assert math.isclose(H[2, 3], 2.0 * math.sin(0.3) + 0.5 * math.sin(0.3 - 1.1), abs_tol=1e-15)


@pytest.mark.parametrize("name", PARAMETRISED)
def test_params_are_made_by_name_of_numbers(name):
    m = module(name)
    attribute = next(iter(stub_params(name)))
    with pytest.raises(TypeError, match=rf"{name}\.Params takes its parameters by name"):
        m.Params(1.0)
    with pytest.raises(TypeError, match=rf"{name}\.Params has no parameter 'nope'; it has .*{attribute}"):
        m.Params(nope=1.0)
    with pytest.raises(TypeError, match=rf"{name}\.Params: {attribute} must be a number, not str"):
        m.Params(**{attribute: "long"})
    assert getattr(m.Params(**{attribute: 3}), attribute) == 3.0
    with pytest.raises(TypeError):
        setattr(m.Params(), attribute, "long")


def test_a_params_of_another_module_is_refused():
    if not {"two_link_arm", "tower_crane", "ur5", "ur5_simd"} <= set(MODULES):
        pytest.skip("needs the two_link_arm, tower_crane, ur5 and ur5_simd modules")
    arm, crane, ur5, ur5_simd = (module(n) for n in ("two_link_arm", "tower_crane", "ur5", "ur5_simd"))
    with pytest.raises(TypeError, match=r"two_link_arm\.pose_tip: p must be a two_link_arm\.Params or None, not tower_crane\.Params"):
        arm.pose_tip(np.zeros(2), crane.Params())
    # Generated from one spec under two names, still two types.
    assert ur5.Params is not ur5_simd.Params and not isinstance(ur5.Params(), ur5_simd.Params)
    with pytest.raises(TypeError, match=r"ur5_simd\.pose_tool0: p must be a ur5_simd\.Params or None, not ur5\.Params"):
        ur5_simd.pose_tool0(np.zeros(6), ur5.Params())
    with pytest.raises(TypeError, match=r"p must be a ur5\.Params or None, not dict"):
        ur5.pose_tool0(np.zeros(6), {})


def first_kernels(name):
    """The module's first kernel, and its first that takes qd (or None)."""
    m = module(name)
    with_velocity = [k for k in m.kernels if k["takes_velocity"]]
    return m, joint_kernels(m)[0], (with_velocity[0] if with_velocity else None)


@pytest.mark.parametrize("name", MODULES)
def test_a_wrong_shape_is_a_value_error_naming_the_expected_one(name):
    m, k, with_velocity = first_kernels(name)
    f, n = getattr(m, k["name"]), m.dof
    expected = rf"{name}\.{k['name']}: q must have shape \({n},\) or \(N, {n}\), not "
    for shape in [(n + 1,), (3, n + 1), (2, 3, n), (), (n, 1) if n != 1 else (2, 2)]:
        with pytest.raises(ValueError, match=expected + re.escape(str(shape))):
            f(np.zeros(shape))
    if with_velocity:
        g = getattr(m, with_velocity["name"])
        with pytest.raises(ValueError, match=rf"qd must have q's shape, \({n},\), not \(2, {n}\)"):
            g(np.zeros(n), np.zeros((2, n)))
        with pytest.raises(ValueError, match=rf"qd must have q's shape, \(3, {n}\), not \(2, {n}\)"):
            g(np.zeros((3, n)), np.zeros((2, n)))


@pytest.mark.parametrize("name", MODULES)
def test_a_type_numpy_does_not_cast_safely_is_a_type_error(name):
    m, k, _ = first_kernels(name)
    f, n = getattr(m, k["name"]), m.dof
    expected = rf"{name}\.{k['name']}: q must be float64, or of a type NumPy casts to it safely, of shape \({n},\) or \(N, {n}\); not "
    for value, what in [(np.zeros(n, complex), "an array of complex128"), (np.zeros(n, np.longdouble), "an array of float128"),
                        (np.array(["a"] * max(n, 1)), "an array of <U1"), ("abc", "str"), ([object()] * max(n, 1), "list"), (None, "NoneType")]:
        with pytest.raises(TypeError, match=expected + re.escape(what)):
            f(value)


@pytest.mark.parametrize("name", MODULES)
def test_what_numpy_casts_safely_and_any_layout_are_converted(name):
    m = module(name)
    reference = Reference(m)
    q = reference.q[:16]
    integers = np.rint(q).astype(np.int32)
    aligned = np.ascontiguousarray(integers, dtype=np.float64)
    # A view 8 bytes into a buffer: not aligned as Eigen's vectorised types are.
    buffer = np.zeros(q.size + 1)
    unaligned = buffer[1:].reshape(q.shape)
    unaligned[...] = q
    for k in joint_kernels(m):
        f = getattr(m, k["name"])
        extra = (reference.qd[:16],) if k["takes_velocity"] else ()
        expected = results(k, f(q, *extra))
        for converted in (np.asfortranarray(q), q[::-1][::-1], np.repeat(q, 2, axis=1)[:, ::2], unaligned):
            assert all(map(same_bits, results(k, f(converted, *extra)), expected)), k["name"]
        assert all(map(same_bits, results(k, f(integers, *extra)), results(k, f(aligned, *extra)))), k["name"]
        assert all(map(same_bits, results(k, f(q.astype(np.float32), *extra)),
                       results(k, f(q.astype(np.float32).astype(np.float64), *extra)))), k["name"]
        single = results(k, f(list(q[3]), *(tuple(list(e[3]) for e in extra))))
        assert all(map(same_bits, single, [r[3] for r in expected])), k["name"]


@pytest.mark.parametrize("name", MODULES)
def test_nan_propagates_without_an_error(name):
    m = module(name)
    reference = Reference(m)
    nan = np.full((4, m.dof), np.nan)
    for k in joint_kernels(m):
        f = getattr(m, k["name"])
        extra = lambda rows: (rows,) if k["takes_velocity"] else ()  # noqa: E731
        at_nan = results(k, f(nan, *extra(nan)))
        varying = zip(results(k, f(reference.q[:2], *extra(reference.qd[:2]))), at_nan)
        for (at_two, value), o in zip(varying, k["outputs"]):
            assert value.shape == (4,) + o["shape"]
            if not np.array_equal(at_two[0], at_two[1]):  # an output that depends on q
                assert np.isnan(value).any(), k["name"]
        results(k, f(nan[0], *extra(nan[0])))


@pytest.mark.parametrize("name", [n for n in ("ur5", "ur5_simd") if n in MODULES])
def test_n_configurations_are_computed_without_the_gil(name):
    """While one thread evaluates many configurations, another runs Python code."""
    m = module(name)
    f = m.pose_and_jacobian_tool0
    q = np.random.default_rng(1).uniform(-3, 3, (100_000, m.dof))
    started, done = threading.Event(), threading.Event()
    call = []

    def evaluate():
        started.set()
        begin = time.perf_counter()
        f(q)
        call.extend((begin, time.perf_counter()))
        done.set()

    worker = threading.Thread(target=evaluate)
    interval = sys.getswitchinterval()
    sys.setswitchinterval(1e-5)  # the threads take turns at Python code every 10 µs
    try:
        worker.start()
        started.wait()
        seen = []
        while not done.is_set():
            seen.append(time.perf_counter())
        worker.join()
    finally:
        sys.setswitchinterval(interval)
    # Holding the GIL, the worker would let this loop run for a turn at most while its call lasts.
    during = [t for t in seen if call[0] < t < call[1]]
    assert during and during[-1] - during[0] > 0.5 * (call[1] - call[0]), (len(during), call)
