"""The ``manikin`` command line.

``manikin body TABLE [--stature M] [--mass KG]`` prints the segments of a body scaled from a shipped
anthropometric table (or a CSV file); ``manikin tables`` lists the shipped tables.
"""

from __future__ import annotations

import argparse
import sys

from . import __version__, anthropometry


def _body(args) -> int:
    segs = anthropometry.segments(
        args.table,
        mass=args.mass,
        stature=args.stature,
        names=args.segments.split(",") if args.segments else None,
    )
    info = anthropometry._resolve(args.table)
    mass = args.mass if args.mass is not None else info.reference_mass
    stature = f"{args.stature:.3f} m" if args.stature is not None else "reference lengths"
    print(f"manikin {__version__}: table {args.table}, body mass {mass:.1f} kg, stature {stature}")
    if info.source:
        print(f"source: {info.source}")
    header = f"{'segment':<14}{'length m':>10}{'mass kg':>10}{'com':>8}{'com m':>9}{'gyration':>10}{'I_com kg·m²':>14}"
    print(header)
    print("-" * len(header))
    for s in segs.values():
        gyr = f"{s.gyration:.3f}" if s.gyration is not None else "-"
        inertia = f"{s.inertia:.5f}" if s.gyration is not None else "-"
        print(
            f"{s.name:<14}{s.length:>10.4f}{s.mass:>10.3f}{s.com:>8.3f}{s.com_distance:>9.4f}{gyr:>10}{inertia:>14}"
        )
    print("lengths in m, masses in kg; com: fraction of length from the proximal end; gyration: fraction of")
    print("length, about the COM; limb segments are listed once and stand for each side.")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="manikin", description="Occupational biomechanics engine")
    parser.add_argument("--version", action="version", version=f"manikin {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    body = sub.add_parser("body", help="print a body's segments scaled from an anthropometric table")
    body.add_argument("table", help=f"a shipped table ({', '.join(anthropometry.names())}) or a CSV file")
    body.add_argument("--stature", type=float, help="stature, m (default: the table's reference lengths)")
    body.add_argument("--mass", type=float, help="body mass, kg (default: the table's reference subject)")
    body.add_argument("--segments", help="comma-separated segments to build (default: the whole body)")
    sub.add_parser("tables", help="list the shipped anthropometric tables")
    args = parser.parse_args(argv)
    try:
        if args.command == "tables":
            for name in anthropometry.names():
                print(name)
            return 0
        return _body(args)
    except (ValueError, TypeError) as exc:
        print(f"manikin: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
