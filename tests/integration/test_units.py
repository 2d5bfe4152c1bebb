"""The same scene in lj and in SI units is the same physics: a method-1 compaction of cohesive
disks with friction and rolling resistance, written in the paper's reduced units (a = F0 = m(a)
= 1) and in SI with a = 10 um, F0 = 1e-7 N, m(a) = 1e-12 kg (T0 = sqrt(m a / F0) = 1e-5 s),
gives the same trajectory in reduced units, the same equilibrium-criterion ratios and the same
analysis of the written state (cd-forces with --a and --f0)."""
import json
import os
import re
import subprocess

import numpy as np
import pytest

from cohesive_disk import log
from cohesive_disk.istate import make_istate, write_data
from command_blocks import page_blocks
from lammps_runner import BUILD, ENV, ROOT, read_dump, requires_lammps, run_lammps

pytestmark = requires_lammps

UNITS = {"lj": dict(a=1.0, f0=1.0, m=1.0), "si": dict(a=1e-5, f0=1e-7, m=1e-12)}

SCENE = """plugin load ${plugin}
units ${units}
dimension 2
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
variable a equal ${A}
variable F0 equal ${F}
variable M0 equal ${M}
variable T0 equal sqrt(v_M0*v_a/v_F0)
read_data istate.data
variable m atom v_M0*(2*radius/v_a)^2
set group all mass v_m
variable kn equal 1e4*v_F0/v_a
variable d0 equal 1e-3*v_a
variable kr equal 1e-4*v_kn*v_a^2
variable mur equal 0.005*v_a
variable skin equal 0.2*v_a
neighbor ${skin} bin
neigh_modify every 1 delay 0 check yes
pair_style cohesive/disk
pair_coeff * * kn ${kn} kt ${kn} zeta 0.8 mu 0.5 f0 ${F0} d0 ${d0} kr ${kr} mur ${mur}
fix int all nve/sphere disc
fix 2d all enforce2d
variable p equal 0.01*v_F0/v_a
fix baro all pr/baro aniso ${p}
compute eq all cohesive/equilibrium baro baro
variable dt equal 2*PI*sqrt(0.125/1e4)/50*v_T0
timestep ${dt}
thermo_style custom step c_eq[1] c_eq[2] c_eq[3] c_eq[4] f_baro[1] f_baro[5]
thermo_modify norm no format float %.15g
thermo 1000
run 12000
compute pairs all pair/local p1 p2 p3 p4 p5 p6 p7
compute ids all property/local patom1 patom2
dump atoms all custom 1 state.atoms id type x y radius mass vx vy omegaz fx fy
dump_modify atoms sort id format float %.17g
dump contacts all local 1 state.contacts c_ids[1] c_ids[2] c_pairs[1] c_pairs[2] c_pairs[3] &
     c_pairs[4] c_pairs[5] c_pairs[6] c_pairs[7]
dump_modify contacts colname 1 id1 colname 2 id2 colname 3 N colname 4 Ne colname 5 Nv &
            colname 6 T colname 7 Gr colname 8 h colname 9 contact format float %.17g
run 0 post no
"""


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    pos, diam, side = make_istate(150, 0.3, 3)
    out = {}
    for name, u in UNITS.items():
        folder = tmp_path_factory.mktemp(name)
        write_data(folder / "istate.data", pos * u["a"], diam * u["a"], side * u["a"])
        run = run_lammps(SCENE, folder, variables=dict(units=name, A=u["a"], F=u["f0"],
                                                       M=u["m"]))
        out[name] = (run, folder)
    return out


def test_si_trajectory_is_the_lj_one_in_reduced_units(runs):
    lj, si = (read_dump(str(runs[n][1] / "state.atoms"))[-1][2] for n in ("lj", "si"))
    u = UNITS["si"]
    t0 = np.sqrt(u["m"] * u["a"] / u["f0"])
    scale = dict(x=u["a"], y=u["a"], vx=u["a"] / t0, vy=u["a"] / t0, omegaz=1 / t0,
                 fx=u["f0"], fy=u["f0"], mass=u["m"], radius=u["a"])
    for column, factor in scale.items():
        reference = np.max(np.abs(lj[column]))
        assert np.max(np.abs(si[column] / factor - lj[column])) < 1e-7 * reference, column


def test_si_criterion_and_cell_are_the_lj_ones(runs):
    """The criterion's ratios are dimensionless; the strain rate is in 1/T0 once scaled: the
    default cell mass 0.3 sum(m) a / L is a mass in every unit system."""
    lj, si = (runs[n][0].thermo() for n in ("lj", "si"))
    t0 = 1e-5
    for k in (1, 2, 3, 4):
        c = f"c_eq[{k}]"
        assert np.allclose(si[c], lj[c], rtol=1e-6, atol=1e-12), c
    assert np.allclose(si["f_baro[1]"] * t0, lj["f_baro[1]"], rtol=1e-6, atol=1e-12)
    assert lj["f_baro[1]"][-1] > 1e-3  # the cell did move


def test_si_state_has_the_lj_analysis(runs):
    bin_dir = os.path.join(BUILD, "bin")
    result = {}
    for name, (_, folder) in runs.items():
        u = UNITS[name]
        out = subprocess.run([os.path.join(bin_dir, "cd-forces"), "--atoms",
                              str(folder / "state.atoms"), "--contacts",
                              str(folder / "state.contacts"), "--a", str(u["a"]), "--f0",
                              str(u["f0"]), "--json", str(folder / "forces.json")],
                             capture_output=True, text=True)
        assert out.returncode == 0, out.stderr
        result[name] = json.load(open(folder / "forces.json"))
    for key in ("z", "z_plus", "z_minus", "z_zero", "phi", "P_star", "rattler_fraction"):
        assert result["si"][key] == pytest.approx(result["lj"][key], rel=1e-6, abs=1e-9), key


# --- docs/units.rst's toner recipe, run as the page writes it -----------------------------------

UNITS_PAGE = os.path.join(ROOT, "docs", "units.rst")
RECIPE_N, RECIPE_STEPS = 400, 60000  # the page's sizes: 3 s a run


def recipe():
    """The page's in.toner (the LAMMPS block captioned so) and its three command blocks."""
    blocks = page_blocks(UNITS_PAGE)
    script = next(b for b in blocks if b.caption == "in.toner")
    shells = [b for b in blocks if b.language == "bash"]
    return "\n".join(script.lines) + "\n", [line for b in shells for line in b.lines if line.strip()]


def reduced_size(line):
    line = re.sub(r"--n \d+", f"--n {RECIPE_N}", line)
    return re.sub(r"-var steps \d+", f"-var steps {RECIPE_STEPS}", line)


@pytest.fixture(scope="module")
def toner(tmp_path_factory):
    """The page's commands, in groups of three (I-state, LAMMPS, cd-forces), each group in an
    empty folder: micro, si, lj in the page's order; name -> (forces JSON, thermo, folder)."""
    script, lines = recipe()
    assert len(lines) == 9, lines
    out = {}
    for group in (lines[0:3], lines[3:6], lines[6:9]):
        units = re.search(r"-var units (\w+)", group[1])
        name = units.group(1) if units else "micro"
        folder = tmp_path_factory.mktemp(f"toner_{name}")
        (folder / "in.toner").write_text(script)
        commands = "set -e\n" + "\n".join(reduced_size(line) for line in group)
        proc = subprocess.run(["bash", "-c", commands.replace("$LMP -in", "$LMP -log toner.log -in")],
                              cwd=folder, env=ENV, capture_output=True, text=True, timeout=300)
        assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
        thermo = log.thermo_tables((folder / "toner.log").read_text())[0]
        out[name] = (json.load(open(folder / "toner.json")), thermo, folder)
    assert set(out) == {"micro", "si", "lj"}
    return out


# cd-forces's values that carry a unit (in the state's units): force, length, 2D stress
SCENE_UNIT = dict({k: "force" for k in ("F0", "F1", "tolerance", "F_perc", "rumpf_force", "Ne_mean",
                                          "N_mean", "N_plus_mean", "N_minus_mean", "N_plus_rms",
                                          "N_minus_rms")}, a="length", pressure="stress")
COUNTS = ("N", "rattler_fraction", "zero_force_fraction", "x_more_than_6")
TONER = {"micro": dict(a=10.0, f0=30.0), "si": dict(a=1e-5, f0=3e-8), "lj": dict(a=1.0, f0=1.0)}


def test_units_page_recipe_gives_the_lj_state_in_micro_and_si(toner):
    """Phi, z and the force statistics (in units of F0 and P*; cd-forces's values in the
    state's units divided by F0, a or F0/a) of the same compaction are the same in the three
    unit systems; the criterion's ratios too, step by step through the first 20000 steps."""
    lj = toner["lj"][0]
    assert lj["z"] > 2.0 and lj["phi"] > 0.6  # the cell collapsed into a contact network
    keys = [k for k, v in lj.items() if isinstance(v, (int, float)) and not isinstance(v, bool)]
    assert {"z", "phi", "P_star", "z_plus", "z_minus", "N_plus_mean", "F_perc"} <= set(keys)
    for name in ("micro", "si"):
        other, u = toner[name][0], TONER[name]
        unit = dict(force=u["f0"], length=u["a"], stress=u["f0"] / u["a"])
        for key in keys:
            value = other[key] / unit[SCENE_UNIT[key]] if key in SCENE_UNIT else other[key]
            # the same contacts (counts equal), the same cell to 1e-6; the forces of a packing
            # still settling carry the rounding of each unit system, amplified: 2e-5 measured
            rel = 0 if key.startswith(("z", "n_")) or key in COUNTS else (
                1e-6 if key in ("phi", "P_star", "pressure") else 1e-4)
            assert value == pytest.approx(lj[key], rel=rel, abs=1e-12), (name, key)
        assert other["x_k"] == lj["x_k"]
        assert other["percolating"] == lj["percolating"]
        early = toner["lj"][1]["Step"] <= 20000  # before the collapse amplifies the rounding
        for k in (1, 2, 3, 4):
            column = f"c_eq[{k}]"
            assert np.allclose(toner[name][1][column][early], toner["lj"][1][column][early],
                               rtol=1e-6, atol=1e-12), (name, column)


def test_units_page_state_is_written_in_the_scene_units(toner):
    """The micro I-state is in um and pg: diameters in [5, 10], masses 630 (d/a)^2."""
    atoms = read_dump(str(toner["micro"][2] / "toner.atoms"))[-1][2]
    d = 2 * atoms["radius"]
    assert 5.0 <= d.min() and d.max() <= 10.0
    assert np.allclose(atoms["mass"], 630.0 * (d / 10.0) ** 2, rtol=1e-12)


def page_table():
    """The toner table of the page: quantity (first cell) -> (reduced, si, micro) strings."""
    text = open(UNITS_PAGE).read()
    table = text[text.index("A material: xerographic toner"):]
    table = table[table.index(".. list-table::"):table.index("The 3D pressure")]
    rows = [r for r in re.split(r"\n   \* - ", table)[1:]]
    out = {}
    for row in rows[1:]:
        cells = [c.strip() for c in re.split(r"\n     - ", row)]
        out[" ".join(cells[0].split())] = tuple(cells[1:4])
    return out


def number(cell):
    """The leading number of a table cell ("6.3e-13 kg" -> 6.3e-13)."""
    return re.match(r"[-+0-9.e]+", cell).group(0)


def agrees(written, exact):
    """`written` (a string) is `exact` rounded to the digits the page gives."""
    mantissa = written.split("e")[0].lstrip("-+").replace(".", "").lstrip("0")
    digits = max(1, len(mantissa.rstrip("0")) if "." not in written.split("e")[0]
                 else len(mantissa))
    return float(f"{exact:.{digits - 1}e}") == pytest.approx(float(written), rel=1e-9)


def test_units_page_numbers_are_the_toner_ones():
    """Each number of the table, computed here from a = 10 um, F0 = 30 nN, D0 = 1e-3 a,
    rho = 1200 kg/m^3 (m(a) = rho pi a^3 / 6, rounded to the page's 6.3e-13 kg), kappa = 1e4,
    mu = 0.5, and the unit systems' definitions (micro: um, pg, us, 1e-9 N)."""
    a, f0, d0 = 1e-5, 3e-8, 1e-8
    mass = 1200 * np.pi * a ** 3 / 6
    assert agrees("6.3e-13", mass)
    mass = 6.3e-13
    kn = 1e4 * f0 / a
    t0 = np.sqrt(mass * a / f0)
    dt_reduced = 2 * np.pi * np.sqrt(0.25 / 2 / 1e4) / 50
    si = {"*a*": a, ":math:`F_0`": f0, ":math:`D_0`": d0, "m(a)": mass, "K_N": kn,
          "K_r": 1e-4 * kn * a ** 2, "mu_r": 0.005 * a, "T_0": t0,
          "V^*": np.sqrt(f0 * d0 / mass), "P^* = 0.01": 0.01 * f0 / a,
          "time step": dt_reduced * t0}
    reduced = {"*a*": 1, ":math:`F_0`": 1, ":math:`D_0`": 1e-3, "m(a)": 1, "K_N": 1e4,
               "K_r": 1, "mu_r": 5e-3, "T_0": 1, "V^*": np.sqrt(1e-3), "P^* = 0.01": 0.01,
               "time step": dt_reduced}
    micro_unit = {"*a*": 1e-6, ":math:`F_0`": 1e-9, ":math:`D_0`": 1e-6, "m(a)": 1e-15,
                  "K_N": 1e-9 / 1e-6, "K_r": 1e-9 * 1e-6, "mu_r": 1e-6, "T_0": 1e-6,
                  "V^*": 1.0, "P^* = 0.01": 1e-9 / 1e-6, "time step": 1e-6}
    table = page_table()
    assert len(table) == len(si), list(table)
    for key in si:
        row = next(v for k, v in table.items() if k.startswith(key) or key in k)
        assert agrees(number(row[0]), reduced[key]), (key, row[0], reduced[key])
        assert agrees(number(row[1]), si[key]), (key, row[1], si[key])
        assert agrees(number(row[2]), si[key] / micro_unit[key]), (key, row[2],
                                                                   si[key] / micro_unit[key])
    # the recipe's index variables are the table's micro column
    script, _ = recipe()
    for var, key in (("a", "*a*"), ("F0", ":math:`F_0`"), ("ma", "m(a)")):
        value = float(re.search(rf"variable {var} index (\S+)", script).group(1))
        assert agrees(number(next(v for k, v in table.items() if k == key)[2]), value), var
