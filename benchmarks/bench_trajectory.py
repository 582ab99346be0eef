"""Benchmark (NOT a test): whole flights of many launches, side by side.

Runs in one process, on the same launches (alpha = g = 1, still air, an
``n x n`` grid of launch angles 10..80 degrees and speeds v0/v_t = 0.5..3,
integrated to t = 1.5 at rtol 1e-12):

* this project's batch ``QuadraticDrag.trajectory`` (continuation of the
  series by re-expansion, one vectorized pass over all launches);
* scipy ``solve_ivp(method="DOP853", rtol=1e-12, atol=1e-14)`` on the original
  equations, launch by launch, on an evenly spaced subsample (its time per
  trajectory is extrapolated; the agreement of the others is checked on it);
* heyoka.py ``taylor_adaptive_batch`` (SIMD batch mode, batch sizes 4 and 8,
  tol 1e-12), if it is importable (``pip install heyoka``; a benchmark-only
  dependency), with the JIT compile time excluded from the timing and reported;
* at 30 digits, for the launch v0 = 1, 60 degrees at t = 1.5 and 3:
  ``trajectory(t, rtol=1e-25, dps=30)`` against mpmath's ``odefun``.

Timings are wall-clock, repeated ``--repeat`` times; the table gives the
minimum (the least disturbed run: the machine is shared) and the spread
(median, maximum).  CPU time of the process is shown as well.

    python benchmarks/bench_trajectory.py                 # the full benchmark
    python benchmarks/bench_trajectory.py --grid 30 --repeat 3 --no-mp   # quick
"""
from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

# One core for every contender: heyoka's batch mode and scipy's DOP853 run on one
# thread, and numpy's BLAS would otherwise start a second thread for the small
# matrix product of each step of this package, which gains no wall time here and
# doubles the CPU time.  Must be set before numpy is imported; override with
# OPENBLAS_NUM_THREADS=2 python benchmarks/bench_trajectory.py.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import mpmath  # noqa: E402
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import drag_series as ds  # noqa: E402

T_END = 1.5
RTOL = 1e-12


def launches(n: int):
    """The n x n grid of launches (angles 10..80 degrees, v0 = 0.5..3)."""
    angle, speed = np.meshgrid(np.linspace(10.0, 80.0, n), np.linspace(0.5, 3.0, n))
    return ds.QuadraticDrag.from_launch(speed.ravel(), angle.ravel())


def timed(fn, repeat: int):
    """Run ``fn`` ``repeat`` times; wall and CPU times of each run, last result."""
    wall, cpu, result = [], [], None
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        result = fn()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return wall, cpu, result


def deviation(got, want):
    """max |got - want| / max(1, |want|) over all entries."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    return float(np.max(np.abs(got - want) / np.maximum(1.0, np.abs(want))))


# -- the contenders ------------------------------------------------------------
def run_ours(problem):
    x, y, vx, vy = problem.trajectory(T_END, rtol=RTOL)
    return np.stack([x, y, vx, vy])


def dop853_rhs(t, s):
    """The original equations (alpha = g = 1, still air), written plainly."""
    vx, vy = s[2], s[3]
    speed = math.hypot(vx, vy)
    return [vx, vy, -speed * vx, -speed * vy - 1.0]


def run_dop853(vx0, vy0):
    out = np.empty((4, vx0.size))
    for i in range(vx0.size):
        sol = solve_ivp(dop853_rhs, (0.0, T_END), [0.0, 0.0, vx0[i], vy0[i]],
                        method="DOP853", rtol=RTOL, atol=1e-14)
        if not sol.success:
            raise RuntimeError(sol.message)
        out[:, i] = sol.y[:, -1]
    return out


def heyoka_integrator(batch_size: int):
    """A heyoka batch integrator of the original equations and its compile time."""
    import heyoka as hy
    x, y, vx, vy = hy.make_vars("x", "y", "vx", "vy")
    speed = hy.sqrt(vx ** 2 + vy ** 2)
    system = [(x, vx), (y, vy), (vx, -speed * vx), (vy, -speed * vy - 1.0)]
    w0 = time.perf_counter()
    ta = hy.taylor_adaptive_batch(system, np.zeros((4, batch_size)), tol=RTOL)
    return ta, time.perf_counter() - w0


def run_heyoka(ta, vx0, vy0, t_end=None, steps=None):
    """All launches through heyoka's batch integrator, ``B`` at a time; with a
    list ``steps``, the number of steps of every lane is appended to it."""
    B = ta.batch_size
    M = vx0.size
    if M % B:
        raise ValueError(f"the number of launches {M} is not a multiple of {B}")
    t_end = T_END if t_end is None else t_end
    out = np.empty((4, M))
    zeros = np.zeros(B)
    for i in range(0, M, B):
        ta.set_time(0.0)
        ta.state[:] = [zeros, zeros, vx0[i:i + B], vy0[i:i + B]]
        ta.propagate_until(t_end)
        out[:, i:i + B] = ta.state
        if steps is not None:
            steps.extend(r[3] for r in ta.propagate_res)
    return out


# -- report --------------------------------------------------------------------
def row(name, wall, cpu, count, extra=""):
    """Print one line of the table; return (min wall, min cpu) per trajectory [us]."""
    per = [w / count * 1e6 for w in wall]
    per_cpu = min(cpu) / count * 1e6
    print(f"  {name:<34s} {min(per):10.2f} {statistics.median(per):9.2f} {max(per):9.2f}"
          f" {per_cpu:9.2f}  {extra}")
    return np.array([min(per), per_cpu])


def verdict(name, ratio, target):
    """A target line: ratios from the minimum wall time and from the CPU time."""
    met = "MET" if min(ratio) >= target else ("MET (cpu only)" if ratio[1] >= target else "MISSED")
    print(f"  {name:<38s} {ratio[0]:8.2f}x wall {ratio[1]:8.2f}x cpu   {met}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--grid", type=int, default=100, help="n for the n x n grid (default 100)")
    ap.add_argument("--repeat", type=int, default=5, help="repetitions (default 5)")
    ap.add_argument("--subsample", type=int, default=200,
                    help="launches integrated by DOP853 (default 200)")
    ap.add_argument("--mp-repeat", type=int, default=2, help="repetitions at 30 digits")
    ap.add_argument("--no-mp", action="store_true", help="skip the 30-digit comparison")
    ap.add_argument("--accuracy", type=int, default=40,
                    help="launches checked against 30-digit solutions (default 40)")
    args = ap.parse_args(argv)

    problem = launches(args.grid)
    M = problem.batch_shape[0]
    vx0, vy0 = problem.ux0, problem.uy0
    sub = np.linspace(0, M - 1, min(args.subsample, M)).round().astype(int)
    print(f"{M} launches to t = {T_END}, rtol = {RTOL:g}; load average "
          f"{os.getloadavg()[0]:.2f} on {os.cpu_count()} CPUs; "
          f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}")
    print(f"  {'per trajectory [us]':<34s} {'min':>10s} {'median':>9s} {'max':>9s}"
          f" {'cpu min':>9s}  notes")

    run_ours(launches(4))   # warm-up (imports, first numpy calls)
    wall, cpu, ours = timed(lambda: run_ours(problem), args.repeat)
    t_ours = row("drag_series trajectory (batch)", wall, cpu, M)
    our_steps = np.mean([len(tk) - 1 for tk in ds.continuation.step_times(problem, T_END, RTOL)])
    print(f"  {'':<34s} {our_steps:.1f} steps per launch, order "
          f"{ds.continuation.resolvent_order(RTOL)}")

    wall, cpu, ref = timed(lambda: run_dop853(vx0[sub], vy0[sub]), args.repeat)
    t_dop = row(f"scipy DOP853 ({sub.size} launches)", wall, cpu, sub.size)
    dev_ours = deviation(ours[:, sub], ref)

    results = {}
    try:
        import heyoka  # noqa: F401
        have_heyoka = True
    except ImportError:
        have_heyoka = False
        print("  heyoka.py is not importable: skipped (pip install heyoka)")
    if have_heyoka:
        for B in (4, 8):
            ta, compile_time = heyoka_integrator(B)
            run_heyoka(ta, vx0[:B], vy0[:B])   # warm-up
            wall, cpu, hy_out = timed(lambda: run_heyoka(ta, vx0, vy0), args.repeat)
            results[B] = row(f"heyoka taylor_adaptive_batch({B})", wall, cpu, M,
                             f"compile {compile_time:.2f} s (excluded)")
            results[f"dev{B}"] = deviation(hy_out[:, sub], ref)
            results[f"out{B}"] = hy_out
            # its Python loop over batches alone (t_end = 1e-9), and its steps
            w_loop, _, _ = timed(lambda: run_heyoka(ta, vx0, vy0, t_end=1e-9), args.repeat)
            steps = []
            run_heyoka(ta, vx0, vy0, steps=steps)
            print(f"  {'':<34s} loop overhead {min(w_loop) / M * 1e6:.2f} us per trajectory,"
                  f" {np.mean(steps):.1f} steps per lane")
            results[f"ours_vs{B}"] = deviation(ours, hy_out)

    # accuracy: every contender against 30-digit solutions on a smaller subsample
    acc = sub[:: max(1, sub.size // args.accuracy)]
    exact = np.empty((4, acc.size))
    with mpmath.workdps(30):
        for j, i in enumerate(acc):
            one = problem.launch(int(i))
            exact[:, j] = [float(c) for c in one.trajectory(T_END, rtol=1e-25, dps=30)]
    where = np.searchsorted(sub, acc)
    print(f"accuracy at t = 1.5 against 30-digit solutions ({acc.size} launches; the package's "
          f"dps=30 path, checked against mpmath odefun in the tests), max over x, y, vx, vy:")
    print(f"  drag_series {deviation(ours[:, acc], exact):.1e}   "
          f"DOP853 {deviation(ref[:, where], exact):.1e}" +
          "".join(f"   heyoka({B}) {deviation(results[f'out{B}'][:, acc], exact):.1e}"
                  for B in (4, 8) if B in results))

    # the same algorithm compiled (benchmark-only experiment, numba_resolvent.py)
    try:
        import numba_resolvent
    except ImportError:
        numba_resolvent = None
        print("  numba is not importable: the compiled transcription is skipped "
              "(pip install numba)")
    if numba_resolvent is not None:
        numba_resolvent.trajectory_end(launches(4), T_END, RTOL)   # JIT (cached)
        wall, cpu, nb_out = timed(lambda: numba_resolvent.trajectory_end(problem, T_END, RTOL),
                                  args.repeat)
        results["numba"] = row("numba transcription (experiment)", wall, cpu, M,
                               f"vs package {deviation(nb_out, ours):.0e}, "
                               f"vs 30 digits {deviation(nb_out[:, acc], exact):.1e}")

    print("agreement (max |a - b| / max(1, |b|) over x, y, vx, vy at t = 1.5):")
    print(f"  drag_series vs DOP853 (subsample): {dev_ours:.1e}")
    for B in (4, 8):
        if B in results:
            print(f"  heyoka({B}) vs DOP853 (subsample): {results[f'dev{B}']:.1e};"
                  f"  drag_series vs heyoka({B}) (all): {results[f'ours_vs{B}']:.1e}")

    print("targets (their time / ours, per trajectory):")
    verdict(">= 100x faster than DOP853", t_dop / t_ours, 100)
    for B in (4, 8):
        if B in results:
            verdict(f">= 1x heyoka batch {B} (as fast)", results[B] / t_ours, 1)
    if "numba" in results:
        print(f"  (the compiled transcription against heyoka batch 8: "
              f"{results[8][0] / results['numba'][0]:.2f}x wall)" if 8 in results else "")
    print(f"  agreement with DOP853 <= 1e-9: {dev_ours:.1e}  "
          f"{'MET' if dev_ours <= 1e-9 else 'MISSED'}")

    if not args.no_mp:
        single = ds.QuadraticDrag.from_launch(1.0, 60.0)
        t = np.array([1.5, 3.0])
        single.trajectory(0.1, rtol=1e-25, dps=30)   # warm-up
        wall, cpu, mine = timed(lambda: single.trajectory(t, rtol=1e-25, dps=30),
                                args.mp_repeat)
        w_mp, c_mp, sol = timed(lambda: ds.reference.solve(single, t, method="mpmath", dps=30),
                                args.mp_repeat)
        with mpmath.workdps(30):
            dev = max(abs(a - b) for c, name in zip(mine, ("x", "y", "vx", "vy"))
                      for a, b in zip(c, sol.mp[name]))
        print("30 digits, v0 = 1, 60 degrees, t = 1.5 and 3 [s]:")
        print(f"  drag_series trajectory(dps=30, rtol=1e-25): min {min(wall):.3f} "
              f"median {statistics.median(wall):.3f} max {max(wall):.3f} cpu min {min(cpu):.3f}")
        print(f"  mpmath odefun (dps=30):                     min {min(w_mp):.3f} "
              f"median {statistics.median(w_mp):.3f} max {max(w_mp):.3f} cpu min {min(c_mp):.3f}")
        print(f"  agreement: {mpmath.nstr(dev, 3)}")
        verdict(">= 10x faster than odefun", np.array([min(w_mp) / min(wall),
                                                       min(c_mp) / min(cpu)]), 10)
    print(f"load average at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
