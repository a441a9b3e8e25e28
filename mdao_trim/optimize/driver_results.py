"""What a sizing run reports of its driver: convergence, cost and the active constraints."""

import numpy as np


def active_constraints(problem, tol=1e-6):
    """Names[index] of the constraints and design-variable bounds active at the answer (within
    ``tol`` of the bound, in units of the variable's ``ref``)."""
    driver, active = problem.driver, []
    for kind, metas, values in (
        ("", driver._cons, driver.get_constraint_values(driver_scaling=False)),
        ("bound ", driver._designvars, driver.get_design_var_values(driver_scaling=False)),
    ):
        for name, meta in metas.items():
            value = np.atleast_1d(values[name])
            scale = np.maximum(np.abs(np.atleast_1d(meta["ref"] or 1.0)), 1e-30)
            for side in ("lower", "upper"):
                bound = meta.get(side)
                if bound is None or np.all(np.abs(bound) >= 1e29):
                    continue
                hit = np.abs(value - bound) <= tol * scale
                active += [f"{kind}{name}[{i}] {side}" for i in np.flatnonzero(hit)]
    return active


def driver_summary(problem, driver_name, wall_s, active_tol=1e-6):
    """The common fields of a sizing JSON: driver, converged, iterations, model and derivative
    evaluations, wall time and the active constraints (within ``active_tol``)."""
    result = problem.driver.result
    return {
        "driver": driver_name,
        "converged": bool(result.success),
        "iterations": int(result.iter_count),
        "model_evals": int(result.model_evals),
        "deriv_evals": int(result.deriv_evals),
        "wall_s": wall_s,
        "active_constraints": active_constraints(problem, active_tol),
    }
