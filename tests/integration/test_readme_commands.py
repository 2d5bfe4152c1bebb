"""Every command block of every README and docs page runs as written, each from an empty
temporary folder, and gives what the page promises: a page cannot describe a command that
fails, or one that works only after another page's commands.

Pages: README.md, examples/**/README.md and the docs pages (docs/*.rst) with commands; not
bench/README.md (its commands are the benchmarks themselves, minutes each; tests/integration/
test_bench_probes.py runs the probes) nor studies/** (each study's tests run its workflow), and
not docs/units.rst, whose commands
tests/integration/test_units.py runs as written and checks in three unit systems.

A block (tests/command_blocks.py) is a Markdown code block (fenced by ```, or indented by four
spaces after a blank line) or an RST ``.. code-block:: bash`` / ``python``.  Each README block
runs alone, in a new empty folder, as one ``bash`` script with ``set -e -o pipefail`` in the
environment of build/env.sh ("everything runs after source build/env.sh"); a docs page's blocks
run in order in one folder (a page is one session on a state), which first holds the states
the page reads (``GIVEN``: a small method-1 packing, written by the fixture, at every prefix the
page names).  Blocks that are files (a ``title="in.minimal"`` or ``:caption:`` block) are
written into the folder; python blocks run with python3.  A block marked ``skip="why"`` is not
run (README.md: the setup and the whole test suite, which this test is part of, and the
commands for a LAMMPS of your own).  What differs from the page, only to keep the run short:

- ``source build/env.sh`` sources the checkout's build/env.sh, then points ``$LMP`` at a
  wrapper that prepends caps to every LAMMPS run, whoever starts it (README lines, run.sh,
  scan.py).  LAMMPS keeps the first definition of an index variable, so the caps win over the
  page's values: ``-var max_steps 1000 -var agg_max_steps 1000 -var steps 500 -var
  settle_steps 500 -var settle_check_steps 500 -var settle_cycles 1 -var ramp_time 0.5
  -var require_eq 0`` (stages capped at 1000 steps are not in equilibrium: require_eq's stop,
  exit status 4, is tested in test_examples.py) and a log file of its own per run
  (``-log lmp-<pid>.log``, unless the command names one), so that every log is checked;
- ``--n <number>`` becomes ``--n 40`` (I-state size); the scripts' environment N=40,
  MAX_STEPS=1000, and ALLOW_SEVERAL_AGGREGATES=1 (the flagship would stop, as it should, on
  an aggregation capped at 1000 steps);
- ``~`` is the temporary folder (HOME), so nothing is written outside it.

Checked after each block: its exit status, no LAMMPS ERROR, the files and lines it promises
(``PROMISES``), and that every thermo table of every LAMMPS log it wrote names its columns the
examples' way (``phi`` ..., ``cohesive_disk.log.thermo_tables``).

Measured: 17 s for all pages on 2 shared cores; the double triangle (25 runs), the V0
scan and the flagship take most of it.
"""
import glob
import os
import re
import shutil
import stat
import subprocess
from pathlib import Path

import pytest

from cohesive_disk import log as lammps_log
from cohesive_disk.istate import make_istate, write_data
from command_blocks import page_blocks
from lammps_runner import ENV, LMP, ROOT, requires_lammps

ROOT_PATH = Path(ROOT)
EXCLUDED = ("bench/",)
RUN_ELSEWHERE = {"docs/units.rst": "tests/integration/test_units.py"}
CAPS = {"max_steps": 1000, "agg_max_steps": 1000, "steps": 500, "settle_steps": 500,
        "settle_check_steps": 500, "settle_cycles": 1, "ramp_time": 0.5, "require_eq": 0}
SCRIPT_ENV = {"N": "40", "MAX_STEPS": "1000", "ALLOW_SEVERAL_AGGREGATES": "1"}
COMMAND_LANGUAGES = ("", "bash", "sh", "console", "python")

# state prefixes a docs page reads, written by the fixture before the page's commands run
GIVEN = {"docs/analysis.rst": ("out/final", "cluster", "S"),
         "docs/elastic.rst": ("out/final",)}
# per page: block index (README) or "page" (docs) -> (files or globs, lines of the output)
PROMISES = {
    "README.md": {0: (["istate.data", "log.mpi"],
                      [r"^Phi = 0\.30000 at the start$",
                       r"^Phi = 0\.3\d{4} after 2000 steps at P\* = 0\.01$"]),
                  1: ([], [r"^Phi = 0\.3\d{4} \(from Python\)$"])},
    "examples/common/README.md": {0: (["istate.data", "istate_v0.data"], []),
                                  1: (["istate_um.data"], [r"a=10, m\(a\)=630"])},
    "examples/double_triangle/README.md": {0: (["dt*", "out/dt_scan/forces.csv",
                                                "out/dt_scan/forces.png"], [])},
    "examples/flagship/README.md": {0: (["out/flagship/state_p001.atoms",
                                         "out/flagship/network_p0.png",
                                         "out/flagship/phi_time.png"],
                                        [r"=== flagship summary ==="])},
    "examples/method1/README.md": {0: (["out/m1.atoms", "out/m1.contacts", "out/m1.json"],
                                       [r"^EQUILIBRIUM METHOD1 ", r'"z":'])},
    "examples/method2/README.md": {0: (["out/m2A_p001.atoms", "out/m2B_p001.atoms"],
                                       [r"^EQUILIBRIUM P001 "]),
                                   1: (["out/m2A_agg.restart", "out/m2A_p001.atoms"],
                                       [r"^EQUILIBRIUM P001 "])},
    "examples/restart/README.md": {0: (["out/restart/packing.restart",
                                        "out/restart/forces_read.dump"], [])},
    "examples/v0_scan/README.md": {0: (["out/v0_scan/summary.txt"], [r"^flagged stages: \d+"])},
    "docs/analysis.rst": {"page": (["rigidity.json", "network.png", "aggregates.png", "phi.png",
                                    "forces.png", "s.json", "sk.png"], [])},
    "docs/elastic.rst": {"page": (["elastic.json", "dos.png", "mode.png", "moduli.png"], [])},
}


def is_page(path):
    rel = path.relative_to(ROOT_PATH).as_posix()
    return not (rel + "/").startswith(EXCLUDED)


def runnable(block):
    return not block.skip and not block.caption and block.language in COMMAND_LANGUAGES


def pages():
    """Every README and docs page with at least one block to run."""
    found = [ROOT_PATH / "README.md"] + sorted((ROOT_PATH / "examples").rglob("README.md"))
    found += sorted((ROOT_PATH / "docs").glob("*.rst"))
    found = [p for p in found if is_page(p)]
    return [p for p in found if any(runnable(b) for b in page_blocks(p))]


def relative(page):
    return page.relative_to(ROOT_PATH).as_posix()


def shortened(line, wrapper):
    """The page's line with the substitutions of the module docstring."""
    if re.match(r"source build/env\.sh(\s|$)", line.strip()):
        return f'source "{ROOT}/build/env.sh" && export LMP="{wrapper}"'
    return re.sub(r"--n \d+", "--n 40", line)


def script_of(block, wrapper):
    """The bash text that runs a block as the user would type it."""
    if block.language == "python":
        return "python3 - <<'CD_PYTHON_BLOCK'\n" + "\n".join(block.lines) + "\nCD_PYTHON_BLOCK"
    return "\n".join(shortened(line, wrapper) for line in block.lines)


def write_wrapper(folder):
    """An executable that runs the real LAMMPS with the caps and a log of its own prepended."""
    caps = " ".join(f"-var {k} {v}" for k, v in CAPS.items())
    path = folder / "lmp-capped"
    path.write_text(f'#!/bin/sh\nexec "{LMP}" {caps} -log "lmp-$$.log" "$@"\n')
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return path


def run_script(text, work, tmp_path, wrapper):
    env = dict(ENV, LMP=str(wrapper), HOME=str(tmp_path), **SCRIPT_ENV)
    return subprocess.run(["bash", "-c", "set -e -o pipefail\n" + text + "\n"], cwd=work,
                          env=env, capture_output=True, text=True, timeout=600)


def check(proc, work, promise, where):
    """Exit status, no LAMMPS ERROR, the promised files and lines, the logs' column names."""
    assert proc.returncode == 0, (f"{where}: exit {proc.returncode}\n{proc.stdout[-3000:]}\n"
                                  f"{proc.stderr[-3000:]}")
    assert not re.search(r"^ERROR", proc.stdout, re.M), proc.stdout[-3000:]
    files, lines = promise
    for pattern in files:
        assert glob.glob(str(work / pattern)), f"{where}: no {pattern} in {sorted(os.listdir(work))}"
    for pattern in lines:
        assert re.search(pattern, proc.stdout, re.M), f"{where}: no line {pattern!r}"
    for path in glob.glob(str(work / "**" / "*"), recursive=True):
        if not (path.endswith(".log") or os.path.basename(path) in ("log.lammps", "log.mpi")):
            continue
        text = open(path, errors="replace").read()
        if not text.startswith("LAMMPS ("):
            continue
        for table in lammps_log.thermo_tables(text):
            assert "phi" in table, f"{where}: {path} has thermo columns {sorted(table)}"


@pytest.fixture(scope="module")
def state(tmp_path_factory):
    """A small method-1 packing (60 disks, in.method1 with settling) for the docs pages."""
    folder = tmp_path_factory.mktemp("given_state")
    pos, diam, side = make_istate(60, 0.36, 1)
    write_data(folder / "istate.data", pos, diam, side)
    proc = subprocess.run([LMP, "-in", str(ROOT_PATH / "examples/method1/in.method1"), "-var",
                           "data", "istate.data", "-var", "out", "final", "-var", "max_steps",
                           "20000", "-var", "settle_damping", "1.0", "-log", "log.lammps", "-screen",
                           "none"], cwd=folder, env=ENV, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stdout[-2000:]
    return folder / "final"


def give(work, prefix, state):
    """The fixture's state at `prefix` (.atoms, .contacts, .json) in `work`, and the log of the
    run that wrote it beside it (log.lammps)."""
    (work / prefix).parent.mkdir(parents=True, exist_ok=True)
    for ext in (".atoms", ".contacts", ".json"):
        shutil.copy(str(state) + ext, str(work / prefix) + ext)
    shutil.copy(state.parent / "log.lammps", (work / prefix).parent / "log.lammps")


def test_every_example_folder_has_a_readme_with_commands():
    readmes = [p for p in (ROOT_PATH / "examples").rglob("README.md") if is_page(p)]
    folders = {p for p in (ROOT_PATH / "examples").iterdir() if p.is_dir() and is_page(p)}
    assert folders <= {p.parent for p in readmes}
    assert len([p for p in pages() if relative(p).startswith("examples/")]) >= 7


def test_every_promise_names_a_page_that_runs():
    names = {relative(p) for p in pages()}
    assert set(PROMISES) <= names, set(PROMISES) - names
    assert "README.md" in names and "docs/analysis.rst" in names
    for page, test in RUN_ELSEWHERE.items():  # pages with commands that another test runs
        assert page in names and f"docs/{Path(page).name}" in (ROOT_PATH / test).read_text()


@requires_lammps
@pytest.mark.parametrize("page", [p for p in pages() if relative(p) not in RUN_ELSEWHERE],
                         ids=relative)
def test_page_commands_run_as_written_from_an_empty_folder(page, tmp_path, request):
    name = relative(page)
    blocks = page_blocks(page)
    wrapper = write_wrapper(tmp_path)
    promises = PROMISES.get(name, {})

    def fresh(label):
        work = tmp_path / f"work_{label}"
        work.mkdir()
        for block in blocks:  # the files the page asks the reader to write
            if block.caption and not block.skip:
                (work / block.caption).write_text("\n".join(block.lines) + "\n")
        return work

    if name.startswith("docs/"):
        work = fresh("page")
        state = request.getfixturevalue("state") if name in GIVEN else None
        for prefix in GIVEN.get(name, ()):
            give(work, prefix, state)
        if name == "docs/elastic.rst":  # moduli(["a.json", "b.json"]): two results given
            for result in ("a.json", "b.json"):
                out = subprocess.run(["cd-elastic", "--atoms", "out/final.atoms", "--contacts",
                                      "out/final.contacts", "--no-modes", "--json", result],
                                     cwd=work, env=ENV, capture_output=True, text=True)
                assert out.returncode == 0, out.stderr
        text = "\n".join(script_of(b, wrapper) for b in blocks if runnable(b))
        check(run_script(text, work, tmp_path, wrapper), work,
              promises.get("page", ([], [])), name)
        return
    for k, block in enumerate(b for b in blocks if runnable(b)):
        work = fresh(k)
        proc = run_script(script_of(block, wrapper), work, tmp_path, wrapper)
        check(proc, work, promises.get(k, ([], [])), f"{name} block {k}")
