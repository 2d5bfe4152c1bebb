"""Every command block of every examples/**/README.md runs as written, from a fresh temporary
folder, so a README cannot describe a command that fails.

A block is a Markdown code block (indented by four spaces, or fenced by ```); the blocks of
one README run in order, in one new folder, as one `bash` script with `set -e -o pipefail`, in
the environment of build/env.sh (examples/README.md: "everything runs after
source build/env.sh").  What differs from the README, and only to keep the run short:

- ``source build/env.sh`` sources the checkout's build/env.sh (the README means the checkout's),
  then points ``$LMP`` at a wrapper that prepends caps to every LAMMPS run, whoever starts it
  (README lines, run.sh, scan.py, the reproduction driver).  LAMMPS keeps the first definition
  of an index variable, so the caps win over the README's own values:
  ``-var max_steps 1000 -var agg_max_steps 1000 -var steps 500 -var settle_steps 500
  -var settle_check_steps 500 -var settle_cycles 1 -var ramp_time 0.5``;
- ``--n <number>`` becomes ``--n 40`` (I-state size); the scripts' environment N=40,
  MAX_STEPS=1000, and ALLOW_SEVERAL_AGGREGATES=1 (the flagship would stop, as it should, on
  an aggregation capped at 1000 steps);
- ``--budget-min <minutes>`` becomes ``--budget-min 0.001`` (the driver starts its first
  samples and no more), with CD_REPRO_RESULTS and CD_REPRO_RUNS in the temporary folder;
- ``driver.py report`` gets ``--help`` (parsed, not run): it writes the committed
  docs/reproduction/README.md and figures, which a test must not rewrite.

Measured: 57 s for all READMEs on 2 shared cores (alone); the reproduction driver (20 s),
the double triangle (25 runs, 13 s) and the V0 scan (12 s) take most of it.
"""
import os
import re
import stat
import subprocess
from pathlib import Path

import pytest

from lammps_runner import ENV, LMP, ROOT, requires_lammps

EXAMPLES = Path(ROOT) / "examples"
READMES = sorted(EXAMPLES.rglob("README.md"))
CAPS = {"max_steps": 1000, "agg_max_steps": 1000, "steps": 500, "settle_steps": 500,
        "settle_check_steps": 500, "settle_cycles": 1, "ramp_time": 0.5}
SCRIPT_ENV = {"N": "40", "MAX_STEPS": "1000", "ALLOW_SEVERAL_AGGREGATES": "1"}


def command_blocks(text):
    """The code blocks of a Markdown text: fenced (```) or indented by four spaces after a
    blank line, each as a list of lines (indentation removed)."""
    blocks, lines, k = [], text.splitlines(), 0
    while k < len(lines):
        if lines[k].startswith("```"):
            end = next(e for e in range(k + 1, len(lines)) if lines[e].startswith("```"))
            blocks.append(lines[k + 1:end])
            k = end + 1
        elif lines[k].startswith("    ") and (k == 0 or not lines[k - 1].strip()):
            block = []
            while k < len(lines) and (lines[k].startswith("    ") or not lines[k].strip()):
                block.append(lines[k][4:])
                k += 1
            blocks.append(block)
        else:
            k += 1
    return [[line for line in b if line.strip()] for b in blocks if any(l.strip() for l in b)]


def shortened(line, wrapper):
    """The README line with the substitutions of the module docstring."""
    if line.strip() == "source build/env.sh":
        return f'source "{ROOT}/build/env.sh" && export LMP="{wrapper}"'
    line = re.sub(r"--n \d+", "--n 40", line)
    line = re.sub(r"--budget-min [0-9.]+", "--budget-min 0.001", line)
    if re.search(r"driver\.py report\b", line):
        line = re.sub(r"(driver\.py report)", r"\1 --help", line)
    return line


def write_wrapper(folder):
    """An executable that runs the real LAMMPS with the caps prepended."""
    caps = " ".join(f"-var {k} {v}" for k, v in CAPS.items())
    path = folder / "lmp-capped"
    path.write_text(f'#!/bin/sh\nexec "{LMP}" {caps} "$@"\n')
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return path


def test_every_example_folder_has_a_readme_with_commands():
    folders = {p.parent for p in EXAMPLES.iterdir() if p.is_dir()}
    assert folders <= {p.parent for p in READMES}
    runnable = [p for p in READMES if command_blocks(p.read_text())]
    assert len(runnable) >= 8, runnable


@requires_lammps
@pytest.mark.parametrize("readme", [p for p in READMES if command_blocks(p.read_text())],
                         ids=lambda p: str(p.relative_to(EXAMPLES)))
def test_readme_commands_run_as_written(readme, tmp_path):
    work = tmp_path / "work"
    work.mkdir()
    wrapper = write_wrapper(tmp_path)
    lines = [shortened(line, wrapper) for block in command_blocks(readme.read_text())
             for line in block]
    script = "set -e -o pipefail\n" + "\n".join(lines) + "\n"
    env = dict(ENV, LMP=str(wrapper), **SCRIPT_ENV,
               CD_REPRO_RESULTS=str(tmp_path / "results.json"),
               CD_REPRO_RUNS=str(tmp_path / "runs"))
    proc = subprocess.run(["bash", "-c", script], cwd=work, env=env, capture_output=True,
                          text=True, timeout=600)
    assert proc.returncode == 0, (f"{readme}: exit {proc.returncode}\n{script}\n"
                                  f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    assert "ERROR" not in proc.stdout, proc.stdout[-3000:]
