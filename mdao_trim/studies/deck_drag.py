"""The paper's profile drag (Eq 36-43) on a user's SOL 144 deck, for ``--problem min-cd``.

A deck has no airfoil: the wing sections' thickness ratio t/c is the user's (``--tc``). The
skin friction is the user's (``--cf``) or van Driest II (adiabatic wall, the paper's) at the
subcase's own flight condition: its TRIM card's dynamic pressure q and Mach M give the static
pressure ``p = 2 q / (gamma M^2)``, the standard atmosphere at that pressure altitude gives the
temperature, density and viscosity, and each wing strip's Reynolds number is ``rho V c / mu``
on its chord (V = M a). Then ``cd0 = Fc cf`` (Eq 37) and ``cd2 = 0.38 cd0 / cos^2`` of the
strip's quarter-chord sweep (Eq 39), per wing strip.
"""

from dataclasses import dataclass

import numpy as np
from openmdao.utils.units import convert_units

from mdao_trim.physics import friction
from mdao_trim.physics.atmosphere import FT, GAMMA, flight_condition, pressure_altitude


@dataclass(frozen=True)
class DeckProfileDrag:
    """Section profile-drag coefficients of the wing strips and where they come from.

    Attributes
    ----------
    cd0, cd2 : ndarray (n_wing_strips,)
        Eq 37 and Eq 39 per wing strip.
    cf : ndarray (n_wing_strips,)
        Skin friction of each strip (the given one, or van Driest II).
    sweep_deg : ndarray (n_wing_strips,)
        Quarter-chord sweep of each strip.
    altitude_m, reynolds : float or None, ndarray or None
        The standard-atmosphere pressure altitude of the subcase and each strip's Reynolds
        number, when cf is van Driest's.
    """

    cd0: np.ndarray
    cd2: np.ndarray
    cf: np.ndarray
    sweep_deg: np.ndarray
    altitude_m: float | None = None
    reynolds: np.ndarray | None = None

    def to_json(self) -> dict:
        out = {"cf": self.cf.tolist(), "cd0": self.cd0.tolist(), "cd2": self.cd2.tolist(),
               "sweep_deg": self.sweep_deg.tolist()}  # fmt: skip
        if self.altitude_m is not None:
            out |= {"pressure_altitude_m": self.altitude_m, "reynolds": self.reynolds.tolist()}
        return out


def quarter_chord_sweep(model, strips) -> np.ndarray:
    """Sweep [rad] of the quarter-chord line of each strip: positive aft going outboard (away
    from the x axis, so a left wing whose CAERO1 runs tip to root sweeps as its mirror)."""
    corners = model.box_corners  # the CAERO1's side 1-2 (LE, TE), then side 4-3
    first = np.array([model.strip_boxes[s][0] for s in strips])
    last = np.array([model.strip_boxes[s][-1] for s in strips])
    side_a = corners[first, 0] + 0.25 * (corners[last, 1] - corners[first, 0])
    side_b = corners[first, 3] + 0.25 * (corners[last, 2] - corners[first, 3])
    outward = np.hypot(side_b[:, 1], side_b[:, 2]) >= np.hypot(side_a[:, 1], side_a[:, 2])
    d = np.where(outward[:, None], side_b - side_a, side_a - side_b)
    return np.arctan2(d[:, 0], np.hypot(d[:, 1], d[:, 2]))


def deck_profile_drag(case, strips, t_over_c, cf=None) -> DeckProfileDrag:
    """`DeckProfileDrag` of the wing ``strips`` of a `Sol144Case` (its q, Mach and units).

    Raises
    ------
    ValueError
        t/c not in (0, 1); without ``cf``: Mach 0, or a q and Mach whose static pressure lies
        outside the standard atmosphere (then give the skin friction with --cf).
    """
    if not 0.0 < t_over_c < 1.0:
        raise ValueError(
            f"--tc {t_over_c}: the wing sections' thickness ratio t/c must be in (0, 1)"
        )
    model = case.lattice.model
    strips = np.asarray(strips, dtype=int)
    sweep = quarter_chord_sweep(model, strips)
    altitude = reynolds = None
    if cf is None:
        mach, units = case.lattice.mach, model.units
        condition = f"TRIM q {case.q:g} {units.pressure} at Mach {mach:g}"
        if not mach > 0.0:
            raise ValueError(f"{condition}: no flight condition for the skin friction; give --cf")
        pressure = 2.0 * convert_units(case.q, units.pressure, "Pa") / (GAMMA * mach**2)
        try:
            altitude = pressure_altitude(pressure)
        except ValueError as error:
            raise ValueError(f"{condition}: {error}; give the skin friction with --cf") from None
        day = flight_condition(altitude / FT, mach)  # as the named studies' `skin_friction`
        reynolds = day.reynolds_per_ft * convert_units(
            model.strip_chord[strips], units.length, "ft"
        )
        cf = friction.van_driest_ii(reynolds, mach, day.temperature)
    cf = np.broadcast_to(np.asarray(cf, dtype=float), strips.shape).copy()
    cd0 = np.asarray(friction.section_cd0(cf, t_over_c), dtype=float)
    cd2 = np.asarray(friction.section_cd2(cd0, sweep), dtype=float)
    return DeckProfileDrag(cd0, cd2, cf, np.degrees(sweep), altitude, reynolds)
