"""Spectra on log axes (matplotlib, the ``plot`` extra; imported only when used)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

#: Length and force unit names of the unit systems trains commonly declare.
UNIT_NAMES = {
    "in-lbf-s": ("in", "lbf"),
    "m-N-s": ("m", "N"),
    "SI": ("m", "N"),
    "mm-N-s": ("mm", "N"),
}

QUANTITY = {
    "force": ("force", "force"),
    "bearing_force": ("dynamic bearing force", "force"),
    "bearing_force_sum": ("summed dynamic bearing force", "force"),
    "mesh_force": ("dynamic mesh force", "force"),
    "dte": ("dynamic transmission error", "length"),
}


def _pyplot():
    try:
        # the backend is the user's choice (a notebook's, a GUI's); matplotlib itself
        # falls back to Agg without a display, and the CLI asks for Agg explicitly
        import matplotlib.pyplot as plt
    except ImportError as err:  # pragma: no cover - depends on the environment
        raise ImportError("plotting needs matplotlib: pip install 'geartrain[plot]'") from err
    return plt


def axis_label(quantity: str, units: str = "") -> str:
    """``"dynamic mesh force (lbf)"`` from a quantity key and a train's ``units``."""
    name, dim = QUANTITY[quantity]
    length, force = UNIT_NAMES.get(units, ("length unit", "force unit"))
    return f"{name} ({force if dim == 'force' else length})"


def plot_spectra(
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]],
    *,
    ylabel: str,
    title: str = "",
    ax=None,
    path: str | Path | None = None,
    markers: Mapping[str, np.ndarray] | None = None,
    overwrite: bool = False,
):
    """Overlay magnitude spectra on log-log axes, one legend entry per curve.

    Parameters
    ----------
    curves : mapping
        ``{label: (frequency_hz, magnitude)}``.
    markers : mapping, optional
        ``{label: frequencies}`` drawn as thin vertical lines (e.g. natural frequencies).
    path : path, optional
        Write the figure there (PNG by suffix) and close it (see :func:`save_figure`).
    overwrite : bool
        Replace an existing file at ``path``.

    Returns
    -------
    matplotlib.axes.Axes
    """
    plt = _pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    for label, (f, y) in curves.items():
        ax.loglog(f, np.abs(y), label=label, lw=1.2)
    for label, freqs in (markers or {}).items():
        for i, fr in enumerate(np.asarray(freqs)):
            ax.axvline(fr, color="0.6", lw=0.5, ls=":", label=label if i == 0 else None)
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    if path is not None:
        save_figure(ax.figure, path, dpi=120, overwrite=overwrite)
    return ax


def save_figure(fig, path, *, dpi: int = 120, overwrite: bool = False) -> None:
    """Write ``fig`` to ``path`` atomically and close it: refused, before drawing, if
    the file exists (unless ``overwrite``), its folder does not, or matplotlib has no
    writer for its suffix.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
    path : str or Path
    dpi : int
    overwrite : bool

    Returns
    -------
    None
    """
    from pathlib import Path

    from ..core.files import check_target, replace_atomic
    from ..errors import GearTrainError

    plt = _pyplot()
    path = Path(path)
    try:
        check_target(path, overwrite=overwrite)
        fmt = path.suffix.lstrip(".").lower()
        if fmt not in fig.canvas.get_supported_filetypes():
            known = ", ".join(sorted(fig.canvas.get_supported_filetypes()))
            raise GearTrainError(f"{path}: no figure format {fmt!r} (known: {known})")
        replace_atomic(path, lambda tmp: fig.savefig(tmp, dpi=dpi, format=fmt), overwrite=overwrite)
    finally:
        plt.close(fig)
