"""Markdown for generated reports: a table, and a cell of mean ± standard deviation.

A cell reads ``mean ± std`` over the values kept by cohesive_disk.stats' NaN policy,
``value (1)`` for a single value and ``—`` for none; a magnitude of 1e4 or more is written
in exponent form (``1.23e+05``).
"""
from .stats import summarize


def number(x, digits=3):
    """`x` with `digits` decimals, or in exponent form when |x| >= 1e4."""
    return f"{x:.{digits}f}" if abs(x) < 1e4 else f"{x:.2e}"


def mean_std_cell(values, digits=3):
    """'mean ± std' of `values` (None and NaN left out), 'value (1)' for one, '—' for none."""
    s = summarize(values)
    if s.n == 0:
        return "—"
    if s.n == 1:
        return f"{number(s.mean, digits)} (1)"
    return f"{number(s.mean, digits)} ± {number(s.std, digits)}"


def table(rows, header):
    """A Markdown table of `rows` (lists of cells, written with str()) under `header`."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(out)


def write_generated(path, text, summary):
    """Write the generated Markdown `text` to `path`, say so on stdout with `summary` (what it
    was made of), and return the text."""
    with open(path, "w") as fh:
        fh.write(text)
    print(f"wrote {path} ({summary})")
    return text
