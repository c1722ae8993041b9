"""The complex-mode animations play offline: no stylesheet or icon font from a CDN."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import animation  # noqa: E402

from squeal.chapters.ch7 import plots as ps  # noqa: E402


def _tiny_animation():
    fig, ax = plt.subplots(figsize=(1, 1), dpi=20)
    line, = ax.plot([0, 1], [0, 0])
    anim = animation.FuncAnimation(fig, lambda k: [line.set_ydata([0, k])], frames=2)
    plt.close(fig)
    return anim


def test_player_has_no_online_assets_and_keeps_its_buttons():
    raw = _tiny_animation().to_jshtml()
    assert "https://" in raw and 'class="fa fa-play"' in raw    # what matplotlib's player loads
    html = ps.animation_html(_tiny_animation())
    assert "https://" not in html and "http://" not in html and "fa fa-" not in html
    assert html.count("<button") == raw.count("<button") == 9
    assert "\u25b6" in html and "\u275a\u275a" in html          # play and pause glyphs
