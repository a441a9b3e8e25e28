"""The representative BWB's design: its numbers and the geometry, grids and masses they give.

Every quantity of ``make_bwb_deck.py`` (which writes them as SOL 144 cards) is set here; the
choices and their reasons are in that script's docstring.
"""

from math import radians, tan

import numpy as np

# --- planform: (y, LE x, chord) at the panel edges, half model, inches --------------------
Y_BODY, Y_KINK, Y_TIP = 200.0, 400.0, 900.0
ROOT_CHORD, BODY_CHORD, KINK_CHORD, TIP_CHORD = 700.0, 450.0, 200.0, 100.0
SWEEP_BODY, SWEEP_INBOARD, SWEEP_OUTBOARD = 55.0, 35.0, 35.0  # leading-edge sweep, deg
WINGLET_HEIGHT, WINGLET_TIP_CHORD, WINGLET_SWEEP = 200.0, 60.0, 35.0

# --- aero mesh: (span boxes, chord boxes) per panel; flaps on the aft FLAP_BOXES rows -----
MESH = {"body": (10, 16), "inboard": (10, 12), "outboard": (25, 12), "winglet": (10, 8)}
FLAP_BOXES = {"body": 4, "inboard": 3, "outboard": 3, "winglet": 2}  # aft 25 % chord
CAERO_ID = {"body": 10000, "inboard": 20000, "outboard": 30000, "winglet": 40000}
#: control surfaces in AESURF id order: (label, panel, first strip, last strip), 1-based
SURFACES = (
    ("ELEV", "body", 1, 8),
    ("INBD1", "inboard", 1, 5),
    ("INBD2", "inboard", 6, 10),
    ("OUTBD1", "outboard", 1, 6),
    ("OUTBD2", "outboard", 7, 12),
    ("OUTBD3", "outboard", 13, 18),
    ("OUTBD4", "outboard", 19, 24),
    ("RUDDER", "winglet", 1, 8),
)

# --- structure ----------------------------------------------------------------------------
EA_FRACTION = 0.40  # elastic axis, fraction of the local chord
STATIONS = {  # beam stations: wing y or winglet z
    "body": np.linspace(0.0, Y_BODY, 5),
    "inboard": np.linspace(Y_BODY, Y_KINK, 5),
    "outboard": np.linspace(Y_KINK, Y_TIP, 9),
    "winglet": np.linspace(0.0, WINGLET_HEIGHT, 5),
}
BOX_WIDTH = 0.5  # spar-box width / chord
THICKNESS = {"body": 0.15, "inboard": 0.13, "outboard": 0.12, "winglet": 0.10}  # t/c
#: skin and spar-web thickness [in]: (inboard end, outboard end) of each panel, linear
SKIN = {"body": (0.50, 0.45), "inboard": (0.45, 0.35), "outboard": (0.35, 0.15), "winglet": 0.15}
E, G, NU = 1.0e7, 3.8e6, 0.32  # aluminium, psi
STIFF_BAR = (1.0e3, 1.0e7, 1.0e7, 1.0e7)  # A, I1, I2, J of the c.g.-to-root bar

# --- weight (full aircraft) and its split over the half model -----------------------------
#: fixed surface rotations [rad] of the deck's TRIM card (the studies make them design
#: variables); the aft c.g. needs nose-down control: with OUTBD2-4 at 15 deg (the former
#: choice) the elevator would trim at +65 deg, with OUTBD1-4 at 30 deg it trims at +6.8 deg
TRIM_FLAPS = {name: radians(30.0) for name in ("OUTBD1", "OUTBD2", "OUTBD3", "OUTBD4")}
WEIGHT = 360_000.0  # lbf, full aircraft: 102 lbf/ft^2 on 3,542 ft^2, BWB-450-like
WEIGHT_SPLIT = {"body": 0.62, "inboard": 0.20, "outboard": 0.17, "winglet": 0.01}
#: chordwise position of the masses, fraction of the local chord. The body's sets the c.g.:
#: 0.72 puts it 19.7 % MAC behind the rigid neutral point (23.3 % elastic), so that at minimum
#: sum |HM| all four outboard flaps saturate (0.65: OUTBD2-4 only); with TRIM_FLAPS the 2.5 g
#: trim is at alpha 3.50 deg with the elevator at +6.81 deg
MASS_CHORD_FRACTION = {"body": 0.72, "inboard": 0.40, "outboard": 0.40, "winglet": 0.40}
G_INCH = 386.0886  # in/s^2

# --- flight condition ---------------------------------------------------------------------
MACH, ALTITUDE_FT, LOAD_FACTOR = 0.6, 10_000.0, 2.5


def _edges():
    """(y, LE x, chord) of the wing panel edges."""
    x_body = Y_BODY * tan(radians(SWEEP_BODY))
    x_kink = x_body + (Y_KINK - Y_BODY) * tan(radians(SWEEP_INBOARD))
    x_tip = x_kink + (Y_TIP - Y_KINK) * tan(radians(SWEEP_OUTBOARD))
    return {
        "body": ((0.0, 0.0, ROOT_CHORD), (Y_BODY, x_body, BODY_CHORD)),
        "inboard": ((Y_BODY, x_body, BODY_CHORD), (Y_KINK, x_kink, KINK_CHORD)),
        "outboard": ((Y_KINK, x_kink, KINK_CHORD), (Y_TIP, x_tip, TIP_CHORD)),
    }


EDGES = _edges()
X_TIP = EDGES["outboard"][1][1]
WINGLET = (
    (0.0, X_TIP, TIP_CHORD),
    (WINGLET_HEIGHT, X_TIP + WINGLET_HEIGHT * tan(radians(WINGLET_SWEEP)), WINGLET_TIP_CHORD),
)


def panel_edges(panel):
    return WINGLET if panel == "winglet" else EDGES[panel]


def section(panel, s):
    """(LE x, chord) at span coordinate s (y on the wing, z on the winglet)."""
    (s0, x0, c0), (s1, x1, c1) = panel_edges(panel)
    eta = (s - s0) / (s1 - s0)
    return x0 + eta * (x1 - x0), c0 + eta * (c1 - c0)


def point(panel, s, x):
    return (x, Y_TIP, s) if panel == "winglet" else (x, s, 0.0)


def planform():
    """Half-model area [in^2] and mean aerodynamic chord [in] of the wing (no winglet)."""
    area = mac = 0.0
    for (y0, _, c0), (y1, _, c1) in EDGES.values():
        area += 0.5 * (c0 + c1) * (y1 - y0)
        mac += (y1 - y0) * (c0 * c0 + c0 * c1 + c1 * c1) / 3.0
    return area, mac / area


# --- grids --------------------------------------------------------------------------------
def grid_ids():
    """{(panel, station index): (beam, LE, TE grid ids)}; shared edges get one set of ids."""
    ids, beam, previous = {}, 1001, None
    for panel in ("body", "inboard", "outboard"):
        for k in range(len(STATIONS[panel])):
            if k == 0 and previous is not None:
                ids[(panel, 0)] = ids[(previous, len(STATIONS[previous]) - 1)]
                continue
            ids[(panel, k)] = (beam, beam + 1000, beam + 2000)
            beam += 1
        previous = panel
    ids[("winglet", 0)] = ids[("outboard", len(STATIONS["outboard"]) - 1)]
    for k in range(1, len(STATIONS["winglet"])):
        ids[("winglet", k)] = (1100 + k, 2100 + k, 3100 + k)
    return ids


def skin(panel, s):
    value = SKIN[panel]
    if np.isscalar(value):
        return float(value)
    (s0, _, _), (s1, _, _) = panel_edges(panel)
    return value[0] + (s - s0) / (s1 - s0) * (value[1] - value[0])


def box_section(panel, s):
    """A, I1 (out-of-plane bending), I2 (in-plane), J of the spar box at span coordinate s."""
    _, chord = section(panel, s)
    w, h, t = BOX_WIDTH * chord, THICKNESS[panel] * chord, skin(panel, s)
    area = 2.0 * t * (w + h)
    i_flap = t * w * h * h / 2.0 + t * h**3 / 6.0
    i_chord = t * h * w * w / 2.0 + t * w**3 / 6.0
    torsion = 2.0 * (w * h) ** 2 * t / (w + h)
    return area, i_flap, i_chord, torsion


def weights_and_offsets(ids):
    """CONM2 (grid, weight [lbf], x offset [in]) of the half model."""
    out = []
    for panel, fraction in WEIGHT_SPLIT.items():
        stations = STATIONS[panel]
        chords = np.array([section(panel, s)[1] for s in stations])
        # tributary span of each station, weighted by the local chord (area share)
        trib = np.zeros_like(stations)
        half = 0.5 * np.diff(stations)
        trib[:-1] += half
        trib[1:] += half
        share = chords * trib / np.sum(chords * trib)
        for k, s in enumerate(stations):
            le, chord = section(panel, s)
            dx = (MASS_CHORD_FRACTION[panel] - EA_FRACTION) * chord
            out.append((ids[(panel, k)][0], 0.5 * WEIGHT * fraction * share[k], dx))
    return out


def centre_of_gravity(masses, xyz):
    w = np.array([m for _, m, _ in masses])
    x = np.array([xyz[g][0] + dx for g, _, dx in masses])
    return float(w @ x / w.sum()), float(w.sum())
