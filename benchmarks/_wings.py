"""Shared builders of the benchmarks: a rectangular Goland-like wing, as an aero model and deck.

The wing: semi-span 20 ft, chord 6 ft, leading edge at x = -1.98 ft (elastic axis at x = 0),
EI 2.365e7 lbf ft^2, GJ 2.39e6 lbf ft^2, M 0.7, q 322 psf, a half model (AEROS SYMXZ). The
deck has a beam of ``N_BARS`` CBARs with RBE2 leading- and trailing-edge arms as in the Goland
deck, an IPS spline and ``n_flaps`` trailing-edge flaps on the aft 20 % chord. The root is
held in every DOF but plunge, which is the SUPORT: a 1 g trim (URDD3 = 1, inertia relief)
with ANGLEA FREE and the flaps FIXED: trimmed elastic loads, the question both codes answer.
"""

import os

import numpy as np
from pyNastran.bdf.field_writer_8 import print_card_8

from mdao_trim.model.aero import AeroModel, ControlSurface, Reference
from mdao_trim.model.panels import Panel

SEMI_SPAN, CHORD, X_LE = 20.0, 6.0, -1.98  # ft
MACH, Q_PSF = 0.7, 322.0
EI, GJ = 2.365e7, 2.39e6  # lbf ft^2
N_BARS = 10
WEIGHT = 1500.0  # lbf per beam grid: a half-wing weight of 16,500 lbf, CL about 0.2
BLAS_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")


def one_blas_thread():
    """Pin BLAS to one thread; call before numpy is first imported (two threads swing 5x)."""
    for name in BLAS_VARIABLES:
        os.environ[name] = "1"


def mesh_shape(n_boxes, n_flaps=20):
    """(n_span, n_chord) strips and chordwise boxes for about ``n_boxes`` boxes.

    The chordwise count grows as sqrt(n / 8) (at least 5) and the strips are a multiple of
    ``n_flaps`` so that every flap spans whole strips.
    """
    n_chord = max(5, int(round(np.sqrt(n_boxes / 8))))
    n_span = max(n_flaps, int(round(n_boxes / n_chord / n_flaps)) * n_flaps)
    return n_span, n_chord


def _flap_boxes(n_span, n_chord, n_flaps, k):
    """0-based box indices of flap ``k`` (strip-major, chordwise fastest)."""
    per_flap = n_span // n_flaps
    aft = range(int(0.8 * n_chord), n_chord)
    strips = range(k * per_flap, (k + 1) * per_flap)
    return [s * n_chord + c for s in strips for c in aft]


def rectangular_wing(n_boxes, n_flaps=20, shape=None):
    """Aero model of the wing with about ``n_boxes`` boxes (or ``shape`` = (n_span, n_chord))
    and ``n_flaps`` flaps."""
    n_span, n_chord = shape or mesh_shape(n_boxes, n_flaps)
    wing = Panel("wing", 1, (X_LE, 0, 0), (X_LE, SEMI_SPAN, 0), CHORD, CHORD, n_span, n_chord)
    flaps = [
        ControlSurface(f"FLAP{k + 1}", [1 + i for i in _flap_boxes(n_span, n_chord, n_flaps, k)])
        for k in range(n_flaps)
    ]
    return AeroModel([wing], flaps, Reference(2 * SEMI_SPAN * CHORD, CHORD, 2 * SEMI_SPAN))


def _cards(fields_list):
    return "".join(print_card_8(fields) for fields in fields_list)


def _structure_cards():
    """Beam grids 1..N+1 on x = 0, LE / TE grids 1001.. / 2001.., CBARs, RBE2s, masses."""
    stations = np.linspace(0.0, SEMI_SPAN, N_BARS + 1)
    cards = []
    for i, y in enumerate(stations, 1):
        y = round(float(y), 6)
        cards += [["GRID", i, None, 0.0, y, 0.0], ["GRID", 1000 + i, None, X_LE, y, 0.0]]
        cards += [["GRID", 2000 + i, None, X_LE + CHORD, y, 0.0]]
        cards += [["RBE2", 10000 + i, i, 345, 1000 + i], ["RBE2", 20000 + i, i, 345, 2000 + i]]
        cards += [["CONM2", 30000 + i, i, None, WEIGHT]]
    for e in range(1, N_BARS + 1):
        cards.append(["CBAR", 100 + e, 1, e, e + 1, 0.0, 0.0, 1.0])
    # E = 1e7, G = 1e6 with I = EI / E and J = GJ / G
    cards += [["PBAR", 1, 1, 1.0, EI / 1e7, EI / 1e7, GJ / 1e6], ["MAT1", 1, 1e7, 1e6, None]]
    cards += [["SPC1", 1, 12456, 1], ["SUPORT", 1, 3]]
    cards += [["PARAM", "WTMASS", 1 / 32.174], ["PARAM", "AUNITS", 1 / 32.174]]
    grids = [g for i in range(1, N_BARS + 2) for g in (i, 1000 + i, 2000 + i)]
    cards.append(["SET1", 100, *grids])
    return cards


def wing_deck_text(n_boxes, n_flaps=20, flap_rad=0.02, shape=None):
    """SOL 144 deck text of the wing in a 1 g trim, every flap FIXED at ``flap_rad``."""
    n_span, n_chord = shape or mesh_shape(n_boxes, n_flaps)
    caero = 100001
    cards = [
        ["AEROS", 0, 0, CHORD, 2 * SEMI_SPAN, 2 * SEMI_SPAN * CHORD, 1],
        ["PAERO1", caero],
        ["CAERO1", caero, caero, None, n_span, n_chord, None, None, 1]
        + [X_LE, 0.0, 0.0, CHORD, X_LE, SEMI_SPAN, 0.0, CHORD],
        ["AELIST", caero, caero, "THRU", caero + n_span * n_chord - 1],
        ["SPLINE4", 10, caero, caero, None, 100, None, "IPS", "BOTH"],
        ["CORD2R", 1, 0, 0.8 * CHORD + X_LE, 0.0, 0.0, 0.8 * CHORD + X_LE, 0.0, 10.0]
        + [0.8 * CHORD + X_LE + 1.0, 0.0, 10.0],
        ["AESTAT", 501, "ANGLEA"],
        ["AESTAT", 502, "URDD3"],
    ]
    trim = ["TRIM", 1, MACH, Q_PSF, "URDD3", 1.0, None, None, 1.0]
    for k in range(n_flaps):
        boxes = [caero + i for i in _flap_boxes(n_span, n_chord, n_flaps, k)]
        cards.append(["AELIST", k + 1, *boxes])
        cards.append(["AESURF", k + 1, f"FLAP{k + 1}", 1, k + 1, None, None, 1.0, None, 1.0, 1.0])
        trim += [f"FLAP{k + 1}", flap_rad]
    cards.append(trim)
    head = "SOL 144\nCEND\nTITLE = rectangular Goland-like wing\nSPC = 1\nSUBCASE 1\n  TRIM = 1\n"
    return head + "BEGIN BULK\n" + _cards(cards + _structure_cards()) + "ENDDATA\n"


def write_wing_deck(directory, n_boxes, n_flaps=20, shape=None):
    """Write the deck (see `wing_deck_text`) to ``directory``; return its path."""
    path = os.path.join(directory, f"wing_{n_boxes}_{n_flaps}_{shape}.bdf".replace(" ", ""))
    with open(path, "w") as handle:
        handle.write(wing_deck_text(n_boxes, n_flaps, shape=shape))
    return path


# --- OpenAeroStruct, the same wing (SI units) ---------------------------------------------
FT, LBF = 0.3048, 4.4482216152605
Q_PA = Q_PSF * LBF / FT**2  # 15417 Pa
T_OVER_C, WALL = 0.15, 0.01  # tube radius = t/c * chord / 2 (OAS); wall thickness [m]


def oas_surface(n_boxes, n_flaps=20):
    """OAS surface dict of the wing: the same half-wing VLM mesh and a tube spar whose E, G
    give EI and GJ (the tube's J = 2 I)."""
    from openaerostruct.meshing.mesh_generator import generate_mesh

    n_span, n_chord = mesh_shape(n_boxes, n_flaps)
    mesh = generate_mesh(
        {
            "num_y": 2 * n_span + 1,
            "num_x": n_chord + 1,
            "wing_type": "rect",
            "symmetry": True,
            "span": 2 * SEMI_SPAN * FT,
            "root_chord": CHORD * FT,
        }
    )
    radius = T_OVER_C * CHORD * FT / 2
    inertia = np.pi / 4 * (radius**4 - (radius - WALL) ** 4)
    return {
        "name": "wing",
        "symmetry": True,
        "S_ref_type": "projected",
        "fem_model_type": "tube",
        "mesh": mesh,
        "twist_cp": np.zeros(n_flaps),  # the 20 shape variables
        "thickness_cp": np.full(N_BARS, WALL),  # the 10 sizing variables
        "t_over_c_cp": np.array([T_OVER_C]),
        "CL0": 0.0,
        "CD0": 0.0,
        "k_lam": 0.05,
        "c_max_t": 0.303,
        "with_viscous": False,
        "with_wave": False,
        "E": EI * LBF * FT**2 / inertia,
        "G": GJ * LBF * FT**2 / (2 * inertia),
        "yield": 500.0e6,
        "mrho": 3.0e3,
        "fem_origin": -X_LE / CHORD,
        "wing_weight_ratio": 1.0,
        "struct_weight_relief": False,
        "distributed_fuel_weight": False,
        "exact_failure_constraint": False,
    }


def _oas_conditions(problem, aerostruct):
    import openmdao.api as om

    speed_of_sound = 340.294
    velocity = MACH * speed_of_sound
    ivc = om.IndepVarComp()
    ivc.add_output("v", val=velocity, units="m/s")
    ivc.add_output("alpha", val=np.degrees(0.05), units="deg")
    ivc.add_output("Mach_number", val=MACH)
    ivc.add_output("re", val=1.0e6, units="1/m")
    ivc.add_output("rho", val=2 * Q_PA / velocity**2, units="kg/m**3")
    ivc.add_output("cg", val=np.zeros(3), units="m")
    if aerostruct:
        ivc.add_output("CT", val=9.80665 * 17.0e-6, units="1/s")
        ivc.add_output("R", val=11.165e6, units="m")
        ivc.add_output("W0", val=5000.0, units="kg")
        ivc.add_output("speed_of_sound", val=speed_of_sound, units="m/s")
        ivc.add_output("load_factor", val=1.0)
        ivc.add_output("empty_cg", val=np.zeros(3), units="m")
    problem.model.add_subsystem("conditions", ivc, promotes=["*"])


def oas_aero_problem(n_boxes):
    """Rigid OAS analysis problem (``Geometry`` + ``AeroPoint``), set up."""
    import openmdao.api as om
    from openaerostruct.aerodynamics.aero_groups import AeroPoint
    from openaerostruct.geometry.geometry_group import Geometry

    surface = oas_surface(n_boxes)
    problem = om.Problem(reports=False)
    _oas_conditions(problem, aerostruct=False)
    problem.model.add_subsystem("wing", Geometry(surface=surface))
    names = ["v", "alpha", "Mach_number", "re", "rho", "cg"]
    problem.model.add_subsystem("aero", AeroPoint(surfaces=[surface]), promotes_inputs=names)
    problem.model.connect("wing.mesh", "aero.wing.def_mesh")
    problem.model.connect("wing.mesh", "aero.aero_states.wing_def_mesh")
    problem.model.connect("wing.t_over_c", "aero.wing_perf.t_over_c")
    problem.setup()
    return problem


def oas_aerostruct_problem(n_boxes, direct):
    """OAS aerostructural problem (tube spar), set up with its NonlinearBlockGS coupling and
    a DirectSolver (``direct``, OAS's default) or LinearBlockGS for the coupled linear system."""
    import openmdao.api as om
    from openaerostruct.integration.aerostruct_groups import AerostructGeometry, AerostructPoint

    surface = oas_surface(n_boxes)
    problem = om.Problem(reports=False)
    _oas_conditions(problem, aerostruct=True)
    problem.model.add_subsystem("wing", AerostructGeometry(surface=surface))
    names = ["v", "alpha", "Mach_number", "re", "rho", "CT", "R", "W0", "speed_of_sound"]
    names += ["empty_cg", "load_factor"]
    point = AerostructPoint(surfaces=[surface])
    problem.model.add_subsystem("point", point, promotes_inputs=names)
    connect, perf = problem.model.connect, "point.wing_perf."
    for name in ("local_stiff_transformed", "nodes", "mesh"):
        connect(f"wing.{name}", f"point.coupled.wing.{name}")
    for name in ("radius", "thickness", "nodes", "t_over_c"):
        connect(f"wing.{name}", perf + name)
    connect("wing.cg_location", "point.total_perf.wing_cg_location")
    connect("wing.structural_mass", "point.total_perf.wing_structural_mass")
    problem.setup()
    coupled = point.coupled  # exists after set-up; solvers are set up in final_setup
    coupled.nonlinear_solver = om.NonlinearBlockGS(use_aitken=True, maxiter=100, atol=1e-7)
    coupled.nonlinear_solver.options["rtol"] = 1e-30
    coupled.nonlinear_solver.options["iprint"] = -1
    if direct:
        coupled.linear_solver = om.DirectSolver(assemble_jac=True)
    else:
        coupled.linear_solver = om.LinearBlockGS(use_aitken=True, maxiter=100, atol=1e-7)
        coupled.linear_solver.options["rtol"] = 1e-30
        coupled.linear_solver.options["iprint"] = -1
    return problem
