"""Which stages take a 3-D train (``docs/three_d.md``), and the refusal of the others.

A 3-D train (``dimension = "3d"``) is assembled, solved for its modes and responses
and its outputs recovered by the same code as a planar one: those stages read the
kinds' 3-D forms through the element groups, and so does the kinematics. Modes at speed,
the Campbell diagram and the run-up (and the noise computed from it) take its spinning
rotors' gyroscopic terms (:mod:`geartrain.numeric.spin`), and so do the periodic state,
simulation and stability (:func:`geartrain.numeric.spin.spinning_gyroscopic`); studies
batch a 3-D train as a
planar one; the drawings add a side view; the symbolic model and LaTeX take the 3-D
energies. Stages that still assume the planar coordinates call
:func:`planar_only` first, so that a 3-D train gets a clear error there, never numbers
computed on the wrong coordinates.
"""

from __future__ import annotations

from geartrain.errors import DimensionError

#: The stages that take a 3-D train.
THREE_D_STAGES = (
    "modes",
    "mode labels",
    "frf",
    "outputs",
    "speeds",
    "train files",
    "modes at speed",
    # (camp3d) gyroscopic whirl, mesh and shaft orders, unbalance
    "campbell",
    "run-up",
    "noise",
    # the time-varying stages (stability: with the spinning rotors' tilts held)
    "stability",
    "periodic state",
    "simulation",
    "simulated sweep",
    "studies",
    "drawings",
    # misc3d: the symbolic model and LaTeX (numeric/symbolic.py)
    "symbolic model",
    "latex",
)


def dimension_of(train) -> str:
    """The dimension of a train, a prepared system or a snapshot.

    Parameters
    ----------
    train : GearTrain or System

    Returns
    -------
    str
        ``"2d"`` or ``"3d"`` (``"2d"`` for an object that has none).
    """
    inner = getattr(train, "train", None)  # a prepared System keeps its snapshot
    if inner is not None and not hasattr(train, "dimension"):
        train = inner
    return getattr(train, "dimension", "2d")


def planar_only(train, stage: str) -> None:
    """Refuse a 3-D train in a stage that is planar only.

    Parameters
    ----------
    train : GearTrain or System
    stage : str
        What was asked, for the message (``"campbell"``).

    Returns
    -------
    None

    Raises
    ------
    DimensionError
        Naming the train and the stage, when ``train`` is 3-D.
    """
    if dimension_of(train) == "2d":
        return
    name = getattr(train, "name", "")
    raise DimensionError(
        f'train {name!r} is 3-D (dimension = "3d"): {stage} models planar trains only '
        f"so far; a 3-D train runs {', '.join(THREE_D_STAGES)} (docs/three_d.md)"
    )
