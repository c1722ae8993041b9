"""Third-party modules imported on first use: the package's one declared list of deferred imports.

``import squeal`` loads the solver layers; three libraries they need only in a
few functions cost about a third of that import: ``scipy.optimize`` (about
0.25 s, for the Hungarian assignment and Brent's root finder), ``scipy.special``
(about 0.06 s, for the Greenwood-Williamson integrals and the analytic plate)
and ``meshio`` (about 0.06 s, for mesh files); METIS (``pymetis``, for the nested-dissection
ordering of large factorisations) is needed only from 10 000 DOF; the command line's progress bar
needs ``rich`` (about 0.05 s), which ``squeal --help`` does not.  They are imported here, inside the
functions that need them, on the first call; every other module of the package
imports this module (and so sees its names) at module level as usual.

The rule (``tests/test_import_graph.py``): an import inside a function is
allowed only in this module and only of a module in :data:`DEFERRED`; no
squeal module is ever imported inside a function, and ``import squeal`` loads
none of the modules in :data:`DEFERRED` (tested in a subprocess).  The
wrappers pass their arguments through unchanged, so results (including how
``linear_sum_assignment`` breaks ties) are those of the libraries themselves.
"""

from __future__ import annotations

import numpy as np

__all__ = ["DEFERRED", "linear_sum_assignment", "brentq", "special", "meshio", "rich_console",
           "rich_progress", "metis_nested_dissection"]

#: The third-party modules imported on first use (inside a function of this module only).
DEFERRED = ("scipy.optimize", "scipy.special", "meshio", "rich", "pymetis")


def linear_sum_assignment(cost_matrix, maximize=False):
    """``scipy.optimize.linear_sum_assignment``, imported on the first call.

    The Hungarian (Jonker–Volgenant) minimum-cost assignment of the rows of
    ``cost_matrix`` to its columns.

    Parameters
    ----------
    cost_matrix : array_like, shape (n, m)
        The cost of assigning row i to column j.
    maximize : bool, optional
        Maximise the total instead of minimising it.

    Returns
    -------
    rows, cols : ndarray of int
        The assignment: row ``rows[k]`` goes to column ``cols[k]``, rows sorted.

    Examples
    --------
    >>> r, c = linear_sum_assignment([[1.0, 0.0], [0.0, 1.0]])
    >>> r.tolist(), c.tolist()
    ([0, 1], [1, 0])
    """
    from scipy.optimize import linear_sum_assignment as solve

    return solve(cost_matrix, maximize=maximize)


def brentq(f, a, b, **options):
    """``scipy.optimize.brentq``, imported on the first call: a root of ``f`` in ``[a, b]``.

    Parameters
    ----------
    f : callable
        A continuous function with ``f(a)`` and ``f(b)`` of opposite signs.
    a, b : float
        The bracket.
    **options
        Passed to ``scipy.optimize.brentq`` (``xtol``, ``rtol``, ``maxiter`` ...).

    Returns
    -------
    float
        The root.

    Examples
    --------
    >>> round(brentq(lambda x: x * x - 2.0, 0.0, 2.0), 12)
    1.414213562373
    """
    from scipy.optimize import brentq as solve

    return solve(f, a, b, **options)


def special():
    """The ``scipy.special`` module, imported on the first call.

    Returns
    -------
    module
        ``scipy.special``.

    Examples
    --------
    >>> float(special().gamma(5.0))
    24.0
    """
    import scipy.special as module

    return module


def meshio():
    """The ``meshio`` module, imported on the first call (mesh files: ``read``, ``write``, ``Mesh``).

    Returns
    -------
    module
        ``meshio``.

    Examples
    --------
    >>> hasattr(meshio(), "read")
    True
    """
    import meshio as module

    return module


def metis_nested_dissection(indptr, indices, weights=None):
    """METIS's nested-dissection ordering of a graph (``pymetis.nested_dissection``), imported on the first call.

    Parameters
    ----------
    indptr, indices : array_like of int
        The graph in compressed sparse row form (no self loops, each edge both ways).
    weights : array_like of int, optional
        Vertex weights (e.g. the number of matrix rows a vertex stands for).

    Returns
    -------
    ndarray of int
        The elimination order: ``order[k]`` is the vertex eliminated k-th.

    Examples
    --------
    >>> sorted(metis_nested_dissection([0, 1, 3, 4], [1, 0, 2, 1]).tolist())
    [0, 1, 2]
    """
    import pymetis

    graph = pymetis.CSRAdjacency(np.asarray(indptr, np.int32), np.asarray(indices, np.int32))
    vw = None if weights is None else np.asarray(weights, np.int32)
    perm, _ = pymetis.nested_dissection(graph, vweights=vw)
    return np.asarray(perm, dtype=np.int64)


def rich_console():
    """The ``rich.console`` module (the command line's terminal output), imported on the first call.

    Returns
    -------
    module
        ``rich.console``.

    Examples
    --------
    >>> hasattr(rich_console(), "Console")
    True
    """
    import rich.console as module

    return module


def rich_progress():
    """The ``rich.progress`` module (the command line's progress bar), imported on the first call.

    Returns
    -------
    module
        ``rich.progress``.

    Examples
    --------
    >>> hasattr(rich_progress(), "Progress")
    True
    """
    import rich.progress as module

    return module
