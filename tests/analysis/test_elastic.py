"""cd-elastic end to end: moduli against a dense numpy static condensation written here from the
definitions (eqs. (deprel1), (defstiff)), zero modes against cd-rigidity's k, spectra against numpy,
the CSV files, the plotting helpers and bad options."""

import json

import numpy as np
import pytest

from analysis_builders import chain, cluster_state, double_triangle, make_state, neighbour_pairs, ring, save, triangle
from analysis_programs import run, run_json
from bad_input_corpus import CORPUS, paths

MODELS = ("friction", "rolling", "frictionless")
KN, KT, KR, F0, D0 = 1e5, 1e5, 10.0, 1.0, 1e-3


def elastic(tmp_path, state, model, *extra, name="s"):
    prefix = save(tmp_path, f"{name}_{model}", state)
    return run_json("cd-elastic", prefix, "--model", model, "--a", 1.0, *extra)


def rigidity_k(tmp_path, state, model, name="s"):
    prefix = save(tmp_path, f"{name}_{model}", state)
    return run_json("cd-rigidity", prefix, "--model", model, "--fixed-cell", "--a", 1.0)["k"]


def contact_point_distance(d, ri, rj):
    """Distance from the centre of i to the centroid of the lens where the disks overlap: the
    two circular segments beyond the common chord, each of area R^2 acos(c/R) - c sqrt(R^2 - c^2)
    (c: distance from its centre to the chord) and centroid at 2 (R^2 - c^2)^(3/2) / (3 area)
    from its centre; ri + gap/2 when they do not overlap.  (An independent form of
    cd-rigidity's contact_point_distance.)"""
    gap = d - ri - rj
    if gap >= 0:
        return ri + gap / 2
    if d <= abs(ri - rj):  # one disk inside the other: the centroid is the smaller one's centre
        return 0.0 if ri <= rj else d
    ci = (d * d + ri * ri - rj * rj) / (2 * d)
    cj = d - ci
    area = [r * r * np.arccos(c / r) - c * np.sqrt(r * r - c * c) for r, c in ((ri, ci), (rj, cj))]
    centroid = [2 * (r * r - c * c) ** 1.5 / (3 * a) for r, c, a in ((ri, ci, area[0]), (rj, cj, area[1]))]
    return (area[0] * centroid[0] + area[1] * (d - centroid[1])) / (area[0] + area[1])


def numpy_stiffness(state, model, prestress=False):
    """Rows of relative displacements g (fixed cell), their stiffnesses k and the affine values
    d (rows x 3 Voigt strains), straight from the definitions (lever arms to the contact point,
    the centroid of the overlap); a = 1."""
    i, j = state.pair_indices()
    r = state.branch_vectors()
    rot = model != "frictionless"
    per = 3 if rot else 2
    n_f = per * state.n_disks
    strains = [np.array([[1, 0], [0, 0]]), np.array([[0, 0], [0, 1]]),
               np.array([[0, 0.5], [0.5, 0]])]
    g, k, d = [], [], []
    for p in range(state.n_pairs):
        length = np.linalg.norm(r[p])
        n = r[p] / length
        t = np.array([-n[1], n[0]])
        contact = bool(state.pairs["contact"][p])
        rows = [(n, KN if contact else -F0 / D0, 0.0)]
        if contact and model != "frictionless":
            rows.append((t, KT, 1.0))
        if prestress and state.pairs["N"][p] != 0:
            rows.append((t, -state.pairs["N"][p] / length, 0.0))
        for e, stiff, lever in rows:
            row = np.zeros(n_f)
            row[per * j[p]:per * j[p] + 2] += e
            row[per * i[p]:per * i[p] + 2] -= e
            if rot and lever:
                li = contact_point_distance(length, state.radius[i[p]], state.radius[j[p]])
                row[per * i[p] + 2] -= li
                row[per * j[p] + 2] -= length - li
            g.append(row)
            k.append(stiff)
            d.append([e @ eps @ r[p] for eps in strains])
        if model == "rolling" and contact:
            row = np.zeros(n_f)
            row[per * j[p] + 2], row[per * i[p] + 2] = 1.0, -1.0
            g.append(row)
            k.append(KR)
            d.append([0.0, 0.0, 0.0])
    return np.array(g).reshape(-1, n_f), np.array(k), np.array(d).reshape(-1, 3)


def numpy_moduli(state, model, prestress=False):
    """C = (d^T k d - F^T K^+ F) / A with F = -G^T k d: the relaxed energy of each strain."""
    g, k, d = numpy_stiffness(state, model, prestress)
    stiffness = g.T @ (k[:, None] * g)
    force = -g.T @ (k[:, None] * d)
    relaxed = np.linalg.lstsq(stiffness, force, rcond=1e-11)[0]
    affine = d.T @ (k[:, None] * d)
    return (affine - force.T @ relaxed) / state.box.area, affine / state.box.area


def random_packing(seed, n=70, box=(5.0, 5.0)):
    rng = np.random.default_rng(seed)
    x = rng.uniform(0, box[0], size=(n, 2))
    radius = rng.uniform(0.3, 0.5, size=n)
    pairs = neighbour_pairs(x, radius, box, 0.0, 0.05)
    normal = rng.uniform(-1.0, 3.0, size=len(pairs))
    return make_state(x, radius, pairs, box, forces={"N": normal})


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("model", MODELS)
def test_moduli_of_random_packings_match_a_dense_condensation(tmp_path, seed, model):
    state = random_packing(seed)
    c, c_affine = numpy_moduli(state, model)
    out = elastic(tmp_path, state, model, "--no-modes")["moduli"]
    assert out["solved"], out["failure"]
    scale = np.abs(c_affine).max()
    assert np.allclose(out["C"], c, rtol=0, atol=1e-8 * scale)
    assert np.allclose(out["C_affine"], c_affine, rtol=0, atol=1e-10 * scale)
    assert out["residual"] < 1e-8 and out["asymmetry"] < 1e-8
    assert out["bulk"] == pytest.approx((c[0, 0] + c[1, 1] + 2 * c[0, 1]) / 4, abs=1e-8 * scale)


@pytest.mark.parametrize("model", MODELS)
def test_prestress_term_matches_the_dense_condensation(tmp_path, model):
    state = random_packing(4)
    c, _ = numpy_moduli(state, model, prestress=True)
    out = elastic(tmp_path, state, model, "--no-modes", "--prestress")
    assert out["prestress"] is True
    assert np.allclose(out["moduli"]["C"], c, rtol=0, atol=1e-8 * np.abs(c).max())


# zero modes of K (fixed cell) = k of cd-rigidity --fixed-cell, by the eigenvalues and by inertia
CLUSTERS = {"triangle": triangle(), "double_triangle": double_triangle(), "chain": chain(5),
            "ring": ring(6)}


@pytest.mark.parametrize("name", CLUSTERS)
@pytest.mark.parametrize("model", MODELS)
def test_zero_modes_of_small_clusters_equal_rigidity_k(tmp_path, name, model):
    state = cluster_state(CLUSTERS[name])
    k = rigidity_k(tmp_path, state, model, name)
    modes = elastic(tmp_path, state, model, name=name)["modes"]
    assert modes["complete"] and modes["zero_modes"] == k and modes["zero_modes_inertia"] == k


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("model", MODELS)
def test_zero_modes_of_random_packings_equal_rigidity_k(tmp_path, seed, model):
    state = random_packing(seed)
    k = rigidity_k(tmp_path, state, model, f"p{seed}")
    out = elastic(tmp_path, state, model, name=f"p{seed}")
    assert out["modes"]["zero_modes"] == k and out["modes"]["zero_modes_inertia"] == k
    # the moduli solve pins the same number of unknowns (rattlers aside)
    per = 2 if model == "frictionless" else 3
    assert out["moduli"]["zero_pivots"] + per * out["moduli"]["rattlers"] == k


@pytest.mark.parametrize("model", MODELS)
def test_spectrum_matches_numpy(tmp_path, model):
    state = random_packing(5)
    g, k, _ = numpy_stiffness(state, model)
    stiffness = g.T @ (k[:, None] * g)
    m = (2 * state.radius) ** 2
    per = 2 if model == "frictionless" else 3
    mass = np.repeat(m, per) if per == 2 else np.column_stack([m, m, m * (2 * state.radius) ** 2 / 8]).ravel()
    a = stiffness / np.sqrt(np.outer(mass, mass))
    expected = np.linalg.eigvalsh(a)
    out = elastic(tmp_path, state, model)["modes"]
    assert out["method"] == "dense" and out["mass_source"] == "dump"
    assert np.allclose(out["omega2"], expected, rtol=0, atol=1e-9 * np.abs(expected).max())


def triangular_lattice(nx, ny):
    x = [[(i + 0.5 * (j % 2)), j * np.sqrt(3) / 2] for j in range(ny) for i in range(nx)]
    return np.array(x) + 0.1, (nx * 1.0, ny * np.sqrt(3) / 2)


def test_triangular_lattice_csv_files_and_pictures(tmp_path):
    x, box = triangular_lattice(8, 8)
    state = make_state(x, 0.5 - 1e-7, neighbour_pairs(x, 0.5 - 1e-7, box, contact_gap=1e-6), box)
    prefix = save(tmp_path, "tri", state)
    out = run_json("cd-elastic", prefix, "--model", "frictionless", "--kn", 1e4,
                   "--csv-prefix", tmp_path / "tri", "--vectors", 3)
    assert out["moduli"]["bulk"] == pytest.approx(np.sqrt(3) / 2 * 1e4, rel=1e-9)
    from cohesive_disk import elastic as el
    from cohesive_disk.plot import read_csv
    modes = read_csv(tmp_path / "tri_modes.csv")
    assert modes["zero"].sum() == 2 and len(modes["omega"]) == 128
    vectors = read_csv(tmp_path / "tri_mode_vectors.csv")
    assert len(vectors["id"]) == 3 * 64
    # the lowest non-zero modes of a periodic lattice are long-wavelength phonons: extended
    assert np.all(modes["participation"][2:5] > 0.5)
    fig = el.density_of_states(tmp_path / "tri")
    fig.savefig(tmp_path / "dos.png")
    fig = el.mode_picture(tmp_path / "tri", mode=int(vectors["mode"][0]))
    fig.savefig(tmp_path / "mode.png")
    fig = el.moduli([out], labels=["triangular"])
    fig.savefig(tmp_path / "moduli.png")
    assert (tmp_path / "dos.png").stat().st_size > 1000


@pytest.mark.parametrize("option,value", [("--modes", 0), ("--dos-bins", 0), ("--model", "x"),
                                          ("--zero-tolerance", 2), ("--kn", -1)])
def test_bad_options_name_the_option(tmp_path, option, value):
    prefix = save(tmp_path, "t", cluster_state(triangle()))
    proc = run("cd-elastic", "--atoms", f"{prefix}.atoms", "--contacts", f"{prefix}.contacts",
               option, value, check=False)
    assert proc.returncode == 2
    assert proc.stderr.startswith("cd-elastic: error:") and option.lstrip("-") in proc.stderr


@pytest.mark.parametrize("atoms,contacts,file,line,problem", CORPUS)
def test_bad_dumps_are_rejected_like_by_the_other_programs(atoms, contacts, file, line, problem):
    a, c = paths(atoms, contacts)
    proc = run("cd-elastic", "--atoms", a, "--contacts", c, check=False)
    assert proc.returncode == 2, proc.stderr
    assert proc.stdout == ""
    message = proc.stderr.strip()
    assert message.startswith("cd-elastic: error: ") and "\n" not in message
    assert f"{file}:{line}: " in message and problem.lower() in message.lower(), message


def test_described_stiffness_is_the_default_and_options_win(tmp_path):
    x, box = triangular_lattice(4, 4)
    # overlaps of 2e-7: Ne = -kn h = 0.004 in every contact, F0 = 0.004 so that N = 0 (no
    # prestress: the bulk modulus is the lattice's sqrt(3)/2 kn)
    f0 = 2e4 * 2e-7
    state = make_state(x, 0.5 + 1e-7, neighbour_pairs(x, 0.5 + 1e-7, box, contact_gap=1e-6), box,
                       f0=f0)
    prefix = save(tmp_path, "described", state)
    with open(f"{prefix}.json", "w") as f:
        json.dump({"format": "cohesive-disk state 1", "units": "lj", "a": 1, "pressure": None,
                   "pstar": None, "coefficients": dict(kn=2e4, kt=2e4, zeta=0.8, mu=0.0, f0=f0,
                                                       d0=1e-3, kr=0.0, mur=0.0)}, f)
    out = run_json("cd-elastic", prefix, "--model", "frictionless", "--no-modes")
    assert out["parameters"]["kn"] == 2e4 and out["description"].endswith("described.json")
    assert out["moduli"]["bulk"] == pytest.approx(np.sqrt(3) / 2 * 2e4, rel=1e-9)
    out = run_json("cd-elastic", prefix, "--model", "frictionless", "--no-modes", "--kn", 1e4)
    assert out["moduli"]["bulk"] == pytest.approx(np.sqrt(3) / 2 * 1e4, rel=1e-9)
