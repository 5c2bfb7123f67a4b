"""geartrain: vibration analysis of parallel-axis gear trains described as graphs.

>>> import geartrain as gt
>>> train = gt.models.model_a()
>>> [round(float(f)) for f in train.modes().frequencies_hz]
[0, 13, 15, 1359, 1452, 1770, 1844, 7704]

Importing the package loads numpy and networkx only (``gt.geometry``, the gear
geometry and ISO 6336 functions, is numpy only); sympy is imported the first time
an element's matrices are derived, matplotlib only by plotting functions.
"""

from __future__ import annotations

from . import geometry
from .builders.planetary import PlanetarySet, add_planetary
from .core.damping import ElementDamping, ModalDamping, RayleighDamping, set_damping_ratio
from .core.excitation import Excitation
from .core.harmonic import HarmonicAnalysis, frf
from .core.hill import PeriodicResponse, periodic
from .core.modes import Modes, modal_analysis
from .core.response import Response, frequency_grid
from .core.simulate import Simulation, SweepResult, simulate, simulate_sweep
from .core.speed_modes import SpeedModes, modes_at_speed
from .core.study import Study, StudyResult
from .core.train import GROUND, GearTrain
from .core.trainfile import dumps, load, loads, save
from .errors import (
    GearTrainError,
    GearTrainWarning,
    ParameterError,
    ResourceError,
    TopologyError,
    TrainFileError,
)
from .thesis import models
from .views.campbell import CampbellResult, campbell
from .views.runup import RunupResult, runup
from .views.stability import Stability, StabilityChart, stability, stability_chart

__version__ = "0.1.0"

__all__ = [
    "CampbellResult",
    "PlanetarySet",
    "add_planetary",
    "ElementDamping",
    "Excitation",
    "GROUND",
    "GearTrain",
    "GearTrainError",
    "GearTrainWarning",
    "HarmonicAnalysis",
    "ModalDamping",
    "Modes",
    "PeriodicResponse",
    "RayleighDamping",
    "Response",
    "RunupResult",
    "Simulation",
    "SweepResult",
    "Study",
    "StudyResult",
    "ParameterError",
    "ResourceError",
    "TopologyError",
    "TrainFileError",
    "campbell",
    "dumps",
    "frequency_grid",
    "frf",
    "geometry",
    "load",
    "loads",
    "modal_analysis",
    "modes_at_speed",
    "SpeedModes",
    "models",
    "periodic",
    "runup",
    "save",
    "set_damping_ratio",
    "Stability",
    "StabilityChart",
    "stability",
    "stability_chart",
    "simulate",
    "simulate_sweep",
]
