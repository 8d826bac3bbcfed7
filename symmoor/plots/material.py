"""Drawing of the paper's material figures (OMAE2010-20040 Figs 2-7, 9(a), 9(b), 10).

:func:`draw_material_figures` draws each :class:`FigureData` (its curves, texts and the
paper's axis ranges) into its PNG file; :func:`symmoor.material_curves.material_figures`
computes the curves (closed forms and IDAS runs of the SLS block) and calls it.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .canvas import subplots

__all__ = ["FigureData", "Curve", "draw_material_figures"]

_log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Curve:
    """One plotted line: abscissa ``x``, ordinate ``y`` (both as plotted, dimensionless)."""

    label: str
    x: np.ndarray
    y: np.ndarray


@dataclass(frozen=True)
class FigureData:
    """A written figure and exactly what it plots.

    Attributes
    ----------
    name
        Figure key, e.g. ``"fig09a"``.
    path
        The PNG file written.
    title, xlabel, ylabel
        Texts on the figure.
    xlim, ylim
        Axis ranges (the paper's).
    curves
        The plotted lines, in drawing order.
    """

    name: str
    path: Path
    title: str
    xlabel: str
    ylabel: str
    xlim: tuple[float, float]
    ylim: tuple[float, float]
    curves: tuple[Curve, ...] = field(default_factory=tuple)

    def curve(self, label: str) -> Curve:
        """The curve with this label."""
        for c in self.curves:
            if c.label == label:
                return c
        raise KeyError(f"figure {self.name!r} has no curve {label!r}; "
                       f"has {[c.label for c in self.curves]}")


def _draw(fig_data: FigureData, dpi: int) -> None:
    fig, ax = subplots(figsize=(6.0, 4.2))
    styles = ["-", "--", "-.", ":"]
    for k, c in enumerate(fig_data.curves):
        ax.plot(c.x, c.y, styles[k % len(styles)], lw=1.6, label=c.label)
    ax.set_xlim(*fig_data.xlim)
    ax.set_ylim(*fig_data.ylim)
    ax.set_xlabel(fig_data.xlabel)
    ax.set_ylabel(fig_data.ylabel)
    ax.set_title(fig_data.title, fontsize=10)
    ax.grid(True, alpha=0.3)
    if len(fig_data.curves) > 1:
        ax.legend(loc="best", fontsize=9)
    fig.tight_layout()
    fig.savefig(fig_data.path, dpi=dpi)


def draw_material_figures(figs: Iterable[FigureData], dpi: int = 120) -> None:
    """Draw every figure of ``figs`` into its ``path`` (PNG, ``dpi`` dots per inch)."""
    for f in figs:
        _draw(f, dpi)
        _log.info("wrote %s", f.path)
