"""What every picture of a report shares: the docs' width, a grid of small panels, a style
per line, one legend outside the data.

Holds:
    WIDTH, DPI -- a figure is WIDTH inches at DPI: 800 pixels, the docs' column, so nothing
        is scaled down (and no text shrunk) where the pages show it.
    line_style -- the colour and line style of the i-th line: both change from one line to
        the next, no two of the first twenty share both.
    MARKERS, marker_of -- the marker of the i-th series: with line_style's colour, no two of
        the first forty share both.
    dodge -- a small sideways offset of the i-th of n series, so that equal points of two
        series stay apart.
    panel_grid -- a figure of n panels in rows of at most three, the unused cells hidden.
    legend_below -- one legend for the whole figure, under its panels (never over data).
    wrap, style_axis -- a label broken into lines that fit a panel's title; a panel's title,
        ticks and grid.
    label_bottom -- the x label under the lowest panel of each column.
    save -- write the figure at DPI and close it.
"""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import Any

__all__ = [
    "DPI",
    "MARKERS",
    "WIDTH",
    "dodge",
    "legend_below",
    "line_style",
    "marker_of",
    "panel_grid",
    "label_bottom",
    "save",
    "style_axis",
    "wrap",
]

WIDTH, DPI = 8.0, 100
COLUMNS = 3
_STYLES = ("-", "--", "-.", ":")
_COLOURS = 10
MARKERS = ("o", "s", "^", "D", "v", "P", "X", "*")


def line_style(index: int) -> dict[str, Any]:
    """Matplotlib keywords of line ``index``: tab10 colour and a dash pattern, both cycling
    (colours by 10, dashes by 4: the pairs repeat after 20 lines)."""
    return {"color": f"C{index % _COLOURS}", "linestyle": _STYLES[index % len(_STYLES)]}


def marker_of(index: int) -> str:
    """The marker of series ``index``: eight shapes cycling, beside line_style's ten colours
    (the pairs repeat after 40 series)."""
    return MARKERS[index % len(MARKERS)]


def dodge(index: int, count: int, span: float, share: float = 0.012) -> float:
    """The offset of series ``index`` of ``count``: steps of ``share`` of ``span`` (the
    axis's data range), centred on zero; 0 for a lone series."""
    return (index - (count - 1) / 2) * share * span if count > 1 else 0.0


def panel_grid(count: int, row_height: float = 2.4, sharey: bool = False, columns: int = COLUMNS):
    """A figure of ``count`` panels, at most ``columns`` (three) a row, with constrained
    layout (room kept for a legend below); the panels in reading order."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = min(columns, COLUMNS, count)
    rows = -(-count // columns)
    width = WIDTH if columns > 1 else 6.0
    height = row_height * rows + (0.9 if columns > 1 else 1.2)
    figure, axes = plt.subplots(rows, columns, figsize=(width, height), squeeze=False,
                                sharey=sharey, layout="constrained")  # fmt: skip
    panels = [axis for row in axes for axis in row]
    for axis in panels[count:]:
        axis.set_visible(False)
    return figure, panels[:count]


def legend_below(figure, handles, labels, title: str | None = None) -> None:
    """One legend under all the panels, in as many columns as fit the width."""
    if not handles:
        return
    longest = max(len(label) for label in labels)
    columns = max(1, min(len(labels), int(110 // (longest + 6))))
    figure.legend(handles, labels, loc="outside lower center", ncol=columns, fontsize=8,
                  title=title, title_fontsize=8, frameon=False)  # fmt: skip


def wrap(label: str, width: int = 36) -> str:
    return "\n".join(textwrap.wrap(label, width, break_on_hyphens=True)) or label


def style_axis(axis, title: str, columns: int) -> None:
    axis.set_title(wrap(title, 36 if columns == COLUMNS else 60), fontsize=8)
    axis.tick_params(labelsize=7)
    axis.grid(alpha=0.3)


def label_bottom(axes, columns: int, xlabel: str) -> None:
    """``xlabel`` under the lowest panel of each column (a figure-wide label would sit on
    the legend below)."""
    for index, axis in enumerate(axes):
        if index + columns >= len(axes):
            axis.set_xlabel(xlabel, fontsize=8)


def save(figure, path: Path) -> None:
    import matplotlib.pyplot as plt

    figure.savefig(path, format=path.suffix.lstrip(".") or "png", dpi=DPI)
    plt.close(figure)
