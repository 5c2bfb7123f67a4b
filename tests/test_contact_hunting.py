"""Hunting orders (issue 24, the chain's gaps, item 2): pitch deviations make the STE
repeat over the hunting cycle ``L = lcm(z_1, z_2)`` mesh cycles, with lines at the
hunting orders ``q / L`` of the mesh frequency. A mesh's ``ste = { model = "contact"
}`` keeps them (``ste_hunting``), the FRF and the run-up take them as
``Fraction(q, L)`` orders, contact_study returns them per variant; the periodic state
and the simulation take them (tests/test_hunting_time.py)."""

from fractions import Fraction

import numpy as np
import pytest
from test_contact_chain import TRAIN

import geartrain as gt
from geartrain.errors import GearTrainWarning

MESH = "pinion-wheel"
E = 4e-6  # one displaced pinion tooth: f_pt = [e, -e, 0, ...], F_p = [e, 0, 0, ...]
L = 50  # lcm(25, 50)
POSITIONS = 32


def _displaced(orders: int = POSITIONS // 2):
    pitch = ", ".join(["4e-6", "-4e-6"] + ["0.0"] * 23)
    src = TRAIN.replace(
        'flank = { tip_relief = "8 um", tip_relief_diameter = "77 mm" }',
        f"flank = {{ pitch_deviations = [{pitch}] }}",
    ).replace(
        'ste = { model = "contact", torque = "150 N m" }',
        f'ste = {{ model = "contact", torque = "150 N m", positions = {POSITIONS}, '
        f"orders = {orders} }}",
    )
    return gt.loads(src.replace('variation = { model = "contact" }\n', ""))


@pytest.fixture(scope="module")
def train():
    return _displaced()


def test_hunting_series_keeps_every_line_and_parseval_holds(train):
    g = train.element(MESH).attrs["geometry"]
    hunt = g["ste_hunting"]
    assert hunt["cycles"] == L
    a = np.array(hunt["amplitude"])
    assert len(a) == POSITIONS * L // 2  # every line up to Nyquist
    te = gt.contact(train, MESH, "150 N m", positions=POSITIONS)
    assert te.cycles == L
    np.testing.assert_allclose(a, te.amplitude, rtol=1e-13)
    # Parseval over the hunting cycle (the Nyquist line, its own conjugate, counts A^2)
    x = te.ste - te.ste.mean()
    energy = np.sum(a[:-1] ** 2) / 2 + a[-1] ** 2
    assert energy == pytest.approx(np.mean(x**2), rel=1e-10)
    # the hunting orders carry energy of their own: not only the mesh orders
    off = np.arange(1, len(a) + 1) % L != 0
    assert np.sum(a[off] ** 2) > 1e-3 * np.sum(a**2)
    # the mesh orders are the lines q = h L, as a mesh order table
    mesh = np.array(g["ste_orders"]["amplitude"])
    np.testing.assert_allclose(mesh, a[L - 1 :: L][: len(mesh)], rtol=0, atol=0)
    assert mesh[0] == pytest.approx(te.harmonic(1), rel=1e-13)


def test_frf_at_a_hunting_order_is_the_ste_line_there(train):
    """Second method: the FRF at hunting order q / L equals the FRF to a flat STE of
    the line's complex amplitude (the response is linear in the STE)."""
    hunt = train.element(MESH).attrs["geometry"]["ste_hunting"]
    freqs = np.array([40.0, 300.0, 900.0])
    for q in (1, 7, 63):
        c = hunt["amplitude"][q - 1] * np.exp(-1j * np.radians(hunt["phase"][q - 1]))
        a = gt.frf(train, freqs, damping=0.03, excitation=gt.Excitation(harmonic=Fraction(q, L)))
        flat = gt.Excitation(ste={MESH: lambda f, c=c: c + 0 * f})
        b = gt.frf(train, freqs, damping=0.03, excitation=flat)
        np.testing.assert_allclose(a.values, b.values, rtol=1e-12, atol=0)
        assert np.abs(a.mesh_force(MESH)).max() > 0
    # a mesh order given as a Fraction is the mesh order
    assert gt.Excitation(harmonic=Fraction(2, 1)).harmonic == 2
    # a flat ste has no hunting lines
    plain = gt.loads(TRAIN.replace('variation = { model = "contact" }\n', "").replace(
        'ste = { model = "contact", torque = "150 N m" }', "ste = 1e-6"))  # fmt: skip
    with pytest.warns(GearTrainWarning, match="no excitation acts"):
        gt.frf(plain, freqs, damping=0.03, excitation=gt.Excitation(harmonic=Fraction(1, L)))


def test_runup_at_a_hunting_order_is_the_frf_at_that_frequency(train):
    # one displaced pinion tooth repeats every 25 mesh cycles: the lines q/50 of odd q
    # are the contact FFT's rounding, no line (tests/test_cli_hunting_orders.py)
    orders = (Fraction(2, L), Fraction(6, L), 1)
    rpm = np.array([600.0, 1500.0, 2400.0])
    r = gt.runup(train, input="motor", rpm=rpm, orders=orders, damping=0.03)
    fm = rpm / 60 * 25  # the pinion turns with the motor
    names = {c.name for c in r.components}
    assert {"1/25x mesh pinion-wheel", "3/25x mesh pinion-wheel", "1x mesh pinion-wheel"} <= names
    for k in orders:
        comp = next(c for c in r.components if c.order == k)
        np.testing.assert_allclose(comp.frequency_hz, float(k) * fm, rtol=1e-12)
        want = gt.frf(train, float(k) * fm, damping=0.03, excitation=gt.Excitation(harmonic=k))
        np.testing.assert_allclose(comp.mesh_force[MESH], np.abs(want.mesh_force(MESH)), rtol=1e-10)
        assert comp.mesh_force[MESH].max() > 0
    d = r.to_dict()  # plain data: a hunting order is named "q/L"
    assert d["orders"] == ["1/25", "3/25", 1] and "1/25" in d["mesh_force"][MESH]


def test_orders_zero_keeps_no_hunting_lines():
    # orders = 0 keeps no STE lines: the loaded stiffness only (the time-domain
    # analyses take the hunting lines since: tests/test_hunting_time.py)
    quiet = _displaced(orders=0)
    assert "ste_hunting" not in quiet.element(MESH).attrs["geometry"]


def test_contact_study_returns_the_hunting_orders_per_variant():
    t = gt.loads(TRAIN)
    pitch = [E, -E] + [0.0] * 23
    grid = {"pinion": {"pitch_deviations": [pitch, [0.0] * 25], "tip_relief": ["8 um"]}}
    s = gt.contact_study(t, MESH, 150.0, grid, positions=POSITIONS)
    assert s.cycles == L and s.amplitude.shape == (2, POSITIONS * L // 2)
    np.testing.assert_allclose(s.orders, np.arange(1, POSITIONS * L // 2 + 1) / L)
    for i, variant in enumerate(s.variants):  # second method: one analysis per variant
        flank = {**t.design_data("pinion")["flank"], **variant["pinion"]}
        te = gt.contact(t, MESH, 150.0, positions=POSITIONS, flank={"pinion": flank})
        lines = te.amplitude if te.cycles == L else None
        if lines is None:  # uniform spacing: one mesh cycle, mesh orders only
            off = np.arange(1, s.amplitude.shape[1] + 1) % L != 0
            assert np.abs(s.amplitude[i, off]).max() <= 1e-9 * s.amplitude[i].max()
            np.testing.assert_allclose(s.amplitude[i, L - 1 :: L][:3], te.amplitude[:3], rtol=1e-9)
        else:
            np.testing.assert_allclose(s.amplitude[i], lines, rtol=1e-9, atol=1e-12 * lines.max())
        np.testing.assert_allclose(s.harmonics[i], [te.harmonic(h) for h in (1, 2, 3)], rtol=1e-9)
    assert s.mesh == MESH
    d = s.to_dict()
    assert d["mesh"] == MESH and d["cycles"] == L
    assert len(d["hunting"]) == 2 and "0.02" in d["hunting"][0]


def test_campbell_draws_a_hunting_line(train):
    c = gt.campbell(train, input="motor", rpm=gt.Sweep(0, 30000, 61), orders=(Fraction(1, L), 1))
    one = next(ln for ln in c.lines if ln.name == "1x mesh pinion-wheel")
    hunt = next(ln for ln in c.lines if ln.name == "1/50x mesh pinion-wheel")
    assert hunt.slope == pytest.approx(one.slope / L, rel=1e-15) and hunt.order == 1 / L
    assert one.slope == pytest.approx(25 / 60, rel=1e-12)  # the pinion turns with the motor
    modes = train.modes().frequencies_hz
    mine = [x for x in c.crossings if x.line == hunt.name]
    assert mine  # at 30000 rpm the line reaches 250 Hz: past the first mode (206 Hz)
    for x in mine:
        assert x.frequency_hz == pytest.approx(hunt.slope * x.rpm, rel=1e-9)
        assert np.min(np.abs(modes - x.frequency_hz)) <= 1e-9 * x.frequency_hz
