"""Bad inputs through the Python API: (id, action, exception name, message fragment).

Each action gets a fresh Model A (``t``) and must raise before any numerics run.
"""

import math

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
        "excitation: ste of mesh 'p1-g1' must be finite",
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
]
