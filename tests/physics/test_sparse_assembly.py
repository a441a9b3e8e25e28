"""The sparse g-set sum of element blocks (`assemble_blocks`) against a dense sum."""

import numpy as np
import pytest

from mdao_trim.physics.sparse_assembly import assemble_blocks
from mdao_trim.physics.structure_matrices import grid_dofs


def _dense_sum(blocks, n, scale=1.0):
    out = np.zeros((n, n), dtype=np.result_type(float, *[v.dtype for _, v in blocks]))
    for d, v in blocks:
        for e in range(len(d)):
            np.add.at(out, np.ix_(d[e], d[e]), v[e])  # a grid twice in one element adds
    return scale * out


def _blocks(rng, n_grids, dtype=float):
    """Quads and bars on whole grids (repeated grids: summed duplicates), a lumped mass with
    all-zero grid pairs, 3-DOF solid-like blocks and scalar masses (the COO path)."""
    quads = rng.integers(0, n_grids, size=(30, 4))
    bars = rng.integers(0, n_grids, size=(12, 2))
    lumped = np.zeros((5, 24, 24), dtype)
    lumped[:, np.arange(24), np.arange(24)] = rng.uniform(1, 2, (5, 24))
    translations = grid_dofs(rng.integers(0, n_grids, size=(7, 4)), 3)
    scalars = rng.integers(0, 6 * n_grids, size=(9, 1))
    values = [rng.normal(size=(30, 24, 24)), rng.normal(size=(12, 12, 12)), lumped,
              rng.normal(size=(7, 12, 12)), rng.normal(size=(9, 1, 1))]  # fmt: skip
    if dtype is complex:
        values = [v + 1j * rng.normal(size=v.shape) for v in values]
    dofs = [grid_dofs(quads), grid_dofs(bars), grid_dofs(quads[:5]), translations, scalars]
    return list(zip(dofs, values, strict=True))


@pytest.mark.parametrize("dtype", [float, complex])
def test_sum_equals_the_dense_sum(dtype):
    """Every family of blocks at once, with duplicates: the dense sum to round-off (2e-16 of
    the largest entry measured; 1e-14 here); complex blocks (complex steps) too."""
    rng = np.random.default_rng(3)
    blocks = _blocks(rng, 11, dtype)
    matrix = assemble_blocks(blocks, 66, scale=2.5)
    expected = _dense_sum(blocks, 66, 2.5)
    assert matrix.dtype == expected.dtype and matrix.has_canonical_format
    assert np.abs(matrix.toarray() - expected).max() < 2.1e-15 * np.abs(expected).max()


def test_zero_grid_pairs_are_not_stored():
    """A lumped mass stores only its diagonal 6 x 6 grid blocks (24 x 24 blocks with 24
    nonzeros: 4 grids x 36 entries, not 16 x 36)."""
    lumped = np.zeros((1, 24, 24))
    lumped[0, np.arange(24), np.arange(24)] = 1.0
    matrix = assemble_blocks([(grid_dofs(np.array([[0, 1, 2, 3]])), lumped)], 24)
    assert matrix.nnz == 4 * 36
    assert np.array_equal(matrix.toarray(), np.eye(24))


def test_no_blocks_and_all_zero_blocks_give_an_empty_matrix():
    empty = assemble_blocks([(np.zeros((0, 12), int), np.zeros((0, 12, 12)))], 18)
    zero = assemble_blocks([(grid_dofs(np.array([[0, 2]])), np.zeros((1, 12, 12)))], 18)
    assert empty.shape == zero.shape == (18, 18) and empty.nnz == zero.nnz == 0
