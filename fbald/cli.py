"""fbald: generate, run and analyse ultrasonic fluidized-bed cases."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def cmd_packing(args) -> int:
    from .packing import lattice_bed, write_positions
    from .parameters import read_parameters

    p = read_parameters(args.case)
    try:
        xyz = lattice_bed(int(p["nParticles"]), float(p["dParticle"]),
                          (float(p["Lx"]), float(p["Ly"]), float(p["Lz"])),
                          float(p["packingGap"]), int(p["packingSeed"]))
    except ValueError as err:
        print(f"fbald packing: {err}", file=sys.stderr)
        return 2
    out = Path(args.case) / "constant" / "kinematicCloudPositions"
    write_positions(out, xyz)
    print(f"fbald packing: {len(xyz)} particles, bed top at z = {xyz[:, 2].max():.4g} m -> {out}")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="fbald", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("packing", help="write a case's initial particle positions")
    p.add_argument("case", nargs="?", default=".", help="case folder (default: .)")
    p.set_defaults(func=cmd_packing)
    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
