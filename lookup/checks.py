"""Input checks of the public lookup functions: bad input is a ``ValueError`` naming the value."""

from __future__ import annotations

import math

__all__ = ["require_finite", "require_positive", "require_friction"]


def require_finite(name: str, value) -> float:
    """``float(value)``, or ``ValueError`` if it is not a finite real number."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"{name}={value!r} must be finite")
    return v


def require_positive(name: str, value) -> float:
    """``float(value)``, or ``ValueError`` unless finite and ``> 0``."""
    v = require_finite(name, value)
    if v <= 0.0:
        raise ValueError(f"{name}={value!r} must be > 0")
    return v


def require_friction(value) -> float:
    """The positive coefficient of friction ``|f|``; the paper's signed ``f`` is rejected, not guessed."""
    v = require_finite("friction", value)
    if v <= 0.0:
        raise ValueError(f"friction={value!r} must be > 0: it is the positive coefficient of friction |f| "
                         "(the paper's signed f of the slipping edge is -friction)")
    return v
