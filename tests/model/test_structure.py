"""Validation of the structural model on construction: errors name the card and the fix."""

import numpy as np
import pytest

from mdao_trim.model.grid_records import Cmass2, Conm2, Rbe2, Spc1, Suport
from mdao_trim.model.structure import Bar, Grid, Structure

PROPS = dict(A=1.0, I1=2.0, I2=3.0, J=4.0, E=1.0e7, G=1.0e6)


def grids():
    return [Grid(1, [0, 0, 0]), Grid(2, [0, 2.5, 0]), Grid(3, [0.6, 0, 0])]


def test_valid_structure_and_dof_numbering():
    s = Structure(
        grids(),
        bars=[Bar(201, 1, 2, [0, 0, 1], **PROPS, wa=[0.6, 0, 0], wb=[0.6, 0, 0])],
        cmass2=[Cmass2(101, 1, 5, 1012.58)],
        conm2=[Conm2(7, 3, 2.0)],
        rbe2=[Rbe2(9, 1, "345", (3,))],
        spc1=[Spc1(1, "1246", (1,))],
        suport=[Suport(3, "35")],
        wtmass=0.031081,
    )
    assert s.n_dof == 18
    assert s.dof(2, 3) == 8 and s.dof(3, 5) == 16
    assert s.rbe2[0].components == (3, 4, 5) and s.spc1[0].components == (1, 2, 4, 6)
    assert np.array_equal(s.xyz(3), [0.6, 0, 0])


def test_missing_grid_names_the_card():
    bar = Bar(201, 1, 99, [0, 0, 1], **PROPS)
    with pytest.raises(ValueError, match=r"CBAR 201 references grid\(s\) \[99\].*add the GRID"):
        Structure(grids(), bars=[bar])
    with pytest.raises(ValueError, match=r"RBE2 4 references grid\(s\) \[8\]"):
        Structure(grids(), rbe2=[Rbe2(4, 1, "123", (8,))])
    with pytest.raises(ValueError, match=r"SUPORT references grid\(s\) \[5\]"):
        Structure(grids(), suport=[Suport(5, "3")])


def test_orientation_vector_parallel_to_the_bar():
    bar = Bar(202, 1, 2, [0, -3.0, 0], **PROPS)
    with pytest.raises(ValueError, match="CBAR 202: orientation vector .* parallel .* G0"):
        Structure(grids(), bars=[bar])


def test_zero_length_after_offsets():
    # End B is pulled back onto end A by its offset.
    bar = Bar(203, 1, 2, [0, 0, 1], **PROPS, wb=[0, -2.5, 0])
    with pytest.raises(ValueError, match=r"CBAR 203: zero length \(end A, GRID \d+ \+ WA, and"):
        Structure(grids(), bars=[bar])


def test_nan_and_bad_values():
    with pytest.raises(ValueError, match="GRID 4 position"):
        Grid(4, [0.0, np.nan, 1.0])
    with pytest.raises(ValueError, match="CBAR 5 offset WA"):
        Bar(5, 1, 2, [0, 0, 1], **PROPS, wa=[np.inf, 0, 0])
    with pytest.raises(ValueError, match="CBAR 5: I1 = -1.0"):
        Bar(5, 1, 2, [0, 0, 1], **{**PROPS, "I1": -1.0})
    with pytest.raises(ValueError, match="CBAR 5: E must be > 0"):
        Bar(5, 1, 2, [0, 0, 1], **{**PROPS, "E": 0.0})
    with pytest.raises(ValueError, match="GRID ids \\[1\\] are defined more than once"):
        Structure(grids() + [Grid(1, [1, 1, 1])])
    with pytest.raises(ValueError, match="WTMASS"):
        Structure(grids(), wtmass=0.0)


def test_the_first_bad_bar_is_named():
    good = Bar(200, 1, 2, [0, 0, 1], **PROPS)
    parallel = Bar(202, 1, 2, [0, -3.0, 0], **PROPS)
    short = Bar(203, 1, 2, [0, 0, 1], **PROPS, wb=[0, -2.5, 0])
    with pytest.raises(ValueError, match="CBAR 202: orientation vector"):
        Structure(grids(), bars=[good, parallel, short])
    with pytest.raises(ValueError, match="CBAR 203: zero length"):
        Structure(grids(), bars=[good, short, parallel])
    with pytest.raises(ValueError, match="CBAR 204: zero length"):
        Structure(grids(), bars=[good, Bar(204, 3, 3, [0, 0, 1], **PROPS)])
