"""Kinds from outside are first-class: a distribution on ``sys.path`` whose metadata
declares entry points in the group ``geartrain.kinds`` (a REAL ``*.dist-info`` folder,
found by importlib.metadata as for an installed package) gives kinds that load from a
train file, run in the CLI (a subprocess that imports only what the path holds) and
label, excite and derive like the built-in ones. Their numbers are checked against a
second model of the same physics built from built-in kinds: the flywheel body is an
inertia, the mount a shaft to ground.

Bad distributions are refused with a KindError naming the entry point and its
distribution: a module that fails to import, an object that is no kind, a kind with a
taken name or missing declarations."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import geartrain as gt
from geartrain.analysis.labels import label_modes
from geartrain.components import KINDS, load_installed, unregister

K_MOUNT = 3.5  # lbf in / rad: soft against Model A's shafts, as in test_new_kind.py
J_WHEEL = 2e-3  # lbf in s^2 / rad
K_WHEEL = 40.0  # lbf in / rad: the shaft from the load to the flywheel

KIND_MODULE = '''
"""Two kinds of a package outside geartrain: a flywheel body whose input plays the
torque role, and a torsional mount to ground in a label family of its own."""

from geartrain.components import Field, FileForm, Kind, Param, Report


def _wheel(s):
    return s.p["J"] * s.v["theta"] ** 2 / 2, 0, 0, s.u["moment"] * s.q["theta"]


FLYWHEEL = Kind(
    name="{prefix}flywheel",
    fields=(Field("inertia", dim="moment of inertia", rule="massless"),),
    coords=("theta",),
    params={{"J": Param("inertia")}},
    inputs={{"moment": None}},
    roles={{"moment": "torque"}},
    energies=_wheel,
    file=FileForm("{prefix}flywheels"),
    draw_shape="square",
    plural="flywheels",
)


def _twist(s):
    return {{"twist": s.end(0)["theta"] - s.end(1)["theta"]}}


def _mount(s):
    # the mount's load work is written through its deflection: it must act
    return 0, s.p["k"] * s.d["twist"] ** 2 / 2, 0, s.u["preload"] * s.d["twist"]


MOUNT = Kind(
    name="{prefix}mount",
    fields=(
        Field("stiffness", dim="torque/angle", symbol=("k_x", "k_{{x,%s}}")),
        Field("preload", 0.0, "any", "torque"),
    ),
    ends=("body", "to"),
    coords=(("theta",), ("theta",)),
    ground_end=1,
    params={{"k": Param("stiffness")}},
    inputs={{"preload": "preload"}},
    deflections=_twist,
    energies=_mount,
    reports={{"{prefix}mount_torque": {{None: Report("twist", dim="torque")}}}},
    family="mount",
    file=FileForm("{prefix}mounts", ends=("body", "to"), required_ends=1),
    plural="mounts",
)

KINDS = [FLYWHEEL, MOUNT]
'''


def distribution(root, name, modules, entry_points):
    """A distribution as pip installs one: its modules, and ``NAME-0.1.dist-info`` with
    METADATA and entry_points.txt, in ``root``."""
    for module, text in modules.items():
        (root / f"{module}.py").write_text(text)
    info = root / f"{name}-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text(f"Metadata-Version: 2.1\nName: {name}\nVersion: 0.1\n")
    lines = "".join(f"{ep} = {target}\n" for ep, target in entry_points.items())
    (info / "entry_points.txt").write_text(f"[geartrain.kinds]\n{lines}")
    return root


@pytest.fixture
def installed(tmp_path, monkeypatch):
    """The distribution ``gt_mounts`` on sys.path, discovered; its kinds removed after."""
    module = KIND_MODULE.format(prefix="")
    distribution(tmp_path, "gt_mounts", {"gt_mounts": module}, {"mounts": "gt_mounts:KINDS"})
    monkeypatch.syspath_prepend(str(tmp_path))
    added = load_installed(rescan=True)
    yield tmp_path, added
    for k in added:
        unregister(k.name)
    sys.modules.pop("gt_mounts", None)


def mounted(train=None):
    """Model A with a flywheel on a shaft from its load, the load held by a mount."""
    t = gt.models.model_a() if train is None else train
    t.add_body("flywheel", "wheel", inertia=J_WHEEL)
    t.add_shaft("load", "wheel", stiffness=K_WHEEL)
    t.add_element("mount", "load", stiffness=K_MOUNT)
    return t


def built_in():
    """The same physics from built-in kinds: an inertia and a shaft to ground."""
    t = gt.models.model_a()
    t.add_inertia("wheel", inertia=J_WHEEL)
    t.add_shaft("load", "wheel", stiffness=K_WHEEL)
    t.add_shaft("load", stiffness=K_MOUNT)
    return t


def test_entry_point_kinds_register_after_the_built_in_ones(installed):
    _, added = installed
    assert [k.name for k in added] == ["flywheel", "mount"]
    names = list(KINDS)
    assert names[-2:] == ["flywheel", "mount"] and names.index("torsion") < names.index("mount")
    assert load_installed(rescan=True) == []  # each entry point loads once


def test_a_train_file_with_installed_kinds_round_trips(installed, tmp_path):
    t = mounted()
    path = tmp_path / "mounted.toml"
    gt.save(t, path)
    text = path.read_text()
    assert "[flywheels.wheel]" in text and "[[mounts]]" in text
    back = gt.load(path)
    assert list(back.graph.nodes(data=True)) == list(t.graph.nodes(data=True))
    assert list(back.graph.edges(keys=True, data=True)) == list(t.graph.edges(keys=True, data=True))
    np.testing.assert_array_equal(back.modes().omega2, t.modes().omega2)
    # and the physics is that of the built-in equivalent
    np.testing.assert_allclose(t.modes().frequencies_hz, built_in().modes().frequencies_hz, 1e-12)


def test_the_cli_runs_a_train_file_with_installed_kinds(installed, tmp_path):
    """A new process finds the distribution through PYTHONPATH alone."""
    path = tmp_path / "mounted.toml"
    gt.save(mounted(), path)
    env = dict(os.environ, PYTHONPATH=str(tmp_path))
    cli = [sys.executable, "-m", "geartrain"]
    run = subprocess.run(
        cli + ["modes", str(path), "--json"], env=env, capture_output=True, text=True, cwd=tmp_path
    )
    assert run.returncode == 0, run.stderr
    out = json.loads(run.stdout)
    np.testing.assert_allclose(out["frequencies_hz"], built_in().modes().frequencies_hz, 1e-9)
    assert any(lb.startswith("mount, mount load-ground") for lb in out["labels"])
    # the FRF: the mount's torque is the torque of the built-in train's shaft to ground
    reference = tmp_path / "built_in.toml"
    gt.save(built_in(), reference)
    frf = [
        subprocess.run(
            cli + ["frf", str(p), "--json", "--points", "120"],
            env=env,
            capture_output=True,
            text=True,
            cwd=tmp_path,
        )
        for p in (path, reference)
    ]
    assert [r.returncode for r in frf] == [0, 0], frf[0].stderr + frf[1].stderr
    mine, theirs = (json.loads(r.stdout) for r in frf)
    torque = np.array(mine["mount_torque"]["load-ground"])
    assert torque.max() > 0
    np.testing.assert_allclose(torque, theirs["shaft_torque"]["load=ground"], rtol=1e-9)
    assert mine["units"]["mount_torque"] == theirs["units"]["shaft_torque"]
    # without the distribution on the path the file names a kind nobody declares
    bare = dict(os.environ)
    bare.pop("PYTHONPATH", None)
    run = subprocess.run(
        cli + ["modes", str(path)], env=bare, capture_output=True, text=True, cwd=tmp_path.parent
    )
    assert run.returncode == 2 and run.stderr.startswith("geartrain: error:")
    assert "flywheels" in run.stderr


def test_installed_kinds_label_excite_and_report(installed):
    t = mounted()
    # the mount's own family names the mode where it strains most
    labels = label_modes(t)
    assert labels[0].family == "mount" and labels[0].text == "mount, mount load-ground"
    assert labels[0].element == "load-ground"
    # the flywheel's input plays the torque role: Excitation(torque=...) drives it, as
    # it drives the built-in inertia
    quiet = dict(ste=False, friction=False)
    grid = (10, 20000, 200)
    r = gt.frf(t, grid, excitation=gt.Excitation(torque={"wheel": 0.3}, **quiet))
    ref = gt.frf(built_in(), grid, excitation=gt.Excitation(torque={"wheel": 0.3}, **quiet))
    peak = np.abs(ref.values).max()
    assert peak > 0
    torque, ref_torque = r.output("mount_torque", "load-ground"), ref.shaft_torque("load=ground")
    np.testing.assert_allclose(torque, ref_torque, rtol=1e-9)
    # the mount's preload, written as work on its deflection, is a torque on the load
    t.set("load-ground", "preload", 0.3)
    r = gt.frf(t, grid, excitation=gt.Excitation(**quiet))
    ref = gt.frf(built_in(), grid, excitation=gt.Excitation(torque={"load": 0.3}, **quiet))
    np.testing.assert_allclose(r.output("mount_torque", "load-ground"),
                               ref.shaft_torque("load=ground"), rtol=1e-9)  # fmt: skip


def test_register_kind_from_python_is_the_same_door(tmp_path, monkeypatch):
    module = KIND_MODULE.format(prefix="py_")
    (tmp_path / "gt_py_mounts.py").write_text(module)
    monkeypatch.syspath_prepend(str(tmp_path))
    import gt_py_mounts

    try:
        for k in gt_py_mounts.KINDS:
            assert gt.register_kind(k) is k
        t = gt.models.model_a()
        t.add_element("py_mount", "load", stiffness=K_MOUNT)
        back = gt.loads(gt.dumps(t))
        np.testing.assert_array_equal(back.modes().omega2, t.modes().omega2)
        with pytest.raises(gt.KindError, match="'py_mount' is already registered"):
            gt.register_kind(gt_py_mounts.MOUNT)
        with pytest.raises(gt.GearTrainError, match="register_kind.. takes a Kind"):
            gt.register_kind({"name": "x"})
    finally:
        for k in gt_py_mounts.KINDS:
            unregister(k.name)
        sys.modules.pop("gt_py_mounts", None)


BAD = {
    "broken": ("gt_broken", "import not_a_module_anywhere\n", "gt_broken:KIND"),
    "nokind": ("gt_nokind", "KIND = {'name': 'nokind'}\n", "gt_nokind:KIND"),
    "taken": (
        "gt_taken",
        "import dataclasses\nfrom geartrain.components import KINDS\n"
        "KIND = dataclasses.replace(KINDS['shaft'], file=None, reports={})\n",
        "gt_taken:KIND",
    ),
    "half": (  # a good kind beside a bad one: the entry point's kinds join together or not
        "gt_half",
        "import dataclasses\nfrom geartrain.components import KINDS\n"
        "shaft = dataclasses.replace(KINDS['shaft'], file=None, reports={})\n"
        "BOTH = [dataclasses.replace(shaft, name='half_good'), shaft]\n",
        "gt_half:BOTH",
    ),
    "fieldless": (
        "gt_fieldless",
        "from geartrain.components import Kind\nKIND = Kind(name='fieldless')\n",
        "gt_fieldless:KIND",
    ),
    "unfinished": (
        "gt_unfinished",
        "from geartrain.components import Field, Kind\n"
        "KIND = Kind(name='unfinished', fields=(Field('mass', rule='massless'),), "
        "coords=('theta',))\n",
        "gt_unfinished:KIND",
    ),
}


@pytest.mark.parametrize(
    "case, fragment",
    [
        ("broken", "failed to import: ModuleNotFoundError: No module named 'not_a_module"),
        ("nokind", "names dict {'name': 'nokind'}, not a component Kind"),
        ("taken", "component kind 'shaft' is already registered (built in)"),
        ("half", "component kind 'shaft' is already registered (built in)"),
        ("fieldless", "failed to import: TypeError"),
        ("unfinished", "component kind 'unfinished': energies and deflections must be"),
    ],
)
def test_a_bad_entry_point_is_named(case, fragment, tmp_path, monkeypatch):
    module, text, target = BAD[case]
    distribution(tmp_path, f"{module}_dist", {module: text}, {f"ep_{case}": target})
    monkeypatch.syspath_prepend(str(tmp_path))
    before = list(KINDS)
    try:
        with pytest.raises(gt.KindError) as info:
            load_installed(rescan=True)
    finally:
        sys.modules.pop(module, None)
    message = str(info.value)
    assert f"entry point 'ep_{case}' = '{target}' of group 'geartrain.kinds'" in message
    assert f"(distribution {module}_dist 0.1)" in message and fragment in message
    assert list(KINDS) == before  # nothing half-registered


def test_a_bad_entry_point_stops_the_cli_with_its_name(tmp_path):
    module, text, target = BAD["broken"]
    distribution(tmp_path, "gt_broken_dist", {module: text}, {"ep_broken": target})
    env = dict(os.environ, PYTHONPATH=str(tmp_path))
    run = subprocess.run(
        [sys.executable, "-m", "geartrain", "modes", "model-a"],
        env=env,
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert run.returncode == 2, run.stderr
    assert run.stderr.startswith("geartrain: error: entry point 'ep_broken'")
    assert "Traceback" not in run.stderr
    # and importing geartrain still works: the package scans no entry point at import
    probe = "import geartrain.components as c; print(c._installed.pending)"
    run = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True, text=True)
    assert run.returncode == 0 and run.stdout.strip() == "True"


def test_installed_kinds_in_the_symbolic_model_drawings_and_studies(installed, tmp_path):
    from geartrain.numeric.symbolic import symbolic_model
    from geartrain.views.drawing import plot_topology

    t = mounted()
    m = symbolic_model(t)
    k = m.symbol("load-ground", "stiffness")
    assert str(k) == "k_x[load-ground]" and m.values[k] == K_MOUNT
    np.testing.assert_allclose(m.numeric()["K"], t.assemble().K, rtol=1e-14)
    np.testing.assert_allclose(m.numeric()["M"], t.assemble().M, rtol=1e-14)
    plot_topology(t, path=tmp_path / "topology.png")
    assert (tmp_path / "topology.png").stat().st_size > 5_000
    # a study varies the installed kind's field as it would a built-in one's
    cases = {"soft": {("load-ground", "stiffness"): 1.0}, "stiff": {("wheel", "inertia"): 5e-3}}
    result = gt.Study(t, cases).run((10, 20000, 100))
    for name, changes in cases.items():
        single = t.copy()
        for (component, fieldname), value in changes.items():
            single.set(component, fieldname, value)
        i = result.names.index(name)
        np.testing.assert_allclose(
            result.frequencies_hz[i], single.modes().frequencies_hz, rtol=1e-12, atol=1e-9
        )
