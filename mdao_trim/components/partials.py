"""Declaring the partials of linear maps: dense when small, else by their sparsity pattern.

OpenMDAO checks every sparse pattern at set-up (about 0.1 ms each), which on a small model
costs more than the dense block; a large map keeps its pattern for memory and speed.
"""

import numpy as np

#: largest partial (rows x columns) declared dense
DENSE_ENTRIES = 20_000


def declare_linear(component, of, wrt, matrix, constant=True):
    """Declare d ``of`` / d ``wrt`` = ``matrix`` (scipy sparse) on ``component``.

    Returns the values in the declared layout (the dense array or the pattern's data), for
    ``compute_partials`` to scale when the map is not ``constant``.
    """
    if np.prod(matrix.shape) <= DENSE_ENTRIES:
        values = matrix.toarray()
        component.declare_partials(of, wrt, val=values if constant else None)
        return values
    coo = matrix.tocoo()
    val = coo.data if constant else None
    component.declare_partials(of, wrt, rows=coo.row, cols=coo.col, val=val)
    return coo.data
