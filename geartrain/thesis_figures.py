"""Thesis Figs. 3.4-3.6: forced response of Models A, B, C at the nominal excitation
(zeta = 0.01 on every flexible mode, mu = 0.03, epsilon = 50 micro-inch, 10-20,000 Hz)."""

from __future__ import annotations

from pathlib import Path

from .models import model_a, model_b, model_c
from .plotting import axis_label, plot_spectra
from .response import frf

GRID = (10.0, 20000.0, 4000)
UNITS = "in-lbf-s"


def nominal_responses(grid=GRID):
    """Responses of Models A, B, C at the nominal excitation, by model letter."""
    return {
        k: frf(build(), grid, damping=0.01)
        for k, build in {"A": model_a, "B": model_b, "C": model_c}.items()
    }


def fig_3_4(path, responses=None):
    """Summed bearing force (sum of every gear's bearing-force magnitude), A, B, C."""
    r = responses or nominal_responses()
    curves = {f"Model {k}": (v.frequency_hz, v.bearing_force_sum()) for k, v in r.items()}
    return plot_spectra(
        curves,
        ylabel=axis_label("bearing_force_sum", UNITS),
        path=path,
        title="Fig. 3.4: summed dynamic bearing force",
    )


def fig_3_5(path, responses=None):
    """Dynamic mesh force of the first mesh (p1-g1), A, B, C."""
    r = responses or nominal_responses()
    curves = {f"Model {k}": (v.frequency_hz, v.mesh_force("p1-g1")) for k, v in r.items()}
    return plot_spectra(
        curves,
        ylabel=axis_label("mesh_force", UNITS),
        path=path,
        title="Fig. 3.5: dynamic mesh force, first mesh",
    )


def fig_3_6(path, responses=None):
    """Dynamic mesh force of the second mesh (B: g1-g2, C: p2-g2) beside A's mesh."""
    r = responses or nominal_responses()
    curves = {
        "Model A, p1-g1": (r["A"].frequency_hz, r["A"].mesh_force("p1-g1")),
        "Model B, g1-g2": (r["B"].frequency_hz, r["B"].mesh_force("g1-g2")),
        "Model C, p2-g2": (r["C"].frequency_hz, r["C"].mesh_force("p2-g2")),
    }
    return plot_spectra(
        curves,
        ylabel=axis_label("mesh_force", UNITS),
        path=path,
        title="Fig. 3.6: dynamic mesh force, second mesh (A: its only mesh)",
    )


FIGURES = {"fig_3_4": fig_3_4, "fig_3_5": fig_3_5, "fig_3_6": fig_3_6}


def write_all(out_dir) -> list[Path]:
    """Write every figure of this module as PNG into ``out_dir``; return the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    responses = nominal_responses()
    paths = []
    for name, fig in FIGURES.items():
        p = out / f"{name}.png"
        fig(p, responses)
        paths.append(p)
    return paths
