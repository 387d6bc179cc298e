# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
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


def cmd_casegen(args) -> int:
    from .casegen import CaseGenError, generate

    try:
        written = generate(args.fidelity, args.only, args.force, args.library, args.cases)
    except CaseGenError as err:
        print(f"fbald casegen: {err}", file=sys.stderr)
        return 2
    for folder in written:
        print(f"fbald casegen: wrote {folder}")
    return 0


def cmd_scene(args) -> int:
    from . import checks, scene
    from .parameters import read_parameters

    case = Path(args.case)
    try:
        p = read_parameters(case)
        checks.check(p)
    except (OSError, checks.ParameterError) as err:
        print(f"fbald scene: {case}: {err}", file=sys.stderr)
        return 2
    print(scene.report(p, str(case)))
    return 0


def cmd_run(args) -> int:
    from .run import RunError, case_folders, run_case

    if args.np < 1:
        print(f"fbald run: -np {args.np}: the number of ranks must be at least 1",
              file=sys.stderr)
        return 2
    if not args.slurm:
        given = [f for f in ("partition", "time", "nodes", "account", "launcher")
                 if getattr(args, f) is not None]
        if given:
            print(f"fbald run: --{given[0]} is a job option: it needs --slurm", file=sys.stderr)
            return 2
    try:
        folders = case_folders(args.case)
        if args.slurm:
            return write_jobs(folders, args)
        for folder in folders:
            run_case(folder, nprocs=args.np, progress=not args.quiet, rerun=args.rerun)
    except RunError as err:
        print(f"fbald run: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("fbald run: interrupted; the case wrote its current time: "
              "run it again to resume", file=sys.stderr)
        return 130
    return 0


def write_jobs(folders, args) -> int:
    """fbald run --slurm: check every case's job first, then write them all."""
    from .inputs import clean_results
    from .run import RunError, check_inputs
    from .slurm import Job, SlurmError, check_case, write_job

    job = Job(nprocs=args.np, time=args.time or Job.time, partition=args.partition,
              nodes=args.nodes, account=args.account, launcher=args.launcher or Job.launcher)
    try:
        job.check()
        for folder in folders:
            check_case(folder, job)
            if not args.rerun:
                check_inputs(folder)
        for folder in folders:
            if args.rerun:
                clean_results(folder)
        for folder in folders:
            script = write_job(folder, job)
            print(f"fbald run: wrote {script} ({args.np} rank(s), {job.time}); "
                  f"submit it with: sbatch {script}")
    except SlurmError as err:
        print(f"fbald run: {err}", file=sys.stderr)
        return 2
    except RunError as err:
        print(f"fbald run: {err}", file=sys.stderr)
        return 1
    return 0


def cmd_monitor(args) -> int:
    from .monitor import watch

    return watch(Path(args.case), interval=args.interval, once=args.once)


def cmd_mesh(args) -> int:
    from .mesh_gmsh import MeshError, gmsh_mesh

    try:
        gmsh_mesh(Path(args.case), grading=args.grading)
    except MeshError as err:
        print(f"fbald mesh: {err}", file=sys.stderr)
        return 1
    return 0


def cmd_report(args) -> int:
    from . import results
    from .post.readers import ReadError
    from .report import write_report

    if args.case:
        folders = [Path(c) for c in args.case]
    else:
        folders = results.sources(args.cases_root, args.results, args.fidelity)
    bad = [str(c) for c in folders
           if not ((c / "system" / "controlDict").is_file() or results.is_saved(c))]
    if bad:
        print(f"fbald report: not a case or saved results: {', '.join(bad)}", file=sys.stderr)
        return 2
    try:
        md = write_report(folders, args.o)
    except ReadError as err:
        print(f"fbald report: {err}", file=sys.stderr)
        return 1
    print(f"fbald report: {md} and {md.with_suffix('.html')}")
    return 0


def cmd_results(args) -> int:
    from . import results

    cases = [Path(c) for c in args.case] or sorted(
        c.parent.parent for c in Path(args.cases_root).glob("*/system/controlDict"))
    try:
        out = results.save(cases, args.fidelity, args.to)
    except results.ResultsError as err:
        print(f"fbald results: {err}", file=sys.stderr)
        return 2
    print(f"fbald results: saved in {out} (report: {out / 'report.md'})")
    return 0


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="fbald", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("packing", help="write a case's initial particle positions")
    p.add_argument("case", nargs="?", default=".", help="case folder (default: .)")
    p.set_defaults(func=cmd_packing)

    from .casegen import CASES, FIDELITIES, LIBRARY
    from .results import RESULTS
    p = sub.add_parser("casegen", help="write the case library cases/<name>/ from templates/")
    p.add_argument("--fidelity", choices=FIDELITIES,
                   help="fidelity level (default: the library's, quick)")
    p.add_argument("--force", action="store_true",
                   help="replace case folders that hold results or edits")
    p.add_argument("--only", action="append", metavar="NAME",
                   help="generate only this case (repeatable)")
    p.add_argument("--library", default=str(LIBRARY), help="the case matrix (default: %(default)s)")
    p.add_argument("--cases", default=str(CASES), help="output folder (default: %(default)s)")
    p.set_defaults(func=cmd_casegen)

    p = sub.add_parser("scene", help="a case's dimensionless numbers and modelling choices")
    p.add_argument("case", nargs="?", default=".")
    p.set_defaults(func=cmd_scene)

    p = sub.add_parser("run", help="run a case (or all of cases/), resuming from its latest time")
    p.add_argument("case", nargs="+", help="case folders, or 'all'")
    p.add_argument("-np", type=int, default=1, help="MPI ranks (decomposePar + mpirun)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--rerun", action="store_true",
                   help="remove the case's results (written times, monitors, logs, and the "
                        "mesh and packing its own steps made) and run it from the start; "
                        "needed when its inputs changed after it ran")
    job = p.add_argument_group("cluster (Slurm)", "with --slurm, write CASE/job.slurm and "
                               "its decomposeParDict, and run nothing")
    job.add_argument("--slurm", action="store_true", help="write a Slurm batch script")
    job.add_argument("--time", help="time limit, HH:MM:SS or D-HH:MM:SS (default 24:00:00)")
    job.add_argument("--partition", help="Slurm partition")
    job.add_argument("--nodes", type=int, help="number of nodes (default: Slurm's choice)")
    job.add_argument("--account", help="Slurm account to charge")
    job.add_argument("--launcher", metavar="{srun,mpirun}",
                     help="how the job starts the ranks (default srun; mpirun for an Open MPI "
                          "not built against the cluster's Slurm)")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("monitor", help="show a case's monitors live while it runs")
    p.add_argument("case", nargs="?", default=".")
    p.add_argument("--interval", type=float, default=5.0, help="seconds between refreshes")
    p.add_argument("--once", action="store_true", help="print one table and exit")
    p.set_defaults(func=cmd_monitor)

    p = sub.add_parser("mesh", help="mesh a case with gmsh (graded toward the vibrating wall)")
    p.add_argument("case", nargs="?", default=".")
    p.add_argument("--grading", type=float, default=1.0,
                   help="last/first cell width ratio across x (>= 1; 1: uniform)")
    p.set_defaults(func=cmd_mesh)

    p = sub.add_parser("report", help="figures and the comparison with the paper, all cases side by side")
    p.add_argument("case", nargs="*", help="case folders (default: every case in cases/)")
    p.add_argument("-o", default="report", help="output folder (default: %(default)s)")
    p.add_argument("--fidelity", choices=FIDELITIES,
                   help="with no CASES: which saved results (results/F/) stand in for the "
                        "cases without results of their own (default: the cases' fidelity "
                        "when they ran, else the most faithful saved)")
    p.add_argument("--results", default=str(RESULTS), help=argparse.SUPPRESS)
    p.add_argument("--cases-root", default=str(CASES), help=argparse.SUPPRESS)
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("results", help="keep a finished library's compact results")
    rsub = p.add_subparsers(dest="action", required=True)
    p = rsub.add_parser("save", help="save the cases' monitors, statistics and report into "
                                     "results/<fidelity>/ (no field dumps)")
    p.add_argument("case", nargs="*", help="case folders (default: every case in cases/)")
    p.add_argument("--fidelity", choices=FIDELITIES,
                   help="the fidelity the cases were generated at (checked)")
    p.add_argument("--to", default=str(RESULTS), help="results folder (default: %(default)s)")
    p.add_argument("--cases-root", default=str(CASES), help=argparse.SUPPRESS)
    p.set_defaults(func=cmd_results)

    args = parser.parse_args(argv)
    return args.func(args)


if __name__ == "__main__":
    sys.exit(main())
