"""How fast and how accurate is each way of getting the answer: the speed-accuracy chart.

Methods compared (all for the edge quantities ``c/c0`` and ``gamma`` of a
given signed ``f`` and edge angle; conventions of :mod:`.figures`):

* ``chebyshev``: the paper's Gauss-Chebyshev scheme (eqs. 19-21) with ``n``
  nodes, :func:`slipzone.generator.solver.solve` ``method="chebyshev"``;
* ``wiener-hopf``: the default solver over its refinement level ``n``;
* ``hp``: the hp-graded collocation (independent check) over its degree ``n``;
* ``lookup``: the shipped tables (:mod:`slipzone.lookup`), ``c_ratio(f)`` and
  ``gamma(f)`` scalar calls;
* ``closed form``: the paper's ``c = 2.4 c0`` (Sec. 6, eq. 28); the paper
  gives no closed form for ``gamma``.

Errors are relative, ``|value / reference - 1|``, against the default solver
at ``n = 4`` (:data:`REFERENCE`), which agrees with ``hp`` at ``n = 14`` to
1e-10. An error of exactly 0 (the same floating-point answer) is drawn at
:data:`ERROR_FLOOR`. Times are wall-clock seconds per answer through the
public call a user makes: ``solve()`` includes the solver's own error
estimate (a second, coarser run); the lookup time is ``c_ratio(f)`` plus
``gamma(f)``; the closed form is eq. (28) for ``c/d0`` in Python. Medians over
the ``f`` values and repeats of one run on one machine, after one untimed
warm-up call per method and resolution.

The measurements are plain dicts (JSON-ready, :func:`save_json`,
:func:`load_json`); ``benchmarks/solver.py`` writes them and prints them as
tables, and the charts draw them. The error measure, the reference and the
failure handling here are shared with the stability map (:mod:`.fig_stability`).
"""

from __future__ import annotations

import json
import math
import os
import platform
import statistics
import time
import timeit

import numpy as np
from matplotlib.figure import Figure

from slipzone import lookup
from slipzone.lookup import Tables

from .eigen import williams
from .figures import PAPER_C_RATIO
from .solver import solve

__all__ = [
    "REFERENCE",
    "ERROR_FLOOR",
    "SOLVER_FAILURES",
    "SOLVER_METHODS",
    "relative_error",
    "attempt",
    "speed_settings",
    "measure_speed_accuracy",
    "speed_accuracy_chart",
    "save_json",
    "load_json",
]

REFERENCE = {"method": "wiener-hopf", "n": 4}
"""The reference answer of every error: the default solver at level 4."""

ERROR_FLOOR = 1e-16
"""Where an error of exactly zero is drawn on the log axes."""

SOLVER_FAILURES = (ArithmeticError, RuntimeError)
"""Exceptions a solver raises when it fails at a point (drawn as failures, never swallowed silently)."""

SOLVER_METHODS = ("chebyshev", "wiener-hopf", "hp")
"""Methods of :func:`slipzone.generator.solver.solve`."""

_LABELS = {
    "chebyshev": "paper Gauss-Chebyshev (eqs. 19-21), n nodes",
    "wiener-hopf": "default solver (Wiener-Hopf), level n",
    "hp": "hp collocation, degree n",
    "lookup": "lookup (shipped tables)",
    "closed form": "closed form c = 2.4 c0 (Sec. 6)",
}


def relative_error(value: float, reference: float) -> float:
    """``|value / reference - 1|``, the error measure of every chart."""
    return abs(value / reference - 1.0)


def speed_settings(quick: bool) -> dict:
    """Keyword arguments of :func:`measure_speed_accuracy` for a full (minutes) or ``quick`` (seconds) run."""
    if quick:
        return {"f_values": (-0.4,), "resolutions": {"chebyshev": (20, 80, 320), "wiener-hopf": (1, 2)},
                "repeats": 1}
    return {"f_values": (-0.5, -0.4, -0.3, -0.2, -0.1),
            "resolutions": {"chebyshev": (10, 20, 40, 80, 160, 320, 640, 1280, 2560), "wiener-hopf": (1, 2, 3),
                            "hp": (6, 8, 10, 12)},
            "repeats": 3}


def measure_speed_accuracy(f_values: tuple[float, ...] = (-0.4,), phi_deg: float = 90.0,
                           resolutions: dict | None = None, repeats: int = 3,
                           tables: Tables | None = None) -> dict:
    """Measure error and wall time per answer of every method (module docstring), in one run.

    Parameters
    ----------
    f_values : tuple of float
        Signed coefficients of friction, ``-g_I < f < 0``.
    phi_deg : float
        Edge angle, degrees; must be tabulated for the lookup.
    resolutions : dict, optional
        ``{method: (n, ...)}`` for the solver methods ``chebyshev``,
        ``wiener-hopf``, ``hp``; default :func:`speed_settings` ``(quick=True)``.
    repeats : int
        Timed repetitions of each call (``>= 1``).
    tables : slipzone.lookup.Tables, optional
        Tables for the lookup (default the shipped ones).

    Returns
    -------
    dict
        ``{"phi_deg", "f", "reference", "repeats", "machine", "curves": [{"method", "label",
        "points": [{"n", "time_s", "c_ratio_error", "gamma_error", "failed"}]}]}``; errors are
        the largest over ``f`` (``None`` where the method has no value), ``failed`` the
        messages of points where the solver raised (:data:`SOLVER_FAILURES`).

    Raises
    ------
    ValueError
        Unknown method, ``repeats < 1``, an ``f`` outside the slipping range.
    RuntimeError
        If the reference solution does not converge.
    """
    res = speed_settings(True)["resolutions"] if resolutions is None else resolutions
    unknown = set(res) - set(SOLVER_METHODS)
    if unknown:
        raise ValueError(f"resolutions has unknown methods {sorted(unknown)}; valid: {SOLVER_METHODS}")
    if repeats < 1:
        raise ValueError(f"repeats={repeats!r} must be >= 1")
    t = lookup.load() if tables is None else tables
    w = williams(phi_deg)
    fs = [float(f) for f in f_values]
    for f in fs:
        if not -w.g_I < f < 0.0:
            raise ValueError(f"f={f!r} must lie in the slipping range {-w.g_I:.6g} < f < 0 for phi_deg={phi_deg}")
    refs = {}
    for f in fs:
        ref = solve(f, phi_deg, **REFERENCE)
        if not ref.converged:
            raise RuntimeError(f"reference {REFERENCE} did not converge at f={f}: {ref.reason}")
        refs[f] = ref
    curves = []
    for method, ns in res.items():
        points = []
        for n in ns:
            times, err_c, err_g, failed = [], [], [], []
            attempt(fs[0], phi_deg, method=method, n=n)  # warm-up, untimed (first-call imports and caches)
            for f in fs:
                try:
                    for _ in range(repeats):
                        start = time.perf_counter()
                        sol = solve(f, phi_deg, method=method, n=n)
                        times.append(time.perf_counter() - start)
                except SOLVER_FAILURES as exc:
                    failed.append(f"f={f:g}: {type(exc).__name__}: {exc}")
                    continue
                err_c.append(relative_error(sol.c_ratio, refs[f].c_ratio))
                err_g.append(relative_error(sol.gamma, refs[f].gamma))
            points.append({"n": int(n), "time_s": statistics.median(times) if times else None,
                           "c_ratio_error": max(err_c) if err_c else None,
                           "gamma_error": max(err_g) if err_g else None, "failed": failed})
        curves.append({"method": method, "label": _LABELS[method], "points": points})
    curves.append({"method": "lookup", "label": _LABELS["lookup"], "points": [_lookup_point(t, fs, phi_deg, refs,
                                                                                          repeats)]})
    curves.append({"method": "closed form", "label": _LABELS["closed form"],
                   "points": [_closed_form_point(w, fs, refs, repeats)]})
    return {"phi_deg": float(phi_deg), "f": fs, "reference": dict(REFERENCE), "repeats": int(repeats),
            "machine": f"{platform.node()} {platform.machine()} {platform.python_implementation()} "
                       f"{platform.python_version()}, OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS', 'unset')}",
            "curves": curves}


def _per_call(fun, repeats: int, number: int = 2000) -> list[float]:
    return [s / number for s in timeit.repeat(fun, number=number, repeat=repeats)]


def _lookup_point(t: Tables, fs, phi_deg, refs, repeats) -> dict:
    times, err_c, err_g = [], [], []
    for f in fs:
        times += _per_call(lambda f=f: (t.c_ratio(f, phi_deg), t.gamma(f, phi_deg)), repeats)
        err_c.append(relative_error(float(t.c_ratio(f, phi_deg)), refs[f].c_ratio))
        err_g.append(relative_error(float(t.gamma(f, phi_deg)), refs[f].gamma))
    return {"n": None, "time_s": statistics.median(times), "c_ratio_error": max(err_c),
            "gamma_error": max(err_g), "failed": []}


def _closed_form_point(w, fs, refs, repeats) -> dict:
    dl = w.lambda_II - w.lambda_I
    times = []
    for f in fs:
        times += _per_call(lambda f=f: PAPER_C_RATIO * (-(f + w.g_I) / (f + w.g_II)) ** (1.0 / dl), repeats)
    return {"n": None, "time_s": statistics.median(times),
            "c_ratio_error": max(relative_error(PAPER_C_RATIO, refs[f].c_ratio) for f in fs),
            "gamma_error": None, "failed": []}


def _floor(err):
    return math.nan if err is None else max(err, ERROR_FLOOR)


def speed_accuracy_chart(data: dict) -> tuple[Figure, np.ndarray]:
    """Relative error of ``c/c0`` (left) and ``gamma`` (right) against wall time per answer.

    Parameters
    ----------
    data : dict
        From :func:`measure_speed_accuracy` (or its JSON).

    Returns
    -------
    fig, ax
        One line per method in each panel, labelled with the method's label,
        points annotated with their resolution ``n``; the closed form has no
        ``gamma`` (right panel).
    """
    fig = Figure(figsize=(12.0, 5.0))
    ax = fig.subplots(1, 2, sharex=True)
    markers = {"chebyshev": "o-", "wiener-hopf": "s-", "hp": "^-", "lookup": "D", "closed form": "*"}
    for k, curve in enumerate(data["curves"]):
        pts = [p for p in curve["points"] if p["time_s"] is not None]
        x = np.array([p["time_s"] for p in pts], dtype=float)
        for a, key in zip(ax, ("c_ratio_error", "gamma_error")):
            y = np.array([_floor(p[key]) for p in pts], dtype=float)
            if np.all(np.isnan(y)):
                continue
            a.loglog(x, y, markers[curve["method"]], color=f"C{k}", ms=8, label=curve["label"])
            for p, xi, yi in zip(pts, x, y):
                if p["n"] is not None and math.isfinite(yi):
                    a.annotate(str(p["n"]), (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
    fs = ", ".join(f"{f:g}" for f in data["f"])
    for a, name in zip(ax, ("c/c0", "gamma")):
        a.axhline(ERROR_FLOOR, color="grey", lw=0.5, ls=":")
        a.set_xlabel("wall time per answer, s (median)")
        a.set_ylabel(f"relative error of {name} (max over f)")
        a.set_title(f"{name}: f = {fs}, phi = {data['phi_deg']:g} deg", fontsize=9)
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    ref = data["reference"]
    fig.suptitle(f"Speed against accuracy; reference {ref['method']} n={ref['n']}; "
                 f"errors of 0 drawn at {ERROR_FLOOR:g}; {data['machine']}", fontsize=9)
    return fig, ax


def attempt(f: float, phi_deg: float, method: str, n: int | None) -> tuple:
    """``(solution, "")``, or ``(None, message)`` if the solver raised one of :data:`SOLVER_FAILURES`."""
    try:
        return solve(f, phi_deg, method=method, n=n), ""
    except SOLVER_FAILURES as exc:
        return None, f"{method} at f={f:.6g}, phi_deg={phi_deg:g}: {type(exc).__name__}: {exc}"


def save_json(data: dict, path: str | os.PathLike) -> None:
    """Write a measurement dict as JSON (``NaN`` not allowed: missing values are ``None``)."""
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(data, fh, indent=1, allow_nan=False)


def load_json(path: str | os.PathLike) -> dict:
    """Read a measurement dict written by :func:`save_json`."""
    with open(path, encoding="utf-8") as fh:
        return json.load(fh)
