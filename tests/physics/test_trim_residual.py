"""`trim_residual.LSetStiffness`: K_ll products from K_aa itself, as the sliced K_ll gives."""

import numpy as np
import scipy.sparse as sp

from mdao_trim.physics.trim_residual import LSetStiffness


def _stiffness(n=40, seed=0):
    rng = np.random.default_rng(seed)
    a = sp.random(n, n, density=0.2, random_state=seed, format="csc")
    return (a + a.T + n * sp.eye(n)).tocsc(), np.sort(rng.choice(n, size=n - 6, replace=False))


def test_products_equal_the_sliced_l_set_matrix():
    k_aa, l_set = _stiffness()
    k_ll = k_aa[l_set][:, l_set]
    rng = np.random.default_rng(1)
    u, block = rng.standard_normal(l_set.size), rng.standard_normal((l_set.size, 3))
    product = LSetStiffness(k_aa, l_set)
    # the same products of the same entries in the same order: equal bit for bit
    np.testing.assert_array_equal(product @ u, k_ll @ u)
    np.testing.assert_array_equal(product @ block, k_ll @ block)


def test_complex_states_and_dense_stiffness():
    """A complex-step check puts complex u (or a complex K) through it; a stick's K is dense."""
    k_aa, l_set = _stiffness(seed=2)
    u = np.random.default_rng(3).standard_normal(l_set.size) * (1.0 + 1e-3j)
    expected = k_aa[l_set][:, l_set] @ u
    for matrix in (k_aa, k_aa.toarray(), k_aa * (1.0 + 0j)):
        out = LSetStiffness(matrix, l_set) @ u
        assert np.iscomplexobj(out)
        # sparse: bit for bit; dense: BLAS's order, 2.1e-16 of the largest measured
        assert np.abs(out - expected).max() <= 2e-15 * np.abs(expected).max()
