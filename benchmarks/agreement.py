"""Converged slip-zone quantities from the two independent methods, side by side.

Run ``python benchmarks/agreement.py``. For each edge angle and ``f`` it prints
``c/c0``, ``gamma`` and ``h0_hat`` from the Wiener-Hopf factorisation (default
method) and from the hp collocation, their relative differences, each method's
own error estimate, and the wall time of one solve.
"""

from __future__ import annotations

import argparse
import time

from slipzone.generator import eigen, solver


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--angles", type=float, nargs="+", default=[90.0, 85.0])
    parser.add_argument("--f", type=float, nargs="+", default=[-0.40, -0.45, -0.50, -0.53])
    parser.add_argument("--hp-degree", type=int, default=14)
    args = parser.parse_args(argv)
    print(f"{'phi':>5} {'f':>6} {'method':>11} {'c/c0':>16} {'gamma':>16} {'h0_hat':>16} {'est.err':>8} {'time':>8}")
    for phi in args.angles:
        g_I = eigen.williams(phi).g_I
        for f in args.f:
            if f <= -g_I:
                print(f"{phi:5.1f} {f:6.3f}  adhered (|f| >= g_I = {g_I:.4f})")
                continue
            rows = []
            for method, n in (("wiener-hopf", None), ("hp", args.hp_degree)):
                t0 = time.perf_counter()
                s = solver.solve(f, phi, method=method, n=n)
                rows.append((method, s, time.perf_counter() - t0))
            for method, s, dt in rows:
                print(f"{phi:5.1f} {f:6.3f} {method:>11} {s.c_ratio:16.12f} {s.gamma:16.12f} {s.h0_hat:16.10e} "
                      f"{s.error:8.1e} {dt * 1e3:6.1f}ms")
            a, b = rows[0][1], rows[1][1]
            print(f"{'':5} {'':6} {'rel.diff':>11} {abs(b.c_ratio / a.c_ratio - 1):16.1e} "
                  f"{abs(b.gamma / a.gamma - 1):16.1e} {abs(b.h0_hat / a.h0_hat - 1):16.1e}")


if __name__ == "__main__":
    main()
