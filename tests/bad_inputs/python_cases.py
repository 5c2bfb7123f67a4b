"""Bad inputs through the Python API: (id, action, exception name, message fragment).

Each action gets a fresh Model A (``t``) and must raise before any numerics run.
"""

import math
import tempfile
from pathlib import Path

import numpy as np

import geartrain as gt

FRF = dict(frequencies=(10, 100, 5))

CASES = [
    (
        "negative zeta",
        lambda t: gt.frf(t, damping=-0.01, **FRF),
        "ParameterError",
        "modal damping: damping ratio must be >= 0, got -0.01",
    ),
    (
        "nan zeta",
        lambda t: gt.frf(t, damping=math.nan, **FRF),
        "ParameterError",
        "damping ratio must be finite",
    ),
    (
        "per-mode zeta of wrong length",
        lambda t: gt.frf(t, damping=gt.ModalDamping((0.01, 0.02)), **FRF),
        "ParameterError",
        "2 ratios given for 8 modes (7 flexible)",
    ),
    (
        "damping of wrong type",
        lambda t: gt.frf(t, damping="modal", **FRF),
        "ParameterError",
        "damping must be a ratio, ModalDamping",
    ),
    (
        "negative Rayleigh beta",
        lambda t: gt.RayleighDamping(0.0, -1e-6),
        "ParameterError",
        "Rayleigh damping: beta must be >= 0",
    ),
    ("fmin zero", lambda t: gt.frf(t, (0, 100, 5)), "ParameterError", "fmin must be > 0, got 0.0"),
    (
        "fmax below fmin",
        lambda t: gt.frf(t, (100, 10, 5)),
        "ParameterError",
        "fmax (10) < fmin (100)",
    ),
    (
        "one point",
        lambda t: gt.frf(t, (10, 100, 1)),
        "ParameterError",
        "points must be an integer >= 2, got 1",
    ),
    (
        "float point count",
        lambda t: gt.frf(t, (10, 100, 5.5)),
        "ParameterError",
        "points must be an integer >= 2, got 5.5",
    ),
    (
        "negative frequency in array",
        lambda t: gt.frf(t, [10.0, -5.0]),
        "ParameterError",
        "frequencies must be finite and > 0 Hz",
    ),
    (
        "unknown gear in output",
        lambda t: gt.frf(t, outputs=["bearing_force:p9"], **FRF),
        "TopologyError",
        "output 'bearing_force:p9': no bearing_force for 'p9' (known: ['g1', 'p1'])",
    ),
    (
        "unknown mesh in output",
        lambda t: gt.frf(t, outputs=["dte:p1-g2"], **FRF),
        "TopologyError",
        "no dte for 'p1-g2' (known: ['p1-g1'])",
    ),
    (
        "unknown output kind",
        lambda t: gt.frf(t, outputs=["bearing"], **FRF),
        "ParameterError",
        "unknown output kind 'bearing'",
    ),
    (
        "non-finite ste",
        lambda t: gt.frf(t, excitation=gt.Excitation(ste=math.inf), **FRF),
        "ParameterError",
        "excitation: ste must be finite, got inf",
    ),
    (
        "ste function of wrong shape",
        lambda t: gt.frf(t, excitation=gt.Excitation(ste=lambda f: [1, 2]), **FRF),
        "ParameterError",
        "returned shape (2,), expected (5,)",
    ),
    (
        "non-finite mu",
        lambda t: gt.frf(t, excitation=gt.Excitation(friction={"p1-g1": math.nan}), **FRF),
        "ParameterError",
        "friction coefficient of mesh 'p1-g1' must be a finite number >= 0",
    ),
    (
        "friction for unknown mesh",
        lambda t: gt.frf(t, excitation=gt.Excitation(friction={"x": 0.1}), **FRF),
        "TopologyError",
        "friction given for unknown mesh 'x'",
    ),
    (
        "normal-load reading without load",
        lambda t: gt.frf(t, excitation=gt.Excitation(friction_load="normal"), **FRF),
        "ParameterError",
        "needs normal_load",
    ),
    (
        "unknown friction reading",
        lambda t: gt.frf(t, excitation=gt.Excitation(friction_load="mu"), **FRF),
        "ParameterError",
        "friction_load must be 'ste' or 'normal'",
    ),
    (
        "torque on unknown node",
        lambda t: gt.frf(t, excitation=gt.Excitation(torque={"motor": 1}), **FRF),
        "TopologyError",
        "torque on unknown node 'motor'",
    ),
    (
        "modal method with non-proportional damping",
        lambda t: (
            gt.set_damping_ratio(t, "p1-g1", 0.1),
            gt.frf(t, damping="element", method="modal", **FRF),
        ),
        "ParameterError",
        "method='modal' needs proportional damping",
    ),
    (
        "set unknown field",
        lambda t: t.set("p1", "masss", 1.0),
        "TopologyError",
        "gear 'p1' has no field 'masss'",
    ),
    (
        "set negative value",
        lambda t: t.set("p1-g1", "stiffness", -1.0),
        "ParameterError",
        "mesh 'p1-g1': stiffness must be > 0",
    ),
    (
        "set on unknown element",
        lambda t: t.set("p1-g9", "stiffness", 1.0),
        "TopologyError",
        "no element named 'p1-g9'",
    ),
    (
        "bearing scale zero",
        lambda t: t.scale_bearings(0.0),
        "ParameterError",
        "bearing scale factor must be > 0",
    ),
    (
        "thesis model ste pair of three",
        lambda t: gt.models.model_b(ste=(1e-6, 2e-6, 3e-6)),
        "ParameterError",
        "expected one value or 2 (one per mesh)",
    ),
    (
        "damping ratio on inertia",
        lambda t: gt.set_damping_ratio(t, "driver", 0.1),
        "TopologyError",
        "no element named 'driver'",
    ),
    (
        "unknown train name in CLI resolver",
        lambda t: __import__("geartrain.cli").cli.resolve_train("model-d"),
        "GearTrainError",
        "unknown train 'model-d'",
    ),
    # ------------------------------------------------------------------ the fuzz
    # harness's classes (tests/fuzz.py, benchmarks/bench_fuzz.py): all but the two
    # chunk entries and the numpy-array bearing (already refused, kept as regressions)
    # escaped as tracebacks, gave NaN, or were taken silently before
    (
        "negative chunk on the direct path",
        lambda t: gt.frf(t, method="direct", chunk=-1, **FRF),
        "ParameterError",
        "chunk must be a positive integer, got -1",
    ),
    (
        "float chunk on the direct path",
        lambda t: gt.frf(t, method="direct", chunk=2.0, **FRF),
        "ParameterError",
        "chunk must be a positive integer, got 2.0",
    ),
    (
        "2-D frequency array",
        lambda t: gt.frf(t, [[10.0, 20.0], [30.0, 40.0]]),
        "ParameterError",
        "or (fmin, fmax, n), got an array of shape (2, 2)",
    ),
    (
        "scalar frequency",
        lambda t: gt.frf(t, 100.0),
        "ParameterError",
        "got an array of shape () (give [f] for one frequency)",
    ),
    (
        "frequencies as strings",
        lambda t: gt.frf(t, ["10", "20"]),
        "ParameterError",
        "frequencies must be a 1-D array of numbers or (fmin, fmax, n), got ['10', '20']",
    ),
    (
        "boolean among frequencies",
        lambda t: gt.frf(t, [True, 10.0]),
        "ParameterError",
        "frequencies must be a 1-D array of numbers",
    ),
    (
        "complex frequencies",
        lambda t: gt.frf(t, [10.0 + 1j, 20.0]),
        "ParameterError",
        "(real numbers in Hz), got an array of complex128",
    ),
    (
        "denormal frequency",
        lambda t: gt.HarmonicAnalysis(t).response([5e-324]),
        "ParameterError",
        "frequencies: 4.94066e-324 Hz is outside",
    ),
    (
        "a two-tuple of frequencies (read as a grid or as two points?)",
        lambda t: gt.frf(t, (10.0, 5.0)),
        "ParameterError",
        "a tuple is the grid (fmin, fmax, n), got (10.0, 5.0)",
    ),
    (
        "frequency grid beyond omega^2 overflow",
        lambda t: gt.frf(t, (1e-308, 1e308, 5)),
        "ParameterError",
        "frequency grid: fmin is 1e-308, below the smallest normal double",
    ),
    (
        "grid of 2**63 points",
        lambda t: gt.frf(t, (10.0, 100.0, 2**63)),
        "ParameterError",
        "points must be at most 1,000,000, got 9,223,372,036,854,775,808",
    ),
    (
        "grid of more points than floats can count",
        lambda t: gt.frf(t, (10.0, 100.0, 10**400)),
        "ParameterError",
        "got an integer of 401 digits",
    ),
    (
        "numpy array as a bearing",
        lambda t: t.add_gear(
            "g9", mass=1.0, inertia=1e-3, base_radius=0.05, bearing=np.array([1e8, 1e8])
        ),
        "TopologyError",
        "gear 'g9': bearing must be",
    ),
    (
        "numpy array as a bearing stiffness",
        lambda t: t.add_gear(
            "g9", mass=1.0, inertia=1e-3, base_radius=0.05, bearing=(np.array([1e8, 2e8]), 1e8)
        ),
        "ParameterError",
        "gear 'g9': bearing.kx must be a real number, got ndarray",
    ),
    (
        "friction coefficient for every mesh as a number",
        lambda t: gt.Excitation(friction=0.1),
        "ParameterError",
        "excitation: friction must be True, False or {mesh: mu}, got float 0.1",
    ),
    (
        "friction given as 0 (read as on)",
        lambda t: gt.Excitation(friction=0),
        "ParameterError",
        "excitation: friction must be True, False or {mesh: mu}, got int 0",
    ),
    (
        "ste_load as a word",
        lambda t: gt.Excitation(ste_load="no"),
        "ParameterError",
        "excitation: ste_load must be True or False, got 'no'",
    ),
    (
        "negative normal load",
        lambda t: gt.Excitation(friction_load="normal", normal_load=-1.0),
        "ParameterError",
        "excitation: normal_load must be >= 0, got -1.0",
    ),
    (
        "torque as a list",
        lambda t: gt.Excitation(torque=[1.0]),
        "ParameterError",
        "excitation: torque must be {node: amplitude}, got list [1.0]",
    ),
    (
        "input channel key not a pair",
        lambda t: gt.Excitation(inputs={"p1-g1": 1.0}),
        "ParameterError",
        "excitation: inputs: keys are (component, input) strings, got 'p1-g1'",
    ),
    (
        "STE beyond the float range",
        lambda t: gt.Excitation(ste=10**400),
        "ParameterError",
        "excitation: ste must be finite",
    ),
    (
        "friction coefficient beyond the float range",
        lambda t: gt.frf(t, excitation=gt.Excitation(friction={"p1-g1": 10**400}), **FRF),
        "ParameterError",
        "friction coefficient of mesh 'p1-g1' must be a finite number >= 0",
    ),
    (
        "displacement of a non-string DOF",
        lambda t: gt.frf(t, **FRF).displacement(3),
        "TopologyError",
        "displacement: a DOF is named 'node.coord', got 3",
    ),
    (
        "bearing-force part None",
        lambda t: gt.frf(t, **FRF).bearing_force("p1", None),
        "ParameterError",
        "bearing_force 'p1': part must be a string",
    ),
    (
        "unknown study case",
        lambda t: gt.Study(t, {"I": {}}).run((10, 100, 5)).case("II"),
        "TopologyError",
        "study: no case named 'II' (cases: 'I')",
    ),
    (
        "study case index out of range",
        lambda t: gt.Study(t, {"I": {}}).run((10, 100, 5)).response.case(3),
        "ParameterError",
        "case(): index must be an integer in [0, 1), got 3",
    ),
    (
        "study cases as a list",
        lambda t: gt.Study(t, [{"friction": 0.1}]),
        "ParameterError",
        "study: cases must be a mapping",
    ),
    (
        "study field change out of range names the case",
        lambda t: gt.Study(t, {"I": {"friction": -0.1}}),
        "ParameterError",
        "study case 'I': friction: mesh 'p1-g1': friction must be >= 0",
    ),
    (
        "study key of non-strings names the case",
        lambda t: gt.Study(t, {"I": {(3, 4): 1.0}}),
        "TopologyError",
        "study case 'I': a field is addressed as (component, field) strings",
    ),
    (
        "frf of something not a train",
        lambda t: gt.frf("model_a", **FRF),
        "ParameterError",
        "train must be a GearTrain, got str",
    ),
    (
        "load a number",
        lambda t: gt.load(3),
        "TrainFileError",
        "the train file to load must be a path (str or Path), got 3",
    ),
    (
        "loads of bytes",
        lambda t: gt.loads(b"name = 'x'"),
        "TrainFileError",
        "<string>: a train file's text must be a str, got bytes",
    ),
    (
        "save something not a train",
        lambda t: gt.save(None, "unused.toml"),
        "TrainFileError",
        "can only write a GearTrain, got NoneType",
    ),
    (
        "save to a number",
        lambda t: gt.save(t, 3),
        "TrainFileError",
        "the path to write must be a file name (str or Path), got 3",
    ),
    (
        "CSV to a number",
        lambda t: gt.frf(t, **FRF).to_csv(3),
        "GearTrainError",
        "the path to write must be a file name (str or Path), got 3",
    ),
    (
        "overwrite as a word",
        lambda t: gt.frf(t, **FRF).to_csv(Path(tempfile.gettempdir()) / "gt.csv", overwrite="no"),
        "GearTrainError",
        "overwrite must be True or False, got 'no'",
    ),
    # found by bench_fuzz.py with seeds 1-3 (not the default seed): each was an escape
    # or an error that named neither the field nor the case
    (
        "plot into something that is not an Axes",
        lambda t: gt.frf(t, **FRF).plot(ax="a"),
        "ParameterError",
        "plot: ax must be a matplotlib Axes, got 'a'",
    ),
    (
        "a friction coefficient whose load overflows",
        lambda t: (t.set("p1-g1", "friction", 1e308), gt.frf(t, **FRF)),
        "ParameterError",
        "mesh 'p1-g1': its friction_ste load overflows a double",
    ),
    (
        "a base radius whose mesh stiffness overflows",
        lambda t: (
            t.add_gear("g9", mass=1e-2, inertia=1e-2, base_radius=1e308, bearing=(1e6, 1e6)),
            t.add_mesh("g1", "g9", stiffness=2.77e6),
            t.modes(),
        ),
        "ParameterError",
        "mesh 'g1-g9' (g9.base_radius = 1e+308)",
    ),
    (
        "a study case whose scaled bearings overflow",
        lambda t: gt.Study(t, {"I": {"bearing_scale": 1e300}}).run(FRF["frequencies"]),
        "ParameterError",
        "study case(s) 'I' (1): train 'Model A': DOF 'p1.x'",
    ),
    # parametric stability (issue 15): refused at the boundary, before any numerics
    (
        "stability of a train whose stiffness does not vary",
        lambda t: gt.stability(t, input="driver", rpm=gt.Sweep(100, 2000, 5)),
        "ParameterError",
        "no element has a 'variation' table",
    ),
    (
        "stability with a negative damping ratio",
        lambda t: gt.stability(t, input="driver", rpm=gt.Sweep(100, 2000, 5), damping=-0.1),
        "ParameterError",
        "stability: damping",
    ),
    (
        "stability from rest",
        lambda t: gt.stability(t, input="driver", rpm=gt.Sweep(0, 2000, 5)),
        "ParameterError",
        "stability: rpm start must be > 0",
    ),
    # input speeds (issue 21): one argument, one validator, named in the message
    (
        "a Campbell diagram over the old (start, stop, points) spelling of a sweep",
        lambda t: gt.campbell(t, input="driver", rpm=(0, 6000, 600)),
        "ParameterError",
        "campbell: rpm must be speeds in ascending order",
    ),
    (
        "a sweep whose stop is below its start",
        lambda t: gt.runup(t, input="driver", rpm=gt.Sweep(3000, 100, 5)),
        "ParameterError",
        "Sweep: rpm stop (100) must be greater than rpm start (3000)",
    ),
    (
        "the modes at a sweep of speeds",
        lambda t: gt.modes_at_speed(t, input="driver", rpm=gt.Sweep(0, 100, 3)),
        "ParameterError",
        "modes at speed: rpm must be one speed",
    ),
    (
        "stability of a varying mesh without teeth",
        lambda t: (
            t.set("p1-g1", "variation", {"model": "fourier", "cos": [0.1]}),
            gt.stability(t, input="driver", rpm=gt.Sweep(100, 2000, 5)),
        ),
        "TopologyError",
        "mesh 'p1-g1' varies over its mesh cycle, but its mesh frequency is unknown",
    ),
    (
        "a simulation of no duration",
        lambda t: gt.simulate(t, 0.0, input="p1", rpm=1000.0),
        "ParameterError",
        "simulate: train 'Model A': duration must be > 0, got 0.0",
    ),
    (
        "a negative backlash",
        lambda t: gt.simulate(t, 0.01, input="p1", rpm=1000.0, backlash={"p1-g1": -1e-4}),
        "ParameterError",
        "simulate: mesh 'p1-g1': backlash must be >= 0, got -0.0001",
    ),
    (
        "a backlash on an unknown mesh",
        lambda t: gt.simulate(t, 0.01, input="p1", rpm=1000.0, backlash={"p9-g9": 1e-4}),
        "TopologyError",
        "backlash given for unknown mesh 'p9-g9'",
    ),
]
