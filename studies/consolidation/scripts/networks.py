"""The force networks of one path at three pressures (cohesive_disk.plot.force_network): its
first stage, the first-loading stage whose P* is nearest the geometric middle of the path's
range, and the highest P*; read from the path's run folder (the stage states path_<k> and
path.table), so the figure and its record are committed, and the report needs neither.

    networks.py --folder RUN/path --source TEXT --figure PNG --record JSON"""
import argparse
import math
import os
import sys

from cohesive_disk import read_state
from cohesive_disk.plot import force_network, pyplot, save
from cohesive_disk.pressure_path import PREFIX
from cohesive_disk.record_store import main_guard, write_json_atomic
from cohesive_disk.state_change import read_table


def three_stages(pstar):
    """Stage indices (from 0) of the first stage, the first-loading stage nearest the geometric
    middle of [first P*, highest P*], and the first stage at the highest P*."""
    pstar = list(pstar)
    top = pstar.index(max(pstar))
    middle = math.sqrt(pstar[0] * pstar[top])
    loading = [k for k in range(top + 1) if pstar[k] >= max(pstar[:k + 1])]
    mid = min(loading, key=lambda k: abs(math.log(pstar[k] / middle)))
    return [0, mid, top]


def run(a):
    table = read_table(os.path.join(a.folder, f"{PREFIX}.table"))
    chosen = three_stages(table["pstar"].tolist())
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.8))
    phis = []
    for ax, k in zip(axes, chosen):
        state = read_state(os.path.join(a.folder, f"{PREFIX}_{k + 1}"))
        force_network(state, ax=ax, key=True)
        phis.append(state.solid_fraction())
        ax.set_title(f"stage {k + 1}: P* = {table['pstar'][k]:g}, Φ = {phis[-1]:.4f}",
                     fontsize=9)
    fig.suptitle(f"force networks: {a.source}", fontsize=10)
    os.makedirs(os.path.dirname(os.path.abspath(a.figure)), exist_ok=True)
    save(fig, a.figure)
    write_json_atomic(a.record, dict(source=a.source, figure=os.path.basename(a.figure),
                                     stages=[k + 1 for k in chosen],
                                     pstar=[float(table["pstar"][k]) for k in chosen],
                                     phi=phis))


def main(argv):
    ap = argparse.ArgumentParser(prog="networks.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--folder", required=True, help="a path's run folder (path.table, path_k)")
    ap.add_argument("--source", required=True, help="what the path is (the figure's title)")
    ap.add_argument("--figure", required=True)
    ap.add_argument("--record", required=True)
    a = ap.parse_args(argv)
    main_guard(lambda: run(a), "networks.py")


if __name__ == "__main__":
    main(sys.argv[1:])
