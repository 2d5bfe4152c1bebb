"""Reading LAMMPS logs of the cohesive-disk inputs: the EQUILIBRIUM lines that the examples'
equilibrate.lmp prints, the thermo tables, and the first ERROR line.

An EQUILIBRIUM line (examples/common/equilibrate.lmp) reads

    EQUILIBRIUM STAGE step time phi z force moment stress kinetic eq [settled [aggregates]]

with the four criteria of compute cohesive/equilibrium in units of F1 (force, moment/a,
stress a/F1, kinetic/(F1 a)), eq and settled 1 or 0, aggregates the cluster count of method 2.
Where the cell is controlled it is followed by

    CELLRATE STAGE max|eps_dot_a| max|Adot/A|

the peak strain rates (per axis, and of the area) since the stage's fix pr/baro was defined.
"""

import re

import numpy as np

_EQUILIBRIUM = re.compile(r"^EQUILIBRIUM (\S+) (.*)$", re.M)
_CELLRATE = re.compile(r"^CELLRATE (\S+) (\S+) (\S+)\s*$", re.M)
_THERMO = re.compile(r"^\s*Step(.*?)\n(.*?)^Loop time", re.M | re.S)


def equilibrium_lines(log_text):
    """{stage: dict(step, time, phi, z, criteria, eq, settled, aggregates)} of every EQUILIBRIUM
    line (the last one of a stage); settled and aggregates are None where not printed."""
    out = {}
    for stage, rest in _EQUILIBRIUM.findall(log_text):
        v = [float(x) for x in rest.split()]
        out[stage] = dict(step=int(v[0]), time=v[1], phi=v[2], z=v[3], criteria=v[4:8],
                          eq=bool(v[8]), settled=bool(v[9]) if len(v) > 9 else None,
                          aggregates=int(v[10]) if len(v) > 10 else None)
    return out


def cell_rate_lines(log_text):
    """{stage: dict(axis=max|eps_dot_a|, area=max|Adot/A|)} of every CELLRATE line (the last
    one of a stage), in 1/time units."""
    return {stage: dict(axis=float(axis), area=float(area))
            for stage, axis, area in _CELLRATE.findall(log_text)}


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


def error_line(log_text):
    """The first line starting with ERROR, else the STOP line of a method-2 run that ended
    after an unfinished aggregation (in.method2 with stop_unaggregated), or None."""
    m = re.search(r"^ERROR.*$", log_text, re.M) or re.search(r"^STOP: .*$", log_text, re.M)
    return m.group(0) if m else None
