"""The g-set DOF numbering: ids, DOF, labels, displacement systems, bad references."""

import numpy as np
import pytest

from mdao_trim.physics.grid_table import GridTable, components


def test_dofs_pairs_and_labels_round_trip_in_gset_order():
    grids = GridTable([30, 10, 20], np.arange(9.0).reshape(3, 3))  # g-set order as given
    dofs = grids.dofs([20, 30], [1, 6], "SPC1 7")
    assert dofs.tolist() == [12, 17, 0, 5]
    assert grids.pairs(dofs).tolist() == [[20, 1], [20, 6], [30, 1], [30, 6]]
    assert grids.labels(dofs[:2]) == ["grid 20 T1", "grid 20 R3"]
    assert grids.n_dof == 18


def test_rotation_is_the_displacement_system_on_both_triples():
    axes = np.array([np.eye(3), [[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]])
    r = GridTable([1, 2], np.zeros((2, 3)), axes).rotation([1])
    assert np.array_equal(r[0, :3, :3], axes[1]) and np.array_equal(r[0, 3:, 3:], axes[1])
    assert np.array_equal(GridTable([1], np.zeros((1, 3))).rotation([0])[0], np.eye(6))


def test_bad_references_name_the_card_and_the_ids():
    with pytest.raises(ValueError, match=r"GRID ids \[4\] are defined more than once"):
        GridTable([4, 5, 4], np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"RBE2 9 references grid\(s\) \[7, 8\]"):
        GridTable([1, 2], np.zeros((2, 3))).index([8, 1, 7], "RBE2 9")


def test_components_of_every_field_form():
    for value in ("1246", 1246, (1, 2, 4, 6), "6421"):
        assert components(value, "SPC1 1 C").tolist() == [1, 2, 4, 6]
    assert components(None, "x").size == components("  ", "x").size == components((), "x").size == 0
