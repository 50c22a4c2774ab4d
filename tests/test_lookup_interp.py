"""Shape-preserving cubic Hermite interpolation (slipzone.lookup.interp)."""

import numpy as np
import pytest

from slipzone.lookup.interp import HermiteTable


def _chebyshev(n, lo=-0.543, hi=-0.01):
    s = 0.5 * (1.0 - np.cos(np.pi * np.arange(n) / (n - 1)))
    return lo + (hi - lo) * s


def test_fourth_order_convergence_on_smooth_data():
    """Halving the spacing divides the error by about 2**4 (exact function as reference)."""
    fun = lambda f: np.exp(f) * np.sin(3.0 * f) + 2.0  # noqa: E731
    xq = np.random.default_rng(1).uniform(-0.543, -0.01, 20000)
    errs = []
    for n in (33, 65, 129):
        x = _chebyshev(n)
        errs.append(np.max(np.abs(HermiteTable(x, fun(x))(xq) - fun(xq))))
    assert errs[0] / errs[1] > 12.0 and errs[1] / errs[2] > 12.0


def test_exact_for_monotone_cubic():
    """Five-point slopes are exact for cubics, so a monotone cubic is reproduced to round-off."""
    fun = lambda x: x**3 + x + 1.0  # noqa: E731
    x = np.sort(np.random.default_rng(2).uniform(-1.0, 1.0, 12))
    xq = np.linspace(x[0], x[-1], 1001)
    assert np.max(np.abs(HermiteTable(x, fun(x))(xq) - fun(xq))) < 1e-13


def test_monotone_data_give_monotone_interpolant_without_overshoot():
    """A steep monotone step: the interpolant stays monotone and inside the data range."""
    x = np.linspace(-1.0, 1.0, 21)
    y = np.tanh(40.0 * x)
    xq = np.linspace(-1.0, 1.0, 20001)
    v = HermiteTable(x, y)(xq)
    assert np.all(np.diff(v) >= -1e-15)
    assert v.min() >= y.min() - 1e-15 and v.max() <= y.max() + 1e-15


def test_vanishing_end_does_not_overshoot():
    """Data rising from 0 like e**2.75 (the c -> 0 end): interpolant never negative."""
    x = np.linspace(0.0, 1.0, 9)
    y = x**2.75
    v = HermiteTable(x, y)(np.linspace(0.0, 1.0, 10001))
    assert v.min() >= 0.0


def test_extremum_keeps_accuracy():
    """A peak inside the table (like gamma's, Sec. 6) is not flattened: error far below a clipped scheme's."""
    fun = lambda x: 1.0 + 0.9 * np.exp(-((x + 0.1) ** 2) / 0.02)  # noqa: E731
    x = _chebyshev(129)
    xq = np.linspace(-0.21, -0.02, 5001)
    assert np.max(np.abs(HermiteTable(x, fun(x))(xq) / fun(xq) - 1.0)) < 1e-7


def test_scalar_and_vector_paths_agree():
    x = _chebyshev(40)
    t = HermiteTable(x, np.cos(x))
    xq = np.random.default_rng(3).uniform(x[0], x[-1], 50)
    assert np.array_equal(t(xq), np.array([t(float(v)) for v in xq]))
    assert t(np.float64(xq[0])) == t(float(xq[0]))
    assert t(x[-1]) == pytest.approx(np.cos(x[-1]), abs=1e-15)


@pytest.mark.parametrize("bad", [-0.6, 0.5, float("nan"), float("inf"), -float("inf")])
def test_outside_or_nonfinite_raises_naming_value_and_range(bad):
    x = _chebyshev(10)
    t = HermiteTable(x, x, name="lambda_s", xname="f")
    for query in (bad, np.array([-0.3, bad])):
        with pytest.raises(ValueError, match=r"f=.*outside the table of lambda_s.*valid range"):
            t(query)


def test_bad_construction_raises():
    with pytest.raises(ValueError, match="strictly increasing"):
        HermiteTable([0, 1, 1, 2, 3], [0, 1, 2, 3, 4])
    with pytest.raises(ValueError, match="finite"):
        HermiteTable([0, 1, 2, 3, 4], [0, 1, np.nan, 3, 4])
    with pytest.raises(ValueError, match=">= 5"):
        HermiteTable([0, 1, 2], [0, 1, 2])
