"""The static aeroelastic equation (Eq 1) with trim, in NASTRAN SOL 144's formulation.

a-set equation ``(K - q Q_aa) u + M u'' = q Q_ax x``; the SUPORT DOF form the r-set, the rest
the l-set; ``D_a = [-K_ll^-1 K_lr; I]`` are the rigid-body modes and quasi-steady
accelerations are ``u''_a = D_a u''_r``. ``x`` holds the trim variables (ANGLEA, PITCH, the
control surfaces, URDDi). Aero matrices are per unit dynamic pressure:

- ``Q_aa = F diag(2 w) A^-1 P`` (P: box pitch per a-set displacement, A: AIC, w: box width,
  F: force transfer of the box forces at the 1/4 chord), ``Q_ax`` likewise with the rigid
  incidence of each trim variable in place of P.

Restrained derivatives hold u_r = 0 (SOL144_NOTES rule 8); unrestrained ones use mean axes,
``D_a^T M u = 0``, with inertia relief (rule 9); the trim itself is restrained (rule 10).
A model with no SUPORT is clamped: its derivatives need no rigid-body set and it is trimmed
by lift and pitching-moment balance (the paper's Eq 18-22).
"""

from functools import cached_property

import numpy as np
import scipy.linalg as sla

from mdao_trim.model.trim import CONTROL

_ACCELERATIONS = {f"URDD{i}": i - 1 for i in range(1, 7)}


class StaticAeroelastic:
    """Matrices of one aeroelastic model at one Mach number (everything but q and sizing).

    Parameters
    ----------
    lattice : VortexLattice
    fe : FEModel
        Its ``K_aa`` is the nominal stiffness; pass another to the solve methods.
    coupling : Coupling
    trim_names, trim_kinds : sequences of str
        Trim variables in order: kind CONTROL (a surface of the aero model), ANGLEA, PITCH or
        URDD1..6 (accelerations in the deck's units; ``aunits`` converts them).
    rigid_modes : ndarray (n_a, 6)
        a-set displacements of the six unit rigid motions about the aero reference point.
    aunits : float
        NASTRAN PARAM AUNITS: acceleration = URDDi / aunits.
    mass_properties : (float, float), optional
        (mass, x of the centre of gravity) of the whole aircraft for the lift and moment
        balance of a clamped model; default from ``fe.M_aa`` and ``rigid_modes``.
    """

    def __init__(
        self,
        lattice,
        fe,
        coupling,
        trim_names,
        trim_kinds,
        rigid_modes,
        aunits=1.0,
        mass_properties=None,
    ):
        self.lattice, self.fe, self.coupling = lattice, fe, coupling
        self.names, self.kinds = list(trim_names), list(trim_kinds)
        model = lattice.model
        columns, accel = [], np.zeros((6, len(self.names)))
        controls = lattice.control_incidence.toarray()
        for j, (name, kind) in enumerate(zip(self.names, self.kinds, strict=True)):
            if kind == CONTROL:
                columns.append(controls[:, model.control_names.index(name)])
            elif kind == "ANGLEA":
                columns.append(lattice.alpha_incidence)
            elif kind == "PITCH":
                columns.append(lattice.pitch_rate_incidence)
            elif kind in _ACCELERATIONS:
                columns.append(np.zeros(model.n_boxes))
                accel[_ACCELERATIONS[kind], j] = 1.0 / aunits
            else:
                raise ValueError(f"trim variable {name}: kind {kind} is not supported in SOL 144")
        load = 2.0 * model.width[:, None]
        # rigid strengths per trim variable (G_x) and per a-set displacement (G_u) in one
        # multi-column solve; only DOF that tilt a box need one (27 of 86 on Goland: the beam
        # and arm T3 and twist, not the in-plane and fuselage DOF)
        tilting = np.flatnonzero(np.any(coupling.pitch, axis=0))
        strengths = lattice.solve(np.column_stack([*columns, coupling.pitch[:, tilting]]))
        self.G_x = strengths[:, : len(columns)]
        self.G_u = np.zeros((model.n_boxes, coupling.pitch.shape[1]))
        self.G_u[:, tilting] = strengths[:, len(columns) :]
        self.Q_ax = coupling.force @ (load * self.G_x)
        self.Q_aa = coupling.force @ (load * self.G_u)
        self.M = fe.M_aa.toarray()
        self.r, self.l = fe.r, fe.l
        # u''_r from the trim accelerations at the reference point (rigid transfer)
        self.acceleration = rigid_modes[self.r] @ accel
        # a clamped model carries the inertia of the rigid acceleration field itself
        self.field_acceleration = rigid_modes @ accel
        if mass_properties is None:
            # the modes rotate about the aero reference point: the c.g. offset from it
            plunge, pitch = rigid_modes[:, 2], rigid_modes[:, 4]
            mass = plunge @ self.M @ plunge
            offset = -(plunge @ self.M @ pitch) / mass if mass else 0.0
            mass_properties = (mass, model.reference.point[0] + offset)
        self.mass, self.x_cg = mass_properties
        self.aunits = aunits
        self.is_acceleration = np.array([k in _ACCELERATIONS for k in self.kinds])
        self._twist_columns = {}

    @cached_property
    def D_a(self):
        """Rigid-body modes of the SUPORT set on the a-set, (n_a, n_r).

        Computed once from the nominal stiffness: rigid-body motions are geometric, so they
        hold for any sizing (|K(s) D_a| / |K| ~ 1e-15 for sizings scaled 0.5-2x on Goland).
        """
        modes = np.zeros((self.M.shape[0], self.r.size))
        modes[self.l] = self.fe.rigid_body_modes()
        modes[self.r] = np.eye(self.r.size)
        return modes

    def _k(self, stiffness):
        return (self.fe.K_aa if stiffness is None else stiffness).toarray()

    def divergence_pressure(self, stiffness=None):
        """Lowest positive restrained divergence dynamic pressure, or inf if there is none."""
        if stiffness is None:
            return self._nominal_divergence_pressure
        return self._divergence_pressure(stiffness)

    @cached_property
    def _nominal_divergence_pressure(self):
        return self._divergence_pressure(None)

    def _divergence_pressure(self, stiffness):
        from mdao_trim.physics.stability import RestrainedEigen  # it builds on this class

        q = RestrainedEigen(self, stiffness).divergence.q
        return np.inf if q is None else q

    def _check_below_divergence(self, q, stiffness):
        q_d = self.divergence_pressure(stiffness)
        if q >= q_d:
            raise ValueError(
                f"dynamic pressure {q:g} is at or above the restrained divergence dynamic "
                f"pressure {q_d:.6g}: K - q Q_aa is singular or indefinite; lower q"
            )

    def columns(self, incidence=None):
        """(rigid strengths, Q_ax, support accelerations, is-acceleration) of the columns.

        The trim variables by default, or unit rigid-incidence patterns (n_boxes, m) such as
        a twist law, which load the structure through the aerodynamics only.
        """
        if incidence is None:
            return self.G_x, self.Q_ax, self.acceleration, self.is_acceleration
        strengths = self.lattice.solve(
            np.asarray(incidence, dtype=float).reshape(self.G_x.shape[0], -1)
        )
        load = 2.0 * self.lattice.model.width[:, None]
        m = strengths.shape[1]
        return (
            strengths,
            self.coupling.force @ (load * strengths),
            np.zeros((self.r.size, m)),
            np.zeros(m, bool),
        )

    def twist_columns(self, modes=None):
        """`columns` of a unit twist of each strip, or of each twist mode (n_strips, m).

        Kept per modes: the components of a flight condition share one solve.
        """
        modes = None if modes is None else np.asarray(modes, dtype=float)
        key = None if modes is None else (modes.shape, modes.tobytes())
        if key not in self._twist_columns:
            twist = self.lattice.twist_incidence
            incidence = twist.toarray() if modes is None else twist @ modes
            self._twist_columns[key] = self.columns(incidence)
        return self._twist_columns[key]

    def rigid(self, incidence=None):
        """Vortex strengths per unit trim variable of the rigid aircraft, (n_boxes, n_x)."""
        return self.columns(incidence)[0]

    def restrained(self, q, stiffness=None, incidence=None):
        """Elastic restrained strengths per unit trim variable (u_r = 0), (n_boxes, n_x).

        With ``incidence`` (n_boxes, m): per unit of each rigid-incidence pattern instead.
        """
        self._check_below_divergence(q, stiffness)
        strengths, q_ax, acceleration, _ = self.columns(incidence)
        k, l = self._k(stiffness), self.l
        rhs = q * q_ax[l] - (self.M @ self.D_a @ acceleration)[l]
        u_l = sla.solve(k[np.ix_(l, l)] - q * self.Q_aa[np.ix_(l, l)], rhs)
        return strengths + self.G_u[:, l] @ u_l

    def unrestrained(self, q, stiffness=None, incidence=None):
        """Elastic unrestrained (mean-axis) strengths per unit trim variable, (n_boxes, n_x).

        Acceleration trim variables have no unrestrained derivative (their columns are zero).
        With ``incidence`` (n_boxes, m): per unit of each rigid-incidence pattern instead.
        """
        if self.r.size == 0:
            return self.restrained(q, stiffness, incidence)
        self._check_below_divergence(q, stiffness)
        strengths, q_ax, _, is_acceleration = self.columns(incidence)
        n_a, n_r = self.M.shape[0], self.r.size
        md = self.M @ self.D_a
        system = np.block([[self._k(stiffness) - q * self.Q_aa, md], [md.T, np.zeros((n_r, n_r))]])
        rhs = np.vstack([q * q_ax, np.zeros((n_r, q_ax.shape[1]))])
        u = sla.solve(system, rhs)[:n_a]
        strengths = strengths + self.G_u @ u
        strengths[:, is_acceleration] = 0.0
        return strengths

    def derivative_strengths(self, column, q, incidence=None):
        """Strengths per unit column variable for a derivative column name.

        ``column`` is "rigid", "elastic_restrained" or "elastic_unrestrained" (the f06's).
        """
        if column == "rigid":
            return self.rigid(incidence)
        if column == "elastic_restrained":
            return self.restrained(q, incidence=incidence)
        if column == "elastic_unrestrained":
            return self.unrestrained(q, incidence=incidence)
        raise ValueError(
            f"derivative column {column!r}: choose rigid, elastic_restrained or "
            "elastic_unrestrained"
        )

    def trim(self, q, fixed, stiffness=None):
        """Trimmed solution: (x (n_x,), u_a (n_a,)) for the FIXED values ``fixed`` {name: value}.

        The FREE variables are the others; their number must equal the SUPORT DOF. A clamped
        model (no SUPORT) takes at most two, found from the lift and pitching-moment balance
        (the paper's Eq 18-22): lift = URDD3 x weight, zero moment about the centre of gravity.
        """
        free = [j for j, n in enumerate(self.names) if n not in fixed]
        known = [j for j, n in enumerate(self.names) if n in fixed]
        x = np.zeros(len(self.names))
        x[known] = [fixed[self.names[j]] for j in known]
        if self.r.size == 0:
            return self._trim_clamped(q, x, free, stiffness)
        if len(free) != self.r.size:
            raise ValueError(
                f"{len(free)} FREE trim variables ({[self.names[j] for j in free]}) but "
                f"{self.r.size} SUPORT degrees of freedom: the numbers must be equal"
            )
        self._check_below_divergence(q, stiffness)
        k, l, d = self._k(stiffness), self.l, self.D_a
        md_acc = self.M @ d @ self.acceleration  # inertial load per unit trim variable
        top_x = -q * self.Q_ax[l] + md_acc[l]
        bottom_x = q * d.T @ self.Q_ax - d.T @ self.M @ d @ self.acceleration
        bottom_u = q * d.T @ self.Q_aa[:, l]
        return self._solve_trim(q, k, x, free, known, top_x, bottom_u, bottom_x)

    def _solve_trim(self, q, k, x, free, known, top_x, bottom_u, bottom_x):
        """Solve [[K_ll - q Q_ll, top_x_f], [bottom_u, bottom_x_f]] [u_l; x_f] = -(known part)."""
        l = self.l
        system = np.block(
            [
                [k[np.ix_(l, l)] - q * self.Q_aa[np.ix_(l, l)], top_x[:, free]],
                [bottom_u, bottom_x[:, free]],
            ]
        )
        rhs = -np.concatenate([top_x[:, known] @ x[known], bottom_x[:, known] @ x[known]])
        solution = np.linalg.solve(system, rhs)
        u = np.zeros(self.M.shape[0])
        u[l] = solution[: l.size]
        x[free] = solution[l.size :]
        return x, u

    def _trim_clamped(self, q, x, free, stiffness):
        """Clamped model: lift and moment balance for up to two FREE variables (Eq 18-22)."""
        if len(free) > 2:
            raise ValueError(
                f"the model has no SUPORT (it is clamped): at most 2 FREE trim variables (lift "
                f"and pitching-moment balance), got {[self.names[j] for j in free]}; make the "
                "others FIXED on the TRIM card, or add SUPORT DOF"
            )
        self._check_below_divergence(q, stiffness)
        k, l = self._k(stiffness), self.l
        ref = self.lattice.model.reference
        rows = self.lattice.coefficients
        # lift: q S CZ - URDD3 W = 0; moment about the c.g.: CMY + CZ (x_cg - x_ref) / c = 0
        balance = np.vstack(
            [q * ref.area * rows[2], rows[4] + rows[2] * (self.x_cg - ref.point[0]) / ref.chord]
        )[: len(free)]
        weight = np.zeros((2, len(self.names)))  # URDD3 x W on the lift row
        if "URDD3" in self.kinds:
            weight[0, self.kinds.index("URDD3")] = self.mass / self.aunits
        weight = weight[: len(free)]
        inertia = self.M @ self.field_acceleration
        top_x = -q * self.Q_ax[l] + inertia[l]
        bottom_u = balance @ self.G_u[:, l]
        bottom_x = balance @ self.G_x - weight
        known = [j for j in range(len(self.names)) if j not in free]
        return self._solve_trim(q, k, x, free, known, top_x, bottom_u, bottom_x)

    def strengths(self, x, u):
        """Vortex strengths of a solution (trim values x, a-set deformation u)."""
        return self.G_x @ x + self.G_u @ u
