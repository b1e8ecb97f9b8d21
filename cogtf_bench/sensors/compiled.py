"""The compiler of the sensors' inner loops (numba), set up once for every kernel.

``kernel`` is ``numba.njit`` with ``cache=True``: the machine code of each kernel is written to
disk on its first call and reused by every later process (a cold compile of all the sensors'
kernels takes a few seconds, once per installation; docs/sensors.md "Compiled kernels").
Where the cache lives is numba's own rule: ``NUMBA_CACHE_DIR`` when set, else ``__pycache__``
beside this package's sources when that folder is writable (an editable install, a checkout),
else the user's cache folder (``~/.cache/numba``: a read-only site-packages). No fast-math: the
kernels round exactly as the NumPy code they replaced, so images and histograms are bit-identical.
"""

from __future__ import annotations

import numba


def kernel(function):
    """Compile ``function`` in nopython mode, cached on disk, without the GIL; division by zero
    gives inf or NaN as in NumPy (numba's ``error_model="numpy"``), not an exception."""
    return numba.njit(cache=True, nogil=True, error_model="numpy")(function)


@kernel
def nan_min(a, b):
    """``np.minimum`` of two scalars in a kernel: NaN when either is NaN."""
    return a if (a < b or a != a) else b


@kernel
def nan_max(a, b):
    """``np.maximum`` of two scalars in a kernel: NaN when either is NaN."""
    return a if (a > b or a != a) else b
