"""Physical regimes of a contact edge and the validity bound of the asymptotic model.

A regime is a *result*, reported with its reason, never an error. The integer
flags are those stored in ``square_block.nc`` (CF ``flag_values`` /
``flag_meanings``).
"""

from __future__ import annotations

__all__ = [
    "SLIPPING",
    "ADHERED",
    "EDGE_OPEN",
    "CONTACT_OPEN",
    "GROSS_SLIDING",
    "SLIP_ZONE_TOO_LARGE",
    "REVERSE_SLIP",
    "REVERSE_SLIP_FACTOR",
    "REGIMES",
    "REGIME_FLAG",
    "C_OVER_A_MAX",
]

SLIPPING = "slipping"
"""A slip zone ``0 < x < c`` at the edge, the rest adhered (paper Secs. 4-6)."""
ADHERED = "adhered"
"""``|f| >= g_I``: the edge sticks, ``c = 0``, ``K_s = K_I0`` (paper Sec. 2)."""
EDGE_OPEN = "edge-open"
"""``K_I0 >= 0``: the dominant term is not compressive, the edge separates (Sec. 2)."""
CONTACT_OPEN = "contact-open"
"""``K_I0 < 0 < K_II0`` (``K_I0/K_II0 < 0``, no real ``d0`` in eq. 12): ``N`` changes
sign at ``x = (-K_I0/K_II0)**(1/(lambda_II-lambda_I))``, the contact opens inside
the asymptotic region and the model does not apply."""
GROSS_SLIDING = "gross-sliding"
"""``|Q| >= |f| P``: the whole contact slides (no edge solution)."""
SLIP_ZONE_TOO_LARGE = "slip-zone-too-large"
"""``c/a > C_OVER_A_MAX`` (or ``c`` unbounded): the slip zone reaches out of the
region where the two adhered Williams terms describe the field."""

REVERSE_SLIP = "reverse-slip"
"""``|f| < |g_II|`` and the outer field slips back (``S/N = f``) within
``REVERSE_SLIP_FACTOR * c`` of the corner: the stick zone between the slip zone
and a reverse slip zone is shorter than the slip zone itself, so the model's
single slip zone with stick beyond it (eq. 22) does not hold."""

REVERSE_SLIP_FACTOR = 2.0
"""``x_reverse / c`` below which the regime is :data:`REVERSE_SLIP`. With the slip
zone's own field the onset moves out (e.g. from 0.63 c to 1.11 c at 100 deg,
f = -0.02, ``EdgeFields.reverse_slip_onset``), so the outer-field value is
compared with twice ``c``."""

REGIMES = (SLIPPING, ADHERED, EDGE_OPEN, CONTACT_OPEN, GROSS_SLIDING, SLIP_ZONE_TOO_LARGE, REVERSE_SLIP)
REGIME_FLAG = {name: i for i, name in enumerate(REGIMES)}
"""Integer flag of each regime (position in :data:`REGIMES`)."""

C_OVER_A_MAX = 0.1
"""Largest slip-zone length ``c/a`` (``a`` = half-width of the body, the length
of eq. 5) for which the edge model is reported as valid.

Choice: the model replaces the body by the two-term adhered Williams field
(eqs. 1, 3), which the paper finds accurate only for ``c/a << 1`` (Sec. 7,
Fig. 8). At the 270-degree corner the first neglected term of the expansion
is the root of eq. (2) with the next-smallest real part, ``lambda = 1.629 +-
0.231i`` (symmetric family; ``lambda = 1`` of the antisymmetric family carries
no stress), so relative to the ``K_II0`` term it decays only like
``(x/a)**0.72``: about 0.19 times its coefficient ratio at ``x = 0.1 a``. The
bound is set there, an order of magnitude below the body size. It is a
placeholder to be replaced by a validity table from a finite-element study;
it is stored as the attribute ``c_over_a_max`` of ``square_block.nc``.
"""
