"""`tiptop-warp` command line: `tiptop-warp demo [--device cpu|cuda] [--out out/demo.html]`."""

from __future__ import annotations

import argparse
import sys

from tiptop_warp.errors import TiptopError


def _demo(args) -> int:
    from tiptop_warp.demo import run_demo

    run_demo(device=args.device, out_html=None if args.no_html else args.out, seed=args.seed)
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="tiptop-warp", description="Table-top TAMP on Warp kernels.")
    sub = ap.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="kinematics + collision demo with a Meshcat HTML replay")
    demo.add_argument("--device", default="cpu", help="Warp device: cpu (default) or cuda")
    demo.add_argument("--out", default="out/demo.html", help="where to write the Meshcat HTML replay")
    demo.add_argument("--no-html", action="store_true", help="skip the HTML replay")
    demo.add_argument("--seed", type=int, default=0)
    demo.set_defaults(func=_demo)
    return ap


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    import warp as wp

    wp.config.log_level = wp.LOG_WARNING
    try:
        return args.func(args)
    except TiptopError as e:
        print(f"tiptop-warp {args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
