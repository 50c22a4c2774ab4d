"""``slipzone figures --out DIR``: register the subcommand without importing matplotlib.

Kept apart from :mod:`.figures` so that building the command-line parser stays
cheap (the rule of :mod:`.cli`: each subcommand imports what it needs only
when it runs).
"""

from __future__ import annotations

import argparse

__all__ = ["add_figures_parser", "run_figures"]


def run_figures(args: argparse.Namespace) -> int:
    """Write every figure (:func:`slipzone.generator.figures.save_all`) and list the files."""
    from .figures import save_all

    formats = tuple(args.format or ("png", "pdf"))
    for path in save_all(args.out, quick=args.quick, data_dir=args.data, formats=formats):
        print(f"wrote {path}")
    return 0


def add_figures_parser(sub) -> argparse.ArgumentParser:
    """Add the ``figures`` subcommand to the subparsers ``sub`` of the ``slipzone`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        From ``parser.add_subparsers(...)``.

    Returns
    -------
    argparse.ArgumentParser
        The ``figures`` parser (its ``run`` default is :func:`run_figures`).
    """
    p = sub.add_parser("figures", help="the paper's figures, the speed-accuracy chart and the stability map")
    p.add_argument("--out", required=True, help="output directory (created)")
    p.add_argument("--data", help="directory with speed_accuracy.json / stability.json from benchmarks/solver.py "
                                  "(default: measure now)")
    p.add_argument("--quick", action="store_true", help="measure the charts on few points (seconds, not minutes)")
    p.add_argument("--format", action="append", choices=("png", "pdf", "svg"),
                   help="output format (repeat; default png and pdf)")
    p.set_defaults(run=run_figures)
    return p
