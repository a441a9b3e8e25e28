"""Property sizing of bars and beams (`mdao_trim.physics.property_sizing`): PBARL and PBEAML
DIMi, PBAR of Timoshenko CBARs.

Decks: a cantilever written here (every PBARL TYPE on a CBAR, the PBEAML TYPEs with a shear
centre on CBEAMs, tapered over three stations, offsets, PBAR with I12 (which makes NASTRAN
ignore its K1, K2) and pins, and a PBAR of a plain and a pinned CBAR), and from ../shared
freedlm.bdf (PBARL BAR and TUBE) and aerobeam.bdf (PBEAML BOX).
"""

from dataclasses import replace

import numpy as np
import pytest
from pyNastran.bdf.bdf import BDF

from mdao_trim.model.cards import Card
from mdao_trim.model.grid_records import Spc1
from mdao_trim.model.nastran import read_deck
from mdao_trim.model.nastran.static import read_static
from mdao_trim.physics.fem_general import assemble_general
from mdao_trim.physics.gset_matrices import rigid_body_matrix
from mdao_trim.physics.property_fields import Variable, nominal, with_values
from mdao_trim.physics.property_sizing import PropertySizing
from mdao_trim.physics.sections import TYPES
from tests.optional import shared_model

#: DIMi of each TYPE (m), as sections.TYPES orders them
DIMS = {
    "BAR": [0.03, 0.05],
    "BOX": [0.06, 0.04, 0.004, 0.003],
    "BOX1": [0.06, 0.04, 0.004, 0.005, 0.003, 0.002],
    "ROD": [0.02],
    "TUBE": [0.03, 0.025],
    "TUBE2": [0.03, 0.004],
    "I": [0.08, 0.05, 0.04, 0.004, 0.006, 0.005],
    "I1": [0.04, 0.004, 0.06, 0.07],
    "H": [0.05, 0.01, 0.06, 0.004],
    "CROSS": [0.05, 0.005, 0.06, 0.004],
    "T": [0.05, 0.06, 0.005, 0.004],
    "T1": [0.05, 0.04, 0.005, 0.004],
    "T2": [0.05, 0.06, 0.005, 0.004],
    "L": [0.05, 0.04, 0.005, 0.004],
    "CHAN": [0.04, 0.07, 0.004, 0.005],
    "CHAN1": [0.035, 0.004, 0.06, 0.07],
    "Z": [0.035, 0.004, 0.06, 0.07],
    "HAT": [0.05, 0.003, 0.04, 0.015],
}
BEAML = [k for k in DIMS if k not in ("BOX1", "HAT")]  # (no derived shear centre)
PBARL_ID = {kind: 10 + i for i, kind in enumerate(DIMS)}
PBEAML_ID = {kind: 50 + i for i, kind in enumerate(BEAML)}
TAPER = (1.0, 0.9, 0.8)  # DIMi at x/L = 0, 0.4, 1 over those of end A
ALL_DIMS = [("PBARL", PBARL_ID[k], f"DIM{i + 1}") for k in DIMS for i in range(len(DIMS[k]))]
ALL_DIMS += [("PBEAML", PBEAML_ID[k], f"DIM{i + 1}") for k in BEAML for i in range(len(DIMS[k]))]
PBARS = [(card, pid, f) for card, pid in (("PBAR", 90), ("PBAR", 91)) for f in "A I1 I2 J".split()]


def _cantilever_text(coupmass=False, edit=None) -> str:
    """CBARs on each PBARL and CBEAMs on each PBEAML along x (0.5 m each, orientation turning
    by 0.3 rad from one to the next, the CBEAMs offset), a CBAR on PBAR 90 (I12; K1, K2 ignored),
    a plain CBAR on PBAR 91 and, beside them (without ``coupmass``: pinned CBARs have no
    coupled mass), pinned CBARs on PBAR 90 and 91; ``edit(properties)`` changes the cards."""
    m = BDF(debug=None)
    m.add_mat1(1, 7.0e10, None, 0.3, rho=2700.0)
    elements = [("CBAR", PBARL_ID[k]) for k in DIMS] + [("CBEAM", PBEAML_ID[k]) for k in BEAML]
    elements += [("CBAR", 90), ("CBAR", 91)]
    for i in range(len(elements) + 1):
        m.add_grid(1 + i, [0.5 * i, 0.0, 0.0])
    for kind, dims in DIMS.items():
        m.add_pbarl(PBARL_ID[kind], 1, kind, dims, nsm=0.1)
        if kind in BEAML:
            stations = [[f * d for d in dims] for f in TAPER]
            m.add_pbeaml(PBEAML_ID[kind], 1, kind, [0.0, 0.4, 1.0], stations,
                         so=["YES"] * 3, nsm=[0.2] * 3)  # fmt: skip
    m.add_pbar(90, 1, A=4e-4, i1=2e-8, i2=3e-8, i12=5e-9, j=4e-8, k1=0.8, k2=0.7, nsm=0.1)
    m.add_pbar(91, 1, A=3e-4, i1=1e-8, i2=2e-8, j=3e-8)
    for i, (card, pid) in enumerate(elements):
        v = [0.0, np.cos(0.3 * i), np.sin(0.3 * i)]
        if card == "CBAR":
            m.add_cbar(1 + i, pid, [1 + i, 2 + i], v, None)
        else:
            m.add_cbeam(1 + i, pid, [1 + i, 2 + i], v, None, wa=[0, 0.01, 0.02], wb=[0, 0.02, 0])
    if not coupmass:
        n = len(elements)
        m.add_cbar(100, 90, [n - 1, n], [0.0, 0.0, 1.0], None, pa=4, pb=56)
        m.add_cbar(101, 91, [n, n + 1], [0.0, 0.0, 1.0], None, pb=6)
    else:
        m.add_param("COUPMASS", [1])
    if edit is not None:
        edit(m.properties)
    cards = [c for group in (m.materials, m.nodes, m.properties, m.elements, m.params)
             for c in group.values()]  # fmt: skip
    bulk = "".join(c.write_card() for c in cards)
    return f"SOL 101\nCEND\nBEGIN BULK\n{bulk}ENDDATA\n"


def _read(tmp_path, coupmass=False, edit=None, name="cantilever"):
    """The cantilever's `Structure`, clamped at grid 1 (SPC1 123456), and its `FEModel`."""
    path = tmp_path / f"{name}.bdf"
    path.write_text(_cantilever_text(coupmass, edit))
    s = read_static(path).structure
    s = replace(s, spc1=[Spc1(1, (1, 2, 3, 4, 5, 6), (1,))])
    return s, assemble_general(s)


@pytest.fixture(scope="module")
def cantilever(tmp_path_factory):
    """Every DIMi of every PBARL and PBEAML and the four PBAR fields of PBAR 90, 91 sized."""
    s, fe = _read(tmp_path_factory.mktemp("cantilever"))
    return s, fe, PropertySizing(s, fe, ALL_DIMS + PBARS)


def _rel(a, b):
    """max |a - b| / max |b| of arrays or sparse matrices."""
    return abs(a - b).max() / abs(b).max()


def _central(f, x, d, h=1e-3):
    """Fourth-order central difference of f(x + s d) at s = 0, step ``h``."""
    v = [f(x + k * h * d) for k in (2, 1, -1, -2)]
    return (-v[0] + 8 * v[1] - 8 * v[2] + v[3]) / (12 * h)


def _columns(ps, x):
    """The directions x_j e_j of every variable."""
    return list(np.diag(x))


def test_nominal_values_give_the_models_matrices(cantilever):
    """stiffness_aa and mass_aa at the deck's values are fe's K_aa and M_aa (1e-14; measured
    0), the values are the cards' (a PBEAML's DIMi at end A), in lengths; with every element
    sized, structural_weight is the mass of a unit translation of M_gg (2e-15; 2.2e-16)."""
    s, fe, ps = cantilever
    assert list(DIMS) == list(TYPES)  # every TYPE, with its count of DIMi
    assert all(len(d) == TYPES[k][0] for k, d in DIMS.items())
    assert _rel(ps.stiffness_aa(ps.values), fe.K_aa) < 1e-14
    assert _rel(ps.mass_aa(ps.values), fe.M_aa) < 1e-14
    dims = [d for k in DIMS for d in DIMS[k]] + [d for k in BEAML for d in DIMS[k]]
    pbars = [4e-4, 2e-8, 3e-8, 4e-8, 3e-4, 1e-8, 2e-8, 3e-8]
    np.testing.assert_array_equal(ps.values, dims + pbars)
    assert ps.units == ["length"] * len(dims) + (["length**2"] + ["length**4"] * 3) * 2
    assert ps.names[0] == "PBARL 10 DIM1" and not ps.linear_mass
    d = rigid_body_matrix(s)[:, 0]
    assert abs(ps.structural_weight(ps.values) / (d @ fe.M_gg @ d) - 1.0) < 2e-15


def test_sized_stiffness_and_mass_are_those_of_the_edited_deck(tmp_path, cantilever):
    """K_aa and M_aa at x are those of the deck written with x (4e-15; measured 3.9e-16 and
    2.9e-16): PBARL DIMi, a PBEAML DIMi (every station scaled, the taper kept), the A of the
    PBAR of a plain and a pinned CBAR and the I12-K1-K2 PBAR's J."""
    _, _, ps = cantilever
    edits = {("PBARL", 16, "DIM3"): 1.3, ("PBEAML", 55, "DIM2"): 0.8}
    edits |= {("PBAR", 91, "A"): 1.2, ("PBAR", 90, "J"): 2.0, ("PBARL", 25, "DIM4"): 1.1}

    def edit(props):
        props[16].dim[2] *= 1.3
        props[55].dim[:, 1] *= 0.8
        props[25].dim[3] *= 1.1
        props[91].A *= 1.2
        props[90].j *= 2.0

    _, fe = _read(tmp_path, edit=edit, name="edited")
    x = ps.values.copy()
    for (card, pid, field), f in edits.items():
        x[ps.names.index(f"{card} {pid} {field}")] *= f
    assert _rel(ps.stiffness_aa(x), fe.K_aa) < 4e-15
    assert _rel(ps.mass_aa(x), fe.M_aa) < 4e-15


def _differences(s, fe, ps, x, quantity):
    """(j, `_central` of ``quantity(sizing, y)`` along x_j e_j at x) of every variable of
    ``ps``, each through a sizing of its property alone: that recomputes only the property's
    elements, and its columns are the same (no element sees another property's fields)."""
    for pid in dict.fromkeys(v.pid for v in ps.variables):
        cols = np.array([j for j, v in enumerate(ps.variables) if v.pid == pid])
        sub = PropertySizing(s, fe, [ps.variables[j][:3] for j in cols])
        for k, j in enumerate(cols):
            d = np.where(np.arange(cols.size) == k, x[j], 0.0)
            yield j, _central(lambda y, sub=sub: quantity(sub, y), x[cols], d)


def test_jacobian_is_the_derivative_and_vjp_its_transpose_product(cantilever):
    """Every column of d(K_aa u)/dx at 1.2 x0 against fourth-order central differences (step
    1e-3 x_j), each through its property's own sizing (`_differences`): the 124 DIMi of the
    18 PBARL and 16 PBEAML TYPEs to 1e-10 of the largest (measured 8.3e-12, HAT DIM4; the
    differences' roundoff: 10 times more at step 1e-4, truncation up to 5e-8 at 1e-2), the
    PBAR fields to 1e-7 (measured 1.1e-8: J and I1, small in K, at the roundoff, falling as
    1/step); psi^T J by vjp to 2e-15 (measured 1.7e-16)."""
    s, fe, ps = cantilever
    rng = np.random.default_rng(0)
    x = 1.2 * ps.values
    u, psi = rng.standard_normal((2, fe.K_aa.shape[0]))
    jac = ps.jacobian(u, x).toarray()
    worst = np.zeros(ps.n)
    for j, fd in _differences(s, fe, ps, x, lambda sub, y: sub.stiffness_aa(y) @ u):
        worst[j] = _rel(jac[:, j] * x[j], fd)
    assert worst[: len(ALL_DIMS)].max() < 1e-10
    assert worst[len(ALL_DIMS) :].max() < 1e-7
    assert _rel(ps.vjp(psi, u, x), jac.T @ psi) < 2e-15


@pytest.mark.parametrize("coupmass", [False, True])
def test_mass_jacobian_and_weight_gradient_at_x(tmp_path, coupmass):
    """M is not linear in the DIMi (A = b h of a BAR, pi (R^2 - r^2) of a TUBE): mass_jacobian
    and structural_weight_gradient at 1.2 x0 against central differences of mass_aa and
    structural_weight (step 1e-3 x_j), lumped and COUPMASS 1: 2e-10 of the largest (measured
    8.0e-12 and 1.9e-11), the weight 2e-11 (measured 1.9e-12); I1, I2, J carry no mass. A
    BAR's dW/dDIM1 (b) grows as h: 1.2 times its nominal at 1.2 x0 (2e-15; 2.2e-16)."""
    s, fe = _read(tmp_path, coupmass=coupmass)
    ps = PropertySizing(s, fe, ALL_DIMS + PBARS)
    a = np.random.default_rng(5).standard_normal(fe.K_aa.shape[0])
    x = 1.2 * ps.values
    jac = ps.mass_jacobian(a, x).toarray()
    grad = ps.structural_weight_gradient(x)

    def both(sub, y):  # the same y: one evaluation of the sized elements' mass
        return np.r_[sub.mass_aa(y) @ a, sub.structural_weight(y)]

    for j, fd in _differences(s, fe, ps, x, both):
        if ps.names[j].split()[-1] in ("I1", "I2", "J"):
            assert grad[j] == 0 and not jac[:, j].any()
            continue
        assert _rel(jac[:, j] * x[j], fd[:-1]) < 2e-10
        assert abs(fd[-1] / (grad[j] * x[j]) - 1.0) < 2e-11
    bar = ps.names.index("PBARL 10 DIM1")
    assert abs(grad[bar] / ps.structural_weight_gradient()[bar] - 1.2) < 2e-15


def test_pbeaml_dims_scale_every_station():
    """A PBEAML DIMi is end A's; the other stations follow in proportion (taper kept)."""
    dims = np.array([[6.0, 1.0, 0.1, 0.1], [5.0, 0.8, 0.1, 0.1]])
    card = Card("PBEAML", 7, {"TYPE": "BOX", "dims": dims})
    var = [Variable("PBEAML", 7, "DIM2", None, 1), Variable("PBEAML", 7, "DIM4", None, 3)]
    assert nominal(card, var[0]) == 1.0
    sized = with_values(card, var, np.array([1.5, 0.2 + 1e-30j]))
    expected = [[6.0, 1.5, 0.1, 0.2 + 1e-30j], [5.0, 1.2, 0.1, 0.2 + 1e-30j]]
    np.testing.assert_allclose(sized["dims"], expected, rtol=1e-15, atol=0)
    assert sized["dims"][0, 1] == 1.5  # end A: the value itself
    assert card["dims"][0, 1] == 1.0


@pytest.mark.parametrize(
    "variables, match",
    [
        ([("PBARL", 10, "DIM3")], r"PBARL 10 DIM3: PBARL 10 TYPE BAR has 2 dimensions, DIM1..DIM2"),
        ([("PBARL", 12, "DIM7")], r"PBARL 12 DIM7: PBARL 12 TYPE BOX1 has 6 dimensions"),
        ([("PBEAML", 51, "DIM5")], r"PBEAML 51 DIM5: PBEAML 51 TYPE BOX has 4 dimensions"),
        ([("PBARL", 10, "A")], r"PBARL 10 A: the sizable fields of PBARL are DIM1..DIMn \(TYPE"),
        ([("PBEAML", 50, "I1")], r"PBEAML 50 I1: the sizable fields of PBEAML are DIM1..DIMn"),
        ([("PBARL", 91, "DIM1")], r"PBARL 91 DIM1: property 91 is a PBAR, not a PBARL"),
        ([("PBAR", 10, "A")], r"PBAR 10 A: property 10 is a PBARL, not a PBAR"),
        ([("PBAR", 92, "A")], r"PBAR 92 A: no CBAR uses a PBAR 92"),
        ([("PBAR", 90, "K1")], r"PBAR 90 K1: the sizable fields of PBAR are A, I1, I2, J"),
        ([("PBARL", 10, "DIM1"), ("pbarl", 10, "dim1")], r"PBARL 10 DIM1: given more than once"),
    ],
)
def test_bad_variables_are_named(cantilever, variables, match):
    s, fe, _ = cantilever
    with pytest.raises(ValueError, match=match):
        PropertySizing(s, fe, variables)


def test_freedom_pbarl_bar_and_tube():
    """freedlm.bdf's PBARL BAR (15, 18) and TUBE (49) with a plain-CBAR PBAR (33): the nominal
    K_aa and M_aa (1e-14; measured 8e-20, 4e-19: the sizing's subtraction), every column at
    1.2 x0 (step 1e-3) of d(K_aa u)/dx to 5e-9 (measured 4.1e-10: PBAR A's roundoff; the DIMi
    6e-11), of d(M_aa a)/dx to 5e-9 (4.8e-10) and the weight gradient to 1e-10 (1.1e-11),
    vjp 4e-15 (4e-16)."""
    s = read_deck(shared_model("freedom/freedlm.bdf")).structure
    fe = assemble_general(s)
    var = [("PBARL", 15, "DIM1"), ("PBARL", 15, "DIM2"), ("PBARL", 18, "DIM2")]
    var += [("PBARL", 49, "DIM1"), ("PBARL", 49, "DIM2"), ("PBAR", 33, "A")]
    ps = PropertySizing(s, fe, var)
    assert _rel(ps.stiffness_aa(ps.values), fe.K_aa) < 1e-14
    assert _rel(ps.mass_aa(ps.values), fe.M_aa) < 1e-14
    rng = np.random.default_rng(0)
    x = 1.2 * ps.values
    u, psi = rng.standard_normal((2, fe.K_aa.shape[0]))
    jac, mass = ps.jacobian(u, x).toarray(), ps.mass_jacobian(psi, x).toarray()
    grad = ps.structural_weight_gradient(x)
    for j, d in enumerate(_columns(ps, x)):
        assert _rel(jac @ d, _central(lambda y: ps.stiffness_aa(y) @ u, x, d)) < 5e-9
        assert _rel(mass @ d, _central(lambda y: ps.mass_aa(y) @ psi, x, d)) < 5e-9
        assert abs(_central(ps.structural_weight, x, d) / (grad[j] * x[j]) - 1.0) < 1e-10
    assert _rel(ps.vjp(psi, u, x), jac.T @ psi) < 4e-15


def test_aerobeam_pbeaml_box():
    """aerobeam.bdf (NX 8.5): its three PBEAML BOX (the design variables of its DVPREL1, DIM3
    and DIM4, and the widths) and the fuselage's plain-CBAR PBAR A: the nominal K_aa and M_aa
    (1e-14; measured 0); at 1.2 x0 (step 1e-3) the jacobian columns to 2e-11 (measured
    1.6e-12), the PBEAML's mass jacobian columns to 1e-9 (1.1e-10; the fuselage's RHO is 0:
    no mass), vjp 3e-15 (3e-16)."""
    s = read_deck(shared_model("aerobeam/aerobeam.bdf")).structure
    fe = assemble_general(s)
    var = [("PBEAML", 101, f"DIM{i}") for i in (1, 2, 3, 4)] + [("PBEAML", 102, "DIM3")]
    var += [("PBEAML", 301, "DIM3"), ("PBEAML", 301, "DIM4"), ("PBAR", 100, "A")]
    ps = PropertySizing(s, fe, var)
    assert _rel(ps.stiffness_aa(ps.values), fe.K_aa) < 1e-14
    assert _rel(ps.mass_aa(ps.values), fe.M_aa) < 1e-14
    np.testing.assert_array_equal(ps.values, [6.0, 1.0, 0.1, 0.1, 0.1, 0.05, 0.05, 2.0])
    rng = np.random.default_rng(1)
    x = 1.2 * ps.values
    u, psi = rng.standard_normal((2, fe.K_aa.shape[0]))
    jac, mass = ps.jacobian(u, x).toarray(), ps.mass_jacobian(psi, x).toarray()
    for name, d in zip(ps.names, _columns(ps, x), strict=True):
        assert _rel(jac @ d, _central(lambda y: ps.stiffness_aa(y) @ u, x, d)) < 2e-11
        if name.startswith("PBEAML"):
            assert _rel(mass @ d, _central(lambda y: ps.mass_aa(y) @ psi, x, d)) < 1e-9
    assert not mass[:, -1].any() and ps.structural_weight_gradient(x)[-1] == 0
    assert _rel(ps.vjp(psi, u, x), jac.T @ psi) < 3e-15
