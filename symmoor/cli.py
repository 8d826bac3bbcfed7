"""The ``symmoor`` command: a thin argparse layer over the public API."""

from __future__ import annotations

import argparse
import sys

from .errors import SymmoorError


def _run(args: argparse.Namespace) -> int:
    from .plots.design import fig11
    from .plots.material import material_figures

    figs = material_figures(args.out)
    paths = [f.path for f in figs.values()] + [fig11(args.out)["path"]]
    print(f"material study (OMAE2010-20040 Figs 2-7, 9-11): {len(paths)} figures written to "
          f"{args.out}")
    for p in paths:
        print(f"  {p}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The command-line parser (documented in docs/cli.md)."""
    ap = argparse.ArgumentParser(prog="symmoor", description=__doc__)
    sub = ap.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run the main job on the embedded paper case")
    run.add_argument("--out", default="results", help="output folder (default: results)")
    run.set_defaults(func=_run)
    from .design import add_tau_command

    add_tau_command(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``symmoor`` console command."""
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except SymmoorError as err:
        print(f"symmoor: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
