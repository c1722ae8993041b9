"""Checks of matrix arguments (dense or :mod:`scipy.sparse`): square, matching, symmetric.

As for the scalar checks (:mod:`squeal.io.checks.scalars`), a wrong value raises
:class:`ValueError` whose message starts with the parameter's name and states
what was expected.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

__all__ = ["square_matrix", "symmetric_matrix"]


def square_matrix(name, A, n=None):
    """Check that ``A`` is a square matrix (of size ``n`` if given); return its size.

    Parameters
    ----------
    name : str
        The parameter's name (it starts every message).
    A : array_like, sparse matrix or None
        The matrix; ``None`` (an optional matrix left out) passes unchecked.
    n : int, optional
        Required size (e.g. the size of ``K`` for ``M`` and ``C``).

    Returns
    -------
    int or None
        The number of rows, ``None`` for ``A=None``.

    Raises
    ------
    ValueError
        ``A`` is not 2-D and square, or not of size ``n``.

    Examples
    --------
    >>> square_matrix("K", np.eye(3))
    3
    >>> square_matrix("M", np.eye(2), 3)
    Traceback (most recent call last):
    ...
    ValueError: M must have shape (3, 3) like K, got (2, 2)
    """
    if A is None:
        return None
    shape = np.shape(A)
    if len(shape) != 2 or shape[0] != shape[1]:
        raise ValueError(f"{name} must be a square matrix, got shape {shape}")
    if n is not None and shape[0] != n:
        raise ValueError(f"{name} must have shape ({n}, {n}) like K, got {shape}")
    return shape[0]


def symmetric_matrix(name, A, *, rtol=1e-10, what=""):
    """Check that ``max |A - A^T| <= rtol max |A|`` (dense or sparse ``A``).

    Parameters
    ----------
    name : str
        The parameter's name (it starts every message).
    A : array_like or sparse matrix
        A square matrix.
    rtol : float
        Allowed asymmetry relative to the largest entry.
    what : str
        What the matrix should be, added to the message (e.g.
        ``" (the reference stiffness without the friction part)"``).

    Returns
    -------
    float
        The relative asymmetry ``max |A - A^T| / max |A|``.

    Raises
    ------
    ValueError
        If the asymmetry exceeds ``rtol``.

    Examples
    --------
    >>> symmetric_matrix("K", np.array([[2.0, 1.0], [1.0, 2.0]]))
    0.0
    >>> symmetric_matrix("K", np.array([[2.0, 1.0], [0.0, 2.0]]))
    Traceback (most recent call last):
    ...
    ValueError: K must be symmetric; max |A - A^T| / max |A| = 5.00e-01
    """
    d = A - A.T
    dn = float(abs(d).max() if sp.issparse(d) else np.abs(d).max(initial=0.0))
    an = float(abs(A).max() if sp.issparse(A) else np.abs(A).max(initial=0.0))
    rel = dn / an if an > 0 else 0.0
    if dn > rtol * an:
        raise ValueError(f"{name} must be symmetric{what}; max |A - A^T| / max |A| = {rel:.2e}")
    return rel
