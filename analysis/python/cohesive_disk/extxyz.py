"""Extended XYZ export of a state, for OVITO, ASE and other viewers (docs/ovito.rst).

One frame: the number of disks, a comment line with the cell and the columns, one line per
disk.  The disks are 2D; positions, velocities and forces get a zero z component and the cell
a z edge of one largest diameter (not periodic), so 3D readers show disks of the right size in
the plane:

    400
    Lattice="Lx 0 0 0 Ly 0 0 0 Lz" Origin="xlo ylo 0" pbc="T T F" Timestep=... Properties=id:I:1:radius:R:1:pos:R:3:velo:R:3:force:R:3
    1 0.5 x y 0 vx vy 0 fx fy 0
    ...

velo and force are written when the state has them (read_state fills State.v and State.f from
the atoms dump's vx vy and fx fy columns; write_state.lmp writes them); OVITO reads Origin,
readers that ignore it see positions in the box [xlo, xhi) x [ylo, yhi).
"""

import numpy as np


def write_extxyz(state, path):
    """Write `state` (a cohesive_disk.State) to `path` as one extended-XYZ frame; returns path."""
    n = state.n_disks
    lx, ly = state.box.lengths
    lz = 2.0 * float(np.max(state.radius, initial=0.5))
    columns = [("id", "I", 1, state.ids.reshape(n, 1)), ("radius", "R", 1, state.radius.reshape(n, 1)),
               ("pos", "R", 3, _in_plane(state.x))]
    if state.v is not None:
        columns.append(("velo", "R", 3, _in_plane(state.v)))
    if state.f is not None:
        columns.append(("force", "R", 3, _in_plane(state.f)))
    properties = ":".join(f"{name}:{kind}:{width}" for name, kind, width, _ in columns)
    pbc = " ".join("T" if p else "F" for p in state.box.periodic) + " F"
    lo = state.box.lo
    header = (f'Lattice="{lx:.17g} 0 0 0 {ly:.17g} 0 0 0 {lz:.17g}" '
              f'Origin="{lo[0]:.17g} {lo[1]:.17g} 0" pbc="{pbc}" Timestep={int(state.timestep)} '
              f"Properties={properties}")
    with open(path, "w") as fh:
        fh.write(f"{n}\n{header}\n")
        for k in range(n):
            words = [str(int(state.ids[k]))]
            for _, kind, _, values in columns[1:]:
                words += [f"{v:.17g}" for v in values[k]]
            fh.write(" ".join(words) + "\n")
    return path


def _in_plane(xy):
    """(N, 3) from (N, 2) with a zero z component."""
    xy = np.asarray(xy, float)
    return np.column_stack([xy, np.zeros(len(xy))])
