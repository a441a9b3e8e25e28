"""check_partials of the performance components, and their values against the kernels."""

import numpy as np
import pytest

from mdao_trim.components.performance import ProfileDrag, RootBendingMoment, TotalDrag
from mdao_trim.physics import vlm
from tests.components.helpers import assert_partials, small_lattice


def test_total_drag_partials():
    assert_partials(TotalDrag(), {"CDi": 1, "CDp": 1})


def test_profile_drag_partials():
    model = small_lattice().model
    comp = ProfileDrag(model=model, strips=np.arange(6), cd0=3e-3, cd2=1e-3)
    assert_partials(comp, {"c_n": model.n_strips})


def test_root_bending_moment_partials_and_value():
    lattice = small_lattice()
    model = lattice.model
    strips = np.arange(6)
    assert_partials(
        RootBendingMoment(lattice=lattice, strips=strips),
        {"G": model.n_boxes, "dynamic_pressure": 1},
    )
    # a unit upward force at span y gives a moment y about the root x axis
    boxes = model.strip_boxes[3]
    row = vlm.box_set_moment_matrix(model, boxes, (0, 0, 0), (1, 0, 0))
    arm = np.cross(model.force_point[boxes], model.normal[boxes])[:, 0]
    assert row[boxes] == pytest.approx(arm * vlm.box_load_factors(model)[boxes])
