"""check_partials of the divergence and control-effectiveness components on the Goland deck."""

import numpy as np
import openmdao.api as om
import pytest

from mdao_trim.components.divergence import ControlEffectiveness, DivergencePressure
from mdao_trim.sol144 import Sol144Case
from tests.components.helpers import central_difference_error
from tests.snapshots import GOLAND_DECK, Q_DIVERGENCE, SNAPSHOT_RTOL


@pytest.fixture(scope="module")
def problem():
    case = Sol144Case.from_deck(GOLAND_DECK)
    p = om.Problem()
    p.model.add_subsystem("div", DivergencePressure(aeroelastic=case.aeroelastic), promotes=["*"])
    surfaces = ["FLAP1", "FLAP10", "FLAP20"]
    effectiveness = ControlEffectiveness(aeroelastic=case.aeroelastic, surfaces=surfaces)
    p.model.add_subsystem("eff", effectiveness, promotes=["*"])
    p.setup()
    p.set_val("dynamic_pressure", 250.0, units="lbf/ft**2")
    p.run_model()
    return p


def test_values(problem):
    q_d = problem.get_val("q_divergence", units="lbf/ft**2")[0]
    assert q_d == pytest.approx(Q_DIVERGENCE, rel=SNAPSHOT_RTOL)
    lift = problem.get_val("lift_effectiveness")
    assert lift[0] > 1.0 and lift[2] < 0.0  # FLAP20 reverses at 206 psf


def test_partials(problem):
    data = problem.check_partials(
        method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None
    )
    for component in data.values():
        for key, entry in component.items():
            fd, analytic = entry["J_fd"], entry["J_fwd"]
            scale = np.abs(fd).max()
            assert np.abs(analytic - fd).max() <= 1e-5 * scale + 1e-30, key


def test_inverse_divergence_pressure_and_its_partials(problem):
    """``inverse=True`` is 1 / q_D with d(1/q_D)/ds = -dq_D/ds / q_D^2 (the same eigenvectors)."""
    case = Sol144Case.from_deck(GOLAND_DECK)
    inverse = om.Problem(reports=False)
    component = DivergencePressure(aeroelastic=case.aeroelastic, inverse=True)
    inverse.model.add_subsystem("div", component, promotes=["*"])
    inverse.setup()
    inverse.run_model()
    q_d = problem.get_val("q_divergence")[0]
    assert inverse.get_val("inverse_q_divergence")[0] == pytest.approx(1.0 / q_d, rel=1e-14)
    direct = problem.compute_totals(["q_divergence"], ["GJ"])["q_divergence", "GJ"]
    inv = inverse.compute_totals(["inverse_q_divergence"], ["GJ"])["inverse_q_divergence", "GJ"]
    np.testing.assert_allclose(inv, -direct / q_d**2, rtol=1e-12)


def test_stability_components_need_a_sizing():
    """A deck without bars and no property_sizing: the error names the option to give."""
    from mdao_trim.studies.shell_wing import wingbox_case

    p = om.Problem(reports=False)
    p.model.add_subsystem("div", DivergencePressure(aeroelastic=wingbox_case().aeroelastic))
    with pytest.raises(ValueError, match="no bar sizing; give the property_sizing option"):
        p.setup()


def test_divergence_partials_with_respect_to_shell_thickness():
    """The wing box's q_D (no divergence at all is possible: swept back) in its PSHELL T:
    the eigenvalue sensitivity through `PropertySizing.vjp`, against central differences of
    relative step 1e-3: measured 1.3e-6 of the largest (the eigenvalue's round-off over the
    step: 3.8e-4 at a step of 1e-6, 1.2e-5 at 1e-4)."""
    from mdao_trim.physics.property_sizing import PropertySizing
    from mdao_trim.studies.shell_wing import part_pids, wingbox_case

    case = wingbox_case()
    pids = part_pids(case.structure)["upper_skin"][:3]
    sizing = PropertySizing(case.structure, case.fe, [("PSHELL", p, "T") for p in pids])
    component = DivergencePressure(aeroelastic=case.aeroelastic, property_sizing=sizing,
                                   inverse=True)  # fmt: skip
    error = central_difference_error(component, "inverse_q_divergence", "property_sizing", 1e-3)
    assert error <= 1.3e-5
