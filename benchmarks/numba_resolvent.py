"""Benchmark-only experiment (NOT part of the package): the float64 step of
``drag_series.continuation.ResolventStepper`` transcribed to numba.

The package runs on numpy only (its dependencies are fixed); this script answers
how fast the same algorithm is when compiled: the resolvent's recurrence, the
step-size bounds, the node values by the same matrix ``B`` and the Gauss-Legendre
weights (taken from a ``ResolventStepper``), the work queue of lanes.  Loops run
over the lanes innermost so that LLVM vectorizes them.  Needs ``pip install numba``
(not in requirements.txt); ``bench_trajectory.py`` uses it when it is importable.
Results agree with ``QuadraticDrag.trajectory`` to rounding (checked there).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _march(ux0, uy0, t_end, alpha, g, N, K, B, wts, rtol, safety, c_K, L):
    M = ux0.size
    out = np.empty((4, M))
    W = np.empty((N + 2, L))
    S = np.empty((N + 1, L))
    D = np.empty(((N + 1) // 2 + 1, L))
    H = np.empty((N + 2, L))
    V = np.empty((2 * K + 2, L))
    x, y, t = np.zeros(L), np.zeros(L), np.zeros(L)
    ux, uy = np.ones(L), np.zeros(L)
    s0, h, acc, p = np.empty(L), np.empty(L), np.empty(L), np.empty(L)
    last = np.zeros(L, np.bool_)
    lane = np.full(L, -1)
    ag = -alpha * g
    vt = math.sqrt(g / alpha)
    lb0 = math.log(rtol) - math.log(N)
    lb1 = math.log(rtol) - math.log(N + 1)
    ls = math.log(safety)
    top = (N - 1) // 2
    nxt = 0
    active = 0
    for j in range(L):
        if nxt < M:
            lane[j] = nxt
            ux[j], uy[j] = ux0[nxt], uy0[nxt]
            nxt += 1
            active += 1
    while active > 0:
        # the resolvent's coefficients omega_0 .. omega_{N+1}
        for j in range(L):
            s = math.sqrt(ux[j] * ux[j] + uy[j] * uy[j])
            s0[j] = s
            W[0, j] = uy[j] / s
            W[1, j] = -g / s
            S[0, j] = 1.0
            W[2, j] = 0.5 * ag
        for n in range(1, N):
            half = (n - 1) // 2
            c = ag / ((n + 1) * (n + 2))
            for j in range(L):
                acc[j] = 0.0
            for k in range(half + 1):
                for j in range(L):
                    acc[j] += W[k, j] * W[n - k, j]
            for k in range(1, half + 1):
                for j in range(L):
                    acc[j] -= S[k, j] * S[n - k, j]
            if n % 2 == 0:
                for j in range(L):
                    acc[j] += D[n // 2, j]
            for j in range(L):
                S[n, j] = acc[j]
                W[n + 2, j] = c * acc[j]
            if n <= top:
                for j in range(L):
                    D[n, j] = 0.5 * (W[n, j] * W[n, j] - acc[j] * acc[j])
        # step size: the series bound and the quadrature bound
        for j in range(L):
            a0 = math.log(abs(W[1, j]) + 1e-300)
            a1 = math.log(abs(W[N, j]) + 1e-300)
            a2 = math.log(abs(W[N + 1, j]) + 1e-300)
            b = min((lb0 + a0 - a1) / (N - 1), (lb1 + a0 - a2) / N) + ls
            hh = min(math.exp(b), c_K / (alpha * (s0[j] + vt)))
            rem = t_end - t[j]
            last[j] = hh >= rem
            h[j] = rem if last[j] else hh
        # node values: H = omega_n h^n, V = B @ H
        for j in range(L):
            H[0, j] = W[0, j]
            p[j] = h[j]
        for n in range(1, N + 2):
            for j in range(L):
                H[n, j] = W[n, j] * p[j]
                p[j] *= h[j]
        for r in range(2 * K + 2):
            for j in range(L):
                V[r, j] = 0.0
            for n in range(N + 2):
                bb = B[r, n]
                for j in range(L):
                    V[r, j] += bb * H[n, j]
        for j in range(L):
            acc[j] = 0.0
            p[j] = 0.0
        for q in range(K):
            wq = wts[q]
            for j in range(L):
                rr = 1.0 / V[K + 1 + q, j]
                acc[j] += wq * rr
                p[j] += wq * V[q, j] * rr
        for j in range(L):
            gt = -g * h[j]
            beta = ux[j] / s0[j]
            x[j] += gt * h[j] * beta * acc[j]
            y[j] += gt * h[j] * p[j]
            gR = gt / V[2 * K + 1, j]
            ux[j] = gR * beta
            uy[j] = gR * V[K, j]
            t[j] += h[j]
        # the work queue
        for j in range(L):
            if lane[j] >= 0 and last[j]:
                i = lane[j]
                out[0, i], out[1, i], out[2, i], out[3, i] = x[j], y[j], ux[j], uy[j]
                x[j], y[j], t[j] = 0.0, 0.0, 0.0
                if nxt < M:
                    lane[j] = nxt
                    ux[j], uy[j] = ux0[nxt], uy0[nxt]
                    nxt += 1
                else:
                    lane[j] = -1
                    ux[j], uy[j] = 1.0, 0.0
                    active -= 1
            elif lane[j] < 0:
                t[j], ux[j], uy[j] = 0.0, 1.0, 0.0
    return out


def trajectory_end(problem, t_end: float, rtol: float = 1e-12, lanes: int = 64):
    """(x, y, vx, vy) of every launch of a still-air QuadraticDrag batch at t_end."""
    from drag_series import continuation as C
    if problem.fluid_velocity != (0.0, 0.0):
        raise ValueError("this experiment handles still air only")
    N = C.resolvent_order(rtol)
    st = C.ResolventStepper(problem.alpha, problem.g, (0.0, 0.0), N, rtol)
    ux0 = np.ascontiguousarray(np.asarray(problem.ux0, dtype=float).ravel())
    uy0 = np.ascontiguousarray(np.asarray(problem.uy0, dtype=float).ravel())
    return _march(ux0, uy0, float(t_end), float(problem.alpha), float(problem.g), N, st.K,
                  st.B, st.weights, rtol, C.SAFETY, st.quadrature_factor, lanes)
