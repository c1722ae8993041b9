"""The two forms of the coupled model, declared once: ``form='reduced'`` (as run) or ``'full'``.

``'reduced'`` is the thesis's model as run (§7.2: the disc and both pads as
Guyan superelements on the decks' master DOFs), the book's primary model;
``'full'`` keeps every finite element DOF (the physics check).  Validation
(:class:`squeal.thesis.coupled.CoupledOptions`, the chapter tables) and the
command line's ``--form`` choice all read :data:`FORMS`.

The keyword was called ``components=`` before; :func:`form_from_alias` accepts
that name for one release with a :class:`FutureWarning` (the word
"components" now means only the substructures disc, inboard and outboard pad:
:data:`squeal.thesis.coupled.COMPONENTS`).

Examples
--------
>>> FORMS
('reduced', 'full')
>>> check_form("full")
'full'
"""

from __future__ import annotations

import typing
import warnings

from squeal.io import checks

__all__ = ["Form", "FORMS", "DEFAULT_FORM", "check_form", "form_from_alias"]

#: The form of the coupled model's structure.
Form = typing.Literal["reduced", "full"]
#: The valid values of ``form``, primary first.
FORMS: tuple = typing.get_args(Form)
#: The primary form: the substructured model as the thesis ran it (§7.2).
DEFAULT_FORM: Form = "reduced"


def check_form(form, name="form") -> str:
    """Check a model form; returns it.

    Parameters
    ----------
    form : {'reduced', 'full'}
    name : str
        The parameter's name in the message.

    Returns
    -------
    str

    Raises
    ------
    TypeError
        ``form`` is not a string.
    ValueError
        ``form`` is not one of :data:`FORMS`.

    Examples
    --------
    >>> check_form("reduced")
    'reduced'
    """
    return checks.choice(name, form, FORMS)


def form_from_alias(form, components, *, default=DEFAULT_FORM, stacklevel=3, given=None):
    """The form given as ``form=`` or as the deprecated ``components=`` (with a FutureWarning).

    Parameters
    ----------
    form : str or None
        The value of ``form=`` (None: not given).
    components : str or None
        The value of the deprecated ``components=`` (None: not given).
    default : str or None
        The form when neither is given.
    stacklevel : int
        Passed to :func:`warnings.warn` (3: the caller of the function that calls this).
    given : bool, optional
        ``components`` was given (a keyword present in ``**options``, even as
        None); default: ``components is not None``.

    Returns
    -------
    str or None
        The form (not yet checked against :data:`FORMS`).

    Raises
    ------
    TypeError
        Both are given.

    Warns
    -----
    FutureWarning
        ``components`` is given: it is ``form`` under its old name.

    Examples
    --------
    >>> form_from_alias(None, None)
    'reduced'
    >>> form_from_alias("full", None)
    'full'
    """
    if not (components is not None if given is None else given):
        return default if form is None else form
    if form is not None:
        raise TypeError("give form= only (components= is its deprecated old name), "
                        f"got form={form!r} and components={components!r}")
    warnings.warn("components= (the model form) is deprecated and will be removed in the next "
                  "release: use form= ('reduced' or 'full')", FutureWarning, stacklevel=stacklevel)
    return components
