"""The extended-XYZ export: re-read with numpy, every disk's id, radius, position, velocity
and force come back, with the cell as Lattice and the periodic axes as pbc."""

import shlex

import numpy as np

from analysis_builders import make_state, save
from cohesive_disk import read_state
from cohesive_disk.extxyz import write_extxyz


def read_extxyz(path):
    """(header key -> value, {property: (N, width) array}) of a one-frame extended XYZ file."""
    lines = open(path).read().splitlines()
    n = int(lines[0])
    header = dict(word.split("=", 1) for word in shlex.split(lines[1]))
    rows = np.loadtxt(lines[2:2 + n], ndmin=2)
    spec = header["Properties"].split(":")
    out, col = {}, 0
    for name, width in zip(spec[0::3], map(int, spec[2::3])):
        out[name] = rows[:, col:col + width]
        col += width
    assert col == rows.shape[1] and len(rows) == n
    return header, out


def test_extxyz_round_trip(tmp_path):
    x = np.array([[0.3, 2.0], [1.3, 2.0], [3.6, 1.0]])
    state = make_state(x, [0.5, 0.5, 0.25], [(0, 1, 1)], (4.0, 3.0), timestep=7)
    state.box.lo = np.array([-1.0, 0.5])
    state.box.hi = state.box.lo + [4.0, 3.0]
    state.v = np.array([[0.1, -0.2], [0.0, 0.3], [1e-9, 2.5]])
    state.f = np.array([[1.0, 0.0], [-1.0, 0.0], [0.0, 0.0]])
    header, props = read_extxyz(write_extxyz(state, tmp_path / "s.xyz"))
    lattice = np.array(header["Lattice"].split(), float).reshape(3, 3)
    assert lattice.tolist() == np.diag([4.0, 3.0, 1.0]).tolist()  # z edge: the largest diameter
    assert header["Origin"].split() == ["-1", "0.5", "0"]
    assert header["pbc"] == "T T F" and header["Timestep"] == "7"
    assert list(props) == ["id", "radius", "pos", "velo", "force"]
    assert props["id"][:, 0].tolist() == [1, 2, 3]
    assert props["radius"][:, 0].tolist() == [0.5, 0.5, 0.25]
    assert np.array_equal(props["pos"], np.column_stack([x, np.zeros(3)]))
    assert np.array_equal(props["velo"][:, :2], state.v) and not props["velo"][:, 2].any()
    assert np.array_equal(props["force"][:, :2], state.f)


def test_read_state_carries_velocities_and_forces_of_the_dump(tmp_path):
    state = make_state([[1.0, 1.0], [2.0, 1.0]], 0.5, [(0, 1, 1)], (4.0, 4.0))
    prefix = save(tmp_path, "s", state)
    atoms = open(f"{prefix}.atoms").read().splitlines()
    head = next(k for k, line in enumerate(atoms) if line.startswith("ITEM: ATOMS"))
    atoms[head] += " vx vy fx fy"
    for k, line in enumerate(atoms[head + 1:], head + 1):
        atoms[k] = line + f" {k}.5 -1 0.25 {k}"
    open(f"{prefix}.atoms", "w").write("\n".join(atoms) + "\n")
    back = read_state(prefix)
    rows = np.arange(head + 1, head + 3)
    assert np.array_equal(back.v, np.column_stack([rows + 0.5, -np.ones(2)]))
    assert np.array_equal(back.f, np.column_stack([np.full(2, 0.25), rows]))
    _, props = read_extxyz(write_extxyz(back, tmp_path / "s.xyz"))
    assert np.array_equal(props["velo"][:, :2], back.v)

