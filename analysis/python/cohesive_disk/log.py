"""Reading LAMMPS logs of the cohesive-disk inputs: the EQUILIBRIUM lines that the examples'
equilibrate.lmp prints, the thermo tables, the timer breakdowns of the runs, and the first
ERROR line.

An EQUILIBRIUM line (examples/common/equilibrate.lmp) reads

    EQUILIBRIUM STAGE step time phi z force moment stress kinetic eq [settled [aggregates]]

with the four criteria of compute cohesive/equilibrium in units of F1 (force, moment/a,
stress a/F1, kinetic/(F1 a)), eq and settled 1 or 0, aggregates the cluster count of method 2.
It is followed (since December 2026) by

    STAGECOST STAGE steps wall

the stage's own steps and wall-clock seconds, and where the cell is controlled by

    CELLRATE STAGE max|eps_dot_a| max|Adot/A|

the peak strain rates (per axis, and of the area) of the stage's runs (before December 2026:
since the stage's fix pr/baro was defined).  Series B's stiffness ramp
(examples/method2/ramp_stiffness.lmp) ends on

    RAMP kappa FROM -> TO SHAPE in STEPS steps (dt DT)

(SHAPE linear or geometric, since 24 December 2026).
"""

import re

import numpy as np

_EQUILIBRIUM = re.compile(r"^EQUILIBRIUM (\S+) (.*)$", re.M)
_CELLRATE = re.compile(r"^CELLRATE (\S+) (\S+) (\S+)\s*$", re.M)
_STAGECOST = re.compile(r"^STAGECOST (\S+) (\S+) (\S+)\s*$", re.M)
_RAMP = re.compile(r"^RAMP kappa (\S+) -> (\S+) (linear|geometric) in (\d+) steps", re.M)
_THERMO = re.compile(r"^\s*Step(.*?)\n(.*?)^Loop time", re.M | re.S)
_LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", re.M)
_TIMER_ROW = re.compile(r"^(\w+)\s*\|[^|\n]*\|\s*(\S+)\s*\|", re.M)    # name | min | avg |


def equilibrium_lines(log_text):
    """{stage: dict(step, time, phi, z, criteria, eq, settled, aggregates, isolated,
    stage_steps, wall_s)} of every EQUILIBRIUM line (the last one of a stage); settled,
    aggregates (the count the stage ended on) and isolated (disks without an interacting pair)
    are None where not printed, stage_steps and wall_s (the stage's steps and wall seconds,
    its STAGECOST line) None in a log without one."""
    cost = {stage: (int(float(steps)), float(wall))
            for stage, steps, wall in _STAGECOST.findall(log_text)}
    out = {}
    for stage, rest in _EQUILIBRIUM.findall(log_text):
        v = [float(x) for x in rest.split()]
        steps, wall = cost.get(stage, (None, None))
        out[stage] = dict(step=int(v[0]), time=v[1], phi=v[2], z=v[3], criteria=v[4:8],
                          eq=bool(v[8]), settled=bool(v[9]) if len(v) > 9 else None,
                          aggregates=int(v[10]) if len(v) > 10 else None,
                          isolated=int(v[11]) if len(v) > 11 else None,
                          stage_steps=steps, wall_s=wall)
    return out


def equilibrium_line_end(log_text, stage):
    """The offset just after the last EQUILIBRIUM line of `stage` (its newline excluded), None
    if the log has none."""
    ends = [m.end() for m in _EQUILIBRIUM.finditer(log_text) if m.group(1) == stage]
    return ends[-1] if ends else None


def cell_rate_lines(log_text):
    """{stage: dict(axis=max|eps_dot_a|, area=max|Adot/A|)} of every CELLRATE line (the last
    one of a stage), in 1/time units."""
    return {stage: dict(axis=float(axis), area=float(area))
            for stage, axis, area in _CELLRATE.findall(log_text)}


def ramp_line(log_text):
    """dict(kappa_from, kappa_to, shape, steps) of the log's last RAMP line, None if it has
    none (no ramp ran, or a log of before the ramp's shape was printed)."""
    found = _RAMP.findall(log_text)
    if not found:
        return None
    kappa_from, kappa_to, shape, steps = found[-1]
    return dict(kappa_from=float(kappa_from), kappa_to=float(kappa_to), shape=shape,
                steps=int(steps))


def _is_number(word):
    try:
        float(word)
        return True
    except ValueError:
        return False


def thermo_tables(log_text):
    """Every thermo table of the log (one per run), in order: dicts of numpy columns named as
    in the header (Step first).  Lines that are not rows of the table (warnings) are left out."""
    tables = []
    for header, body in _THERMO.findall(log_text):
        names = ["Step"] + header.split()
        rows = [line.split() for line in body.strip().splitlines()]
        rows = [r for r in rows if len(r) == len(names) and all(map(_is_number, r))]
        data = np.array(rows, dtype=float).reshape(len(rows), len(names))
        tables.append({n: data[:, k] for k, n in enumerate(names)})
    return tables


def timer_breakdowns(log_text):
    """The timing of every run of the log, in order: dict(loop, procs, steps, atoms, sections),
    loop the wall time of the run (s) and sections {name: average time over the ranks (s)} of
    LAMMPS's breakdown (Pair, Neigh, Comm, Output, Modify, Other; Bond and Kspace when present),
    empty for a run that printed none (run 0, or timer off)."""
    loops = list(_LOOP.finditer(log_text))
    out = []
    for k, m in enumerate(loops):
        end = loops[k + 1].start() if k + 1 < len(loops) else len(log_text)
        block = log_text[m.end():end]
        table = block.split("Section |", 1)
        sections = {}
        if len(table) == 2:
            body = table[1].split("\n\n", 1)[0]
            sections = {name: float(avg) for name, avg in _TIMER_ROW.findall(body)}
        out.append(dict(loop=float(m.group(1)), procs=int(m.group(2)), steps=int(m.group(3)),
                        atoms=int(m.group(4)), sections=sections))
    return out


def error_line(log_text):
    """The first line starting with ERROR, else the STOP line of a method-2 run that ended
    after an unfinished aggregation (in.method2 with stop_unaggregated), or None."""
    m = re.search(r"^ERROR.*$", log_text, re.M) or re.search(r"^STOP: .*$", log_text, re.M)
    return m.group(0) if m else None
