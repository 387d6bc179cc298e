# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""A Slurm batch script for a case: CASE/job.slurm, written and not run.

The job sources the project environment, meshes and packs the case if it
has not been, decomposes it (the decomposeParDict fbald writes here, so the
script's rank count and numberOfSubdomains are the same number), runs the
solver on the job's ranks and reconstructs the times it wrote. A
resubmitted job resumes: the case starts from its latest time and keeps its
processor folders. Slurm's ``--signal=TERM@<grace>`` reaches the solver's
ranks, which the case's controlDict (stopAtWriteNowSignal 15) turns into
"write the current time and stop" before the time limit ends the job.
"""
from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

from . import shared
from .decomposition import DecompositionError, cells, layout, write_decomposition
from .foam import BASHRC
from .parameters import read_parameters
from .inputs import written_times
from .run import processor_count

SCRIPT = "job.slurm"
SOLVER = "ultrasonicDPMFoam"
# HH:MM:SS or D-HH:MM:SS (Slurm reads a bare MM:SS as minutes, so two fields are refused)
_TIME = re.compile(r"^(?:(\d+)-)?(\d{1,4}):([0-5]\d):([0-5]\d)$")
_NAME = re.compile(r"^[A-Za-z0-9_.,+-]+$")
LAUNCHERS = ("srun", "mpirun")


class SlurmError(ValueError):
    """A job option is wrong; the message names it and what is allowed."""


@dataclass
class Job:
    nprocs: int
    time: str = "24:00:00"
    partition: str | None = None
    nodes: int | None = None
    account: str | None = None
    launcher: str = "srun"
    grace: int = 300          # seconds between Slurm's SIGTERM and the time limit

    def check(self) -> None:
        if self.nprocs < 1:
            raise SlurmError(f"-np {self.nprocs}: the number of ranks must be at least 1")
        m = _TIME.match(self.time)
        if not m:
            raise SlurmError(f"--time {self.time!r}: allowed forms are HH:MM:SS and "
                             f"D-HH:MM:SS (minutes and seconds 00-59)")
        if self.seconds() <= self.grace:
            raise SlurmError(f"--time {self.time}: must exceed the {self.grace} s the solver "
                             f"is given to write before the limit")
        if self.nodes is not None and not 1 <= self.nodes <= self.nprocs:
            raise SlurmError(f"--nodes {self.nodes}: allowed 1 to the rank count ({self.nprocs})")
        for flag, value in (("--partition", self.partition), ("--account", self.account)):
            if value is not None and not _NAME.match(value):
                raise SlurmError(f"{flag} {value!r}: allowed letters, digits and _ . , + -")
        if self.launcher not in LAUNCHERS:
            raise SlurmError(f"--launcher {self.launcher!r}: allowed {', '.join(LAUNCHERS)}")

    def seconds(self) -> int:
        d, h, mi, s = _TIME.match(self.time).groups()
        return ((int(d or 0) * 24 + int(h)) * 60 + int(mi)) * 60 + int(s)


def script_text(case: Path, job: Job) -> str:
    """The batch script for ``case`` (an absolute path) and ``job``."""
    q = shlex.quote
    head = [f"#SBATCH --job-name=fbald-{case.name}",
            f"#SBATCH --ntasks={job.nprocs}",
            f"#SBATCH --time={job.time}",
            f"#SBATCH --signal=TERM@{job.grace}",
            f"#SBATCH --chdir={case}",
            "#SBATCH --output=log.slurm-%j"]
    if job.nodes:
        head.append(f"#SBATCH --nodes={job.nodes}")
    if job.partition:
        head.append(f"#SBATCH --partition={job.partition}")
    if job.account:
        head.append(f"#SBATCH --account={job.account}")
    parallel = job.nprocs > 1
    if not parallel:
        run = f"{SOLVER}"
    elif job.launcher == "srun":
        run = f"srun --ntasks={job.nprocs} --kill-on-bad-exit=1 {SOLVER} -parallel"
    else:
        run = f"mpirun -np {job.nprocs} {SOLVER} -parallel"
    body = [
        "set -eo pipefail",
        f"cd {q(str(case))}",
        f". {q(str(BASHRC))}",
        "",
        "[ -f constant/polyMesh/faces ] || blockMesh > log.blockMesh 2>&1",
        "[ -f constant/kinematicCloudPositions ] || fbald packing . > log.packing 2>&1",
    ]
    if parallel:
        body += [
            f"# decomposeParDict: numberOfSubdomains {job.nprocs} (written by fbald run --slurm)",
            "[ -d processor0 ] || decomposePar -latestTime -force > log.decomposePar 2>&1",
        ]
    body += [
        f'echo "// fbald job $SLURM_JOB_ID: {job.nprocs} rank(s)" >> log.{SOLVER}',
        f"{run} >> log.{SOLVER} 2>&1",
    ]
    if parallel:
        body.append("reconstructPar -newTimes > log.reconstructPar 2>&1")
    return "\n".join(["#!/bin/bash", *head, "", *body, ""])


def check_case(case: Path | str, job: Job) -> None:
    """Refuse a case the job cannot run: decomposed for another rank count,
    or a mesh the ranks cannot be laid out on."""
    case = Path(case).resolve()
    if re.search(r"\s", str(case)):
        raise SlurmError(f"{str(case)!r}: #SBATCH lines cannot hold a path with white space; "
                         f"allowed: a case path without spaces")
    src = shared.source(case)
    if src and not written_times(case) and shared.time_folder(src[0], src[1]) is None:
        raise SlurmError(f"{case} starts from {src[0].name}'s state at t = {src[1]:g} s, which "
                         f"{src[0].name} has not written: run {src[0].name} first (its own job), "
                         "then write this one")
    decomposed = processor_count(case)
    if decomposed and decomposed != job.nprocs:
        raise SlurmError(f"{case} is decomposed for {decomposed} ranks, not {job.nprocs}: "
                         f"use -np {decomposed}, or remove its processor* folders")
    if job.nprocs > 1:
        try:
            layout(job.nprocs, *cells(read_parameters(case)))
        except DecompositionError as err:
            raise SlurmError(str(err)) from None


def _no_base_run(base: Path) -> None:
    raise shared.SharedStateError(f"{base} has not written the state to start from: run it first")


def write_job(case: Path | str, job: Job) -> Path:
    """Check the options, set the case's decomposition and write CASE/job.slurm.

    Nothing is written when an option or the decomposition is wrong.
    """
    case = Path(case).resolve()
    job.check()
    check_case(case, job)
    if shared.source(case) and not written_times(case):
        try:
            shared.start_from_state(case, _no_base_run)
        except shared.SharedStateError as err:
            raise SlurmError(str(err)) from None
    if job.nprocs > 1:
        write_decomposition(case, job.nprocs)
    out = case / SCRIPT
    out.write_text(script_text(case, job))
    out.chmod(0o755)
    return out
