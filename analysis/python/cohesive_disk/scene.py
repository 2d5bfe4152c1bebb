"""The examples' own rules (examples/common/scene.lmp, examples/method1/in.method1,
examples/method2/in.method2): their time step, how many steps a stage needs at another
stiffness or time step, fix pr/baro's default cell mass, and the command lines of the two
assembling methods from explicit parameters.

Units are the paper's: a = F0 = 1, D0 = 1e-3 a, kappa = K_N a / F0.  The scripts are found
under `examples` (an argument), else $COHESIVE_DISK_ROOT/examples (build/env.sh sets it).
"""
import math
import os

import numpy as np

from .lammps_run import lammps_command

DEFAULT_DT_DIVISOR = 50   # scene.lmp: dt = tau / 50


def scene_timestep(kappa, divisor=DEFAULT_DT_DIVISOR):
    """scene.lmp's time step: tau/divisor, tau = 2 pi sqrt(0.125/k) with
    k = max(K_N, F0/D0) = max(kappa, 1e3) (a = F0 = 1, D0 = 1e-3 a)."""
    return 2 * math.pi * math.sqrt(0.125 / max(kappa, 1e3)) / divisor


def step_scale(kappa, divisor=None):
    """How many more steps than at kappa = 1e4, dt = tau/50 a stage needs to last as long in
    time units (dt ~ 1/sqrt(k), k = max(K_N, F0/D0) = K_N for kappa >= 1e3)."""
    return scene_timestep(1e4) / scene_timestep(kappa, divisor or DEFAULT_DT_DIVISOR)


def steps_at_divisor(steps, divisor=None):
    """A step cap counted in steps of dt = tau/50, counted at dt = tau/divisor instead (the
    same stiffness: as many time units)."""
    return int(round(steps * (divisor or DEFAULT_DT_DIVISOR) / DEFAULT_DT_DIVISOR))


def default_cell_mass(diameters, side):
    """fix pr/baro's default M = 0.3 sum(m) a/L of an I-state (m = d^2, a = the largest d,
    L = the side of the square cell)."""
    diameters = np.asarray(diameters, float)
    return 0.3 * float(np.sum(diameters ** 2)) * float(diameters.max()) / float(side)


def examples_folder(examples=None):
    """`examples`, else $COHESIVE_DISK_ROOT/examples (FileNotFoundError if neither)."""
    if examples is None:
        root = os.environ.get("COHESIVE_DISK_ROOT")
        if not root:
            raise FileNotFoundError("the examples folder is not given and $COHESIVE_DISK_ROOT "
                                    "is not set (source build/env.sh)")
        examples = os.path.join(root, "examples")
    return examples


def method_script(method, examples=None):
    """The path of examples/method<method>/in.method<method>."""
    return os.path.join(examples_folder(examples), f"method{method}", f"in.method{method}")


def method_variables(data, out, kappa, mu, mur, cohesive, max_steps, thermo_every=20000,
                     settle=None, baro_extra=None, dt_divisor=None, eq_tolerance=None):
    """The -var variables common to in.method1 and in.method2, in their order: the I-state
    `data`, the state prefix `out`, the law (kappa, mu, mur = mu_r/a, cohesive), the step cap
    per stage `max_steps` (in steps of the run's own dt), the thermo interval, `settle` (a
    dict of equilibrate.lmp's settle_damping, settle_steps, settle_check_steps,
    settle_cycles), extra fix pr/baro keywords, scene.lmp's dt_divisor and the criterion's
    tolerance (None: the scripts' defaults)."""
    var = {"data": data, "out": out, "kappa": kappa, "mu": mu, "mur": mur,
           "cohesion": 1 if cohesive else 0, "max_steps": max_steps,
           "thermo_every": thermo_every}
    var.update(settle or {})
    if baro_extra:
        var["baro_extra"] = baro_extra
    if dt_divisor:
        var["dt_divisor"] = dt_divisor
    if eq_tolerance:
        var["eq_tolerance"] = eq_tolerance
    return var


def method1_command(examples=None, lmp=None, nprocs=1, **variables):
    """The command line of in.method1 with method_variables(**variables)."""
    return lammps_command(method_script(1, examples), method_variables(**variables), lmp, nprocs)


def method2_command(examples=None, lmp=None, nprocs=1, kappa_agg=None, ramp_time=None,
                    ramp_shape=None, stop_unaggregated=None, agg_max_steps=None, resume=None, agg_rattlers=None,
                    erate=None, **variables):
    """The command line of in.method2 with method_variables(**variables) and its own:
    kappa_agg (the aggregation's stiffness), ramp_time and ramp_shape (of the stiffness ramp:
    linear or geometric), stop_unaggregated
    (1: stop after an aggregation capped with several aggregates), agg_max_steps (the
    aggregation's cap), resume (the stage a continuation starts from), agg_rattlers, erate
    (the P* = 0.01 stage's cap); None leaves the script's default."""
    var = method_variables(**variables)
    own = dict(kappa_agg=kappa_agg, ramp_time=ramp_time, ramp_shape=ramp_shape,
               stop_unaggregated=stop_unaggregated,
               agg_max_steps=agg_max_steps, resume=resume, agg_rattlers=agg_rattlers,
               erate=erate)
    var.update({k: v for k, v in own.items() if v is not None})
    return lammps_command(method_script(2, examples), var, lmp, nprocs)
