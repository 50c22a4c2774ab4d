"""The stability map: where each solver method converges, where it fails, and where the model stops holding.

Every solver method of :func:`slipzone.generator.solver.solve` is run at its
default resolution over ``f`` in ``(-g_I, 0)`` for several edge angles, and
each run is classified (:func:`stability_data`): converged by its own error
estimate, reported not converged, or failed (it raised one of
:data:`~slipzone.generator.fig_methods.SOLVER_FAILURES`). Errors are those of
:mod:`.fig_methods` (relative, against its ``REFERENCE``). Two regions where
the asymptotic model itself is doubtful are marked (:func:`stability_map`):
``|f| < |g_II|``, where the adhered far field slips back (``x_reverse``
finite), and ``c/d0 > C_HAT_MAX``. Conventions of :mod:`.figures`.
"""

from __future__ import annotations

import math

import numpy as np
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from scipy.optimize import brentq

from .eigen import williams
from .fig_methods import ERROR_FLOOR, REFERENCE, SOLVER_METHODS, attempt, relative_error
from .solver import solve

__all__ = ["C_HAT_MAX", "PAPER_SCHEME_F", "stability_settings", "stability_data", "large_slip_onset",
           "stability_map"]

C_HAT_MAX = 1.0
"""``c/d0`` above which the stability map shades the asymptotic model as doubtful:
beyond ``x = d0`` the ``K_II0`` term dominates the adhered field (eq. 12), so the
slip zone is no longer small on the scale of the two-term field."""

PAPER_SCHEME_F = -0.4
"""Sec. 5: the paper's quadrature "converges rapidly if -f > 0.4" (90-degree edge)."""


def stability_settings(quick: bool) -> dict:
    """Keyword arguments of :func:`stability_data` for a full (about a minute) or ``quick`` run."""
    if quick:
        return {"phi_degs": (90.0,), "n_f": 6, "methods": ("wiener-hopf", "chebyshev")}
    return {"phi_degs": (90.0, 100.0, 120.0), "n_f": 16, "methods": ("wiener-hopf", "hp", "chebyshev")}


def stability_data(phi_degs: tuple[float, ...] = (90.0, 100.0, 120.0), n_f: int = 16,
                   methods: tuple[str, ...] = SOLVER_METHODS, c_hat_max: float = C_HAT_MAX) -> dict:
    """Run every method over ``f`` in ``(-g_I, 0)`` for each edge angle and record how it ends.

    Parameters
    ----------
    phi_degs : tuple of float
        Edge angles, degrees.
    n_f : int
        Points per angle, ``f = -s g_I`` for ``s`` evenly spaced in ``[0.02, 0.98]`` (``n_f >= 2``).
    methods : tuple of str
        Solver methods at their default resolution.
    c_hat_max : float
        Threshold of :data:`C_HAT_MAX`.

    Returns
    -------
    dict
        ``{"methods", "c_hat_max", "angles": [{"phi_deg", "g_I", "g_II", "f", "c_hat",
        "x_reverse_hat", "large_slip_onset_f", "results": {method: [{"status", "error", "message"}]}}]}``.
        ``status`` is ``"converged"``, ``"not-converged"`` (the method's own
        error estimate is above its tolerance; ``message`` its reason) or
        ``"failed"`` (it raised one of :data:`~slipzone.generator.fig_methods.SOLVER_FAILURES`; ``message`` the
        exception); ``error`` is the relative error of ``c/c0`` against
        :data:`REFERENCE` (``None`` if either failed). ``c_hat`` and
        ``x_reverse_hat`` (``None`` for infinite) are the reference's;
        ``large_slip_onset_f`` is :func:`large_slip_onset`.

    Raises
    ------
    ValueError
        Unknown method or ``n_f < 2``.
    """
    bad = [m for m in methods if m not in SOLVER_METHODS]
    if bad:
        raise ValueError(f"methods {bad} are not solver methods {SOLVER_METHODS}")
    if n_f < 2:
        raise ValueError(f"n_f={n_f!r} must be >= 2")
    angles = []
    for phi in phi_degs:
        w = williams(phi)
        fs = [float(-s * w.g_I) for s in np.linspace(0.02, 0.98, n_f)]
        refs = [attempt(f, phi, **REFERENCE) for f in fs]
        results = {}
        for m in methods:
            row = []
            for f, (ref, _) in zip(fs, refs):
                sol, message = attempt(f, phi, method=m, n=None)
                if sol is None:
                    row.append({"status": "failed", "error": None, "message": message})
                    continue
                error = None if ref is None else relative_error(sol.c_ratio, ref.c_ratio)
                row.append({"status": "converged" if sol.converged else "not-converged", "error": error,
                            "message": sol.reason})
            results[m] = row
        angles.append({
            "phi_deg": float(phi), "g_I": w.g_I, "g_II": w.g_II, "f": fs,
            "c_hat": [None if r is None else r.c_hat for r, _ in refs],
            "x_reverse_hat": [None if r is None or math.isinf(r.x_reverse_hat) else r.x_reverse_hat
                              for r, _ in refs],
            "large_slip_onset_f": large_slip_onset(phi, c_hat_max),
            "results": results,
        })
    return {"methods": list(methods), "c_hat_max": float(c_hat_max), "angles": angles}


_ONSET_BRACKET = (0.99, 1e-6)


def large_slip_onset(phi_deg: float, c_hat_max: float = C_HAT_MAX) -> float | None:
    """Signed ``f`` above which the reference solution has ``c/d0 > c_hat_max``; None if nowhere in ``(-g_I, 0)``.

    ``c/d0`` grows monotonically from 0 at ``f = -g_I`` as ``|f|`` falls (eq. 27
    times a slowly varying ``c/c0``); the crossing is found by Brent's method on
    the reference solver to ``1e-10`` in ``f``, searched in ``-0.99 g_I < f <
    -1e-6 g_I`` (nearer ``-g_I`` the solver's ``gamma`` loses accuracy and the
    slip zone is tiny); ``-0.99 g_I`` is returned if ``c/d0`` is large already there.

    Raises
    ------
    RuntimeError
        If the reference solver does not converge at a bracketing point.
    """
    w = williams(phi_deg)

    def excess(f: float) -> float:
        sol = solve(f, phi_deg, **REFERENCE)
        if not sol.converged:
            raise RuntimeError(f"reference {REFERENCE} did not converge at f={f}: {sol.reason}")
        return math.log(sol.c_hat / c_hat_max)

    lo, hi = -_ONSET_BRACKET[0] * w.g_I, -_ONSET_BRACKET[1] * w.g_I
    if excess(hi) <= 0.0:
        return None
    if excess(lo) >= 0.0:
        return lo
    return float(brentq(excess, lo, hi, xtol=1e-10))


def stability_map(data: dict) -> tuple[Figure, np.ndarray]:
    """Where each method converges, fails, and where the asymptotic model itself stops holding.

    One panel per edge angle, one row per method, ``f`` across. Filled
    circles: converged by the method's own estimate; open circles: reported
    not converged; red crosses: the method raised. Colour: ``log10`` of the
    relative error of ``c/c0`` against :data:`REFERENCE`. Shaded: ``f > g_II``
    (``|f| < |g_II|``: the adhered far field slips back, ``x_reverse`` finite)
    and ``c/d0 > c_hat_max`` (slip zone not small on the scale ``d0``).

    Parameters
    ----------
    data : dict
        From :func:`stability_data` (or its JSON).

    Returns
    -------
    fig, ax
        ``ax`` has one axes per angle.
    """
    angles = data["angles"]
    methods = data["methods"]
    fig = Figure(figsize=(9.0, 1.2 + 1.1 * len(angles) * max(len(methods), 2) / 2), layout="constrained")
    ax = np.atleast_1d(fig.subplots(len(angles), 1, squeeze=False)[:, 0])
    mappable = ScalarMappable(norm=Normalize(vmin=-16.0, vmax=0.0), cmap=colormaps["viridis"].with_extremes(bad="0.5"))
    for a, ang in zip(ax, angles):
        fs = np.array(ang["f"])
        a.axvspan(ang["g_II"], 0.0, facecolor="none", edgecolor="0.4", hatch="//", lw=0,
                  label="|f| < |g_II|: far field slips back")
        onset = ang["large_slip_onset_f"]
        if onset is not None:
            a.axvspan(onset, 0.0, color="C1", alpha=0.2, label=f"c/d0 > {data['c_hat_max']:g}")
        if ang["phi_deg"] == 90.0:
            a.axvline(PAPER_SCHEME_F, color="k", ls="--", lw=0.8, label="paper: its scheme good for -f > 0.4 (Sec. 5)")
        for row, m in enumerate(methods):
            res = ang["results"][m]
            err = np.array([math.nan if r["error"] is None else math.log10(max(r["error"], ERROR_FLOOR))
                            for r in res])
            status = np.array([r["status"] for r in res])
            y = np.full(fs.shape, row)
            colours = mappable.to_rgba(err)
            for st, label in (("converged", "converged"), ("not-converged", "not converged")):
                sel = status == st
                if np.any(sel):
                    face = colours[sel] if st == "converged" else "none"
                    a.scatter(fs[sel], y[sel], facecolors=face, edgecolors=colours[sel], s=60, marker="o",
                              linewidths=1.5, label=label)
            sel = status == "failed"
            if np.any(sel):
                a.scatter(fs[sel], y[sel], marker="x", color="red", s=60, label="failed (raised)")
        a.set_yticks(range(len(methods)), methods)
        a.set_ylim(-0.7, len(methods) - 0.3)
        a.set_xlim(-ang["g_I"], 0.0)
        a.set_title(f"phi = {ang['phi_deg']:g} deg (slipping range -g_I = {-ang['g_I']:.4f} < f < 0)", fontsize=9)
        a.set_xlabel("f (signed)")
    legend = {}
    for a in ax:
        for h, lab in zip(*a.get_legend_handles_labels()):
            legend.setdefault(lab, h)
    fig.legend(legend.values(), legend.keys(), fontsize=7, loc="outside lower center", ncol=3)
    fig.colorbar(mappable, ax=list(ax), label="log10 relative error of c/c0 (grey: no reference)")
    fig.suptitle("Stability map: where each method converges and where the asymptotic model holds", fontsize=10)
    return fig, ax
