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

from geartrain import (
    geometry,
    views,  # noqa: F401  (views register the drawers results plot with)
)
from geartrain.analysis.campbell import CampbellResult, campbell
from geartrain.analysis.damping import (
    ElementDamping,
    ModalDamping,
    RayleighDamping,
    set_damping_ratio,
)
from geartrain.analysis.excitation import Excitation
from geartrain.analysis.harmonic import HarmonicAnalysis, frf
from geartrain.analysis.hill import PeriodicResponse, periodic
from geartrain.analysis.modes import Modes, modal_analysis
from geartrain.analysis.response import Response, frequency_grid
from geartrain.analysis.runup import RunupResult, runup
from geartrain.analysis.simulate import Simulation, SweepResult, simulate, simulate_sweep
from geartrain.analysis.speed_modes import SpeedModes, modes_at_speed
from geartrain.analysis.stability import Stability, StabilityChart, stability, stability_chart
from geartrain.analysis.study import Study, StudyResult
from geartrain.components import register as register_kind
from geartrain.errors import (
    GearTrainError,
    GearTrainWarning,
    KindError,
    ParameterError,
    ResourceError,
    TopologyError,
    TrainFileError,
)
from geartrain.model.planetary import PlanetarySet, add_planetary
from geartrain.model.train import GROUND, GearTrain
from geartrain.model.trainfile import dumps, load, loads, save
from geartrain.numeric import checks, kinematics  # noqa: F401  (they provide the train's services)
from geartrain.numeric.assembly import System, prepare
from geartrain.thesis import models
from geartrain.version import __version__ as __version__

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
    "KindError",
    "ModalDamping",
    "Modes",
    "PeriodicResponse",
    "RayleighDamping",
    "Response",
    "RunupResult",
    "Simulation",
    "SweepResult",
    "System",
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
    "prepare",
    "register_kind",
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
