#!/usr/bin/env python3
"""The UR5's pose and Jacobian from Python: N = 1,000 and 100,000 configurations at once through the generated modules,
against the same batch function called from C++ (kingen_batch_timer), one call's overhead, and the standard DH table
vectorised with NumPy as a user writes it. A timing, not a test: python3 bench/python_batch.py [BUILD_DIR].

It needs the bench targets bench_ur5_python, bench_ur5_simd_python and kingen_batch_timer built in BUILD_DIR
(default build/); each figure is the best of 40 runs (10 for the single calls and NumPy), C++ and Python taking turns."""
import pathlib
import subprocess
import sys
import time

import numpy as np

N = 100_000
REPEATS = 40  # runs of each, in ROUNDS turns
ROUNDS = 10
build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build").resolve()
sys.path.insert(0, str(build / "bench" / "python"))
import ur5  # noqa: E402
import ur5_simd  # noqa: E402

# specs/ur5.yaml's standard DH table.
D = np.array([0.089159, 0, 0, 0.10915, 0.09465, 0.0823])
A = np.array([0, -0.425, -0.39225, 0, 0, 0])
ALPHA = np.array([np.pi / 2, 0, 0, np.pi / 2, -np.pi / 2, 0])


def numpy_dh_pose_and_jacobian(q):
    """H of the tool and its geometric Jacobian, the DH transforms chained with matmul, vectorised over q's rows."""
    n = len(q)
    T = np.broadcast_to(np.eye(4), (n, 4, 4))
    origins, axes = [T[:, :3, 3]], [T[:, :3, 2]]
    for i in range(6):
        ct, st = np.cos(q[:, i]), np.sin(q[:, i])
        ca, sa = np.cos(ALPHA[i]), np.sin(ALPHA[i])
        link = np.zeros((n, 4, 4))
        link[:, 0, 0], link[:, 0, 1], link[:, 0, 2], link[:, 0, 3] = ct, -st * ca, st * sa, A[i] * ct
        link[:, 1, 0], link[:, 1, 1], link[:, 1, 2], link[:, 1, 3] = st, ct * ca, -ct * sa, A[i] * st
        link[:, 2, 1], link[:, 2, 2], link[:, 2, 3] = sa, ca, D[i]
        link[:, 3, 3] = 1
        T = T @ link
        origins.append(T[:, :3, 3])
        axes.append(T[:, :3, 2])
    J = np.empty((n, 6, 6))
    for i in range(6):
        J[:, :3, i] = np.cross(axes[i], T[:, :3, 3] - origins[i])
        J[:, 3:, i] = axes[i]
    return T, J


def best(f, repeats):
    """The best of `repeats` runs of f, in seconds."""
    times = []
    for _ in range(repeats):
        begin = time.perf_counter()
        f()
        times.append(time.perf_counter() - begin)
    return min(times)


def cpp_times(n):
    """kingen_batch_timer's best times at n configurations, ns per configuration, by its names."""
    out = subprocess.run([str(build / "bench" / "kingen_batch_timer"), str(n), str(REPEATS // ROUNDS)],
                         capture_output=True, text=True, check=True).stdout
    return {name: float(value.split()[0]) for name, value in
            (line.split(" ", 1) for line in out.splitlines() if line.endswith("ns/config"))}


def measure(n):
    """Every contender's best time at n configurations (ns per configuration), C++ and Python taking turns so that a
    change in the machine's load weighs on both alike; and one Python call's time (ns)."""
    q = np.random.default_rng(1).uniform(-np.pi, np.pi, (n, 6))
    rows = list(q[:10_000])
    t = {}
    for _ in range(ROUNDS):
        for name, value in cpp_times(n).items():
            t[name] = min(t.get(name, np.inf), value)
        for name, f, repeats in [("python_simd", lambda: ur5_simd.pose_and_jacobian_tool0(q), REPEATS // ROUNDS),
                                 ("python", lambda: ur5.pose_and_jacobian_tool0(q), REPEATS // ROUNDS),
                                 ("numpy", lambda: numpy_dh_pose_and_jacobian(q), 1)]:
            t[name] = min(t.get(name, np.inf), best(f, repeats) / n * 1e9)
        single = best(lambda: [ur5.pose_and_jacobian_tool0(x) for x in rows], 1) / len(rows) * 1e9
        t["single"] = min(t.get("single", np.inf), single)
    return t


def main():
    q = np.random.default_rng(1).uniform(-np.pi, np.pi, (N, 6))
    H, J = ur5_simd.pose_and_jacobian_tool0(q)
    H_np, J_np = numpy_dh_pose_and_jacobian(q)
    deviation = max(np.abs(H - H_np).max(), np.abs(J - J_np).max())
    sizes = (1_000, N)
    t = {n: measure(n) for n in sizes}
    rows = [("C++    ur5_simd::pose_and_jacobian_tool0_batch, into std::vector", "batch_pose_and_jacobian"),
            ("C++    the same into memory advised as huge pages, as NumPy's is", "batch_pose_and_jacobian_huge_pages"),
            ("Python ur5_simd.pose_and_jacobian_tool0(q), q (N, 6)", "python_simd"),
            ("C++    ur5::pose_and_jacobian_tool0, one after another", "scalar_pose_and_jacobian"),
            ("Python ur5.pose_and_jacobian_tool0(q), q (N, 6)", "python"),
            ("NumPy  the standard DH table, vectorised over N", "numpy")]
    print(f"UR5 pose and Jacobian, ns per configuration, best of {REPEATS} runs (NumPy {ROUNDS})")
    print(f"{'':66}" + "".join(f"{'N = ' + str(n):>12}" for n in sizes))
    for label, key in rows:
        print(f"{label:66}" + "".join(f"{t[n][key]:12.1f}" for n in sizes))
    ratios = [("Python ur5_simd / the C++ batch call (std::vector)", "python_simd", "batch_pose_and_jacobian"),
              ("Python ur5_simd / the C++ batch call (huge pages)", "python_simd", "batch_pose_and_jacobian_huge_pages"),
              ("Python ur5 / the C++ loop", "python", "scalar_pose_and_jacobian"),
              ("NumPy / Python ur5_simd", "numpy", "python_simd"),
              ("NumPy / Python ur5", "numpy", "python")]
    for label, a, b in ratios:
        print(f"{label:66}" + "".join(f"{t[n][a] / t[n][b]:12.2f}" for n in sizes))
    single = min(t[n]["single"] for n in sizes)
    kernel = min(t[n]["scalar_pose_and_jacobian"] for n in sizes)
    print(f"one call ur5.pose_and_jacobian_tool0(q[i]): {single / 1e3:.2f} us, {(single - kernel) / 1e3:.2f} us over "
          f"the kernel's {kernel:.0f} ns; the NumPy DH results deviate from kingen's by {deviation:.1e} at most")


if __name__ == "__main__":
    main()
