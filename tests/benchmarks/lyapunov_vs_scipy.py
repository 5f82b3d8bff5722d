#!/usr/bin/env python3
"""The Lyapunov solve of eq14 (andi::linalg::solve_lyapunov_positive_definite) beside SciPy's
scipy.linalg.solve_continuous_lyapunov (LAPACK's dgees and dtrsyl: Bartels-Stewart), for the
same sizes, in one run of this script, so that both see the same machine load (issue 19).

The andi figures are BM_LyapunovSolve of tests/benchmarks (Google Benchmark: the median CPU time
of the repetitions); the SciPy figures are the median CPU time (time.process_time) of as many
repetitions, each timing a loop long enough to last about 0.2 s. The matrices are drawn the same
way, not with the same bits: A with entries uniform in [-1, 1], shifted so that its rightmost
eigenvalue lies at -0.5 (tests/support/random.hpp, random_hurwitz), Q symmetric positive definite
with eigenvalues uniform in [1, 11] (random_spd). Both solve A^T P + P A = -Q; the residual
ratio ||A^T P + P A + Q||_F / (eps ||A||_F ||P||_F) is printed beside each time.

Needs python3-numpy and python3-scipy (Debian: apt-get install python3-scipy; run it with Debian's
/usr/bin/python3 when another python3 comes first on PATH). BLAS runs on one thread, as the
andi solver does. Usage:
  tests/benchmarks/lyapunov_vs_scipy.py [--benchmarks build/release/tests/benchmarks/andi_benchmarks]
                                        [--sizes 10,100,200] [--repetitions 5]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time


def andi_times(binary, sizes, repetitions):
    """Median CPU time in microseconds and the residual ratio per size, from Google Benchmark."""
    pattern = "BM_LyapunovSolve/(" + "|".join(str(n) for n in sizes) + ")$"
    out = subprocess.run(
        [binary, "--benchmark_filter=" + pattern, "--benchmark_format=json",
         "--benchmark_repetitions=%d" % repetitions, "--benchmark_report_aggregates_only=true"],
        check=True, capture_output=True, text=True).stdout
    result = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        n = int(b["run_name"].split("/")[1])
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        result[n] = (b["cpu_time"] * scale, b.get("residual_ratio", float("nan")))
    return result


def scipy_times(sizes, repetitions):
    # One thread, as the andi solver: a threaded BLAS would add its threads' CPU time.
    for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[name] = "1"
    import numpy as np
    from scipy.linalg import solve_continuous_lyapunov

    rng = np.random.default_rng(20080601)
    result = {}
    for n in sizes:
        A = rng.uniform(-1.0, 1.0, (n, n))
        A -= (np.linalg.eigvals(A).real.max() + 0.5) * np.eye(n)
        Qm, _ = np.linalg.qr(rng.uniform(-1.0, 1.0, (n, n)))
        Q = Qm @ np.diag(1.0 + 10.0 * rng.uniform(0.0, 1.0, n)) @ Qm.T
        # scipy solves A X + X A^H = Q; eq14 is A^T P + P A = -Q: pass A^T and -Q.
        P = solve_continuous_lyapunov(A.T, -Q)
        start = time.process_time()
        loops = 0
        while time.process_time() - start < 0.05:
            solve_continuous_lyapunov(A.T, -Q)
            loops += 1
        loops = max(1, int(loops * 4))
        samples = []
        for _ in range(repetitions):
            t0 = time.process_time()
            for _ in range(loops):
                solve_continuous_lyapunov(A.T, -Q)
            samples.append((time.process_time() - t0) / loops * 1e6)
        residual = np.linalg.norm(A.T @ P + P @ A + Q) / (np.finfo(float).eps * np.linalg.norm(A) * np.linalg.norm(P))
        result[n] = (statistics.median(samples), residual)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--benchmarks", default="build/release/tests/benchmarks/andi_benchmarks",
                        help="the andi_benchmarks executable (default: %(default)s)")
    parser.add_argument("--sizes", default="10,100,200", help="comma-separated n (default: %(default)s)")
    parser.add_argument("--repetitions", type=int, default=5, help="repetitions per size (default: %(default)s)")
    args = parser.parse_args()
    try:
        sizes = [int(s) for s in args.sizes.split(",")]
    except ValueError:
        parser.error("--sizes: '%s' is not a comma-separated list of whole numbers" % args.sizes)
    if args.repetitions < 1:
        parser.error("--repetitions must be at least 1")
    try:
        import scipy  # noqa: F401
    except ImportError:
        print("lyapunov_vs_scipy: SciPy is not installed (Debian: apt-get install python3-scipy)", file=sys.stderr)
        return 2
    andi = andi_times(args.benchmarks, sizes, args.repetitions)
    missing = [n for n in sizes if n not in andi]
    if missing:
        print("lyapunov_vs_scipy: %s has no BM_LyapunovSolve for n = %s (its sizes: 2, 5, 10, 50, 100, 200)"
              % (args.benchmarks, ", ".join(str(n) for n in missing)), file=sys.stderr)
        return 2
    scipy_result = scipy_times(sizes, args.repetitions)
    print("| n | andi (us, CPU) | SciPy (us, CPU) | andi / SciPy | andi residual ratio | SciPy residual ratio |")
    print("|---|---|---|---|---|---|")
    for n in sizes:
        a, ar = andi[n]
        s, sr = scipy_result[n]
        print("| %d | %.4g | %.4g | %.2f | %.3g | %.3g |" % (n, a, s, a / s, ar, sr))
    return 0


if __name__ == "__main__":
    sys.exit(main())
