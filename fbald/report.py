# SPDX-License-Identifier: GPL-3.0-or-later
# This file is part of fbald (GNU General Public License v3 or later, LICENSE).
"""``fbald report``: every case's figures side by side and the comparison
with the paper's published values, as Markdown (PNG figures) and HTML.

The report is built as a list of blocks (heading, text, table, figure) and
rendered twice, so the two versions say the same thing.
"""
from __future__ import annotations

import html
import math
import time
from pathlib import Path

import numpy as np

from . import results, scene, tables
from .post import claims, figures, tradeoff
from .parameters import read_parameters
from .post.case import CaseAnalysis, analyse, vibrating
from .post.readers import ReadError

#: The paper's bed and times (fbald/data/paper.toml)
SETUP = claims.load()["setup"]
PAPER_PARTICLES = SETUP["particles"]
PAPER_TIME = SETUP["analysis_time"]

SPEED_HEAD = ["knob", "point", "wall (s)", "CPU (s)", "err Δp", "err bed height", "err mean CN",
              "err P(CN=0)", "err agglomerate size", "err Δp at f", "err wall gas velocity at f",
              "largest error"]


def _fmt(v) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.3g}"


def why_different(a: CaseAnalysis | None, key: str) -> str:
    """Why our number may differ, from the case's size and fbald scene's choices."""
    if a is None:
        return "case not in this report"
    p = a.params
    reasons = []
    n = int(p.get("nParticles", 0))
    if n < PAPER_PARTICLES:
        reasons.append(f"{n} particles, not {PAPER_PARTICLES}")
    if a.time is not None and a.time < 0.5 * PAPER_TIME:
        reasons.append(f"analysed at {a.time:.3g} s, not {PAPER_TIME} s"
                       + (f" (vibration from {float(p['vibrationStart']):.3g} s, not "
                          f"{SETUP['vibration_start']:g} s)"
                          if float(p.get("amplitude", 0)) > 0 else ""))
    ch = {c.topic: c for c in scene.choices(p)}
    if key == "max_k_x":
        if p.get("simulationType") != "RAS":
            reasons.append("laminar (fbald scene: " + ch["turbulence"].reason.split(";")[0]
                           + "): no k; the phase-resolved energy of Fig. 5 stands in")
        else:
            reasons.append("k-ε as in the paper, at a bed Reynolds number where it has no "
                           "turbulence to model")
    if key in ("steady_dp", "dp_amp_f"):
        reasons.append(f"inlet {float(p['Uinlet']):g} m/s (as the paper's §2.3; its §3.1 says 0.4)")
        reasons.append("weight/area at fraction 0.6 is ~3.2 Pa for the paper's bed: the "
                       "drop scales with the bed mass per area, here "
                       f"{n} particles over {float(p['Lx'])*1e3:g} x {float(p['Ly'])*1e3:g} mm")
    if key in ("mean_cn", "p_cn0"):
        reasons.append(f"contacts by the {a.criterion or '?'} criterion (JKR records until the "
                       "separation overlap); the paper does not say how it counts")
    if key in ("dp_amp_f", "max_speed_x", "mean_speed", "p_cn0") and "near-wall mesh" in ch:
        reasons.append("near-wall mesh " + ch["near-wall mesh"].choice)
    if "drag" in ch and key in ("steady_dp", "mean_speed", "max_speed_x"):
        reasons.append(ch["drag"].choice + f" (Cc = {scene.numbers(p)[0]['Cc'].value:.2f}); "
                       "the template's continuum drag, as the paper's, has none"
                       " (ErgunWenYuSlipDrag adds it)")
    return "; ".join(reasons)


def claims_table(cases: list[CaseAnalysis]) -> list[list[str]]:
    """The paper's claims (fbald/data/paper.toml) judged on the cases
    (fbald.post.claims): ours, its uncertainty, the verdict and why."""
    by_name = {a.name: a for a in cases}
    groups = claims.seed_groups(cases)
    rows = []
    for j in claims.judge(cases):
        c, o = j.claim, j.ours
        a = by_name.get(c["case"])
        why = [j.why]
        if j.verdict == claims.CANNOT and j.why == claims.NOT_STEADY:
            why = []
            for name in (c["case"], c.get("against")):
                for m in groups.get(name, []):
                    if m.window is not None and not m.window.steady:
                        why.append(f"{m.name}: window {m.window.reason()}")
        if j.verdict == claims.DISAGREES and a is not None:
            why.append(why_different(a, c["quantity"]))
        ours = "-" if o is None else _fmt(o.value)
        sigma = "-" if o is None or not math.isfinite(o.sigma) else f"{o.sigma:.2g} ({o.basis})"
        rows.append([c["claim"], c["figure"], claims.paper_text(c), ours, sigma, j.verdict,
                     "; ".join(w for w in why if w)])
    return rows


CLAIMS_TEXT = ("Ours is the case's value over its statistics window, the mean over its packing "
               "seeds where it has several; sigma from the seeds' spread (2 seeds or more, "
               "at least the windows' own error), else from the window's batch means. "
               "Verdict: cannot tell when a window is not steady or sigma exceeds the effect "
               "(for a direction, half of ours); agrees when ours is within 2 sigma of the "
               "paper (sigma with the paper's reading uncertainty), a direction when ours has "
               "the paper's sign beyond 2 sigma; else disagrees (doc/statistics.md).")
CLAIMS_HEAD = ["the paper's claim", "Fig.", "paper", "ours", "sigma (from)", "verdict", "why"]


def _since(v: dict, key: str) -> str:
    """When a quantity became steady in the case's span (from the wall's
    start for a vibrating case): a time, 'not steady' when the check never
    passed, '-' when there is no series."""
    if key not in v:
        return "-"
    return "not steady" if v[key] is None else _fmt(v[key])


def _pm(a: CaseAnalysis, key: str) -> str:
    """A value with its window's standard error where it has one."""
    v, e = a.values.get(key), a.errors.get(key)
    text = _fmt(v)
    if text != "-" and e is not None and math.isfinite(e):
        text += f" ± {e:.2g}"
    return text


def case_table(cases: list[CaseAnalysis]) -> list[list[str]]:
    rows = []
    for a in cases:
        p, v = a.params, a.values
        rows.append([a.name, f"{float(p['frequency'])/1e3:g}", f"{float(p['amplitude'])*1e6:g}",
                     str(p.get("gasModel", "incompressible")),
                     str(p.get("simulationType", "?")), _fmt(a.time), str(v.get("particles", "-")),
                     _since(v, "dp_steady_since"), _since(v, "bed_steady_since"),
                     _since(v, "cn_steady_since"),
                     "-" if a.window is None else _since(v, "window_start"),
                     _pm(a, "steady_dp"), _pm(a, "dp_amp_f"), _pm(a, "mean_cn"),
                     _pm(a, "p_cn0"), str(v.get("agglomerates", "-")), str(v.get("largest", "-")),
                     _fmt(v.get("mean_speed")), _fmt(v.get("max_speed_x")),
                     _fmt(v.get("max_phase_energy")), _fmt(v.get("max_k_x"))])
    return rows


CASE_HEAD = ["case", "f (kHz)", "A (µm)", "gas", "gas flow", "analysis t (s)", "particles",
             "Δp steady from (s)", "bed height steady from (s)", "mean CN steady from (s)",
             "statistics window from (s)", "steady Δp (Pa)", "Δp amplitude at f (Pa)", "mean CN", "P(CN=0)", "agglomerates",
             "largest (particles)", "mean speed (m/s)", "max speed along x (m/s)",
             "max phase-resolved energy (m²/s²)", "max k along x (m²/s²)"]


def _err(r: dict, key: str) -> str:
    return "-" if r["reference"] else _fmt(r[key])


def speed_error_blocks(out: Path, results: Path = tables.DATA) -> list:
    """The speed-against-error tables and Pareto plots, for the beds whose
    table exists (fbald.tables); the plot is drawn from the table into the
    report folder."""
    bl = []
    for bed in tables.SPEED_ERROR_BEDS:
        path = results / f"speed_error_{bed}.csv"
        if not path.is_file():
            continue
        rows = tradeoff.read_csv(path)
        if not bl:
            bl += [("h2", "Speed against error"),
                   ("p", "Each knob swept alone on the 20 kHz / 20 µm case (packed start, a "
                    "fluidization span, 2 vibration periods); errors against the finest point "
                    "of the knob's sweep (the reference row): relative, P(CN=0) absolute. "
                    "Measured by tests/benchmarks/speed_error.py. "
                    "Not available: " + "; ".join(f"{k}: {v}" for k, v in
                                                  tradeoff.NOT_AVAILABLE.items()) + ".")]
        table = []
        for r in rows:
            table.append([r["knob"], r["label"] + (" (reference)" if r["reference"] else "")
                          + (f" [{r['note']}]" if r.get("note") else ""),
                          f"{r['wall_s']:.1f}", f"{r['cpu_s']:.1f}",
                          *(_err(r, f"err_{m}") for m in tradeoff.METRICS), _err(r, "error")])
        png = f"speed_error_{bed}.png"
        figures.speed_error(rows, out / png, f"{bed} bed: solver CPU time against the largest error")
        bl.append(("h3", f"{bed} bed"))
        about = path.with_suffix(".txt")
        if about.is_file():
            # the benchmark's own description of the bed it ran
            bl.append(("p", about.read_text().strip()))
        bl += [("table", SPEED_HEAD, table),
               ("img", png, f"{bed} bed: solver CPU time against the largest error "
                "(dashed: Pareto front)")]
    return bl


ALD_HEAD = ["case", "f (kHz)", "A (µm)", "seed", "site scale c", "fed (kg)",
            "utilization (run)", "utilization per pulse", "in gas at end / fed",
            "largest p_out/p_in", "mean θ",
            "5th percentile θ", "CV of θ", "surface hidden by contacts",
            "pulse to 99 % of 5th percentile, run (s)", "physical pulse (s)", "from"]


def _has_ald(a: CaseAnalysis) -> bool:
    return "ald_pulses" in a.values


def ald_table(cases: list[CaseAnalysis]) -> list[list[str]]:
    """One row per case with the coating on: base first (fbald.post.coating)."""
    rows = []
    for a in sorted((a for a in cases if _has_ald(a)), key=lambda a: vibrating(a.params)):
        p, v = a.params, a.values
        fed, held = v.get("ald_fed"), v.get("ald_held")
        pulses = " / ".join(_fmt(u) + ("" if ok else " (partial)") for u, ok in
                            zip(v.get("ald_pulse_utilization", []),
                                v.get("ald_pulse_complete", [])))
        if v.get("ald_t99_p5") is None:
            how = "no coverage to fit"
        elif v.get("ald_t99_extrapolated"):
            how = f"extrapolated: 1 - exp(-t/τ), τ = {_fmt(v.get('ald_tau_p5'))} s"
        else:
            how = "reached in the run"
        rows.append([a.name, f"{float(p['frequency'])/1e3:g}" if vibrating(p) else "-",
                     f"{float(p['amplitude'])*1e6:g}", str(p.get("packingSeed", "-")),
                     _fmt(v.get("ald_site_density_scale")), _fmt(fed),
                     _fmt(v.get("ald_utilization")), pulses or "-",
                     _fmt(held / fed) if fed and held is not None else "-",
                     _fmt(v.get("ald_breakthrough_max")),
                     _fmt(v.get("ald_mean")), _fmt(v.get("ald_p5")), _fmt(v.get("ald_cv")),
                     _fmt(v.get("ald_hidden")), _fmt(v.get("ald_t99_p5")),
                     _fmt(v.get("ald_t99_p5_physical")), how])
    return rows


def _over_seeds(members: list[CaseAnalysis], key: str) -> tuple[float, float, int]:
    """(mean over the seeds, its standard error or NaN for one seed, count)."""
    vals = np.array([m.values.get(key) for m in members
                     if m.values.get(key) is not None], dtype=float)
    vals = vals[np.isfinite(vals)]
    if not len(vals):
        return math.nan, math.nan, 0
    se = float(vals.std(ddof=1) / math.sqrt(len(vals))) if len(vals) > 1 else math.nan
    return float(vals.mean()), se, len(vals)


def _ratio(num: tuple, den: tuple) -> tuple[float, float]:
    r = num[0] / den[0] if den[0] else math.nan
    if num[2] > 1 and den[2] > 1:
        return r, abs(r) * math.hypot(num[1] / num[0], den[1] / den[0])
    return r, math.nan


def ald_verdicts(cases: list[CaseAnalysis]) -> list[str]:
    """Per vibrating case against base: the utilization ratio and how
    many times shorter its 5th percentile's pulse to 99 % is, with the
    seeds' uncertainty (2 seeds or more on both sides)."""
    groups = {k: [m for m in g if _has_ald(m)] for k, g in claims.seed_groups(cases).items()}
    groups = {k: g for k, g in groups.items() if g}
    still = [k for k, g in groups.items() if not vibrating(g[0].params)]
    if not still:
        return ["No case without vibration ran with the coating: nothing to compare against."]
    base = "base" if "base" in still else still[0]
    b = groups[base]
    bu, bt = _over_seeds(b, "ald_utilization"), _over_seeds(b, "ald_t99_p5_physical")
    out = []
    for name, g in groups.items():
        if name in still:
            continue
        ru, su = _ratio(_over_seeds(g, "ald_utilization"), bu)
        rt, st = _ratio(bt, _over_seeds(g, "ald_t99_p5_physical"))
        seeds = math.isfinite(su) or math.isfinite(st)

        def judged(r, sig):
            if not math.isfinite(r):
                return None
            if r == 1 or (math.isfinite(sig) and abs(r - 1) <= 2 * sig):
                return 0
            return 1 if r > 1 else -1
        ju, jt = judged(ru, su), judged(rt, st)
        if ju == 1 and jt == 1:
            verdict = "supports the paper's claim (more precursor used, a shorter pulse)"
        elif ju == -1 and jt == -1:
            verdict = "contradicts the paper's claim (less precursor used, a longer pulse)"
        elif 0 in (ju, jt):
            verdict = ("cannot tell: within 2 sigma of base on one of the two" if seeds
                       else "no difference on one of the two")
        elif None in (ju, jt):
            verdict = "cannot tell: a number is missing"
        else:
            verdict = "mixed"
        pm = lambda r, sig: _fmt(r) + (f" ± {sig:.2g}" if math.isfinite(sig) else "")  # noqa: E731
        extra = any(m.values.get("ald_t99_extrapolated") for m in g + b)
        ends = {m.name: (m.values.get("ald_span") or [math.nan] * 2)[1] for m in g + b}
        step = float(g[0].params.get("deltaT", 0))
        if max(ends.values()) - min(ends.values()) > step:
            # the utilizations of the run are over different spans
            verdict += ("; the runs end at different times ("
                        + ", ".join(f"{k} {v:.4g} s" for k, v in ends.items()) + ")")
        out.append(f"{name} against {base}: utilization {pm(ru, su)} times base's; base's "
                   f"physical pulse to 99 % of the 5th percentile over this case's "
                   f"{pm(rt, st)} (above 1: the vibration shortens it)"
                   + (" (extrapolated)" if extra else "") + "; "
                   + ("seeds' standard error" if seeds else "one seed: no uncertainty")
                   + f": {verdict}.")
    return out


ALD_TEXT = ("The precursor's half-reaction (coating chemisorption, doc/physics.md): from the "
            "solver log's balance lines (utilization = taken up / fed, fed the inlet's net "
            "flux, per pulse from its start to the next one's) and every written time's "
            "coverage field (mean, 5th percentile, coefficient of variation over the "
            "particles, at the last written time). The surface hidden by contacts: each "
            "particle's pair and wall records, each hiding the cap of the contact radius "
            "the solver logs, by the model's own formula. The pulse to 99 %: the pulse-on "
            "time at which the 5th percentile reaches 0.99, extrapolated with a fitted "
            "1 - exp(-t/τ) where the run ends before; the physical pulse is that over the "
            "site-density scale c (a run of t stands for a pulse of t/c). Breakthrough: "
            "the outlet's area-averaged partial pressure (the precursorOutlet monitor) over "
            "the inlet's, a vibrating case's averaged over each period (its wall pumps the "
            "gas out of the outlet and back many times the mean flow).")


def ald_blocks(cases: list[CaseAnalysis], out: Path) -> list:
    """The ALD section, or nothing where no case ran with the coating."""
    if not any(_has_ald(a) for a in cases):
        return []
    ald = [a for a in cases if _has_ald(a)]
    bl = [("h2", "ALD: precursor and coverage"), ("p", ALD_TEXT),
          ("table", ALD_HEAD, ald_table(cases))]
    bl += [("p", "Verdict: " + line) for line in ald_verdicts(cases)]
    for name, caption, make in (
            ("ald_breakthrough.png", "Breakthrough: outlet over inlet partial pressure",
             figures.ald_breakthrough),
            ("ald_coverage.png", "Coverage percentiles against time",
             figures.ald_coverage)):
        fig = make(ald)
        fig.savefig(out / name, dpi=110)
        figures.plt.close(fig)
        bl += [("h3", caption), ("img", name, caption)]
    return bl


def blocks(cases: list[CaseAnalysis], figs: list[tuple[str, str]], seconds: float,
           extra: list | None = None) -> list:
    out = [("h1", "fbald report: ultrasonic-vibration-assisted fluidized bed"),
           ("p", f"{len(cases)} cases: " + ", ".join(a.name for a in cases) + ". "
            "Each case's statistics are taken over its window: from the time at which its "
            "pressure drop, bed height and mean coordination number are all steady (the "
            "stationarity check over the run of a still case, from the wall's start for a "
            "vibrating one), averaged over the window's monitor samples and written times; "
            "where one is not steady, at the latest written time and marked 'not steady' "
            "(doc/statistics.md). Profiles along x over the vibrating section's height; "
            "contacts from the solver's collision records (pairHertzMindlinJKR keeps one "
            "while a pair carries force: from EDEM's attraction gap delta_c with the edem "
            f"convention). Post-processing took {seconds:.1f} s."),
           ("h2", "The paper's claims"),
           ("p", CLAIMS_TEXT),
           ("table", CLAIMS_HEAD, claims_table(cases)),
           ("h2", "Cases"),
           ("table", CASE_HEAD, case_table(cases))]
    notes = [f"{a.name}: {n}" for a in cases for n in a.notes]
    if notes:
        out.append(("p", "Notes: " + "; ".join(notes)))
    out.append(("h2", "Figures"))
    for name, caption in figs:
        out.append(("h3", caption))
        out.append(("img", name, caption))
    return out + (extra or [])


def markdown(bl) -> str:
    lines = []
    for b in bl:
        kind = b[0]
        if kind in ("h1", "h2", "h3"):
            lines += ["#" * int(kind[1]) + " " + b[1], ""]
        elif kind == "p":
            lines += [b[1], ""]
        elif kind == "table":
            esc = lambda s: str(s).replace("|", "\\|")  # noqa: E731
            lines.append("| " + " | ".join(map(esc, b[1])) + " |")
            lines.append("|" + "---|" * len(b[1]))
            lines += ["| " + " | ".join(map(esc, r)) + " |" for r in b[2]]
            lines.append("")
        elif kind == "img":
            lines += [f"![{b[2]}]({b[1]})", ""]
    return "\n".join(lines)


def html_page(bl) -> str:
    e = html.escape
    body = []
    for b in bl:
        kind = b[0]
        if kind in ("h1", "h2", "h3"):
            body.append(f"<{kind}>{e(b[1])}</{kind}>")
        elif kind == "p":
            body.append(f"<p>{e(b[1])}</p>")
        elif kind == "table":
            head = "".join(f"<th>{e(h)}</th>" for h in b[1])
            rows = "".join("<tr>" + "".join(f"<td>{e(str(c))}</td>" for c in r) + "</tr>" for r in b[2])
            body.append(f"<table><thead><tr>{head}</tr></thead><tbody>{rows}</tbody></table>")
        elif kind == "img":
            body.append(f'<figure><img src="{e(b[1])}" alt="{e(b[2])}"><figcaption>{e(b[2])}'
                        "</figcaption></figure>")
    style = ("body{font-family:sans-serif;max-width:1400px;margin:2em auto}"
             "table{border-collapse:collapse;font-size:0.85em}td,th{border:1px solid #bbb;"
             "padding:3px 6px;vertical-align:top}img{max-width:100%}")
    return ("<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>fbald report</title>"
            f"<style>{style}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")


def write_report(case_dirs, out, progress=print) -> Path:
    """Analyse the cases, write the figures, report.md, report.html and
    claims.md (the claims table alone) into out. A folder of saved results
    (fbald.results) is read as saved, not analysed again."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    cases = []
    for c in case_dirs:
        progress(f"fbald report: analysing {c}")
        try:
            cases.append(results.load(c) if results.is_saved(c) else analyse(c))
        except ReadError as err:
            # one unreadable case does not hide the others
            a = CaseAnalysis(Path(c).name, read_parameters(c))
            a.notes.append(f"not analysed: {err}")
            cases.append(a)
    progress(f"fbald report: figures -> {out}")
    figs = figures.write_all(cases, out)
    bl = blocks(cases, figs, time.perf_counter() - t0,
                ald_blocks(cases, out) + speed_error_blocks(out))
    (out / "report.md").write_text(markdown(bl))
    (out / "claims.md").write_text(markdown([("table", CLAIMS_HEAD, claims_table(cases))]))
    (out / "report.html").write_text(html_page(bl))
    return out / "report.md"
