"""Write ``mdao_trim/data/bwb_sol144.bdf``: a representative blended-wing-body SOL 144 deck.

No public model of the paper's BWB (Zhao & Kapania 2017, Section VII.A) exists, so this script
builds an X-48B-like full-scale half model in lbf-in-s that mdao_trim's reader and solver
accept. It is *not* the paper's model: the numbers below are round, plausible choices.

Planform (half model, y >= 0, x aft, basic coordinates = aero coordinates)::

    station        y [in]   LE x [in]   chord [in]
    centreline        0         0          700      centre body (LE sweep 55 deg)
    body/wing       200       285.6        450      inboard wing (LE sweep 35 deg)
    kink            400       425.7        200      outboard wing (LE sweep 35 deg)
    tip             900       775.8        100
    winglet       z 0..200 at the tip, chord 100 -> 60, LE sweep 35 deg, vertical

Full span 1,800 in, reference area 510,000 in^2 (3,542 ft^2), aspect ratio 6.35, mean
aerodynamic chord 396.1 in (AEROS REFC), length 876 in. Aerodynamics: four CAERO1 panels in one
interference group (centre body 10 x 16 boxes, inboard wing 10 x 12, outboard wing 25 x 12,
winglet 10 x 8: 660 boxes), symmetric half model (AEROS SYMXZ = 1), reference point (RCSID) at
the centre of gravity. Control surfaces on the aft 25 % chord: ELEV (centre-body strips at y
0..160), INBD1/INBD2 (inboard wing, y 200..300 and 300..400), OUTBD1..4 (outboard wing, 120 in
each from y 400 to 880) and RUDDER (winglet, z 0..160). Each AESURF has a CORD2R whose y axis
runs along its hinge line (hinge at 75 % chord), REFC = mean flap chord and REFS = flap area, so
the C_H are per flap area and chord.

Structure: a CBAR beam on the 40 % chord line (17 wing stations, 4 winglet stations) with
RBE2 arms (123456) to leading- and trailing-edge grids at every station; one IPS spline
(SPLINE1) per panel on the grids of its stations. Box-beam sections from the local chord: spar
box of width ``BOX_WIDTH`` x chord, depth t/c x chord, skins and spar webs of thickness
``SKIN``; aluminium. Masses: CONM2 at the beam grids, weights split over the panels by
``WEIGHT_SPLIT`` and over the stations by local area. Weight 360,000 lbf: wing loading
102 lbf/ft^2, BWB-450-like. Centre-body masses at 72 % chord put the c.g. (x = 557.1 in) far
aft, 19.7 % / 23.3 % MAC behind the rigid / elastic neutral point (x = 479.2 / 465.0 in;
SM = -CMY_alpha / CZ_alpha). Why: the model is calibrated so that its 2.5 g pull-up, like the
paper's, needs the whole outboard flap authority: the lift's nose-up moment about the c.g. is
balanced by nose-down (trailing-edge-down) control from the aft outboard flaps, and at
minimum sum |HM| (elevator and rudder free of hinge moment) all four OUTBD flaps saturate, as
in the paper's Table 2. This reproduces the paper's pitch demand; it is not a claim about the
paper's aircraft. (With the c.g. 4 % MAC behind the rigid neutral point and 200,000 lbf only
OUTBD4 saturated.) A centreline grid at the c.g. (grid 1), joined to the beam root by a stiff
bar, carries the SUPORT (TZ, RY) and the symmetry constraints (SPC 1246; 246 at the beam root).

Flight: M 0.6 at 10,000 ft (ISA, q = 2.547 psi = 366.8 psf), 2.5 g symmetric pull-up:
TRIM URDD3 = 2.5, PITCH = 0, OUTBD1-4 FIXED at 30 deg and the other surfaces at 0 (the studies
make them design variables), ANGLEA and ELEV FREE: trim at alpha 3.50 deg, elevator +6.81 deg
(trailing edge down). PARAM WTMASS = AUNITS = 1/386.0886 (weights in lbf; URDD3 in g). Run
``python run_scripts/make_bwb_deck.py`` (deterministic).
"""

import sys
from pathlib import Path

import numpy as np
from pyNastran.bdf.field_writer_8 import print_card_8

from mdao_trim.physics.atmosphere import flight_condition

sys.path.insert(0, str(Path(__file__).parent))
from _bwb_design import (  # noqa: E402  (the design's numbers and geometry)
    ALTITUDE_FT,
    CAERO_ID,
    EA_FRACTION,
    FLAP_BOXES,
    G_INCH,
    LOAD_FACTOR,
    MACH,
    MESH,
    NU,
    STATIONS,
    STIFF_BAR,
    SURFACES,
    TRIM_FLAPS,
    Y_TIP,
    E,
    G,
    box_section,
    centre_of_gravity,
    grid_ids,
    panel_edges,
    planform,
    point,
    section,
    weights_and_offsets,
)

OUT = Path(__file__).resolve().parents[1] / "mdao_trim" / "data" / "bwb_sol144.bdf"


# --- cards --------------------------------------------------------------------------------
def coord_card(cid, origin, y_axis, z_hint):
    """CORD2R with origin, y axis along ``y_axis`` and z as close to ``z_hint`` as possible."""
    y = np.asarray(y_axis, float) / np.linalg.norm(y_axis)
    z = np.asarray(z_hint, float) - np.dot(z_hint, y) * y
    z /= np.linalg.norm(z)
    x = np.cross(y, z)
    a = np.asarray(origin, float)
    b, c = a + 100.0 * z, a + 100.0 * x
    return ["CORD2R", cid, 0, *_r(a), *_r(b), *_r(c)]


def _r(v, digits=4):
    return [round(float(f), digits) for f in v]


def flap_geometry(panel, first, last):
    """Hinge origin and axis, mean flap chord and flap area of strips first..last."""
    n_span, n_chord = MESH[panel]
    hinge = 1.0 - FLAP_BOXES[panel] / n_chord
    (s0, _, _), (s1, _, _) = panel_edges(panel)
    sa = s0 + (first - 1) / n_span * (s1 - s0)
    sb = s0 + last / n_span * (s1 - s0)
    ends = []
    for s in (sa, sb):
        le, chord = section(panel, s)
        ends.append(np.array(point(panel, s, le + hinge * chord)))
    flap_chords = [(1.0 - hinge) * section(panel, s)[1] for s in (sa, sb)]
    chord = 0.5 * sum(flap_chords)
    return ends[0], ends[1] - ends[0], chord, chord * (sb - sa)


def flap_boxes(panel, first, last):
    n_span, n_chord = MESH[panel]
    eid = CAERO_ID[panel]
    return [
        eid + s * n_chord + c
        for s in range(first - 1, last)
        for c in range(n_chord - FLAP_BOXES[panel], n_chord)
    ]


def bulk_cards(q):
    ids = grid_ids()
    cards, xyz = [], {}

    def grid(gid, p):
        xyz[gid] = np.array(p, float)
        cards.append(["GRID", gid, None, *_r(p)])

    # beam, leading- and trailing-edge grids of every station
    for panel in ("body", "inboard", "outboard", "winglet"):
        for k, s in enumerate(STATIONS[panel]):
            beam, le_id, te_id = ids[(panel, k)]
            if beam in xyz:
                continue
            le, chord = section(panel, s)
            grid(beam, point(panel, s, le + EA_FRACTION * chord))
            grid(le_id, point(panel, s, le))
            grid(te_id, point(panel, s, le + chord))
    masses = weights_and_offsets(ids)
    x_cg, half_weight = centre_of_gravity(masses, xyz)
    grid(1, (round(x_cg, 2), 0.0, 0.0))
    area, mac = planform()

    # beam elements, one PBAR each; MAT1 1 aluminium, MAT1 2 the stiff c.g. link
    cards.append(["MAT1", 1, E, G, NU])
    cards.append(["MAT1", 2, E, G, NU])
    eid = 101
    for panel in ("body", "inboard", "outboard", "winglet"):
        stations = STATIONS[panel]
        orient = (0.0, 1.0, 0.0) if panel == "winglet" else (0.0, 0.0, 1.0)
        for k in range(len(stations) - 1):
            ga, gb = ids[(panel, k)][0], ids[(panel, k + 1)][0]
            a, i1, i2, j = box_section(panel, 0.5 * (stations[k] + stations[k + 1]))
            cards.append(["CBAR", eid, eid, ga, gb, *orient])
            cards.append(["PBAR", eid, 1, *_sig([a, i1, i2, j])])
            eid += 1
    cards.append(["CBAR", 100, 100, 1, ids[("body", 0)][0], 0.0, 0.0, 1.0])
    cards.append(["PBAR", 100, 2, *STIFF_BAR])

    # rigid arms to the leading and trailing edges
    for beam, le_id, te_id in sorted(set(ids.values())):
        cards.append(["RBE2", 10000 + beam, beam, 123456, le_id, te_id])

    # masses (weights; WTMASS converts), c.g. grid constraints and SUPORT
    for n, (gid, weight, dx) in enumerate(masses, start=1):
        cards.append(["CONM2", n, gid, 0, round(weight, 3), round(dx, 3), 0.0, 0.0])
    cards.append(["SPC1", 1, 1246, 1])
    cards.append(["SPC1", 1, 246, ids[("body", 0)][0]])
    cards.append(["SUPORT", 1, 35])
    cards.append(["PARAM", "WTMASS", 1.0 / G_INCH])
    cards.append(["PARAM", "AUNITS", 1.0 / G_INCH])

    # aerodynamics
    cards.append(
        [
            "CORD2R",
            9,
            0,
            round(x_cg, 2),
            0.0,
            0.0,
            round(x_cg, 2),
            0.0,
            100.0,
            round(x_cg, 2) + 100.0,
            0.0,
            0.0,
        ]
    )
    cards.append(["AEROS", 0, 9, round(mac, 3), 2.0 * Y_TIP, 2.0 * area, 1, 0])
    for panel, eid in CAERO_ID.items():
        n_span, n_chord = MESH[panel]
        (s0, x0, c0), (s1, x1, c1) = panel_edges(panel)
        p1, p4 = point(panel, s0, x0), point(panel, s1, x1)
        cards.append(
            ["CAERO1", eid, eid, 0, n_span, n_chord, None, None, 1, *_r(p1), c0, *_r(p4), c1]
        )
        cards.append(["PAERO1", eid])
    spline_sets = {}
    for panel in CAERO_ID:
        members = []
        for k in range(len(STATIONS[panel])):
            members += list(ids[(panel, k)])
        spline_sets[panel] = members
    for n, panel in enumerate(CAERO_ID, start=1):
        eid = CAERO_ID[panel]
        last = eid + MESH[panel][0] * MESH[panel][1] - 1
        cards.append(["SET1", 100 + n, *spline_sets[panel]])
        cards.append(["SPLINE1", 100 + n, eid, eid, last, 100 + n, 0.0, "IPS", "BOTH"])
    for n, (label, panel, first, last) in enumerate(SURFACES, start=1):
        origin, axis, chord, flap_area = flap_geometry(panel, first, last)
        normal = (0.0, -1.0, 0.0) if panel == "winglet" else (0.0, 0.0, 1.0)
        cards.append(coord_card(n, origin, axis, normal))
        cards.append(["AELIST", n, *flap_boxes(panel, first, last)])
        cards.append(
            ["AESURF", n, label, n, n, None, None, None, None, round(chord, 3), round(flap_area, 1)]
        )
    for n, label in enumerate(("ANGLEA", "PITCH", "URDD3"), start=501):
        cards.append(["AESTAT", n, label])
    fixed = [(label, TRIM_FLAPS.get(label, 0.0)) for label, *_ in SURFACES if label != "ELEV"]
    flat = [f for pair in fixed for f in pair]
    cards.append(["TRIM", 1, MACH, q, "URDD3", LOAD_FACTOR, "PITCH", 0.0, 1.0, *flat])
    summary = dict(x_cg=x_cg, weight=2.0 * half_weight, area=2.0 * area, mac=mac)
    return cards, summary


def _sig(values, digits=5):
    """Round to ``digits`` significant digits (the 8-character fields hold no more)."""
    return [float(f"{v:.{digits - 1}e}") for v in values]


def header(q, summary):
    n_boxes = sum(a * b for a, b in MESH.values())
    lines = [
        "Representative blended-wing-body (X-48B-like, full scale) SOL 144 deck,",
        "built for mdao_trim by run_scripts/make_bwb_deck.py. It is NOT the model of",
        "Zhao & Kapania 2017 (that one is not public); every number is a plausible",
        "round choice documented in the script. Units lbf, in, s (WTMASS = 1/386.0886).",
        f"Half model (SYMXZ = 1): span {2 * Y_TIP:.0f} in, area {summary['area']:.0f} in^2,",
        f"MAC {summary['mac']:.1f} in, weight {summary['weight']:.0f} lbf, "
        f"c.g. x = {summary['x_cg']:.1f} in,",
        f"{n_boxes} boxes on 4 CAERO1 (centre body, inboard, outboard wing, winglet),",
        "8 control surfaces ELEV INBD1 INBD2 OUTBD1-4 RUDDER on the aft 25 % chord.",
        f"Trim: M {MACH}, {ALTITUDE_FT:.0f} ft ISA, q = {q} psi, 2.5 g pull-up, ANGLEA and",
        "ELEV free, OUTBD1-4 fixed at 30 deg, the others at 0.",
    ]
    return "".join(f"$ {line}\n" for line in lines)


CASE_CONTROL = """SOL 144
CEND
TITLE = REPRESENTATIVE BWB FOR MDAO_TRIM (NOT THE PAPER'S MODEL)
SUBTITLE = 2.5 G SYMMETRIC PULL-UP, M 0.6, 10000 FT
LABEL = SEMI-SPAN MODEL, LBF-IN-S
ECHO = NONE
SPC = 1
SUBCASE 1
  TRIM = 1
BEGIN BULK
"""


def deck_text():
    q = round(float(flight_condition(ALTITUDE_FT, MACH).q) / 144.0, 3)  # psf -> psi
    cards, summary = bulk_cards(q)
    bulk = "".join(print_card_8(card) for card in cards)
    return header(q, summary) + CASE_CONTROL + bulk + "ENDDATA\n"


if __name__ == "__main__":
    OUT.write_text(deck_text())
    print(f"wrote {OUT}")
