"""One vortex lattice at one Mach number: the AIC, its LU factorization and the load maps.

Every component of a flight condition shares one ``VortexLattice``, so the AIC is built and
factored once, and each right-hand side (forward or adjoint) costs one pair of triangular
solves.
"""

import warnings
from functools import cached_property

import numpy as np

from mdao_trim.model.trim import CONTROL, RIGID_BODY_SYMMETRY
from mdao_trim.physics import incidence, validity, vlm
from mdao_trim.physics.conditioning import Factorization
from mdao_trim.physics.slender_body import BodyInterference


def incidence_kinds():
    """The rigid-body trim variables with a box (and slender-element) incidence."""
    return incidence.RIGID_INCIDENCE


class VortexLattice:
    """Cached steady vortex-lattice operators of ``model`` at ``mach``.

    Parameters
    ----------
    model : mdao_trim.model.aero.AeroModel
    mach : float
        Free-stream Mach number (subsonic).
    symmetry : str, optional
        The subcase's XZ symmetry (AESYMXZ: SYMMETRIC or ANTISYMMETRIC for a half model,
        ASYMMETRIC for a full one); by default symmetric for a half model.
    """

    def __init__(self, model, mach, symmetry=None):
        vlm.prandtl_glauert_beta(mach)
        validity.warn_compressibility(mach)
        self.model = model
        self.mach = float(mach)
        self.image = vlm.image_sign(model.reference, symmetry)
        self.symmetry = {1.0: "SYMMETRIC", -1.0: "ANTISYMMETRIC", 0.0: "ASYMMETRIC"}[self.image]

    @cached_property
    def aic(self):
        """Normalwash influence matrix D [1/length] (``D @ G = incidence``), on demand.

        A component that applies D itself (``VortexStrength``) asks for it before the first
        solve, so that the factorization keeps it (see `lu`).
        """
        return self._decoupled(vlm.aic_matrix(self.model, self.mach, image=self.image))

    @cached_property
    def plane_boxes(self):
        """Boxes in the XZ symmetry plane with normals along y (a fin on a half model's
        centreline) in a symmetric subcase: with their mirror images they carry no load, and
        their AIC rows are singular. They are decoupled (identity rows, no influence) and
        their incidence is zeroed (`mask`), so their strength is zero, as NASTRAN's fin in
        aerobeam.bdf's symmetric subcase (its RUDDER CZ -7.5e-10)."""
        if self.image <= 0:
            return np.zeros(0, dtype=int)
        m = self.model
        scale = np.ptp(m.box_corners.reshape(-1, 3), axis=0).max()
        on_plane = np.abs(m.collocation[:, 1]) <= 1e-9 * scale
        boxes = np.flatnonzero(on_plane & (np.abs(m.normal[:, 1]) > 1.0 - 1e-9))
        if boxes.size:
            warnings.warn(
                f"{boxes.size} boxes {self._panels_of(boxes)} lie on the XZ symmetry plane of "
                "this symmetric subcase: they carry no load here, while NASTRAN gives their "
                "control surfaces a hinge moment (aerobeam.bdf's RUDDER: -11.72 per rad); "
                "the forces and moments of the aircraft agree",
                stacklevel=1,  # inside a cached_property: the CLI keeps the package's own
            )
        return boxes

    def _decoupled(self, matrix):
        boxes = self.plane_boxes
        if boxes.size:
            matrix[boxes, :] = 0.0
            matrix[:, boxes] = 0.0
            matrix[boxes, boxes] = 1.0
        return matrix

    def mask(self, values):
        """``values`` (n_boxes, ...) with the `plane_boxes` rows zeroed (a copy if any)."""
        if not self.plane_boxes.size:
            return values
        values = np.array(values, dtype=float)
        values[self.plane_boxes] = 0.0
        return values

    @cached_property
    def lu(self):
        """Checked `Factorization` of D^T: the C-ordered D read in Fortran order, so LAPACK
        needs no copy.

        If nothing holds the AIC yet it is built and factored in place (no second n^2 array:
        half the memory, and no copy, whose fresh pages cost more than the AIC's kernel here);
        else a copy is factored and ``aic`` is kept. One unit (1/length) throughout: no
        scaling.
        """
        kept = "aic" in self.__dict__
        matrix = (
            self.aic
            if kept
            else self._decoupled(vlm.aic_matrix(self.model, self.mach, image=self.image))
        )
        return Factorization(
            matrix.T,
            "the vortex-lattice AIC",
            lambda: [f"box {b}" for b in self.model.box_ids],
            self._panels_of,
            "two boxes share a collocation point or a box lies on another's vortex line; "
            "check the CAERO1 points, chords and divisions",
            overwrite=not kept,
            mode="the singular pattern",
        )

    def _panels_of(self, boxes):
        names = dict.fromkeys(self.model.panels[p].name for p in self.model.box_panel[boxes])
        return f"on {', '.join(names)}"

    def solve(self, incidence, transpose=False):
        """Vortex strength per unit speed G [length] for the incidence [rad] (or the adjoint):
        ``D^-1 P incidence`` (`mask` P), adjoint ``P D^-T``."""
        if transpose:
            return self.mask(self.inverse(incidence, transpose=True))
        return self.inverse(self.mask(incidence))

    def inverse(self, rhs, transpose=False):
        """``D^-1 rhs`` (``D^-T rhs``): the factored AIC's solve, no masking."""
        # the factors are of D^T: D G = rhs is the transposed solve
        return self.lu.solve(rhs, trans=0 if transpose else 1)

    @cached_property
    def alpha_incidence(self):
        """Box incidence per unit angle of attack [rad/rad], (n_boxes,)."""
        return incidence.alpha_incidence(self.model)

    @cached_property
    def pitch_rate_incidence(self):
        """Box incidence per unit pitch rate q c / 2V, (n_boxes,)."""
        return incidence.pitch_rate_incidence(self.model)

    def has_no_derivatives(self, kind):
        """Whether rigid-body variable ``kind`` is of the other XZ symmetry than this subcase
        (a half model's symmetric or antisymmetric run), so without derivatives here."""
        other = {1.0: "ANTISYMMETRIC", -1.0: "SYMMETRIC"}.get(self.image)
        return other is not None and RIGID_BODY_SYMMETRY.get(kind) == other

    def rigid_incidence(self, kind):
        """Box incidence per unit of rigid-body trim variable ``kind`` (ANGLEA, SIDES, ROLL,
        PITCH, YAW), (n_boxes,); zero for a variable of the other symmetry in a half model's
        subcase, which has no derivatives there (as NASTRAN prints them)."""
        if self.has_no_derivatives(kind):
            return np.zeros(self.model.n_boxes)
        return incidence.RIGID_INCIDENCE[kind](self.model)

    @cached_property
    def bodies(self):
        """`BodyInterference` of the model's CAERO2 slender bodies, or None without any."""
        if self.model.bodies is None:
            return None
        return BodyInterference(self.model, self.model.bodies, self.mach, self.image)

    @property
    def n_unknowns(self):
        """Number of strengths: the boxes', then any slender-body elements' (`bodies`)."""
        return self.model.n_boxes if self.bodies is None else self.bodies.size

    def rigid_strengths(self, incidence, kinds):
        """Strengths [G, body f] (n_unknowns, n) of box incidences (n_boxes, n), column j a
        rigid variable of kind ``kinds[j]`` (its slender-element normalwash too) or another
        (None, a surface); without bodies `solve` itself. The rigid columns' solution."""
        incidence = np.asarray(incidence, dtype=float).reshape(self.model.n_boxes, -1)
        if self.bodies is None:
            return self.solve(incidence)
        rigid = [k if k in incidence_kinds() else None for k in kinds]
        w = np.column_stack(
            [self.bodies.extend_incidence(incidence[:, j], k) for j, k in enumerate(rigid)]
        )
        return self.bodies.solve(w) / self.bodies._unit[:, None]

    def deformation_strengths(self, box_normalwash, slender_normalwash=None):
        """Strengths [G, body f] (n_unknowns, m) of a deformation: the boxes' normalwash
        (n_boxes, m) and the slender-body elements' (n_slender, m; their slope), none on the
        interference elements (they only cancel the flow at the tube)."""
        box = np.asarray(box_normalwash, dtype=float).reshape(self.model.n_boxes, -1)
        if self.bodies is None:
            return self.solve(box)
        w = self.bodies.normalwash(box)
        if slender_normalwash is not None:
            w[self.bodies.slender_block] = slender_normalwash
        return self.bodies.solve(w) / self.bodies._unit[:, None]

    @cached_property
    def rigid_coefficients(self):
        """(6, n_unknowns): CX..CMZ per unit `rigid_strengths` (box and body loads)."""
        return self.coefficients if self.bodies is None else self.bodies.coefficient_matrix

    @cached_property
    def intercept_strengths(self):
        """Vortex strength of the intercept (DMI W2GJ incidence, FA2J forces), (n_boxes,):
        NASTRAN's REF. COEFF. / INTERCEPT column. The camber and twist it stands for are
        symmetric: none in an antisymmetric subcase (aerobeam.bdf's subcase 3 REF. COEFF.
        is 0 to 4e-17 with its W2GJ)."""
        c = self.model.corrections
        n = self.model.n_boxes
        g = np.zeros(n if self.bodies is None else self.bodies.size)
        if self.image < 0:
            return g
        if c.w2gj is not None:
            g = g + self.rigid_strengths(c.w2gj, [None])[:, 0]
        if c.fa2j is not None:  # a force with no incidence: as the strength that carries it
            g[:n] += c.fa2j / vlm.box_load_factors(self.model)
        return g

    def trim_incidence(self, names, kinds):
        """(n_boxes, n_x) incidence per unit of each trim variable (kind CONTROL: the surface
        ``name``; ANGLEA, SIDES, ROLL, PITCH, YAW; URDDi: none, they act through the mass)."""
        pairs = list(zip(names, kinds, strict=True))
        surfaces = [self.model.control_names.index(n) for n, k in pairs if k == CONTROL]
        controls = iter(self.control_incidence[:, surfaces].toarray().T)  # one sparse slice
        columns = []
        for name, kind in pairs:
            if kind == CONTROL:
                columns.append(next(controls))
            elif kind in incidence.RIGID_INCIDENCE:
                columns.append(self.rigid_incidence(kind))
            elif kind.startswith("URDD"):
                columns.append(np.zeros(self.model.n_boxes))
            else:
                raise ValueError(f"trim variable {name}: kind {kind} is not supported in SOL 144")
        return np.column_stack(columns) if columns else np.zeros((self.model.n_boxes, 0))

    @cached_property
    def control_incidence(self):
        """Box incidence per unit rotation of each control surface, sparse (n_boxes, n_controls)."""
        return incidence.control_incidence(self.model)

    @cached_property
    def twist_incidence(self):
        """Box incidence per unit twist of each strip, sparse (n_boxes, n_strips)."""
        return incidence.twist_incidence(self.model)

    @cached_property
    def coefficients(self):
        """(6, n_boxes): CX, CY, CZ, CMX, CMY, CMZ per unit G."""
        return vlm.coefficient_matrix(self.model, self.image)

    @cached_property
    def hinge_moments(self):
        """Sparse (n_controls, n_boxes): hinge moment per q per unit G [length**2]."""
        return vlm.hinge_moment_matrix(self.model)

    @cached_property
    def strip_normal_force(self):
        """Sparse (n_strips, n_boxes): strip c_n per unit G."""
        return vlm.strip_normal_force_matrix(self.model)

    @cached_property
    def strip_lift(self):
        """Sparse (n_strips, n_boxes): strip c_l (z part of the normal force) per unit G."""
        return vlm.strip_normal_force_matrix(self.model, lift_only=True)

    @cached_property
    def hinge_reference(self):
        """ref_chord * ref_area of each control surface [length**3]."""
        return np.array([c.ref_chord * c.ref_area for c in self.model.controls])

    def rigid_derivatives(self):
        """Rigid stability derivatives per radian: dict name -> (CZ, CMY, C_H array).

        Trim variables are ANGLEA, PITCH (per unit q c / 2V) and every control surface.
        """
        columns = [self.alpha_incidence, self.pitch_rate_incidence]
        columns += list(self.control_incidence.toarray().T)
        names = ["ANGLEA", "PITCH", *self.model.control_names]
        strength = self.solve(np.column_stack(columns))
        coefficients = self.coefficients @ strength
        hinge = (self.hinge_moments @ strength) / self.hinge_reference[:, None]
        return {
            name: (coefficients[2, j], coefficients[4, j], hinge[:, j])
            for j, name in enumerate(names)
        }
