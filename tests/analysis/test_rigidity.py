"""Rigidity counts N_f + h = M + k (appendix) against results known independently of the code."""

import numpy as np
import pytest
from scipy.integrate import quad

from cohesive_disk import PairKind
from analysis_builders import cluster_state, chain, double_triangle, make_state, neighbour_pairs, ring, save, triangle
from analysis_programs import run_json

MODELS = ("friction", "rolling", "frictionless")


def rigidity(tmp_path, state, model, *extra):
    prefix = save(tmp_path, f"s_{model}", state)
    return run_json("cd-rigidity", prefix, "--model", model, *extra)


# (positions, {model: (N_f, M, h, k)}) for isolated clusters in a large fixed cell.
CLUSTERS = {
    # isostatic without RR; with RR the loop adds 2 force and 1 moment self-stress
    "triangle": (triangle(), {"friction": (9, 6, 0, 3), "rolling": (9, 9, 3, 3),
                              "frictionless": (6, 3, 0, 3)}),
    # the paper's hyperstatic 4-disk, 5-contact cluster (h = 1 without RR)
    "double_triangle": (double_triangle(), {"friction": (12, 10, 1, 3), "rolling": (12, 15, 6, 3),
                                            "frictionless": (8, 5, 0, 3)}),
    # a straight chain: a tree, so no self-stress; without RR every inner disk can roll
    "chain": (chain(5), {"friction": (15, 8, 0, 7), "rolling": (15, 12, 0, 3),
                         "frictionless": (10, 4, 0, 6)}),
}


@pytest.mark.parametrize("name", CLUSTERS)
@pytest.mark.parametrize("model", MODELS)
def test_small_cluster_counts(tmp_path, name, model):
    x, expected = CLUSTERS[name]
    out = rigidity(tmp_path, cluster_state(x), model, "--fixed-cell")
    n_f, m, h, k = expected[model]
    assert (out["N_f"], out["M"], out["h"], out["k"]) == (n_f, m, h, k)
    assert out["identity_holds"] and out["N_f"] + out["h"] == out["M"] + out["k"]
    assert out["model"] == model
    # a free cluster keeps its rigid-body motions: K is not positive definite
    assert out["positive_definite"] is False


@pytest.mark.parametrize("decimals", [5, 6, 8])
def test_double_triangle_rotates_rigidly_with_rolling_resistance(tmp_path, decimals):
    """The issue's case: centres 0.99999 apart in a 20 x 20 cell, the positions rounded as a dump
    writes them, so that the five distances differ slightly. With the radii as lever arms a rigid
    rotation left a residual omega h on every tangential row and the SVD found a rank one too
    high (h, k = 5, 2); counting frames gives h = 3 N_c - 3 N + 3 = 6 and k = 3."""
    d = 0.99999
    x = np.array([[10, 10], [10 + d, 10], [10 + d / 2, 10 + d * np.sqrt(3) / 2],
                  [10 + d / 2, 10 - d * np.sqrt(3) / 2]]).round(decimals)
    state = make_state(x, 0.5, neighbour_pairs(x, 0.5, (20, 20)), (20, 20))
    expected = {"friction": (12, 10, 1, 3), "rolling": (12, 15, 6, 3), "frictionless": (8, 5, 0, 3)}
    for model, counts in expected.items():
        out = rigidity(tmp_path, state, model, "--fixed-cell")
        assert (out["N_f"], out["M"], out["h"], out["k"]) == counts, model
        assert out["k_internal"] == 0


def test_ring_with_rolling_resistance_has_three_self_stresses(tmp_path):
    out = rigidity(tmp_path, cluster_state(ring(6)), "rolling", "--fixed-cell")
    # 2 components of the force circulating round the loop + a uniform rolling moment
    assert (out["N_f"], out["M"], out["h"], out["k"], out["k_internal"]) == (18, 18, 3, 3, 0)


def test_ring_without_rolling_resistance_is_floppy(tmp_path):
    out = rigidity(tmp_path, cluster_state(ring(6)), "friction", "--fixed-cell")
    # 3N + h = 2 N_c + k: a 6-ring of frictional disks has 3 internal mechanisms
    assert (out["h"], out["k"], out["k_internal"]) == (0, 6, 3)


def triangular_lattice(nx, ny, d=1.0):
    x = [[(i + 0.5 * (j % 2)) * d, j * d * np.sqrt(3) / 2] for j in range(ny) for i in range(nx)]
    return np.array(x) + 0.1, (nx * d, ny * d * np.sqrt(3) / 2)


@pytest.mark.parametrize("model", MODELS)
def test_periodic_triangular_lattice_is_rigid(tmp_path, model):
    x, box = triangular_lattice(4, 4)
    state = make_state(x, 0.5 - 1e-7, neighbour_pairs(x, 0.5 - 1e-7, box, contact_gap=1e-6), box)
    out = rigidity(tmp_path, state, model, "--fixed-cell")
    assert out["n_contacts"] == 3 * 16
    assert out["k"] == 2  # the two global translations only
    assert out["positive_definite"] is True
    free = rigidity(tmp_path, state, model)
    assert free["N_f"] == out["N_f"] + 2 and free["k"] == 2 and free["positive_definite"] is True


def test_sparse_qr_path_on_a_larger_lattice(tmp_path):
    x, box = triangular_lattice(24, 24)
    state = make_state(x, 0.5 - 1e-7, neighbour_pairs(x, 0.5 - 1e-7, box, contact_gap=1e-6), box)
    out = rigidity(tmp_path, state, "friction", "--svd-limit", 100)
    assert out["rank_method"] == "spqr" and out["rank_svd"] == -1
    assert (out["N_f"], out["M"], out["k"], out["h"]) == (3 * 576 + 2, 6 * 576, 2, 6 * 576 - 3 * 576)


def test_rattler_makes_stiffness_singular(tmp_path):
    x, box = triangular_lattice(4, 4)
    pairs = [p for p in neighbour_pairs(x, 0.5 - 1e-7, box, contact_gap=1e-6) if 5 not in p[:2]]
    out = rigidity(tmp_path, make_state(x, 0.5 - 1e-7, pairs, box), "friction", "--fixed-cell")
    assert out["k"] == 2 + 3 and out["positive_definite"] is False


# ---- random packings against a dense SVD rank computed here, independently -------------------

def lens_centroid(d, ri, rj):
    """Distance from the centre of i to the centroid of the intersection of two disks (the
    contact point, section II), by quadrature across the line of centres; the middle of the gap
    for disks apart."""
    if d >= ri + rj:
        return ri + (d - ri - rj) / 2
    width = lambda x: 2 * np.sqrt(max(0.0, min(ri ** 2 - x ** 2, rj ** 2 - (d - x) ** 2)))  # noqa: E731
    lo, hi = max(-ri, d - rj), min(ri, d + rj)
    chord = (d ** 2 + ri ** 2 - rj ** 2) / (2 * d)  # where the width changes formula
    chord = [chord] if lo < chord < hi else None
    area = quad(width, lo, hi, points=chord, epsabs=0, epsrel=1e-10)[0]
    return quad(lambda x: x * width(x), lo, hi, points=chord, epsabs=0, epsrel=1e-10)[0] / area


def numpy_rigidity_matrix(state, model, fixed_cell):
    """G built directly from the definition of the relative displacements (eq. (deprel1)), with
    the lever arms from the centres to the contact point."""
    i, j = state.pair_indices()
    r = state.branch_vectors()
    a = state.largest_diameter()
    rot = model != "frictionless"
    per = 3 if rot else 2
    n_f = per * state.n_disks + (0 if fixed_cell else 2)
    rows = []
    for p in range(state.n_pairs):
        n = r[p] / np.linalg.norm(r[p])
        t = np.array([-n[1], n[0]])
        li = lens_centroid(np.linalg.norm(r[p]), state.radius[i[p]], state.radius[j[p]])
        lj = np.linalg.norm(r[p]) - li
        directions = [n] if (model == "frictionless"
                             or state.pairs["contact"][p] != PairKind.CONTACT) else [n, t]
        for e in directions:
            g = np.zeros(n_f)
            g[per * j[p]:per * j[p] + 2] += e
            g[per * i[p]:per * i[p] + 2] -= e
            if rot and e is t:
                g[per * i[p] + 2] -= li / a
                g[per * j[p] + 2] -= lj / a
            if not fixed_cell:
                g[-2:] = -e * r[p] / a
            rows.append(g)
        if model == "rolling" and state.pairs["contact"][p] == PairKind.CONTACT:
            g = np.zeros(n_f)
            g[per * j[p] + 2], g[per * i[p] + 2] = 1.0, -1.0
            rows.append(g)
    return np.array(rows).reshape(-1, n_f)


def random_packing(seed, n=24, box=(4.5, 4.5)):
    rng = np.random.default_rng(seed)
    x = rng.uniform(0, box[0], size=(n, 2))
    radius = rng.uniform(0.25, 0.5, size=n)
    return make_state(x, radius, neighbour_pairs(x, radius, box, 0.0, 0.08), box)


@pytest.mark.parametrize("seed", [1, 2, 3])
@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("fixed", [True, False])
def test_random_packing_rank_matches_dense_svd(tmp_path, seed, model, fixed):
    state = random_packing(seed)
    g = numpy_rigidity_matrix(state, model, fixed)
    rank = np.linalg.matrix_rank(g) if g.size else 0
    out = rigidity(tmp_path, state, model, "--svd-limit", -1, *(["--fixed-cell"] if fixed else []))
    assert (out["N_f"], out["M"]) == g.shape[::-1]
    assert out["rank"] == rank and out["rank_svd"] == rank and out["rank_spqr"] == rank
    assert out["identity_holds"]
    assert out["k"] == g.shape[1] - rank and out["h"] == g.shape[0] - rank
