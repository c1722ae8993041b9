"""The README's "Use it on your own brake" example, executed verbatim."""

import re
from pathlib import Path

README = Path(__file__).resolve().parents[1] / "README.md"


def _block():
    text = README.read_text()
    sec = text.split("## Use it on your own brake", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", sec, flags=re.S)
    assert len(blocks) == 1, "the section must hold exactly one python block"
    return blocks[0]


def test_readme_own_brake_example_runs(capsys):
    ns = {}
    exec(compile(_block(), "README.md (Use it on your own brake)", "exec"), ns)
    model, result = ns["model"], ns["result"]
    assert len(model.pads) == 2 and model.n_dof > 1000
    t = result.table
    assert sorted(t["param"].unique()) == sorted(ns["np"].linspace(100e6, 600e6, 6))
    assert len(t) > 10 and t["f_hz"].between(1000.0, 10000.0).all()
    # each pad's contact stiffnesses sum to K_c (eq 3.3 with F_TOT the pad's own total)
    assert abs(model.pairs.groupby("pad")["k_n_per_m"].sum() - 300e6).max() < 1e-3
    assert "sigma_ansys" in capsys.readouterr().out
