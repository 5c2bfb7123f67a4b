"""Forced response: two methods against each other, closed forms and physical laws."""

import math

import numpy as np
import pytest
from compare import kind_scaled_error
from randomtrains import random_train
from test_assembly import branch_train

import geartrain as gt
from geartrain.numeric.assembly import assemble
from geartrain.numeric.channels import build_channels

F_GRID = (10, 20000, 400)


def _scaled(r, factor):
    return gt.Response(r.frequency_hz, r.outputs, r.values * factor, r.info)


def _negligible(x, scale):
    return np.abs(x).max() <= 1e-10 * scale


@pytest.mark.parametrize("build", [gt.models.model_a, gt.models.model_b, gt.models.model_c])
def test_modal_equals_direct_on_thesis_models(build):
    t = build()
    r1 = gt.frf(t, F_GRID, method="modal")
    r2 = gt.frf(t, F_GRID, method="direct")
    assert r1.info["method"] == "modal" and r2.info["method"] == "direct"
    assert kind_scaled_error(r1, r2) < 1e-8


@pytest.mark.parametrize("seed", range(12))
@pytest.mark.parametrize("damping", [gt.ModalDamping(0.03), gt.RayleighDamping(5.0, 2e-6)])
def test_modal_equals_direct_on_random_trains(seed, damping):
    t = random_train(seed)
    exc = gt.Excitation(torque={"motor": 1.0})
    r1 = gt.frf(t, F_GRID, damping=damping, excitation=exc, method="modal")
    r2 = gt.frf(t, F_GRID, damping=damping, excitation=exc, method="direct")
    assert kind_scaled_error(r1, r2) < 1e-8


@pytest.mark.parametrize("block", [50, 1000, 10**9])
def test_modal_sum_blocking_does_not_change_the_result(monkeypatch, block):
    # the sweep is cut into blocks of cases, or of frequencies when one case is large;
    # every cut must give the unblocked sum, and the direct solve
    import geartrain.analysis.harmonic as response

    t = gt.models.model_c()
    study = gt.Study(t, {"I": {}, "II": {"bearing_scale": 0.8}, "III": {"zeta": 0.05}})
    whole = study.run(F_GRID).response
    monkeypatch.setattr(response, "MODAL_BLOCK", block)
    cut = study.run(F_GRID).response
    for i in range(3):
        assert kind_scaled_error(cut.case(i), whole.case(i)) < 1e-13
    one = gt.frf(t, F_GRID, method="modal")
    assert kind_scaled_error(one, gt.frf(t, F_GRID, method="direct")) < 1e-8


def test_auto_picks_direct_for_non_proportional_element_damping():
    t = gt.models.model_c()
    gt.set_damping_ratio(t, "p1-g1", 0.05)
    r = gt.frf(t, F_GRID, damping="element")
    assert r.info["method"] == "direct"
    with pytest.raises(gt.ParameterError, match="proportional"):
        gt.frf(t, F_GRID, damping="element", method="modal")


@pytest.mark.parametrize("seed", range(6))
def test_reciprocity(seed):
    """Torque at a -> rotation at b equals torque at b -> rotation at a; likewise
    STE of mesh 1 -> DTE of mesh 2 over k1 equals the converse over k2."""
    t = random_train(seed)
    f = np.geomspace(10, 20000, 50)
    ra = gt.frf(t, f, excitation=gt.Excitation(ste=False, friction=False, torque={"motor": 1.0}))
    rb = gt.frf(t, f, excitation=gt.Excitation(ste=False, friction=False, torque={"load": 1.0}))
    np.testing.assert_allclose(
        ra.displacement("load.theta"), rb.displacement("motor.theta"), rtol=1e-9, atol=0
    )
    meshes = list(t.iter_meshes())
    if len(meshes) >= 2:
        (_, _, m1), (_, _, m2) = meshes[:2]
        n1, n2 = m1["name"], m2["name"]
        kw = dict(method="modal")
        only = lambda n: gt.Excitation(ste={m: float(m == n) for m in t.meshes}, friction=False)  # noqa: E731
        r1 = gt.frf(t, f, excitation=only(n1), **kw)
        r2 = gt.frf(t, f, excitation=only(n2), **kw)
        np.testing.assert_allclose(
            r1.dte(n2) / m1["stiffness"], r2.dte(n1) / m2["stiffness"], rtol=1e-8
        )


def test_static_limit_equals_static_solution():
    t = branch_train()  # rotation clamped to ground through load2
    for m in t.meshes:
        t.set(m, "ste", 2e-5)
    r = gt.frf(t, np.array([1e-7]), damping=0.02, excitation=gt.Excitation(friction=False))
    s = assemble(t)
    ch = build_channels(s.groups, s.dofs)
    u = np.array([2e-5 if (e, inp) == ("mesh", "ste") else 0.0 for e, _, inp in ch.inputs])
    q = np.linalg.solve(s.K, ch.G @ u)
    for i, d in enumerate(s.dofs):
        assert r.displacement(d)[0].real == pytest.approx(q[i], abs=1e-9 * np.abs(q).max())


def test_undamped_single_dof_closed_form():
    t = gt.GearTrain()
    t.add_inertia("disk", inertia=0.02)
    t.add_shaft("disk", stiffness=800.0)  # clamped: w_n = 200 rad/s
    f = np.array([1.0, 10.0, 30.0, 50.0, 100.0])
    with pytest.warns(gt.GearTrainWarning, match="no gears"):
        r = gt.frf(t, f, damping=0.0, excitation=gt.Excitation(torque={"disk": 3.0}))
    w = 2 * np.pi * f
    np.testing.assert_allclose(
        r.displacement("disk.theta"), 3.0 / (800.0 - w**2 * 0.02), rtol=1e-12
    )
    np.testing.assert_allclose(
        r.shaft_torque("disk=ground"), 800 * 3.0 / (800.0 - w**2 * 0.02), rtol=1e-12
    )


@pytest.mark.parametrize("seed", range(6))
def test_dynamic_equilibrium_of_every_gear_under_element_damping(seed):
    """-w^2 M q + element forces (bearing, mesh, shaft, from the recovered outputs) =
    applied loads, DOF by DOF, to 1e-9 of the largest term."""
    t = random_train(seed)
    for m in t.meshes:
        gt.set_damping_ratio(t, m, 0.04)
        t.set(m, "arm_driver", 0.01)
        t.set(m, "arm_driven", -0.02)
    for g in t.gears:
        if isinstance(t.support(g), dict):
            gt.set_damping_ratio(t, g, 0.02)
    for s_ in t.shafts:
        t.set(s_, "damping", 0.3)
    f = np.geomspace(10, 20000, 60)
    exc = gt.Excitation(torque={"motor": 2.0})
    r = gt.frf(t, f, damping="element", excitation=exc)
    w2 = (2 * np.pi * f) ** 2
    g = t.graph
    for node in t.bodies:
        d = g.nodes[node]
        for coord in t.coords(node):
            mass = d["mass"] if coord in "xy" else d["inertia"]
            terms = [-w2 * mass * r.displacement(f"{node}.{coord}")]
            applied = np.zeros_like(f, dtype=complex)
            if coord == "theta" and node == "motor":
                applied += 2.0
            if coord in "xy" and isinstance(t.support(node), dict):
                terms.append(r.bearing_force(node, coord))
            for a, b, e in t.iter_meshes():
                if node not in (a, b):
                    continue
                psi = math.radians(e["angle"])
                sign = 1.0 if node == a else -1.0
                fm = r.mesh_force(e["name"])
                ff = e["friction"] * e["stiffness"] * e["ste"]
                if coord == "x":
                    terms.append(sign * math.cos(psi) * fm)
                    applied += -sign * math.sin(psi) * ff
                elif coord == "y":
                    terms.append(sign * math.sin(psi) * fm)
                    applied += sign * math.cos(psi) * ff
                else:
                    radius = g.nodes[node]["base_radius"]
                    terms.append(radius * fm)
                    applied += ff * (e["arm_driver"] if node == a else e["arm_driven"])
            for a, b, e in t.iter_shafts():
                if coord == "theta" and node in (a, b):
                    terms.append((1.0 if node == a else -1.0) * r.shaft_torque(e["name"]))
            residual = sum(terms) - applied
            scale = max(np.abs(x).max() for x in terms + [applied])
            assert np.abs(residual).max() <= 1e-9 * scale, f"{node}.{coord}"


@pytest.mark.parametrize("build", [gt.models.model_a, gt.models.model_b, gt.models.model_c])
def test_ste_alone_excites_only_loa_and_rotation(build):
    t = build()
    r = gt.frf(t, F_GRID, excitation=gt.Excitation.ste_only())
    x_scale = max(np.abs(r.displacement(f"{g}.x")).max() for g in t.gears)
    f_scale = max(np.abs(r.bearing_force(g, "loa")).max() for g in t.gears)
    assert x_scale > 0 and f_scale > 0
    for gear in t.gears:
        assert _negligible(r.displacement(f"{gear}.y"), x_scale)
        assert _negligible(r.bearing_force(gear, "oloa"), f_scale)


@pytest.mark.parametrize("build", [gt.models.model_a, gt.models.model_b, gt.models.model_c])
def test_friction_alone_excites_only_oloa(build):
    t = build()
    r = gt.frf(t, F_GRID, excitation=gt.Excitation.friction_only())
    y_scale = max(np.abs(r.displacement(f"{g}.y")).max() for g in t.gears)
    f_scale = max(np.abs(r.bearing_force(g, "oloa")).max() for g in t.gears)
    assert y_scale > 0 and f_scale > 0
    for node in t.bodies:
        assert _negligible(r.displacement(f"{node}.theta"), y_scale)
    for gear in t.gears:
        assert _negligible(r.displacement(f"{gear}.x"), y_scale)
    for m in t.meshes:
        assert _negligible(r.mesh_force(m), f_scale)


def test_linear_scaling_in_ste_and_friction():
    base = gt.frf(gt.models.model_c(), F_GRID)
    r = gt.frf(gt.models.model_c(ste=3 * 50e-6), F_GRID)
    assert kind_scaled_error(r, _scaled(base, 3)) < 1e-10
    f1 = gt.frf(gt.models.model_c(), F_GRID, excitation=gt.Excitation.friction_only())
    f2 = gt.frf(gt.models.model_c(friction=0.15), F_GRID, excitation=gt.Excitation.friction_only())
    assert kind_scaled_error(f2, _scaled(f1, 5)) < 1e-10


def test_friction_load_readings_for_ste_times_five():
    """Spec Sec. 7 item 4: with F_f = mu k eps the OLOA force scales with eps; with a
    fixed normal load it does not."""
    t1, t5 = gt.models.model_b(), gt.models.model_b(ste=250e-6)
    y1 = gt.frf(t1, F_GRID).bearing_force("p1", "oloa")
    y5 = gt.frf(t5, F_GRID).bearing_force("p1", "oloa")
    np.testing.assert_allclose(np.abs(y5), 5 * np.abs(y1), rtol=1e-10)
    normal = gt.Excitation(friction_load="normal", normal_load=100.0)
    z1 = gt.frf(t1, F_GRID, excitation=normal).bearing_force("p1", "oloa")
    z5 = gt.frf(t5, F_GRID, excitation=normal).bearing_force("p1", "oloa")
    np.testing.assert_allclose(z5, z1, rtol=1e-10)
    # ... while the LOA part still grows fivefold
    x1 = gt.frf(t1, F_GRID, excitation=normal).bearing_force("p1", "loa")
    x5 = gt.frf(t5, F_GRID, excitation=normal).bearing_force("p1", "loa")
    np.testing.assert_allclose(x5, 5 * x1, rtol=1e-10)


@pytest.mark.parametrize("build", [gt.models.model_a, gt.models.model_b, gt.models.model_c])
def test_summed_bearing_force_peaks_sit_at_natural_frequencies(build):
    from scipy.signal import find_peaks

    t = build()
    fn = t.modes().frequencies_hz
    r = gt.frf(t, (100, 20000, 20000))
    s = r.bearing_force_sum()
    peaks, _ = find_peaks(s, prominence=0.01 * s.max())
    assert len(peaks) >= 4
    for fp in r.frequency_hz[peaks]:
        assert np.min(np.abs(fn - fp) / fn.clip(1)) < 0.005, fp


def test_bearing_magnitudes_follow_their_definition():
    # the compiled magnitude loop against numpy's own |.|, for one train and a batch
    t = gt.models.model_c()
    r = gt.frf(t, (10, 20000, 300))
    batch = gt.Study(t, {"I": {}, "II": {"bearing_scale": 1.3}}).run((10, 20000, 300)).response
    for resp in (r, batch):
        total = 0
        for g in resp.components("bearing_force"):
            loa, oloa = resp.bearing_force(g, "loa"), resp.bearing_force(g, "oloa")
            expected = np.sqrt(np.abs(loa) ** 2 + np.abs(oloa) ** 2)
            np.testing.assert_allclose(resp.bearing_force(g), expected, rtol=1e-14, atol=0)
            total = total + expected
        np.testing.assert_allclose(resp.bearing_force_sum(), total, rtol=1e-14, atol=0)
    np.testing.assert_array_equal(batch.case(0).bearing_force_sum(), batch.bearing_force_sum()[0])


def test_frequency_dependent_ste():
    t = gt.models.model_a()
    f = np.geomspace(10, 20000, 100)
    shape = lambda fz: 50e-6 * (1 + fz / 1000)  # noqa: E731
    r = gt.frf(t, f, excitation=gt.Excitation(ste=shape, friction=False))
    r0 = gt.frf(t, f, excitation=gt.Excitation(ste=1.0, friction=False))
    assert kind_scaled_error(r, _scaled(r0, shape(f)[:, None])) < 1e-10


def test_grid_is_log_spaced_and_inclusive():
    f = gt.frequency_grid((10, 20000, 7))
    assert f[0] == 10 and f[-1] == pytest.approx(20000, rel=1e-15)
    np.testing.assert_allclose(np.diff(np.log(f)), np.log(2000) / 6)


@pytest.mark.parametrize(
    "kwargs, error, fragment",
    [
        (dict(damping=-0.1), gt.ParameterError, "damping ratio must be >= 0"),
        (dict(frequencies=(0, 100, 10)), gt.ParameterError, "fmin must be > 0"),
        (dict(frequencies=(100, 10, 10)), gt.ParameterError, "fmax"),
        (dict(frequencies=(10, 100, 1)), gt.ParameterError, "points must be an integer >= 2"),
        (dict(frequencies=[10, -1]), gt.ParameterError, "> 0 Hz"),
        (dict(outputs=["bearing_force:zz"]), gt.TopologyError, "no bearing_force for 'zz'"),
        (dict(outputs=["mesh_force:p1-zz"]), gt.TopologyError, "known: ['p1-g1']"),
        (dict(outputs=["forces"]), gt.ParameterError, "unknown output kind"),
        (dict(excitation=dict(ste=math.nan)), gt.ParameterError, "must be finite"),
        (
            dict(excitation=dict(friction={"p1-g1": math.inf})),
            gt.ParameterError,
            "friction coefficient",
        ),
        (
            dict(excitation=dict(ste={"nope": 1.0})),
            gt.TopologyError,
            "unknown mesh 'nope'",
        ),
        (
            dict(excitation=dict(torque={"nope": 1.0})),
            gt.TopologyError,
            "unknown node 'nope'",
        ),
        (
            dict(excitation=dict(friction_load="normal")),
            gt.ParameterError,
            "needs normal_load",
        ),
        (dict(method="fast"), gt.ParameterError, "method must be"),
    ],
)
def test_bad_frf_input(kwargs, error, fragment):
    kwargs = {"frequencies": (10, 100, 5), **kwargs}
    with pytest.raises(error) as info:
        if "excitation" in kwargs:  # refused when made or when solved, either is fine
            kwargs["excitation"] = gt.Excitation(**kwargs["excitation"])
        gt.frf(gt.models.model_a(), **kwargs)
    assert fragment in str(info.value)


def test_damping_ratio_at_or_above_one_warns():
    with pytest.warns(gt.GearTrainWarning, match=">= 1"):
        gt.frf(gt.models.model_a(), (10, 100, 5), damping=1.0)


def test_response_accessors_name_missing_components():
    r = gt.frf(gt.models.model_a(), (10, 100, 5))
    with pytest.raises(gt.TopologyError, match="available: \\['g1', 'p1'\\]"):
        r.bearing_force("g9")


def test_csv_export(tmp_path):
    r = gt.frf(gt.models.model_b(), (10, 20000, 9))
    path = tmp_path / "r.csv"
    r.to_csv(path)
    rows = path.read_text().splitlines()
    assert len(rows) == 10
    header = rows[0].split(",")
    col = header.index("mesh_force:g1-g2:abs")
    vals = [float(x.split(",")[col]) for x in rows[1:]]
    np.testing.assert_allclose(vals, np.abs(r.mesh_force("g1-g2")), rtol=1e-15)


@pytest.mark.parametrize("seed", range(4))
def test_modal_equals_direct_with_rates_and_frequency_dependent_inputs(seed):
    """Rayleigh damping puts rate terms in loads and outputs; a frequency-dependent STE
    takes the general (non-constant) modal branch."""
    t = random_train(seed)
    exc = gt.Excitation(ste=lambda fz: 1e-5 * (1 + 1j * fz / 5000), torque={"load": 0.5})
    a = gt.HarmonicAnalysis(t, damping=gt.RayleighDamping(3.0, 1e-6))
    r1 = a.response(F_GRID, exc, method="modal")
    r2 = a.response(F_GRID, exc, method="direct")
    assert kind_scaled_error(r1, r2) < 1e-8


def test_source_contributions_superpose_to_the_response():
    """Each input's share (by transfer matrix) sums to the response, and the STE's and
    friction's shares equal the responses to each excitation alone (superposition)."""
    t = gt.models.model_c()
    a = gt.HarmonicAnalysis(t, damping=gt.RayleighDamping(alpha=5.0, beta=1e-6))
    f = (10, 20000, 300)
    r = a.response(f, contributions=True)
    whole = a.response(f)
    scale = np.abs(whole.values).max(axis=0)
    np.testing.assert_allclose(r.values, whole.values, rtol=0, atol=1e-9 * scale.max())
    np.testing.assert_allclose(r.contributions.sum(-1), r.values, rtol=1e-12, atol=0)
    ste = a.response(f, gt.Excitation(ste=True, friction=False))
    fric = a.response(f, gt.Excitation.friction_only())
    i = r.outputs.index(("bearing_force", "p1", "y"))
    by_ste = sum(r.contribution("mesh", m, "ste")[:, i] for m in t.meshes)
    by_friction = sum(r.contribution("mesh", m, "friction_ste")[:, i] for m in t.meshes)
    np.testing.assert_allclose(by_ste, ste.values[:, i], rtol=1e-9, atol=1e-12 * scale[i])
    np.testing.assert_allclose(by_friction, fric.values[:, i], rtol=1e-9, atol=1e-12 * scale[i])


def test_unknown_output_messages_say_what_is_unknown():
    """(Found by the newcomer run.) An unknown kind names the kinds there are; an
    unknown component is not blamed on a part the user did not give."""
    r = gt.frf(gt.models.model_b(), (10, 20000, 20))
    with pytest.raises(gt.TopologyError, match=r"no output kind 'nonsense' \(it has: \['bearing"):
        r.output("nonsense", "p1")
    with pytest.raises(gt.TopologyError) as err:
        r.bearing_force("zz")
    assert "'zz'" in str(err.value) and "part" not in str(err.value)
    assert repr(r).splitlines()[0].endswith("modal>")


def test_a_train_without_bearings_sums_no_bearing_force():
    """A torsional train (no body on a bearing) has no bearing-force outputs: their sum is
    the empty sum, 0 at every frequency (it raised a reshape error), for a single train
    and a batch."""
    from pathlib import Path

    t = gt.load(Path(__file__).resolve().parent.parent / "examples/marine_double_reduction.toml")
    r = gt.frf(t, (10, 1000, 20), outputs=["bearing_force"])
    assert r.components("bearing_force") == []
    np.testing.assert_array_equal(r.bearing_force_sum(), np.zeros(20))
    batch = gt.Study(t, {"a": {"zeta": 0.01}, "b": {"zeta": 0.03}}).run(
        (10, 1000, 20), outputs=["bearing_force"]
    )
    np.testing.assert_array_equal(batch.response.bearing_force_sum(), np.zeros((2, 20)))
