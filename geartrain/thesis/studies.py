"""The thesis's sensitivity studies (Tables 3.3-3.6, Figs. 3.7-3.14) as data.

Each study is a set of named cases of changes (see :mod:`geartrain.analysis.study`) applied to
Models B and C at the nominal excitation (zeta = 0.01, mu = 0.03, epsilon = 50 micro-
inch), reported as the dynamic bearing force at the input pinion ``p1`` over
10-20,000 Hz: its magnitude, or its LOA and OLOA parts for Table 3.4.
"""

from __future__ import annotations

from pathlib import Path

from geartrain.analysis.study import Study
from geartrain.thesis.models import THESIS_MODELS
from geartrain.views.plotting import _pyplot, axis_label, save_figure, series_style

GRID = (10.0, 20000.0, 3000)
UNITS = "in-lbf-s"
INPUT_PINION = "p1"


def _per_mesh(first: float, second: float):
    """Friction of the first and the second mesh, whichever model it is applied to."""
    return ("per-mesh", first, second)


#: Study key -> title, cases, figure per model, bearing-force parts plotted.
STUDIES = {
    "3.3": {
        "title": "STE, friction and damping",
        "cases": {
            "I (mu 0.03, eps 50, zeta 0.01)": {},
            "II (mu 0.15)": {"friction": 0.15},
            "III (eps 250)": {"ste": 250e-6},
            "IV (zeta 0.05)": {"zeta": 0.05},
        },
        "figures": {"B": "fig_3_7", "C": "fig_3_8"},
        "parts": ("magnitude",),
    },
    "3.4": {
        "title": "STE and friction, LOA and OLOA",
        "cases": {
            "I (mu 0.03, eps 50)": {},
            "II (mu 0.15)": {"friction": 0.15},
            "III (eps 250)": {"ste": 250e-6},
        },
        "figures": {"B": "fig_3_9", "C": "fig_3_10"},
        "parts": ("loa", "oloa"),
    },
    "3.5": {
        "title": "friction per mesh (first / second)",
        "cases": {
            "I (0.03 / 0.03)": {"friction": _per_mesh(0.03, 0.03)},
            "II (0.15 / 0.03)": {"friction": _per_mesh(0.15, 0.03)},
            "III (0.03 / 0.15)": {"friction": _per_mesh(0.03, 0.15)},
            "IV (0.15 / 0.15)": {"friction": _per_mesh(0.15, 0.15)},
        },
        "figures": {"B": "fig_3_11", "C": "fig_3_12"},
        "parts": ("magnitude",),
    },
    "3.6": {
        "title": "bearing stiffness",
        "cases": {
            "I (bearings x0.8)": {"bearing_scale": 0.8},
            "II (x1.0)": {},
            "III (x1.2)": {"bearing_scale": 1.2},
        },
        "figures": {"B": "fig_3_13", "C": "fig_3_14"},
        "parts": ("magnitude",),
    },
}

MODELS = {k: THESIS_MODELS[k] for k in "BC"}  # the dual-mesh models


def cases_for(train, study: str) -> dict:
    """The study's cases with per-mesh values resolved to ``train``'s mesh names."""
    out = {}
    for name, changes in STUDIES[study]["cases"].items():
        resolved = {}
        for key, value in changes.items():
            if isinstance(value, tuple) and value and value[0] == "per-mesh":
                resolved[key] = dict(zip(train.meshes, value[1:]))
            else:
                resolved[key] = value
        out[name] = resolved
    return out


def run(study: str, model: str, grid=GRID, excitation=None):
    """Run one study on Model B or C; returns the :class:`~geartrain.analysis.study.StudyResult`."""
    train = MODELS[model]()
    s = Study(train, cases_for(train, study), excitation=excitation)
    return s.run(grid, outputs=[f"bearing_force:{INPUT_PINION}"])


def figure(study: str, model: str, path=None, result=None):
    """The thesis figure of ``study`` for ``model``: input-pinion bearing force of every case."""
    plt = _pyplot()
    spec = STUDIES[study]
    result = run(study, model) if result is None else result
    parts = spec["parts"]
    fig, axes = plt.subplots(
        len(parts), 1, figsize=(8, 4.2 * len(parts)), layout="constrained", squeeze=False
    )
    f = result.response.frequency_hz
    for ax, part in zip(axes[:, 0], parts):
        for i, name in enumerate(result.names):
            y = abs(result.case(name).bearing_force(INPUT_PINION, part))
            ax.loglog(f, y, label=name, lw=1.1, **series_style(i, len(result.names), len(f)))
        what = {"magnitude": "", "loa": " (LOA)", "oloa": " (OLOA)"}[part]
        ax.set_ylabel(axis_label("bearing_force", UNITS).replace("force", f"force{what}", 1))
        ax.set_xlabel("frequency (Hz)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    number = spec["figures"][model].replace("fig_", "").replace("_", ".")
    axes[0, 0].set_title(
        f"Fig. {number}: Model {model}, bearing force at the input pinion\n"
        f"(Table {study}: {spec['title']})",
        fontsize=10,
    )
    if path is not None:
        save_figure(fig, path, dpi=110)
    return fig


def write_all(out_dir) -> dict[str, Path]:
    """Run every study on B and C and write Figs. 3.7-3.14; returns ``{figure: path}``."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    paths = {}
    for study, spec in STUDIES.items():
        for model, fig in spec["figures"].items():
            p = out / f"{fig}.png"
            figure(study, model, p)
            paths[fig] = p
    return paths
