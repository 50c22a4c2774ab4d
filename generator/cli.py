"""The ``slipzone`` command line.

Each subcommand imports what it needs only when it runs, so that
``slipzone check`` (lookup only) never loads the generator's scipy stack.
"""

from __future__ import annotations

import argparse
import sys
from importlib.metadata import version


def _eigen(args: argparse.Namespace) -> int:
    import numpy as np

    from .eigen import lambda_s, sliding_branch, williams

    w = williams(args.phi_deg)
    b = sliding_branch(args.phi_deg)
    print(f"Williams eigen-solutions, punch edge angle phi = {w.phi_deg:g} deg (paper eqs. 2, 3)")
    for name in ("lambda_I", "lambda_II", "g_I", "g_II"):
        print(f"  {name:9s} = {getattr(w, name): .12f}")
    print(f"slipping exponent lambda_s(f) (eq. 4), branch {b.f_lo:.6g} < f < {b.f_hi:.6g}")
    print("        f      lambda_s")
    f_values = np.r_[-w.g_I, np.linspace(-0.5, 0.0, 6)]
    f_values = np.unique(f_values[(f_values > b.f_lo) & (f_values < b.f_hi)])
    for f, lam in zip(f_values, lambda_s(f_values, args.phi_deg)):
        print(f"  {f: .6f}  {lam:.12f}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser with every subcommand."""
    parser = argparse.ArgumentParser(prog="slipzone", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"slipzone {version('slipzone')}")
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("eigen", help="Williams and slipping eigen-solutions for an edge angle")
    p.add_argument("--phi-deg", type=float, default=90.0, help="punch edge angle in degrees (default 90)")
    p.set_defaults(run=_eigen)
    return parser


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``slipzone`` console script."""
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except ValueError as exc:
        print(f"slipzone: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
