"""Vortex strengths of the trimmed elastic aircraft, the input of the existing load components."""

import numpy as np
import openmdao.api as om

from mdao_trim.components.trim_inputs import (
    add_fixed_inputs,
    component_inputs,
    declare_trim_options,
    free_units,
)


class ElasticStrength(om.ExplicitComponent):
    """``G = G_x x + G_s B_l u_l``: rigid strengths of the trim variables plus the deformation's.

    ``x`` is the extended trim vector (fixed inputs, ``trim_free`` and twist) of
    `~mdao_trim.components.trim_inputs.trim_inputs`; u_r = 0 (restrained trim). The
    deformation acts through the spline DOF ``z = B_l u_l`` (B_l sparse, G_s of the spline DOF
    only), so the component is matrix-free: no strength per l-set DOF is formed.

    Options
    -------
    aeroelastic : StaticAeroelastic
    free : list of str
        May be empty (a clamped model at fixed trim: no ``trim_free`` input).
    fixed_names : list of str, optional
    applied : ndarray (n_a,), optional
    linked : dict, optional
    twist : bool
    twist_modes : ndarray (n_strips, m), optional
    """

    def initialize(self):
        declare_trim_options(self.options)

    def setup(self):
        aeroelastic, free = self.options["aeroelastic"], self.options["free"]
        model = aeroelastic.lattice.model
        self._spec, columns, constant = component_inputs(self.options)
        # the x inputs in one list: (name, columns of the extended trim vector)
        self._x_inputs = [(name, cols) for name, cols, _, _ in self._spec]
        if free:  # none on a clamped model with every trim variable fixed
            self._x_inputs.append(("trim_free", [aeroelastic.names.index(n) for n in free]))
        self._g_x = columns.strengths[: model.n_boxes]
        # the strengths of the column held at 1 (the W2GJ intercept's; applied loads have none)
        self._g_0 = self._g_x[:, -1] if constant else np.zeros(model.n_boxes)
        self._g_s = aeroelastic.G_s[: model.n_boxes]
        self._b_l = aeroelastic.B_l
        self.add_input("u_l", np.zeros(aeroelastic.l.size), desc="l-set deformation (length, rad)")
        if free:
            self.add_input(
                "trim_free",
                np.zeros(len(free)),
                units=free_units(aeroelastic, free),
                desc=f"FREE trim variables {free}",
            )
        add_fixed_inputs(self, self._spec)
        self.add_output(
            "G",
            np.zeros(model.n_boxes),
            units=model.units.length,
            desc="vortex strength / free-stream speed",
        )

    def compute(self, inputs, outputs):
        g = self._g_0 + self._g_s @ (self._b_l @ inputs["u_l"])
        for name, cols in self._x_inputs:
            g = g + self._g_x[:, cols] @ inputs[name]
        outputs["G"] = g

    def compute_jacvec_product(self, inputs, d_inputs, d_outputs, mode):
        if mode == "fwd":
            if "u_l" in d_inputs:
                d_outputs["G"] += self._g_s @ (self._b_l @ d_inputs["u_l"])
            for name, cols in self._x_inputs:
                if name in d_inputs:
                    d_outputs["G"] += self._g_x[:, cols] @ d_inputs[name]
            return
        seed = d_outputs["G"]
        if "u_l" in d_inputs:
            d_inputs["u_l"] += self._b_l.T @ (self._g_s.T @ seed)
        for name, cols in self._x_inputs:
            if name in d_inputs:
                d_inputs[name] += self._g_x[:, cols].T @ seed
