# The closed-form IK kernels (ik_<frame>) of every module whose spec has them: the module binds each of the header's,
# with its constants; at poses of seeded configurations within the joint limits every solution is within the limits
# and reproduces the pose through the module's own pose kernel in the entries the kernel reads, and the configuration
# is among the solutions, with every 2*pi variant the limits allow; at a wrist singularity solutions are flagged
# singular; a pose out of reach gives none; bad arguments raise as the other kernels' do.
import itertools
import re

import numpy as np
import pytest

from conftest import IK, MODULES, MODULES_DIR, ik_kernels, module, same_bits

WITH_IK = [n for n in MODULES if ik_kernels(module(n))]
# Chains of bounded reach: a pose 1000 times as far out as one they reach is out of reach (the tower crane's rope
# has no length limit).
BOUNDED = [n for n in WITH_IK if n.split("_simd")[0] in ("ur5", "panda", "scara", "two_link_arm")]
CONFIGURATIONS = 200


def test_the_robots_with_ik_in_their_spec_have_ik_kernels():
    assert {"ur5", "panda", "ur5_simd", "panda_simd"} & set(MODULES) <= set(WITH_IK)


def header_ik(name):
    """The header's IK kernels: {name: (branches, max_solutions)}, in the order it defines them."""
    header = (MODULES_DIR / f"{name}.hpp").read_text()
    constants = dict(re.findall(r"inline constexpr int (ik_\w+) = (\d+);", header))
    kernels = re.findall(r"^template <class S, std::size_t N>\nint (ik_\w+)\(", header, re.M)
    return {k: (int(constants[k + "_branches"]), int(constants[k + "_max_solutions"])) for k in kernels}


@pytest.mark.parametrize("name", MODULES)
def test_every_ik_kernel_of_the_header_is_bound_with_its_constants(name):
    m = module(name)
    bound = {k["name"]: (k["branches"], k["max_solutions"]) for k in ik_kernels(m)}
    assert bound == header_ik(name)
    for k in ik_kernels(m):
        assert k["name"] == "ik_" + k["target"] and callable(getattr(m, k["name"]))
        assert set(k["free"]) <= set(m.joint_names)
        assert k["reads"] and all(0 <= r < 3 and 0 <= c < 4 for r, c in k["reads"])
        assert k["outputs"] == [{"name": "q", "rows": None, "cols": m.dof, "shape": (None, m.dof)}]
        assert (k["kind"], k["reports_singular"], k["batch"], k["takes_velocity"]) == (IK, True, None, False)


def within_limits(m, rng, count):
    """Seeded configurations inside the joint limits (and within [-pi, pi] where they are wider), 0.05 from each end."""
    lower, upper = np.maximum(m.lower_limits, -np.pi) + 0.05, np.minimum(m.upper_limits, np.pi) - 0.05
    return rng.uniform(lower, upper, (count, m.dof))


def parameter_sets(m):
    """None, and where the spec has parameters a Params with each 0.5 off the spec's value."""
    default = m.Params()
    attributes = [a for a in dir(default) if not a.startswith("_")]
    return [None] + ([m.Params(**{a: getattr(default, a) + 0.5 for a in attributes})] if attributes else [])


def solve(m, k, H, q, p=None):
    """k at H, the free joints' values taken from q."""
    free = [q[m.joint_names.index(j)] for j in k["free"]]
    return getattr(m, k["name"])(H, free, p) if k["free"] else getattr(m, k["name"])(H, p)


def wrapped(d):
    """Differences of angles into [-pi, pi)."""
    return (d + np.pi) % (2 * np.pi) - np.pi


@pytest.mark.parametrize("name", WITH_IK)
def test_every_solution_reproduces_the_pose_and_the_configuration_is_among_them(name):
    m = module(name)
    rng = np.random.default_rng(13)
    for k in ik_kernels(m):
        pose = getattr(m, "pose_" + k["target"])
        rows, cols = zip(*k["reads"])
        free = [m.joint_names.index(j) for j in k["free"]]
        for p in parameter_sets(m):
            for q in within_limits(m, rng, CONFIGURATIONS):
                H = pose(q, p)
                solutions, singular = solve(m, k, H, q, p)
                n = len(solutions)
                assert 1 <= n <= k["max_solutions"], (k["name"], q)
                assert solutions.shape == (n, m.dof) and solutions.dtype == np.float64
                assert singular.shape == (n,) and singular.dtype == np.bool_ and not singular.any()
                assert np.all(solutions >= m.lower_limits) and np.all(solutions <= m.upper_limits), (k["name"], q)
                assert np.array_equal(solutions[:, free], np.broadcast_to(q[free], (n, len(free))))
                error = np.abs(pose(solutions, p)[:, rows, cols] - H[rows, cols]).max()
                assert error < 1e-10, (k["name"], q, error)
                nearest = np.abs(wrapped(solutions - q)).max(axis=1).min()
                assert nearest < 1e-9, (k["name"], q, nearest)


@pytest.mark.parametrize("name", [n for n in ("ur5", "ur5_simd") if n in MODULES])
def test_every_2pi_variant_the_limits_allow_comes_back(name):
    """The UR5's joints are all revolute, within [-2 pi, 2 pi]: the solutions are those in (-pi, pi] with every shift
    by 2 pi of each joint that stays within its limits."""
    m = module(name)
    for q in within_limits(m, np.random.default_rng(16), 20):
        solutions, _ = m.ik_tool0(m.pose_tool0(q))
        principal = np.unique(np.round(-wrapped(-solutions), 9), axis=0)
        shifts = [[s for s in (-2 * np.pi, 0, 2 * np.pi) if lower <= x + s <= upper]
                  for row in principal for x, lower, upper in zip(row, m.lower_limits, m.upper_limits)]
        variants = [np.array(v) + row for i, row in enumerate(principal)
                    for v in itertools.product(*shifts[i * m.dof:(i + 1) * m.dof])]
        assert len(solutions) == len(variants) > m.kernels[-1]["branches"] == 8
        assert np.allclose(np.array(sorted(map(tuple, solutions))), np.array(sorted(map(tuple, variants))), atol=1e-8)


@pytest.mark.parametrize("name", [n for n in ("ur5", "ur5_simd") if n in MODULES])
def test_at_a_wrist_singularity_the_solutions_set_by_convention_are_flagged(name):
    m = module(name)
    H = m.pose_tool0([0.0, -1.0, 1.0, 0.0, 0.0, 0.0])  # q5 = 0: the axes of q2, q3, q4 and q6 parallel
    solutions, singular = m.ik_tool0(H)
    assert singular.any()
    assert np.abs(m.pose_tool0(solutions) - H).max() < 1e-10


@pytest.mark.parametrize("name", BOUNDED)
def test_a_pose_out_of_reach_has_no_solution(name):
    m = module(name)
    rng = np.random.default_rng(14)
    for k in ik_kernels(m):
        for q in within_limits(m, rng, 20):
            H = getattr(m, "pose_" + k["target"])(q)
            H[:3, 3] *= 1000
            solutions, singular = solve(m, k, H, q)
            assert solutions.shape == (0, m.dof) and singular.shape == (0,), k["name"]


@pytest.mark.parametrize("name", WITH_IK)
def test_nan_gives_no_solution_without_an_error(name):
    m = module(name)
    for k in ik_kernels(m):
        solutions, singular = solve(m, k, np.full((4, 4), np.nan), np.zeros(m.dof))
        assert solutions.shape == (0, m.dof) and singular.shape == (0,)


@pytest.mark.parametrize("name", WITH_IK)
def test_what_numpy_casts_safely_is_converted_and_results_are_new(name):
    m = module(name)
    q = within_limits(m, np.random.default_rng(15), 1)[0]
    for k in ik_kernels(m):
        H = getattr(m, "pose_" + k["target"])(q)
        expected = solve(m, k, H, q)
        for converted in (H.tolist(), np.asfortranarray(H), H.T.copy().T):
            assert all(map(same_bits, solve(m, k, converted, q), expected)), k["name"]
        single = H.astype(np.float32)
        assert all(map(same_bits, solve(m, k, single, q), solve(m, k, single.astype(np.float64), q)))
        rounded = np.rint(H * 4).astype(np.int32)
        assert all(map(same_bits, solve(m, k, rounded, q), solve(m, k, rounded.astype(np.float64), q)))
        first, second = solve(m, k, H, q), solve(m, k, H, q)
        for a, b in zip(first, second):
            assert a.flags["C_CONTIGUOUS"] and a.flags["OWNDATA"] and a.flags["WRITEABLE"]
            assert not np.shares_memory(a, b)


@pytest.mark.parametrize("name", WITH_IK)
def test_a_wrong_shape_or_type_raises_naming_the_expected_one(name):
    m = module(name)
    for k in ik_kernels(m):
        f, prefix = getattr(m, k["name"]), rf"{name}\.{k['name']}: "
        free = [np.zeros(len(k["free"]))] if k["free"] else []
        for shape in [(3, 4), (4,), (2, 4, 4), (), (4, 3)]:
            with pytest.raises(ValueError, match=prefix + r"H must have shape \(4, 4\), not " + re.escape(str(shape))):
                f(np.zeros(shape), *free)
        for value, what in [(np.zeros((4, 4), complex), "an array of complex128"), ("abc", "str"), (None, "NoneType")]:
            with pytest.raises(TypeError, match=prefix + r"H must be float64, or of a type NumPy casts to it safely, "
                                                r"of shape \(4, 4\); not " + re.escape(what)):
                f(value, *free)
        with pytest.raises(TypeError, match=prefix + rf"p must be a {name}\.Params or None, not dict"):
            f(np.eye(4), *free, {})
        if k["free"]:
            n = len(k["free"])
            for shape in [(n + 1,), (), (1, n)]:
                expected = prefix + rf"free must have shape \({n},\), not " + re.escape(str(shape))
                with pytest.raises(ValueError, match=expected):
                    f(np.eye(4), np.zeros(shape))
            with pytest.raises(TypeError, match=prefix + r"free must be float64"):
                f(np.eye(4), "abc")
            with pytest.raises(TypeError):
                f(np.eye(4))
