"""Force statistics on hand-made states whose answers are known."""

import csv
import json

import numpy as np
import pytest

from analysis_builders import make_state, save
from analysis_programs import run_json


def square_lattice(n=3, d=1.0):
    """n x n square lattice of unit disks in a periodic n x n cell; horizontal pairs first."""
    x = np.array([[(i + 0.5) * d, (j + 0.5) * d] for j in range(n) for i in range(n)])
    idx = lambda i, j: (j % n) * n + (i % n)  # noqa: E731
    horizontal = [(idx(i, j), idx(i + 1, j), 1) for j in range(n) for i in range(n)]
    vertical = [(idx(i, j), idx(i, j + 1), 1) for j in range(n) for i in range(n)]
    return x, horizontal, vertical, (n * d, n * d)


def test_compressed_rows_and_stretched_columns(tmp_path):
    x, hor, ver, box = square_lattice()
    n_force = np.r_[np.full(9, 1.0), np.full(9, -0.5)]
    ne = np.r_[np.full(9, 2.0), np.full(9, 0.5)]  # N = Ne - F0 with F0 = 1
    state = make_state(x, 0.5, hor + ver, box, forces={"N": n_force, "Ne": ne})
    out = run_json("cd-forces", save(tmp_path, "sq", state))
    assert out["z"] == pytest.approx(4.0)
    assert (out["z_plus"], out["z_minus"], out["z_zero"]) == pytest.approx((2.0, 2.0, 0.0))
    assert out["N_plus_mean"] == pytest.approx(1.0) and out["N_plus_rms"] == pytest.approx(1.0)
    assert out["N_minus_mean"] == pytest.approx(-0.5) and out["N_minus_rms"] == pytest.approx(0.5)
    assert out["phi"] == pytest.approx(np.pi / 4)
    # sigma = (1/A) sum F (x) r: 9 bonds of force 1 and length 1 along x, 9 of -0.5 along y
    assert out["stress"][:2] == pytest.approx([1.0, -0.5])
    assert out["pressure"] == pytest.approx(0.25)
    # the compressed rows wrap around the cell in x
    assert out["percolating"] and out["F_perc"] == pytest.approx(1.0)
    # Rumpf, eq. (rumpf2D): F_N = (7 pi a / 9) P / (z Phi); <N> = 0.25, a = 1
    assert out["rumpf_ratio"] == pytest.approx(0.25 / (7 * np.pi / 9 * 0.25 / (4 * np.pi / 4)))
    # every disk has 4 force-carrying pairs, no rattler
    assert out["x_k"] == pytest.approx([0, 0, 0, 0, 1, 0, 0])
    assert out["rattler_fraction"] == 0 and out["z_star"] == pytest.approx(4.0)


def test_percolation_across_the_periodic_boundary(tmp_path):
    x, hor, ver, box = square_lattice()
    # Strong bonds only in the first row, including the bond through the x boundary.
    strong = np.r_[[2.0, 2.0, 2.0], np.full(6, 0.1), np.full(9, 0.1)]
    out = run_json("cd-forces", save(tmp_path, "p", make_state(x, 0.5, hor + ver, box,
                                                                 forces={"N": strong})))
    assert out["F_perc"] == pytest.approx(2.0)
    # Break the boundary bond: the strong row no longer wraps, 0.1 bonds are needed.
    strong[2] = 0.05
    out = run_json("cd-forces", save(tmp_path, "q", make_state(x, 0.5, hor + ver, box,
                                                                 forces={"N": strong})))
    assert out["F_perc"] == pytest.approx(0.1)


def test_no_percolation_in_a_finite_cluster(tmp_path):
    x = np.array([[10.0, 10.0], [11.0, 10.0]])
    out = run_json("cd-forces", save(tmp_path, "c", make_state(x, 0.5, [(0, 1, 1)], (40, 40),
                                                                 forces={"N": [1.0]})))
    assert out["percolating"] is False and out["F_perc"] == 0


def test_rattlers_without_cohesion(tmp_path):
    x, hor, ver, box = square_lattice()
    n = np.full(18, 0.3)
    # disk 4 (the centre) carries nothing on its 4 pairs: a rattler
    silent = [k for k, p in enumerate(hor + ver) if 4 in p[:2]]
    n[silent] = 0.0
    state = make_state(x, 0.5, hor + ver, box, forces={"N": n, "Ne": n})
    out = run_json("cd-forces", save(tmp_path, "r", state), "--f0", "0", "--tol", "1e-6")
    assert out["rattler_fraction"] == pytest.approx(1 / 9)
    assert out["x_k"][0] == pytest.approx(1 / 9)
    # the 4 neighbours of the rattler keep 3 force-carrying pairs, the 4 corners 4
    assert out["x_k"][3] == pytest.approx(4 / 9) and out["x_k"][4] == pytest.approx(4 / 9)
    assert out["z_active"] == pytest.approx(2 * 14 / 9)
    assert out["z_star"] == pytest.approx(out["z_active"] / (1 - 1 / 9))  # eq. (defzs)
    assert out["z"] == pytest.approx(4.0) and out["z_zero"] == pytest.approx(2 * 4 / 9)
    assert out["zero_force_fraction"] == pytest.approx(4 / 18)


def test_adhesive_contact_at_rest_is_not_a_rattler(tmp_path):
    # N = T = 0 but Ne = F0: the elastic repulsion balances the attraction
    x = np.array([[10.0, 10.0], [11.0 - 1e-5, 10.0]])
    state = make_state(x, 0.5, [(0, 1, 1)], (40, 40), forces={"Ne": [1.0]})
    out = run_json("cd-forces", save(tmp_path, "a", state))
    assert out["rattler_fraction"] == 0 and out["z_zero"] == pytest.approx(1.0)
    assert out["zero_force_fraction"] == 1.0 and out["x_k"][1] == 1.0


def test_histograms_and_force_angle(tmp_path):
    x, hor, ver, box = square_lattice()
    n = np.r_[np.full(9, 1.0), np.full(9, -1.0)]
    t = np.r_[np.full(9, np.sqrt(3.0)), np.full(9, 0.0)]  # theta = 60 deg, then 180 deg
    prefix = save(tmp_path, "h", make_state(x, 0.5, hor + ver, box, forces={"N": n, "T": t}))
    run_json("cd-forces", prefix, "--csv-prefix", tmp_path / "h", "--bins", "4")
    with open(tmp_path / "h_theta.csv") as f:
        rows = list(csv.DictReader(f))
    counts = {float(r["theta_deg"]): int(r["count"]) for r in rows}
    assert counts[62.5] == 9 and counts[177.5] == 9 and sum(counts.values()) == 18
    width = 5.0
    assert sum(float(r["pdf"]) for r in rows) * width == pytest.approx(1.0)
    with open(tmp_path / "h_pdf_N.csv") as f:
        pdf = list(csv.DictReader(f))
    assert [int(r["count"]) for r in pdf] == [9, 0, 0, 9]
    with open(tmp_path / "h_NT.csv") as f:
        nt = list(csv.DictReader(f))
    assert len(nt) == 18 and float(nt[0]["theta_deg"]) == pytest.approx(60.0)


def test_states_are_averaged(tmp_path):
    x, hor, ver, box = square_lattice()
    a = make_state(x, 0.5, hor + ver, box, timestep=1, forces={"N": np.full(18, 1.0)})
    b = make_state(x, 0.5, hor + ver, box, timestep=2, forces={"N": np.full(18, 3.0)})
    from cohesive_disk import write_state
    write_state(tmp_path / "m", [a, b])
    out = run_json("cd-forces", tmp_path / "m")
    assert out["n_states"] == 2 and out["timesteps"] == [1, 2]
    assert out["N_plus_mean"] == pytest.approx(2.0) and out["N_plus_mean_err"] == pytest.approx(1.0)
    one = run_json("cd-forces", tmp_path / "m", "--timestep", "2")
    assert one["N_plus_mean"] == pytest.approx(3.0)


def test_fractions_are_exact_ratios_of_counts(tmp_path):
    """42 disks, none carrying force: x_0 = 42/42 is 1 exactly (summing 1/42 42 times gave
    1.0000000000000007); with 3 of them in one force-carrying triangle, x_0 = 39/42, x_2 = 3/42."""
    x = np.array([[2.0 * (k % 7) + 1.0, 2.0 * (k // 7) + 1.0] for k in range(42)])
    out = run_json("cd-forces", save(tmp_path, "free", make_state(x, 0.5, [], (14.0, 12.0))))
    assert out["rattler_fraction"] == 1.0 and out["x_k"][0] == 1.0
    assert out["z_star"] == 0.0
    x[1] = x[0] + [0.99, 0.0]
    x[2] = x[0] + [0.495, 0.99 * np.sqrt(3) / 2]
    state = make_state(x, 0.5, [(0, 1, 1), (1, 2, 1), (0, 2, 1)], (14.0, 12.0),
                       forces={"N": [0.5, 0.5, 0.5]})
    out = run_json("cd-forces", save(tmp_path, "tri", state))
    assert out["rattler_fraction"] == 39 / 42 and out["x_k"][2] == 3 / 42
    assert out["z_star"] == 2 * 3 / 3  # 3 force-carrying pairs among the 3 backbone disks


def test_z_counts_contacts_and_distant_attractions(tmp_path):
    """3 x 3 periodic lattice: rows in contact (overlap 1e-5), columns at a gap 2e-4 < D0 held by
    the distant attraction alone. Every disk has 2 contacts and 2 distant pairs: z = 4 =
    z_contacts + z_distant = 2 + 2, all of them attractive (N = Ne - F0 = -0.9, and
    N = -F0 (1 - h/D0) = -0.8 at a distance, eq. (attrac))."""
    n, dx, dy = 3, 1.0 - 1e-5, 1.0 + 2e-4
    x = np.array([[(i + 0.5) * dx, (j + 0.5) * dy] for j in range(n) for i in range(n)])
    idx = lambda i, j: (j % n) * n + (i % n)  # noqa: E731
    rows = [(idx(i, j), idx(i + 1, j), 1) for j in range(n) for i in range(n)]
    columns = [(idx(i, j), idx(i, j + 1), 0) for j in range(n) for i in range(n)]
    state = make_state(x, 0.5, rows + columns, (n * dx, n * dy), f0=1.0, d0=1e-3,
                       forces={"N": np.full(18, -0.9)})
    prefix = save(tmp_path, "mixed", state)
    with open(f"{prefix}.json", "w") as f:
        json.dump({"coefficients": {"kn": 1e4, "kt": 1e4, "f0": 1.0, "d0": 1e-3}}, f)
    out = run_json("cd-forces", prefix)
    assert (out["n_contacts"], out["n_distant"], out["n_pairs"]) == (9, 9, 18)
    assert out["z_contacts"] == pytest.approx(2.0) and out["z_distant"] == pytest.approx(2.0)
    assert out["z"] == pytest.approx(4.0) == out["z_contacts"] + out["z_distant"]
    assert out["z_minus"] == pytest.approx(4.0) and out["z_plus"] == 0.0
    assert out["N_minus_mean"] == pytest.approx(-0.85, rel=1e-9)
    # every disk holds its 4 pairs: no rattler, z* = z
    assert out["x_k"][4] == pytest.approx(1.0) and out["z_star"] == pytest.approx(4.0)
    # Rumpf, eq. (rumpf2D), with z = 4 (contacts and distant pairs)
    rumpf = 7 * np.pi / 9 * out["pressure"] / (4.0 * out["phi"])
    assert out["rumpf_ratio"] == pytest.approx(-0.85 / rumpf, rel=1e-9)


def test_counts_are_integers_in_the_json(tmp_path):
    x, hor, ver, box = square_lattice()
    a = make_state(x, 0.5, hor + ver, box, timestep=1, forces={"N": np.full(18, 1.0)})
    b = make_state(x, 0.5, hor[:8] + ver, box, timestep=2, forces={"N": np.full(17, 1.0)})
    from cohesive_disk import write_state
    write_state(tmp_path / "m", [a, b])
    one = run_json("cd-forces", tmp_path / "m", "--timestep", "1")
    for key, value in (("N", 9), ("n_pairs", 18), ("n_contacts", 18), ("n_distant", 0),
                       ("n_states", 1)):
        assert type(one[key]) is int and one[key] == value, key
    both = run_json("cd-forces", tmp_path / "m")
    assert type(both["N"]) is int and both["N"] == 9    # the same count in every state
    assert both["n_pairs"] == 17.5 and both["n_pairs_err"] == pytest.approx(0.5)    # a mean
