"""Flight-condition performance outputs: profile and total drag, WRBM (Eq 6, 24, 36-44)."""

import numpy as np
import openmdao.api as om

from mdao_trim.physics import vlm


class ProfileDrag(om.ExplicitComponent):
    """Profile drag coefficient CDp = sum (cd0 + cd2 c_n^2) S_i / S_half over the wing strips.

    Eq 36-43: quadratic in each strip's normal-force coefficient; for a half model the modelled
    wing over S / 2 gives the full aircraft's CDp (the paper's 2 CDp of Eq 44).
    """

    def initialize(self):
        self.options.declare("model", recordable=False)
        self.options.declare("strips", desc="indices of the wing strips")
        self.options.declare("cd0", desc="zero-lift section drag (Eq 37), scalar or per strip")
        self.options.declare("cd2", desc="section drag per c_n^2 (Eq 39), scalar or per strip")

    def setup(self):
        model = self.options["model"]
        self._strips = np.asarray(self.options["strips"], dtype=int)
        ref = model.reference
        half = ref.area / 2 if ref.symmetric_xz else ref.area
        area = model.strip_area[self._strips] / half
        self._cd0_term = np.sum(np.broadcast_to(self.options["cd0"], area.shape) * area)
        self._weight = np.broadcast_to(self.options["cd2"], area.shape) * area
        self.add_input("c_n", shape=model.n_strips, desc="strip normal-force coefficients")
        self.add_output("CDp", val=0.0, desc="profile drag coefficient")
        self.declare_partials("CDp", "c_n")  # one dense row, zero off the wing strips
        self._row = np.zeros((1, model.n_strips))

    def compute(self, inputs, outputs):
        c_n = inputs["c_n"][self._strips]
        outputs["CDp"] = self._cd0_term + np.sum(self._weight * c_n**2)

    def compute_partials(self, inputs, partials):
        self._row[0, self._strips] = 2.0 * self._weight * inputs["c_n"][self._strips]
        partials["CDp", "c_n"] = self._row


class RootBendingMoment(om.ExplicitComponent):
    """Wing-root bending moment WRBM [force * length] about the root x axis (Eq 6, 24).

    The moment of the wing boxes' forces (q * 2 G width along each normal) about the x axis
    through ``origin``: dihedral and vertical surfaces enter through the cross product.
    """

    def initialize(self):
        self.options.declare("lattice", recordable=False)
        self.options.declare("strips", desc="indices of the wing strips")
        self.options.declare("origin", default=(0.0, 0.0, 0.0))

    def setup(self):
        lattice = self.options["lattice"]
        model = lattice.model
        boxes = np.concatenate([model.strip_boxes[s] for s in self.options["strips"]])
        # one dense row, zero off the wing boxes
        self._row = vlm.box_set_moment_matrix(model, boxes, self.options["origin"], (1, 0, 0))
        units = model.units
        self.add_input("G", shape=model.n_boxes, units=units.length)
        self.add_input("dynamic_pressure", val=1.0, units=units.pressure)
        self.add_output("WRBM", val=0.0, units=units.moment, desc="wing-root bending moment")
        self.declare_partials("WRBM", ["G", "dynamic_pressure"])

    def compute(self, inputs, outputs):
        outputs["WRBM"] = inputs["dynamic_pressure"][0] * (self._row @ inputs["G"])

    def compute_partials(self, inputs, partials):
        partials["WRBM", "G"] = inputs["dynamic_pressure"][0] * self._row
        partials["WRBM", "dynamic_pressure"] = self._row @ inputs["G"]


class TotalDrag(om.ExplicitComponent):
    """Total drag coefficient CD = CDi + CDp (Eq 44)."""

    def setup(self):
        self.add_input("CDi", val=0.0, desc="induced drag coefficient")
        self.add_input("CDp", val=0.0, desc="profile drag coefficient")
        self.add_output("CD", val=0.0, desc="drag coefficient")
        self.declare_partials("CD", ["CDi", "CDp"], val=1.0)

    def compute(self, inputs, outputs):
        outputs["CD"] = inputs["CDi"] + inputs["CDp"]
