"""Units at the boundary (docs/units.md): presets, values with units, output in another
system.

Independent sources: the exact definitions of the inch (0.0254 m) and of the pound-force
(0.45359237 kg x 9.80665 m/s^2 = 4.4482216152605 N), from which this file builds its own
factor for every dimension (never geartrain's or pint's); and a physical law: natural
frequencies (Hz) do not depend on the units a train is written in.
"""

import json
import math
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import geartrain as gt
from geartrain.cli import main
from geartrain.components import KINDS
from geartrain.model.trainfile import from_dict
from geartrain.numeric.assembly import assemble
from geartrain.quantities import units
from geartrain.quantities import values as quantities
from geartrain.quantities.beams import MATERIAL_KEYS, SECTION_KEYS
from geartrain.thesis.models import BUILTIN

INCH = 0.0254  # m, exact (1959)
LBF = 0.45359237 * 9.80665  # N, exact: the pound mass times standard gravity
EXAMPLES = sorted((Path(__file__).parents[1] / "examples").glob("*.toml"))

#: (length, force) exponents of each dimension (time and radians convert by 1 between
#: the presets): mass = F s^2/L, inertia = F s^2 L, density = F s^2/L^4 ...
EXPONENTS = {
    "length": (1, 0),
    "force": (0, 1),
    "mass": (-1, 1),
    "moment of inertia": (1, 1),
    "torque": (1, 1),
    "force/length": (-1, 1),
    "force*time/length": (-1, 1),
    "torque/angle": (1, 1),
    "torque*time/angle": (1, 1),
    "pressure": (-2, 1),
    "density": (-4, 1),
    "mass*length": (0, 1),  # an unbalance: F s^2
    "angle (degrees)": (0, 0),
    "angle": (0, 0),
    "time": (0, 0),
    "": (0, 0),
    "count": (0, 0),
    "mesh cycles": (0, 0),
}
#: (length, force) of each preset in SI.
PRESET = {"SI": (1.0, 1.0), "m-N-s": (1.0, 1.0), "mm-N-s": (1e-3, 1.0), "in-lbf-s": (INCH, LBF)}
#: SI unit text of each dimension, for values written as strings.
SI_TEXT = {
    "length": "m",
    "force": "N",
    "mass": "kg",
    "moment of inertia": "kg*m^2",
    "torque": "N*m",
    "force/length": "N/m",
    "force*time/length": "N*s/m",
    "torque/angle": "N*m/rad",
    "torque*time/angle": "N*m*s/rad",
    "force/angle": "N/rad",
    "force*time/angle": "N*s/rad",
    "pressure": "Pa",
    "density": "kg/m^3",
    "mass*length": "kg*m",
}


def si_factor(dim: str, system: str) -> float:
    """One unit of ``dim`` in ``system``, in SI: this file's own closed form."""
    a, b = EXPONENTS[dim]
    length, force = PRESET[system]
    return length**a * force**b


# ---------------------------------------------------------------- closed forms
def test_factors_match_the_exact_definitions():
    assert LBF == 4.4482216152605  # the product is exact in decimal; float rounds it once
    assert quantities.factor("length", "in-lbf-s") == INCH
    assert quantities.factor("force", "in-lbf-s") == LBF
    # the mass unit lbf s^2/in = 175.126835... kg
    assert quantities.factor("mass", "in-lbf-s") == pytest.approx(LBF / INCH, rel=1e-15)
    assert LBF / INCH == pytest.approx(175.126835246476, rel=1e-14)
    assert quantities.factor("mass", "mm-N-s") == pytest.approx(1000.0, rel=1e-15)  # t
    assert quantities.factor("moment of inertia", "mm-N-s") == pytest.approx(1e-3, rel=1e-15)
    for system in PRESET:
        for dim in EXPONENTS:
            got = quantities.factor(dim, system)
            assert got == pytest.approx(si_factor(dim, system), rel=1e-15), (dim, system)
        # the same units convert by exactly 1 (bare numbers of an SI train stay as given)
        assert quantities.factor("mass", "SI") == 1.0


def test_every_preset_is_coherent():
    """F = m a in each preset's units: its mass unit is its force unit s^2 per length
    unit, its inertia unit that times length^2 (pint's algebra, not the table)."""
    ureg = quantities.registry()
    for system in units.UNIT_SYSTEMS:
        length = units.unit_of("length", system)
        force = units.unit_of("force", system)
        mass = ureg.Quantity(1.0, units.unit_of("mass", system))
        inertia = ureg.Quantity(1.0, units.unit_of("moment of inertia", system))
        assert mass.to(f"{force}*s^2/{length}").magnitude == pytest.approx(1.0, rel=1e-15)
        assert inertia.to(f"{force}*s^2*{length}").magnitude == pytest.approx(1.0, rel=1e-15)


def test_every_declared_dimension_has_a_unit_in_every_system():
    """Each field, design datum and output of every kind names a dimension the presets
    know, whose unit has the dimensionality of its words (length x force exponents)."""
    ureg = quantities.registry()
    si = {"length": "m", "force": "N", "time": "s", "angle": "rad", "torque": "N*m"}
    dims = {f.dim for k in KINDS.values() for f in k.fields}
    dims |= {r.dim for k in KINDS.values() for parts in k.reports.values() for r in parts.values()}
    dims |= {r.dim for k in KINDS.values() for ps in k.reports_3d.values() for r in ps.values()}

    def leaves(d):  # a table of data may nest tables and lists (a gear's flank)
        if isinstance(d, dict):
            return set().union(*(leaves(x) for x in d.values()))
        if d is None:  # a name or a flag
            return set()
        while isinstance(d, tuple) and len(d) == 1:
            d = d[0]
        if isinstance(d, tuple):  # per-entry dimensions (a bearing's matrix)
            return {x for row in d for x in (row if isinstance(row, tuple) else (row,))}
        return {d}

    for k in KINDS.values():
        for d in (k.design.dims if k.design else {}).values():
            dims |= leaves(d)
    assert dims <= set(units.DIMENSIONS), dims - set(units.DIMENSIONS)
    for dim in dims:
        text = SI_TEXT.get(dim) or si.get(dim, "")
        if dim in ("angle (degrees)",):
            text = "deg"
        words = ureg.parse_units(text).dimensionality if text else {}
        for system in units.UNIT_SYSTEMS:
            unit = units.unit_of(dim, system)
            got = ureg.parse_units(unit).dimensionality if unit else {}
            assert dict(got) == dict(words), (dim, system, unit)


def test_strings_convert_against_closed_forms():
    t = gt.GearTrain("t", units="in-lbf-s")
    t.add_gear("p", mass="3 kg", inertia="0.05 kg m^2", base_radius="30 mm", teeth=20)
    p = t.body("p")
    assert p["mass"] == pytest.approx(3 / (LBF / INCH), rel=1e-15)
    assert p["inertia"] == pytest.approx(0.05 / (LBF * INCH), rel=1e-15)
    assert p["base_radius"] == pytest.approx(30e-3 / INCH, rel=1e-15)
    assert p["teeth"] == 20
    t.add_gear("g", mass=1, inertia=1, base_radius=2)
    t.add_mesh("p", "g", stiffness="4e8 N/m", angle="0.3 rad", ste="25 um")
    m = t.element("p-g").attrs
    assert m["stiffness"] == pytest.approx(4e8 * INCH / LBF, rel=1e-15)
    assert m["angle"] == pytest.approx(0.3 * 180 / math.pi, rel=1e-15)
    assert m["ste"] == pytest.approx(25e-6 / INCH, rel=1e-15)
    t.set("p-g", "angle", "20 deg")
    assert m["angle"] == 20.0
    t.add_gear("b", mass=1, inertia=1, base_radius=1, bearing={"kx": "1 lbf/in", "ky": 2.0})
    t.set("b", "bearing.ky", "175.1268352464764 N/m")  # 1 lbf/in is 175.12683... N/m
    assert t.element("b").attrs["kx"] == 1.0
    assert t.element("b").attrs["ky"] == pytest.approx(1.0, rel=1e-14)


def test_pint_quantities_are_read_in_the_python_api():
    import pint

    other = pint.UnitRegistry()  # not geartrain's registry: converted by its own
    t = gt.GearTrain("t", units="mm-N-s")
    t.add_gear("p", mass=other.Quantity(3.0, "kg"), inertia=1.0, base_radius=other("20 mm"))
    assert t.body("p")["mass"] == pytest.approx(3e-3, rel=1e-15)  # tonnes
    assert t.body("p")["base_radius"] == pytest.approx(20.0, rel=1e-15)
    with pytest.raises(gt.ParameterError, match=r"gear 'q': mass = .*\[length\]"):
        t.add_gear("q", mass=other.Quantity(3.0, "m"), inertia=1.0, base_radius=1.0)


@pytest.mark.parametrize(
    "value, fragment",
    [
        ("3 kg", "gear 'p': base_radius = '3 kg': a unit of [mass]"),
        ("3 furlongs_per_mile", "gear 'p': base_radius = '3 furlongs_per_mile': cannot read"),
        ("3", "gear 'p': base_radius must be a real number, got str '3'"),
        ("3 mm mm", "gear 'p': base_radius = '3 mm mm': a unit of [length] ** 2"),
    ],
)
def test_bad_units_are_named(value, fragment):
    t = gt.GearTrain("t")
    with pytest.raises(gt.ParameterError) as info:
        t.add_gear("p", mass=1.0, inertia=1.0, base_radius=value)
    assert fragment in str(info.value)


def test_tokens_stay_tokens():
    t = gt.GearTrain("t", units="mm-N-s")
    t.add_gear("p", teeth=20, module="3 mm", face_width=40, material="steel", bearing="rigid")
    t.add_gear("g", teeth=41, module=3, face_width="0.04 m", material="bronze", bearing="rigid")
    t.add_mesh("p", "g", stiffness="iso6336")
    assert t.design_data("p")["module"] == t.design_data("g")["module"] == 0.003  # SI
    assert t.design_data("g")["face_width"] == 0.04 and t.design_data("g")["material"] == "bronze"
    # the derived stiffness comes back in N/mm
    s = t.derived("p-g")
    # ISO 6336-1: k = c_gamma_alpha b, N/(mm um) x 40 mm = N/um, 1e3 N/mm
    assert t.element("p-g").attrs["stiffness"] == pytest.approx(
        s["c_gamma_alpha"] * 40 * 1e3, rel=1e-12
    )


def test_unknown_preset_is_an_error_naming_units():
    with pytest.raises(gt.ParameterError, match=r"train 't': units = 'parsec'"):
        gt.GearTrain("t", units="parsec")
    src = 'units = "furlong"\n[inertias.a]\ninertia = 1.0\n'
    with pytest.raises(gt.ParameterError, match=r"<string>: train .*units = 'furlong'"):
        gt.loads(src)
    assert gt.loads("[inertias.a]\ninertia = 1.0\n").units == "SI"  # a new file: SI


# ---------------------------------------------------------------- every existing train
def _trains():
    out = [(p.stem, gt.load(p)) for p in EXAMPLES]
    return out + [(name, build()) for name, build in BUILTIN.items()]


TRAINS = _trains()


def _rewrite(doc: dict, convert) -> dict:
    """Every dimensional field and design datum of a parsed train file through
    ``convert(value, dim)``; names, tokens, counts and ends left alone."""
    inline = {k.file.inline: k for k in KINDS.values() if k.file and k.file.inline}

    def table(k, t):
        fields = {f.name: f.dim for f in k.fields if not f.integer}
        design = k.design.dims if k.design else {}
        for key, x in list(t.items()):
            if key in inline and isinstance(x, dict):
                table(inline[key], x)
            elif key in fields and isinstance(x, float):
                t[key] = convert(x, fields[key])
            elif key in design:
                t[key] = datum(x, design[key])

    def datum(x, dim):
        if isinstance(dim, dict):
            return {k: datum(v, dim.get(k)) for k, v in x.items()} if isinstance(x, dict) else x
        if isinstance(dim, tuple):
            return [datum(v, dim[0]) for v in x]
        return convert(x, dim) if isinstance(x, float) and dim is not None else x

    for k in KINDS.values():
        section = doc.get(k.file.section) if k.file else None
        for t in (section.values() if k.is_body else section) if section else ():
            table(k, t)
    # a beam's tables (geartrain.quantities.beams): its material and its sections
    for beam in doc.get("beams", {}).values():
        material = beam.get("material", {})
        for key, dim in MATERIAL_KEYS.items():
            if isinstance(material.get(key), float):
                material[key] = convert(material[key], dim)
        for sec in beam.get("sections", []):
            for key, dim in SECTION_KEYS.items():
                if isinstance(sec.get(key), float):
                    sec[key] = convert(sec[key], dim)
    return doc


def _flexible(train):
    m = train.modes()
    return m.frequencies_hz[~m.rigid]


@pytest.mark.parametrize("name, train", TRAINS, ids=[n for n, _ in TRAINS])
def test_existing_trains_give_identical_numbers_written_with_units(name, train):
    """Each example and thesis model, its numbers written as strings with its own
    system's units, gives the very same M and K (a unit the system's converts by 1)."""
    doc = tomllib.loads(gt.dumps(train))
    system = train.units

    def same(x, dim):
        unit = units.unit_of(dim, system)
        return f"{x!r} {unit}" if unit and dim != "angle (degrees)" else x

    again = from_dict(_rewrite(doc, same))
    a, b = assemble(train), assemble(again)
    np.testing.assert_array_equal(a.M, b.M)
    np.testing.assert_array_equal(a.K, b.K)
    np.testing.assert_array_equal(train.modes().frequencies_hz, again.modes().frequencies_hz)


@pytest.mark.parametrize("name, train", TRAINS, ids=[n for n, _ in TRAINS])
def test_frequencies_do_not_depend_on_the_units(name, train):
    """Physical law: the same train written in SI numbers, in mm-N-s numbers, in
    in-lbf-s numbers and as SI strings (angles in radians) has the same natural
    frequencies, to 1e-12."""
    f0 = _flexible(train)
    for target in ("SI", "mm-N-s", "in-lbf-s", "strings"):
        doc = tomllib.loads(gt.dumps(train))
        here = train.units
        if target == "strings":

            def convert(x, dim):
                if dim == "angle (degrees)":
                    return f"{math.radians(x)!r} rad"
                if dim not in SI_TEXT:
                    return x
                return f"{x * si_factor(dim, here)!r} {SI_TEXT[dim]}"

        else:
            doc["units"] = target

            def convert(x, dim):
                return x * si_factor(dim, here) / si_factor(dim, target)

        again = from_dict(_rewrite(doc, convert))
        np.testing.assert_allclose(_flexible(again), f0, rtol=1e-12, err_msg=target)


def test_dumps_writes_the_units_and_reloads_design_data_exactly():
    t = gt.GearTrain("mm", units="mm-N-s")
    # the pair of the ISO 6336 contract example (issue 13), in mm
    kw = {"face_width": 45.0, "helix_angle": 12.0}
    t.add_gear("p", teeth=23, module=4, shift=0.2, position=[0, 0], **kw)
    t.add_gear("g", teeth=61, module="4 mm", shift=-0.1, position=["172 mm", 0], **kw)
    t.add_mesh("p", "g", stiffness="iso6336", center_distance=172)
    text = gt.dumps(t)
    assert 'units = "mm-N-s"' in text and "module = 4.0" in text
    again = gt.loads(text)
    for n in ("p", "g", "p-g"):
        assert again.design_data(n) == t.design_data(n)
        assert again.derived(n) == t.derived(n)
    assert gt.dumps(again) == text


# ---------------------------------------------------------------- fuzz
LENGTHS = {"m": 1.0, "mm": 1e-3, "cm": 1e-2, "in": INCH, "ft": 12 * INCH, "um": 1e-6}
MASSES = {"kg": 1.0, "g": 1e-3, "t": 1e3, "lb": 0.45359237}
FORCES = {"N": 1.0, "kN": 1e3, "lbf": LBF}
TIMES = {"s": 1.0, "ms": 1e-3}
ANGLES = {"rad": 1.0, "deg": math.pi / 180}


def _unit(rng, dim):
    """A random unit of ``dim`` and its SI factor (this file's own)."""

    def pick(table):
        k = rng.choice(sorted(table))
        return k, table[k]

    (L, fl), (M, fm), (F, ff), (T, ft), (A, fa) = (
        pick(t) for t in (LENGTHS, MASSES, FORCES, TIMES, ANGLES)
    )
    return {
        "length": (L, fl),
        "mass": (M, fm),
        "moment of inertia": (f"{M}*{L}^2", fm * fl**2),
        "force/length": (f"{F}/{L}", ff / fl),
        "force*time/length": (f"{F}*{T}/{L}", ff * ft / fl),
        "torque/angle": (f"{F}*{L}/{A}", ff * fl / fa),
        "torque*time/angle": (f"{F}*{L}*{T}/{A}", ff * fl * ft / fa),
        "angle (degrees)": (A, fa * 180 / math.pi),
    }[dim]


def _fuzz_train(system, value):
    """A geared pair on bearings, driven through a shaft; ``value(comp, field, si)`` is
    what is given for each field (its SI value ``si``)."""
    t = gt.GearTrain("fuzz", units=system)
    v = value
    t.add_inertia("motor", inertia=v("motor", "inertia", 2e-3))
    for n, (m, J, r) in {"p": (1.2, 6e-4, 0.03), "g": (3.5, 9e-3, 0.07)}.items():
        bearing = {
            "kx": v(n, "bearing.kx", 3e8),
            "ky": v(n, "bearing.ky", 2e8),
            "cx": v(n, "bearing.cx", 150.0),
        }
        t.add_gear(
            n,
            mass=v(n, "mass", m),
            inertia=v(n, "inertia", J),
            base_radius=v(n, "base_radius", r),
            bearing=bearing,
        )
    t.add_mesh(
        "p",
        "g",
        stiffness=v("p-g", "stiffness", 4e8),
        angle=v("p-g", "angle", 15.0),
        ste=v("p-g", "ste", 2e-5),
        damping=v("p-g", "damping", 300.0),
        arm_driver=v("p-g", "arm_driver", 0.004),
    )
    t.add_shaft("motor", "p", name="motor-p", stiffness=v("motor-p", "stiffness", 4e4))
    return t


DIM_OF = {
    "inertia": "moment of inertia",
    "mass": "mass",
    "base_radius": "length",
    "bearing.kx": "force/length",
    "bearing.ky": "force/length",
    "bearing.cx": "force*time/length",
    "angle": "angle (degrees)",
    "ste": "length",
    "damping": "force*time/length",
    "arm_driver": "length",
}


def _dim(comp, field):
    if comp == "motor-p":
        return "torque/angle"
    return "force/length" if field == "stiffness" else DIM_OF[field]


@pytest.mark.parametrize("seed", range(8))
def test_fuzz_random_units_give_the_same_train(seed):
    rng = np.random.default_rng(seed)
    reference = _fuzz_train("SI", lambda c, f, x: x)
    system = str(rng.choice(sorted(PRESET)))
    written = {}

    def value(comp, field, si):
        unit, factor = _unit(rng, _dim(comp, field))
        if field == "angle" and unit == "deg":  # degrees: the SI value is degrees
            return f"{si!r} deg"
        if field == "angle":
            return f"{math.radians(si)!r} rad"
        written[(comp, field)] = si
        return f"{si / factor!r} {unit}"

    t = _fuzz_train(system, value)
    np.testing.assert_allclose(_flexible(t), _flexible(reference), rtol=1e-12)
    for (comp, field), si in written.items():  # every stored value, in the system
        name = field.split(".")[-1]
        if field.startswith("bearing."):
            attrs = t.element(comp).attrs  # the inline bearing is named after its gear
        else:
            attrs = t.body(comp) if comp in t.bodies else t.element(comp).attrs
        stored = attrs[name] * si_factor(_dim(comp, field), system)
        assert stored == pytest.approx(si, rel=1e-13), (comp, field, system)


#: A unit of each base dimensionality, for mismatches: (length, mass, time) exponents.
OTHER = {"m": (1, 0, 0), "kg": (0, 1, 0), "s": (0, 0, 1), "N": (1, 1, -2), "N/m": (0, 1, -2)}
LMT = {
    "moment of inertia": (2, 1, 0),
    "mass": (0, 1, 0),
    "length": (1, 0, 0),
    "force/length": (0, 1, -2),
    "force*time/length": (0, 1, -1),
    "torque/angle": (2, 1, -2),
    "angle (degrees)": (0, 0, 0),
}


@pytest.mark.parametrize("seed", range(8))
def test_fuzz_incompatible_units_name_the_field(seed):
    rng = np.random.default_rng(100 + seed)
    fields = [(c, f) for c in ("motor", "p", "g") for f in ("inertia", "mass", "base_radius")]
    fields = [x for x in fields if not (x[0] == "motor" and x[1] != "inertia")]
    fields += [("p-g", f) for f in ("stiffness", "ste", "damping", "arm_driver")]
    fields += [("motor-p", "stiffness"), ("g", "bearing.kx")]
    comp, field = fields[rng.integers(len(fields))]
    dim = _dim(comp, field)
    wrong = [u for u, e in OTHER.items() if e != LMT[dim]]
    unit = str(rng.choice(wrong))

    def value(c, f, si):
        return f"{si} {unit}" if (c, f) == (comp, field) else si

    with pytest.raises(gt.ParameterError) as info:
        _fuzz_train(str(rng.choice(sorted(PRESET))), value)
    message = str(info.value)
    name = field.split(".")[-1]
    assert repr(comp) in message and f"{name} = " in message and "a unit of" in message


# ---------------------------------------------------------------- CLI and output
def test_cli_bad_unit_exits_2_naming_the_field(tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text('[gears.p]\nmass = "3 mm"\ninertia = 1e-3\nbase_radius = 0.02\n')
    assert main(["modes", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("geartrain: error: ") and "[gears.p]: gear 'p': mass = '3 mm'" in err
    path.write_text('units = "cubits"\n[inertias.a]\ninertia = 1.0\n')
    assert main(["modes", str(path)]) == 2
    assert "units = 'cubits' is not a known unit system" in capsys.readouterr().err


def _frf_json(capsys, *extra):
    assert main(["frf", "model-a", "--points", "30", "--json", *extra]) == 0
    return json.loads(capsys.readouterr().out)


def test_cli_units_option_converts_the_output(capsys):
    native, si = _frf_json(capsys), _frf_json(capsys, "--units", "SI")
    assert native["units"]["system"] == "in-lbf-s" and si["units"]["system"] == "SI"
    assert native["units"]["mesh_force"] == "force [lbf]" and si["units"]["dte"] == "length [m]"
    assert si["frequency_hz"] == native["frequency_hz"]  # Hz in every system
    for key, factor in (("mesh_force", LBF), ("dte", INCH)):
        for m, values in native[key].items():
            np.testing.assert_allclose(si[key][m], np.array(values) * factor, rtol=1e-14)
    np.testing.assert_allclose(
        si["bearing_force_sum"], np.array(native["bearing_force_sum"]) * LBF, rtol=1e-14
    )


def test_output_conversion_agrees_with_the_train_converted_at_input():
    """A response in lbf and in (thesis Model A) converted to SI at the output equals
    the response of Model A written in SI numbers (converted at the input by this file's
    own factors): the two ends of the boundary agree."""
    a = gt.models.model_a()
    doc = tomllib.loads(gt.dumps(a))
    doc["units"] = "SI"
    si = from_dict(
        _rewrite(doc, lambda x, dim: x * si_factor(dim, "in-lbf-s") / si_factor(dim, "SI"))
    )
    band = (100.0, 20000.0, 60)
    ex = gt.Excitation(ste=False, friction=False, torque={"driver": 1.0})  # 1 lbf in
    ex_si = gt.Excitation(ste=False, friction=False, torque={"driver": LBF * INCH})
    r = gt.frf(a, band, excitation=ex, damping=0.02).to_units("SI")
    r_si = gt.frf(si, band, excitation=ex_si, damping=0.02)
    for kind in ("mesh_force", "dte", "bearing_force"):
        for comp in r.components(kind):
            part = "x" if kind == "bearing_force" else None
            y = r_si.output(kind, comp, part)
            # the modal sum's rounding floor: 1e-10 of the curve's peak
            np.testing.assert_allclose(
                r.output(kind, comp, part), y, rtol=1e-9, atol=1e-10 * np.abs(y).max()
            )
    assert r.unit("dte") == "length [m]" and r_si.unit("mesh_force") == "force [N]"


def test_runup_converts_forces(capsys):
    path = Path(__file__).parents[1] / "examples" / "model_c_teeth.toml"
    r = gt.runup(
        gt.load(path), input="driver", rpm=gt.Sweep(500, 3000, 12), orders=(1,), load=100.0
    )
    args = ["runup", str(path), "--input", "driver", "--rpm", "500:3000:12", "--orders", "1"]
    assert main([*args, "--load", "100", "--json", "--units", "SI"]) == 0
    printed = json.loads(capsys.readouterr().out)
    for m, per in r.mesh_force.items():
        got = printed["mesh_force"][m]["total"]
        np.testing.assert_allclose(got, per["total"] * LBF, rtol=1e-14)
    assert main(args + ["--units", "SI"]) == 0
    assert "forces in N (SI)" in capsys.readouterr().out
    s = r.to_units("SI")
    for m, per in r.mesh_force.items():
        np.testing.assert_allclose(s.mesh_force[m]["total"], per["total"] * LBF, rtol=1e-14)
    assert s.to_dict()["units"]["mesh_force"].startswith("force [N]")
    assert s.load == {m: pytest.approx(100.0 * LBF, rel=1e-15) for m in r.load}
    for m in r.k_v:  # K_v = 1 + F_dyn / F_static is a ratio: the same in every system
        np.testing.assert_array_equal(s.k_v[m], r.k_v[m])
    with pytest.raises(gt.ParameterError, match="units = 'cgs'"):
        r.to_units("cgs")


def test_import_geartrain_does_not_load_pint():
    """pint is imported on the first value with a unit, not by geartrain or by a train
    of bare numbers in any preset."""
    code = (
        "import sys, geartrain as gt; gt.models.model_a().modes(); "
        "gt.load(sys.argv[1]).modes(); assert 'pint' not in sys.modules; "
        "gt.GearTrain('t').add_inertia('a', inertia='1 kg m^2'); assert 'pint' in sys.modules"
    )
    two_stage = str(Path(__file__).parents[1] / "examples" / "two_stage_design.toml")
    subprocess.run([sys.executable, "-c", code, two_stage], check=True)


def test_planetary_part_tables_take_units():
    """A planetary set's part tables are bodies' fields: values with units convert."""
    path = Path(__file__).parents[1] / "examples" / "planetary_3.toml"
    text = path.read_text()
    edits = {
        "mass = 1.2\n": 'mass = "1200 g"\n',
        "radius = 0.062\n": 'radius = "62 mm"\n',
        "base_radius = 0.04\n": 'base_radius = "40 mm"\n',
        "kr = 2e8": 'kr = "2e5 N/mm"',
        "torsion = 1e7 ": 'torsion = "1e4 kN m/rad" ',
    }
    for a, b in edits.items():
        assert text.count(a) == 1, a
        text = text.replace(a, b)
    np.testing.assert_allclose(_flexible(gt.loads(text)), _flexible(gt.load(path)), rtol=1e-12)
