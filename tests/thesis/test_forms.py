"""The model form declared once (squeal.thesis.forms) and its deprecated old name ``components=``."""

import typing

import click
import numpy as np
import pytest

from squeal.chapters.ch8 import studies as pm
from squeal.cli import model_options
from squeal.thesis import forms
from squeal.thesis.coupled import CoupledOptions, coupled_model

DEPRECATED = r"components= \(the model form\) is deprecated.*use form="


def test_forms_are_the_literal_choices_primary_first():
    assert forms.FORMS == typing.get_args(forms.Form) == ("reduced", "full")
    assert forms.DEFAULT_FORM == forms.FORMS[0] == CoupledOptions().form


@pytest.mark.parametrize("bad, exc", [("partial", ValueError), (None, TypeError), (1, TypeError)])
def test_check_form_rejects_other_values(bad, exc):
    with pytest.raises(exc, match=r"form must be one of \['reduced', 'full'\]"):
        forms.check_form(bad)


def test_deprecated_components_warns_and_builds_the_same_model():
    new = coupled_model(form="full")
    with pytest.warns(FutureWarning, match=DEPRECATED):
        old = coupled_model(components="full")
    assert old.options == new.options and old.options.form == "full"
    assert (old.K_struct != new.K_struct).nnz == 0 and (old.M != new.M).nnz == 0
    with pytest.warns(FutureWarning, match=DEPRECATED):
        red = new.with_(components="reduced")
    assert red.n_dof == coupled_model().n_dof < new.n_dof


def test_deprecated_components_on_the_options_and_the_chapter_functions():
    with pytest.warns(FutureWarning, match=DEPRECATED):
        o = CoupledOptions(components="full")
    assert o == CoupledOptions(form="full")
    with pytest.warns(FutureWarning, match=DEPRECATED):
        old = pm.study_cases(["baseline", "mu"], components="full")
    assert old == pm.study_cases(["baseline", "mu"], form="full")
    with pytest.warns(FutureWarning, match=DEPRECATED):
        kw = model_options.coupled_kwargs({"components": "full", "kc": None})
    assert kw == {"form": "full"}


def test_form_and_components_together_are_refused():
    with pytest.raises(TypeError, match="give form= only"):
        coupled_model(form="full", components="full")
    with pytest.raises(TypeError, match="form"), pytest.warns(FutureWarning):
        coupled_model(components=None)             # given, but no form: not the default


def test_command_line_choice_is_the_declared_list():
    @click.command()
    @model_options.model_options
    def cmd(**kw):
        pass

    opt = {p.name: p for p in cmd.params}
    assert tuple(opt["form"].type.choices) == forms.FORMS
    assert opt["components"].hidden


def test_results_do_not_depend_on_the_spelling():
    with pytest.warns(FutureWarning):
        a = coupled_model(components="reduced", kc=200e6)
    b = coupled_model(form="reduced", kc=200e6)
    sa, _ = a.complex_modes(2000.0, 11000.0, vectors=False)
    sb, _ = b.complex_modes(2000.0, 11000.0, vectors=False)
    np.testing.assert_array_equal(np.sort_complex(sa), np.sort_complex(sb))
