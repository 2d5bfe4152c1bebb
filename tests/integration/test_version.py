"""One version number: the plugin prints it at `plugin load`, every post-processor prints it
for --version, the Python package has it as __version__, and CHANGELOG.md's newest entry and
CITATION.cff name it; all from analysis/python/cohesive_disk/_version.py."""
import os
import re
import subprocess

import pytest

import cohesive_disk
from lammps_runner import BUILD, ENV, LMP, PLUGIN, ROOT, requires_lammps, run_lammps


def source_version():
    text = open(os.path.join(ROOT, "analysis/python/cohesive_disk/_version.py")).read()
    return re.search(r'^__version__ = "([0-9.]+)"$', text, re.M).group(1)


def test_package_has_the_source_version():
    assert cohesive_disk.__version__ == source_version()


def test_changelog_and_citation_name_the_version():
    changelog = open(os.path.join(ROOT, "CHANGELOG.md")).read()
    newest = re.search(r"^## ([0-9.]+)", changelog, re.M).group(1)
    assert newest == source_version()
    citation = open(os.path.join(ROOT, "CITATION.cff")).read()
    assert re.search(r'^version: "([0-9.]+)"$', citation, re.M).group(1) == source_version()


@pytest.mark.parametrize("program", ["cd-forces", "cd-rigidity", "cd-structure", "cd-elastic"])
def test_post_processor_prints_the_version(program):
    path = os.path.join(BUILD, "bin", program)
    if not os.path.exists(path):
        pytest.skip(f"{program} is not built")
    out = subprocess.run([path, "--version"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == f"{program} (cohesive-disk {source_version()})"


@requires_lammps
def test_plugin_prints_the_version_at_load(tmp_path):
    run = run_lammps("plugin load ${plugin}\n", tmp_path)
    assert f"cohesive-disk {source_version()} (plugin for LAMMPS" in run.output
    assert f"cohesive-disk {source_version()} (plugin for LAMMPS" in open(run.path("log.lammps")).read()


@requires_lammps
def test_plugin_prints_the_version_once_on_two_ranks(tmp_path):
    """Rank 0 alone prints it: a second rank's line reached mpirun's stdout when it was flushed,
    once inside a thermo line of rank 0 (a thermo table read from the output lost a step)."""
    run = run_lammps("plugin load ${plugin}\n", tmp_path, nprocs=2)
    assert run.output.count(f"cohesive-disk {source_version()} (plugin for LAMMPS") == 1



@requires_lammps
def test_plugin_prints_the_version_once_when_autoloaded_and_loaded_again(tmp_path):
    """LAMMPS_PLUGIN_PATH (build/env.sh sets it) autoloads the plugin at start-up; an input's own
    `plugin load` of the same file then registers nothing (LAMMPS skips each style already
    there): the version line comes once, from the load that registered the styles (twice
    before)."""
    (tmp_path / "in.twice").write_text(f"plugin load {PLUGIN}\n")
    env = dict(ENV, LAMMPS_PLUGIN_PATH=os.path.dirname(PLUGIN))
    out = subprocess.run([LMP, "-in", "in.twice"], cwd=tmp_path, capture_output=True, text=True,
                         env=env, timeout=120)
    assert out.returncode == 0, out.stdout + out.stderr
    assert f"Loaded 1 plugins from {os.path.dirname(PLUGIN)}" in out.stdout     # autoloaded
    assert out.stdout.count(f"cohesive-disk {source_version()} (plugin for LAMMPS") == 1
