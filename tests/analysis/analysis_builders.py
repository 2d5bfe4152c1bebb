"""Hand-made states for the tests (geometry chosen so that the answers are known)."""

import numpy as np

from cohesive_disk import Box, PairKind, State, write_state


def make_state(x, radius, pairs, box=(100.0, 100.0), timestep=0, forces=None, f0=None, d0=None):
    """State with disks at x (N, 2) and the given pairs [(i, j, contact), ...] (0-based indices).
    forces: optional dict column -> per-pair values (N, Ne, Nv, T, Gr).

    The columns satisfy the pair law the readers check (dump_reader.h): a contact's Ne, unless
    given, is N + F0 - Nv, F0 being f0 or the least F0 >= 0 that keeps every Ne >= 0; a distant
    pair's N is -F0 (1 - h/D0), D0 being d0 or twice the largest distant gap."""
    x = np.asarray(x, float)
    radius = np.broadcast_to(np.asarray(radius, float), (len(x),)).copy()
    b = Box(np.zeros(2), np.asarray(box, float))
    s = State(timestep, b, np.arange(1, len(x) + 1), np.ones(len(x), int), x, radius,
              mass=(2 * radius) ** 2)
    pairs = list(pairs)
    m = len(pairs)
    i = np.array([p[0] for p in pairs], int)
    j = np.array([p[1] for p in pairs], int)
    r = b.minimum_image(x[j] - x[i]) if m else np.zeros((0, 2))
    gap = np.linalg.norm(r, axis=1) - radius[i] - radius[j] if m else np.zeros(0)
    s.pairs = {"id1": i + 1, "id2": j + 1, "h": gap,
               "contact": np.array([p[2] for p in pairs], int)}
    for c in ("N", "Ne", "Nv", "T", "Gr"):
        s.pairs[c] = np.asarray((forces or {}).get(c, np.zeros(m)), float) * np.ones(m)
    p = s.pairs
    contact = p["contact"] == PairKind.CONTACT
    if "Ne" in (forces or {}):
        law_f0 = p["Ne"][contact] + p["Nv"][contact] - p["N"][contact]
        f0 = f0 if f0 is not None else (law_f0[0] if law_f0.size else 0.0)
    else:
        if f0 is None:
            f0 = max(0.0, float(np.max(p["Nv"] - p["N"], where=contact, initial=0.0)))
        p["Ne"] = np.where(contact, p["N"] + f0 - p["Nv"], 0.0)
    distant = p["contact"] == PairKind.DISTANT
    if np.any(distant):
        d0 = d0 if d0 is not None else 2.0 * float(np.max(gap[distant]))
        p["N"] = np.where(distant, -f0 * (1.0 - gap / d0), p["N"])
    return s


def neighbour_pairs(x, radius, box, contact_gap=0.0, distant_gap=None):
    """Pairs with gap < contact_gap (contacts) or < distant_gap (distant pairs)."""
    x = np.asarray(x, float)
    radius = np.broadcast_to(np.asarray(radius, float), (len(x),))
    b = Box(np.zeros(2), np.asarray(box, float))
    pairs = []
    for i in range(len(x)):
        for j in range(i + 1, len(x)):
            gap = np.linalg.norm(b.minimum_image(x[j] - x[i])) - radius[i] - radius[j]
            if gap < contact_gap:
                pairs.append((i, j, PairKind.CONTACT))
            elif distant_gap is not None and gap < distant_gap:
                pairs.append((i, j, PairKind.DISTANT))
    return pairs


def elastic_contacts(state, kn):
    """The state with Ne = -kn h in every contact, as pair cohesive/disk writes it (the readers
    check it against a described kn), and N = Ne + Nv - F0 for the F0 it had (Ne + Nv - N)."""
    p = state.pairs
    contact = p["contact"] == PairKind.CONTACT
    f0 = p["Ne"] + p["Nv"] - p["N"]
    p["Ne"] = np.where(contact, -kn * p["h"], p["Ne"])
    p["N"] = np.where(contact, p["Ne"] + p["Nv"] - f0, p["N"])
    return state


def save(tmp_path, name, state):
    prefix = tmp_path / name
    write_state(prefix, state)
    return prefix


# Clusters of unit-diameter disks, touching with an overlap of 1e-6.
D = 1.0 - 1e-6


def triangle():
    return np.array([[50, 50], [50 + D, 50], [50 + D / 2, 50 + D * np.sqrt(3) / 2]])


def double_triangle():
    return np.vstack([triangle(), [[50 + D / 2, 50 - D * np.sqrt(3) / 2]]])


def ring(n):
    # n disks on a circle with neighbours touching: chord = D
    rad = D / (2 * np.sin(np.pi / n))
    ang = 2 * np.pi * np.arange(n) / n
    return 50 + rad * np.column_stack([np.cos(ang), np.sin(ang)])


def chain(n):
    return np.column_stack([50 + D * np.arange(n), np.full(n, 50.0)])


def cluster_state(x, box=(100.0, 100.0), f0=None):
    return make_state(x, 0.5, neighbour_pairs(x, 0.5, box), box, f0=f0)
