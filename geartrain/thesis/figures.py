"""Thesis Figs. 3.4-3.6: forced response of Models A, B, C at the nominal excitation
(zeta = 0.01 on every flexible mode, mu = 0.03, epsilon = 50 micro-inch, 10-20,000 Hz)."""

from __future__ import annotations

from pathlib import Path

from geartrain.analysis.harmonic import frf
from geartrain.thesis.models import THESIS_MODELS
from geartrain.views.plotting import axis_label, plot_spectra

GRID = (10.0, 20000.0, 4000)
UNITS = "in-lbf-s"


def nominal_responses(grid=GRID):
    """Responses of Models A, B, C at the nominal excitation, by model letter."""
    return {k: frf(build(), grid, damping=0.01) for k, build in THESIS_MODELS.items()}


#: figure -> (title, quantity for the axis label, {legend: (model, what to plot)})
SPECS = {
    "fig_3_4": (
        "Fig. 3.4: summed dynamic bearing force",
        "bearing_force_sum",
        {f"Model {k}": (k, lambda r: r.bearing_force_sum()) for k in "ABC"},
    ),
    "fig_3_5": (
        "Fig. 3.5: dynamic mesh force, first mesh",
        "mesh_force",
        {f"Model {k}": (k, lambda r: r.mesh_force("p1-g1")) for k in "ABC"},
    ),
    "fig_3_6": (
        "Fig. 3.6: dynamic mesh force, second mesh (A: its only mesh)",
        "mesh_force",
        {
            f"Model {k}, {mesh}": (k, lambda r, mesh=mesh: r.mesh_force(mesh))
            for k, mesh in (("A", "p1-g1"), ("B", "g1-g2"), ("C", "p2-g2"))
        },
    ),
}


def figure(name: str, path=None, responses=None):
    """Draw thesis figure ``name`` (``"fig_3_4"`` ...); write it to ``path`` if given."""
    title, quantity, curves = SPECS[name]
    r = responses or nominal_responses()
    data = {label: (r[k].frequency_hz, what(r[k])) for label, (k, what) in curves.items()}
    return plot_spectra(data, ylabel=axis_label(quantity, UNITS), path=path, title=title)


def fig_3_4(path, responses=None):
    """Summed bearing force (sum of every gear's bearing-force magnitude), A, B, C."""
    return figure("fig_3_4", path, responses)


def fig_3_5(path, responses=None):
    """Dynamic mesh force of the first mesh (p1-g1), A, B, C."""
    return figure("fig_3_5", path, responses)


def fig_3_6(path, responses=None):
    """Dynamic mesh force of the second mesh (B: g1-g2, C: p2-g2) beside A's mesh."""
    return figure("fig_3_6", path, responses)


FIGURES = {"fig_3_4": fig_3_4, "fig_3_5": fig_3_5, "fig_3_6": fig_3_6}


def write_all(out_dir, responses=None) -> list[Path]:
    """Write every figure of this module as PNG into ``out_dir``; return the paths.

    ``responses`` (from :func:`nominal_responses`) may be passed to reuse them."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    responses = responses or nominal_responses()
    paths = []
    for name, fig in FIGURES.items():
        p = out / f"{name}.png"
        fig(p, responses)
        paths.append(p)
    return paths
