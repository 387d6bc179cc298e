# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""Running cases: mesh, packing and the solver, serial or with MPI.

Each application writes log.<application> in the case (the solver's log is
appended to on a resume, so it holds the whole history). A run resumes from
the latest written time (the cases' controlDict starts from latestTime),
provided that the results are those of the case's inputs as they are now
(fbald.inputs: a changed input refuses the run, ``rerun`` starts again).
SIGINT or SIGTERM to ``fbald run`` is passed to the solver as SIGTERM, which
the case's controlDict (OptimisationSwitches stopAtWriteNowSignal 15) turns
into "write the current time and stop"; the solver is started in its own
session, so a terminal's Ctrl-C reaches only fbald run.
"""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

from . import inputs, shared
from .decomposition import DecompositionError, write_decomposition
from .foam import ROOT, FoamError, foam_env, processor_folders, run_app
from .parameters import read_parameters

SOLVER = "ultrasonicDPMFoam"
_TIME = re.compile(rb"^Time = (\S+)$", re.M)


class RunError(RuntimeError):
    """A case failed to run; the message says which and where its log is."""


def case_folders(names: list[str]) -> list[Path]:
    if names == ["all"]:
        folders = sorted(p.parent.parent for p in (ROOT / "cases").glob("*/system/controlDict"))
        if not folders:
            raise RunError(f"no cases in {ROOT / 'cases'} (run fbald casegen first)")
        return folders
    out = []
    for name in names:
        folder = Path(name)
        if not (folder / "system" / "controlDict").is_file():
            raise RunError(f"{folder}: not a case (no system/controlDict)")
        out.append(folder)
    return out


def time_dirs(folder: Path) -> list[float]:
    return [float(p.name) for p in inputs.time_folders(folder)]


def processor_count(case: Path) -> int:
    """How many processor* folders (decomposePar's) the case holds."""
    return len(processor_folders(case))


def latest_time(case: Path, nprocs: int = 1) -> float:
    folder = case / "processor0" if nprocs > 1 and (case / "processor0").is_dir() else case
    times = time_dirs(folder)
    return times[-1] if times else 0.0


def solver_time(log: Path) -> float | None:
    """The last 'Time = ' of a log (read from its tail)."""
    if not log.exists():
        return None
    with open(log, "rb") as f:
        f.seek(0, 2)
        f.seek(max(0, f.tell() - 200_000))
        hits = _TIME.findall(f.read())
    return float(hits[-1]) if hits else None


def bar(t: float, t0: float, t1: float, started: float, width: int = 30) -> str:
    frac = 0.0 if t1 <= t0 else min(1.0, max(0.0, (t - t0) / (t1 - t0)))
    elapsed = time.monotonic() - started
    eta = f"{elapsed * (1 - frac) / frac:7.0f} s left" if frac > 0 else "        ?"
    return (f"[{'#' * int(frac * width):<{width}}] t = {t:.6g} / {t1:.6g} s "
            f"({100 * frac:5.1f} %) {elapsed:6.0f} s, {eta}")


def _children(pid: int) -> list[int]:
    out = []
    for task in Path(f"/proc/{pid}/task").glob("*"):
        try:
            out += [int(c) for c in (task / "children").read_text().split()]
        except OSError:
            pass
    return out


def run_solver(case: Path, nprocs: int, t1: float, progress: bool) -> int:
    """Run the solver (appending to its log); return its exit code."""
    log = case / f"log.{SOLVER}"
    cmd = [SOLVER] if nprocs == 1 else ["mpirun", "-np", str(nprocs), SOLVER, "-parallel"]
    env = foam_env()
    t0 = latest_time(case, nprocs)
    with open(log, "ab") as out:
        out.write(f"\n// fbald run: start from {t0:g} s, {nprocs} rank(s)\n".encode())
        out.flush()
        proc = subprocess.Popen(cmd, cwd=case, stdout=out, stderr=subprocess.STDOUT, env=env,
                                start_new_session=True)
    stopping = []

    def stop(signum, frame):
        if not stopping:
            stopping.append(signum)
            targets = _children(proc.pid) if nprocs > 1 else []
            for pid in targets or [proc.pid]:
                try:
                    os.kill(pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass
            if progress:
                print(f"\nfbald run: {case}: stopping, writing the current time ...",
                      file=sys.stderr)

    old = {s: signal.signal(s, stop) for s in (signal.SIGINT, signal.SIGTERM)}
    started = time.monotonic()
    try:
        while proc.poll() is None:
            if progress:
                t = solver_time(log)
                if t is not None and t >= t0:
                    print("\r" + bar(t, t0, t1, started), end="", file=sys.stderr, flush=True)
            try:
                proc.wait(timeout=1.0)
            except subprocess.TimeoutExpired:
                pass
    finally:
        for s, h in old.items():
            signal.signal(s, h)
    if progress:
        t = solver_time(log)
        print("\r" + bar(t if t is not None else t0, t0, t1, started), file=sys.stderr)
    if stopping:
        raise KeyboardInterrupt
    return proc.returncode


def check_inputs(case: Path) -> tuple[inputs.Inputs, str | None]:
    """The case's inputs and a note; RunError if its results are not theirs.

    Results are theirs when the record written as they started holds the
    same inputs, or the same but an endTime not before the latest written
    time. Results with no record (a run outside fbald run) are taken as
    current, with a note saying so.
    """
    now = inputs.current(case)
    written = inputs.written_times(case)
    if not written:
        return now, None
    old = inputs.recorded(case)
    if old is None:
        return now, (f"{case}: no record of the inputs its results were run with; "
                     f"taking them as those it has now")
    bad = inputs.stale(old, now, written[-1])
    if bad:
        more = f" and {len(bad) - 3} more" if len(bad) > 3 else ""
        raise RunError(f"{case}: its inputs changed since its results were written "
                       f"({'; '.join(bad[:3])}{more}): run it with --rerun to remove "
                       f"the results and run it again, or undo the change")
    return now, None


def run_case(case: Path | str, nprocs: int = 1, progress: bool = True,
             rerun: bool = False) -> Path:
    """Run one case to its endTime, resuming from its latest time; return the solver log.

    A case whose results were written with other inputs is refused before
    anything is written (``check_inputs``); with ``rerun`` its results are
    removed first (``inputs.clean_results``) and it runs from the start.
    """
    case = Path(case)
    if rerun:
        inputs.clean_results(case)
    now, note = check_inputs(case)
    if note and progress:
        print(f"fbald run: {note}", file=sys.stderr)
    inputs.record(case, now)
    if shared.source(case) and not inputs.written_times(case) and not processor_folders(case):
        try:
            line = shared.start_from_state(
                case, lambda base: run_case(base, progress=progress))
        except shared.SharedStateError as err:
            raise RunError(str(err)) from None
        if progress:
            print(f"fbald run: {case}: {line}", file=sys.stderr)
    p = read_parameters(case)
    t1 = float(p["endTime"])
    log = case / f"log.{SOLVER}"
    try:
        if not (case / "constant" / "polyMesh" / "faces").exists():
            run_app("blockMesh", case)
        if not (case / "constant" / "kinematicCloudPositions").exists():
            run_app("fbald", case, "packing", ".", log="log.packing")
        if nprocs > 1:
            decomposed = processor_count(case)
            if decomposed == 0:
                write_decomposition(case, nprocs)
                run_app("decomposePar", case, "-latestTime", "-force")
            elif decomposed != nprocs:
                raise RunError(f"{case} is decomposed for {decomposed} ranks, not {nprocs}: "
                               f"run it with -np {decomposed}, or remove its processor* "
                               f"folders (after reconstructPar) to decompose again")
    except FoamError as err:
        raise RunError(str(err)) from None
    except DecompositionError as err:
        raise RunError(f"{case}: {err}") from None
    t0 = latest_time(case, nprocs)
    if t0 >= t1 * (1 - 1e-9):
        if progress:
            print(f"fbald run: {case} is done (t = {t0:g} s)", file=sys.stderr)
        return log
    if progress:
        print(f"fbald run: {case}: {SOLVER} from {t0:g} to {t1:g} s, log {log}", file=sys.stderr)
    started = time.monotonic()
    rc = run_solver(case, nprocs, t1, progress)
    text_tail = log.read_bytes()[-4000:].decode(errors="replace")
    if rc != 0 or "FOAM FATAL" in text_tail:
        raise RunError(f"{case}: {SOLVER} exited {rc}; see {log}:\n"
                       + "\n".join(text_tail.splitlines()[-15:]))
    if nprocs > 1:
        try:
            run_app("reconstructPar", case, "-newTimes")
        except FoamError as err:
            raise RunError(str(err)) from None
    if progress:
        print(f"fbald run: {case} done in {time.monotonic() - started:.0f} s", file=sys.stderr)
    return log
