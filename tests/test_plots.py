"""Strip charts: written as a PNG of the expected size, with no display, an overloaded net drawn red."""
import numpy as np
import pytest

from arrow_analog.plots import draw_cards, strip_chart, strip_chart_figure, strip_chart_frame
from arrow_analog.recording import Recording

PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def chart(tmp_path_factory):
    """A strip chart of two nets, the second overloaded, in a folder that does not exist yet."""
    t = np.linspace(0, 10, 1001)
    rec = Recording(t=t, data=np.column_stack([30 * np.sin(t), np.clip(150 * np.cos(t), -100, 100)]),
                    nets={"2q": ("pitch rate", "deg/s", 2.0), "-3x": ("x", "m", -3.0)})
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("MPLBACKEND", "Agg")
        mp.delenv("DISPLAY", raising=False)
        return strip_chart(rec, ["2q", "-3x"], tmp_path_factory.mktemp("plots") / "new" / "chart.png",
                           title="a title", overloaded={"-3x"})


def test_strip_chart_is_a_png_of_the_figure_size(chart):
    data = chart.read_bytes()
    assert chart.name == "chart.png" and data[:8] == PNG
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (width, height) == (9 * 110, round((1.6 + 1.45 * 2) * 110))   # 9 in wide, 1.45 in a trace, 110 dpi
    assert 20_000 < len(data) < 500_000


def test_a_frame_built_beforehand_gives_the_same_chart_and_one_of_other_strips_is_refused(chart, tmp_path):
    # the drawing worker builds the frame while the run flies (drawing.Drawer.prepare); the chart is the same
    t = np.linspace(0, 10, 1001)
    rec = Recording(t=t, data=np.column_stack([30 * np.sin(t), np.clip(150 * np.cos(t), -100, 100)]),
                    nets={"2q": ("pitch rate", "deg/s", 2.0), "-3x": ("x", "m", -3.0)})
    framed = strip_chart(rec, ["2q", "-3x"], tmp_path / "framed.png", title="a title", overloaded={"-3x"},
                         frame=strip_chart_frame(2))
    assert framed.read_bytes() == chart.read_bytes()
    with pytest.raises(ValueError, match="a frame of 3 strips for 2 nets"):
        strip_chart_figure(rec, ["2q", "-3x"], frame=strip_chart_frame(3))


def test_an_overloaded_net_is_drawn_red_and_the_others_blue(chart):
    import matplotlib.image
    img = matplotlib.image.imread(chart)[:, :, :3]
    near = lambda rgb: np.all(np.abs(img - np.array(rgb)) < 0.02, axis=2)  # noqa: E731
    red, blue = near((0.839, 0.153, 0.157)), near((0.122, 0.467, 0.706))    # tab:red, tab:blue
    half = img.shape[0] // 2                   # the first trace is drawn above the second
    assert blue[:half].sum() > 500 and blue[half:].sum() == 0
    assert red[half:].sum() > 500 and red[:half].sum() == 0


def test_draw_cards(cg29, tmp_path):
    some = {n: cg29[n] for n in (2, 11, 18, 54, 68)}
    paths = draw_cards(some, tmp_path / "png")
    assert [p.name for p in paths] == ["card02_CL_alpha_R.png", "card18_CM_q.png",
                                       "card54_Ch_delta_R.png", "card68_g9.png"]
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert draw_cards(some, tmp_path / "png") == paths          # same names, overwritten


def test_figures_never_switch_the_users_backend():
    import matplotlib
    before = matplotlib.get_backend()
    rec = Recording(t=np.linspace(0, 1, 5), data=np.zeros((5, 1)), nets={"x": ("x", "V", 1.0)})
    fig = rec.plot()
    assert type(fig).__name__ == "Figure" and len(fig.axes) >= 1
    assert strip_chart_figure(rec).axes[0].get_ylabel() == "x\n[V]"
    assert matplotlib.get_backend() == before
