"""bench: the Python package's cost per call, scalar and per element of a batch.

Run, with the package installed as the README says (a venv v):
  v/bin/python src/bench/bench.py [--n 100000] [--repeat 7]

Each figure is the median of --repeat timings (each over enough calls to
last about 0.1 s, or one batch of --n elements), in nanoseconds per call or
per element. The goals: a scalar arched_terms() or matrix() within 1 us; in a
batch of 100k, matrix() within 100 ns and accelerations() within 300 ns per
element. build/bin/pfam-bench prints the C library's own figures. A benchmark,
not a test: it always exits 0 unless the package fails.
"""

import argparse
import statistics
import time

import numpy as np

import parafoil_am as pfam


def per_call(fn, repeat, target=0.1):
    """median ns per call of fn()"""
    n = 1
    while True:  # calls per timing: about target seconds
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        dt = time.perf_counter() - t0
        if dt > target / 4 or n > 1 << 24:
            break
        n *= 4
    n = max(1, int(n * target / max(dt, 1e-9)))
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        times.append((time.perf_counter() - t0) / n)
    return 1e9 * statistics.median(times)


def per_element(fn, n, repeat):
    """median ns per element of one batch call fn() over n elements"""
    fn()  # warm up (page faults of the first results)
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return 1e9 * statistics.median(times) / n


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, default=100000, help="batch size [100000]")
    ap.add_argument("--repeat", type=int, default=7, help="timings per figure [7]")
    a = ap.parse_args()
    n, rep = a.n, a.repeat

    canopy = pfam.Canopy(3.0, 1.0, 0.15, 2.5, 0.611)
    terms = pfam.arched_terms(canopy)
    o, o_np = (0.0, 0.0, 0.5), np.array([0.0, 0.0, 0.5])
    A = pfam.matrix(terms, 1.225, o)
    R = pfam.rigid_matrix(9.0, (0.0, 0.0, 0.3), np.diag([2.0, 1.5, 1.1]))
    v, w, zero, f, g = (9.0, 0.1, 2.5), (0.05, -0.02, 0.1), (0.0, 0.0, 0.0), \
        (1.0, 2.0, 80.0), (0.1, 0.5, -0.2)
    v_np, w_np = np.array(v), np.array(w)

    rng = np.random.default_rng(1)
    spans = rng.uniform(2.9, 3.1, n)
    batch_canopy = pfam.Canopy(spans, 1.0, 0.15, 2.5, 0.611)
    bt = pfam.arched_terms(batch_canopy)
    bo = rng.normal(size=(n, 3)) * 0.1
    bA = pfam.matrix(bt, 1.225, bo)
    bv = np.asarray(v) + rng.normal(size=(n, 3))
    bw = np.asarray(w) + 0.1 * rng.normal(size=(n, 3))

    rows = [
        ("scalar arched_terms(canopy)", per_call(lambda: pfam.arched_terms(canopy), rep), 1000),
        ("scalar matrix(terms, rho, o tuple)", per_call(lambda: pfam.matrix(terms, 1.225, o),
                                                       rep), 1000),
        ("scalar matrix(terms, rho, o array)", per_call(lambda: pfam.matrix(terms, 1.225, o_np),
                                                       rep), 1000),
        ("scalar translate(A, d)", per_call(lambda: pfam.translate(A, o), rep), None),
        ("scalar accelerations(...) tuples", per_call(
            lambda: pfam.accelerations(R, A, v, w, zero, f, g, True), rep), None),
        ("scalar accelerations(...) arrays", per_call(
            lambda: pfam.accelerations(R, A, v_np, w_np, zero, f, g, True), rep), None),
        (f"batch {n}: arched_terms, per element",
         per_element(lambda: pfam.arched_terms(batch_canopy), n, rep), None),
        (f"batch {n}: matrix, per element",
         per_element(lambda: pfam.matrix(bt, 1.225, bo), n, rep), 100),
        (f"batch {n}: translate, per element",
         per_element(lambda: pfam.translate(bA, bo), n, rep), None),
        (f"batch {n}: nonlinear, per element",
         per_element(lambda: pfam.nonlinear(bA, bv, bw), n, rep), None),
        (f"batch {n}: accelerations, per element",
         per_element(lambda: pfam.accelerations(R, bA, bv, bw, zero, f, g, True), n, rep), 300),
    ]
    print(f"parafoil_am {pfam.version()}, numpy {np.__version__}: median of {rep} timings")
    width = max(len(r[0]) for r in rows)
    for name, ns, goal in rows:
        verdict = "" if goal is None else (f"  (goal <= {goal} ns: "
                                           f"{'met' if ns <= goal else 'NOT met'})")
        print(f"  {name:<{width}}  {ns:8.1f} ns{verdict}")


if __name__ == "__main__":
    main()
