"""The one place that says how the physics is compiled.

``kernel``: a numba-compiled function, cached on disk beside its module.
Division follows IEEE (error_model="numpy") rather than raising
ZeroDivisionError: configs are validated before a run, and the check on every
division would cost more than the arithmetic in the cell loops.
``cell_kernel``: the same, also allowing floating-point reassociation for the
loops over cells (sums of currents and losses), which changes results only in
the last bits and identically from run to run.
"""

from numba import njit

kernel = njit(cache=True, error_model="numpy")
cell_kernel = njit(cache=True, error_model="numpy", fastmath=True)
inline_cell_kernel = njit(cache=True, error_model="numpy", fastmath=True, inline="always")
inline_kernel = njit(cache=True, error_model="numpy", inline="always")
