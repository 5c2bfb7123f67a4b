"""The report's sections: the model, the modes, the Campbell diagram, the FRFs, the
loaded transmission error, the run-up, the sound levels, the stability map and the
warnings (:mod:`.sections` registers them)."""

from __future__ import annotations

import numpy as np

from geartrain.analysis.campbell import campbell as run_campbell
from geartrain.analysis.contact.analysis import contact as run_contact
from geartrain.analysis.harmonic import frf as run_frf
from geartrain.analysis.labels import label_modes
from geartrain.analysis.noise import noise as run_noise
from geartrain.analysis.results import noise_floor, peak
from geartrain.analysis.runup import runup as run_runup
from geartrain.analysis.stability import stability as run_stability
from geartrain.components import GROUND, KINDS
from geartrain.errors import GearTrainError
from geartrain.quantities.units import unit_of
from geartrain.quantities.values import from_si
from geartrain.webreport import figures
from geartrain.webreport.page import esc, figure, num, table, unit_text
from geartrain.webreport.sections import section

#: Units of the derived geometry's keys (stored in SI: docs/design_data.md), by suffix.
GEOMETRY_DIMS = {
    "diameter": "length",
    "distance": "length",
    "radius": "length",
    "pitch_point": "length",
    "width": "length",
    "angle": "angle (degrees)",
    "alpha_wt_positions": "angle (degrees)",
}


def _geometry_dim(key: str) -> str:
    for suffix, dim in GEOMETRY_DIMS.items():
        if key.endswith(suffix):
            return dim
    return ""


def _value(v) -> str:
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, (int, float, np.floating, np.integer)) and not isinstance(v, bool):
        return num(v, 6)
    return str(v)


def _kind_table(kind: str, members: list, units: str) -> str:
    """One table of the components of ``kind``: a row each, a column per field (its
    unit in the heading), derived values marked, the fields' meanings below."""
    fields = [
        f
        for f in KINDS[kind].fields
        if any(f.name in a and not (f.hide_zero and not a[f.name]) for _, _, a in members)
    ]
    head = ["name"] + (["joins"] if any(e for _, e, _ in members) else [])
    head += [f"{f.name} ({unit_text(unit_of(f.dim, units))})" for f in fields]
    rows = []
    for name, ends, attrs in members:
        derived = attrs.get("derived") or {}
        row = [name] + ([ends] if len(head) > len(fields) + 1 else [])
        for f in fields:
            v = attrs.get(f.name)
            row.append(
                "-" if v is None else _value(v) + (" (derived)" if f.name in derived else "")
            )
        rows.append(row)
    start = len(head) - len(fields)
    title = KINDS[kind].plural or kind
    meaning = "; ".join(f"<i>{esc(f.name)}</i>: {esc(f.doc)}" for f in fields if f.doc)
    return (
        f"<p><b>{esc(title)}</b> ({esc(kind)})</p>"
        + table(head, rows, numeric=range(start, len(head)))
        + (f'<p class="note">{meaning}</p>' if meaning else "")
    )


def _field_rows(kind, attrs: dict, units: str) -> list[list[str]]:
    rows = []
    for f in KINDS[kind].fields:
        if f.name not in attrs:
            continue
        v = attrs[f.name]
        if f.hide_zero and not v:
            continue
        given = "derived" if f.name in (attrs.get("derived") or {}) else "given"
        rows.append([f.name, _value(v), unit_text(unit_of(f.dim, units)), given, f.doc])
    return rows


def _design_rows(name: str, attrs: dict, units: str, dims: dict) -> list[list[str]]:
    rows = []
    for key, value in (attrs.get("design") or {}).items():
        dim = dims.get(key, "")
        if isinstance(dim, dict):  # a material: a name, or a table of properties
            rows.append([name, "design", key, _value(value), "-"])
            continue
        if isinstance(dim, tuple):
            dim = dim[0]
        if dim and isinstance(value, (int, float, list, tuple)):
            value = (
                [from_si(x, dim, units) for x in value]
                if isinstance(value, (list, tuple))
                else from_si(value, dim, units)
            )
        rows.append(
            [
                name,
                "design",
                key,
                _value(value),
                unit_text(unit_of(dim, units))
                if dim
                else ("1" if isinstance(value, (int, float)) else "-"),
            ]
        )
    for key, value in (attrs.get("geometry") or {}).items():
        dim = _geometry_dim(key)
        if dim == "length":
            value = (
                [from_si(x, dim, units) for x in value]
                if isinstance(value, (list, tuple))
                else from_si(value, dim, units)
            )
        unit = unit_text(unit_of(dim, units)) if isinstance(value, (int, float, list)) else "-"
        rows.append([name, "derived geometry", key, _value(value), unit])
    return rows


def _dims_of(kind: str) -> dict:
    design = KINDS[kind].design
    return dict(design.dims) if design is not None else {}


@section("model", "Model", 10)
def model(ctx) -> str:
    """The topology drawing, a parameter table per component, the design data and
    derived geometry, and the kinematics at the top speed asked for."""
    train = ctx.train
    units = train.units or "SI"
    out = [figure(ctx, figures.topology(train))]
    out.append(
        f'<p class="note">Unit system: {esc(units)}; frequencies in Hz, speeds in '
        "rpm. Every table gives each value's unit; 1 marks a dimensionless value."
        "</p>"
    )
    out.append("<h3>Parameters, one table per kind of component</h3>")
    groups: dict[str, list] = {}
    for n in train.bodies:
        groups.setdefault(train.body(n)["kind"], []).append((n, "", train.body(n)))
    for e in train.elements():
        ends = " - ".join(b for b in e.ends if b != GROUND) + (
            " to ground" if GROUND in e.ends else ""
        )
        groups.setdefault(e.kind, []).append((e.name, ends, e.attrs))
    for kind, members in groups.items():
        out.append(_kind_table(kind, members, train.units))
    design = []
    for n in train.bodies:
        design += _design_rows(n, train.body(n), train.units, _dims_of(train.body(n)["kind"]))
    for e in train.elements():
        design += _design_rows(e.name, e.attrs, train.units, _dims_of(e.kind))
    if design:
        out.append("<h3>Design data and derived geometry</h3>")
        out.append(table(["component", "source", "key", "value", "unit"], design, numeric=(3,)))
    if ctx.input is not None:
        out.append(_kinematics(ctx))
    return "\n".join(out)


def _kinematics(ctx) -> str:
    top = float(np.max(ctx.speeds()))
    try:
        s = ctx.get("speeds", lambda: ctx.train.speeds(input=ctx.input, rpm=top))
    except GearTrainError as err:
        return f'<p class="warn">kinematics: {esc(err)}</p>'
    out = [f"<h3>Kinematics ({esc(ctx.input)} at {num(top)} rpm)</h3>"]
    rows = [[b, num(n), "rpm", num(s.ratios[b])] for b, n in s.rpm.items()]
    out.append(table(["body", "speed", "unit", "speed / input speed (1)"], rows, numeric=(1, 3)))
    if s.mesh_hz:
        rows = []
        for m, f in s.mesh_hz.items():
            teeth = "/".join(str(z) if z else "-" for z in s.teeth[m])
            rows.append([m, teeth, "no teeth" if f is None else num(f), "Hz"])
        out.append(table(["mesh", "teeth", "mesh frequency", "unit"], rows, numeric=(2,)))
    return "\n".join(out)


@section("modes", "Natural frequencies and mode shapes", 20)
def modes(ctx) -> str:
    """The labelled modes table and the interactive mode shapes."""
    m = ctx.get("modes", ctx.train.modes)
    labels = ctx.get("labels", lambda: label_modes(ctx.train, m))
    d = m.to_dict()
    rows = []
    for r, f in enumerate(m.frequencies_hz):
        dominant = ", ".join(
            f"{dof} {100 * share:.0f} %" for dof, share in _dominant(d["dominant_dofs"][r])
        )
        rows.append([str(r + 1), num(f, 6), "Hz", labels[r].text, dominant])
    head = ["mode", "frequency", "unit", "label", "dominant DOFs (share of kinetic energy)"]
    out = [table(head, rows, numeric=(0, 1))]
    if any(m.frequencies_hz > 0):
        out.append(
            '<p class="note">Choose a mode from the menu at the top right; hover a '
            "centre for the body's motion (normalised: the largest of |x|, |y|, "
            "|r theta| is 1).</p>"
        )
        out.append(figure(ctx, figures.mode_shapes(ctx.train, m, labels)))
    return "\n".join(out)


def _dominant(entry) -> list[tuple[str, float]]:
    if isinstance(entry, dict):
        return list(entry.items())
    out = []
    for item in entry:
        if isinstance(item, dict):
            out.append((item.get("dof", "?"), float(item.get("share", item.get("fraction", 0)))))
        else:
            out.append((item[0], float(item[1])))
    return out


def _needs_input(ctx, name: str) -> bool:
    if ctx.input is None:
        ctx.skip(name, "no input body given (--input BODY --rpm START:STOP:POINTS)")
        return False
    return True


@section("campbell", "Campbell (interference) diagram", 30)
def campbell(ctx) -> str | None:
    """The interference diagram and its crossings table."""
    if not _needs_input(ctx, "Campbell"):
        return None
    try:
        c = ctx.get("campbell", lambda: run_campbell(ctx.train, input=ctx.input, rpm=ctx.rpm))
    except GearTrainError as err:
        ctx.skip("Campbell", str(err))
        return None
    if not c.lines:
        ctx.skip("Campbell", "no excitation line (no teeth, no shaft speed)")
        return None
    out = [figure(ctx, figures.campbell(c))]
    rows = [
        [
            x.line,
            str(x.mode),
            x.label,
            num(x.rpm),
            "rpm",
            num(x.frequency_hz),
            "Hz",
            f"{100 * x.energy_fraction:.0f} %",
        ]
        for x in c.crossings
    ]
    if rows:
        head = [
            "line",
            "mode",
            "mode label",
            "speed",
            "unit",
            "frequency",
            "unit",
            "mode's strain energy in the line",
        ]
        out.append(table(head, rows, numeric=(1, 3, 5, 7)))
    else:
        out.append("<p>No line crosses a mode in the speed range.</p>")
    return "\n".join(out)


#: The FRF figures: output kinds drawn together (one dimension each), and their titles.
FRF_GROUPS = (
    (("bearing_force",), "bearing forces"),
    (("mesh_force",), "mesh forces"),
    (("pin_force",), "planet pin forces"),
    (("dte",), "dynamic transmission errors"),
    (("shaft_torque", "torsion_torque"), "shaft and support torques"),
    (("displacement",), "displacements"),
)


@section("frf", "Frequency responses", 40)
def frf(ctx) -> str | None:
    """Every output's FRF, a figure per kind of output, and the peaks refined between
    the grid points (outputs below the noise floor reported as zero)."""
    try:
        r = ctx.get("frf", lambda: run_frf(ctx.train, ctx.frequencies, damping=ctx.damping))
    except GearTrainError as err:
        ctx.skip("FRF", str(err))
        return None
    f = r.frequency_hz
    out = [
        f'<p class="note">Response to every mesh\'s STE and friction, modal damping '
        f"ratio {num(ctx.damping)}, {len(f)} points {num(f[0])}-{num(f[-1])} Hz; peaks "
        "refined between the grid points; an output below 1e-10 of the largest of its "
        "dimension is reported as zero (rounding noise).</p>"
    ]
    by_unit: dict[str, list] = {}
    groups = []
    for kinds, title in FRF_GROUPS:
        curves = {}
        for kind in kinds:
            for c in r.components(kind):
                parts = [p for k, cc, p in r.outputs if k == kind and cc == c]
                if kind != "displacement":
                    try:  # a scalar, or a vector's magnitude (a bearing force)
                        curves[(kind, c, None)] = r.magnitude(kind, c)
                        continue
                    except GearTrainError:
                        pass
                for p in parts:  # each part (displacements, pin forces)
                    curves[(kind, c, p)] = r.magnitude(kind, c, p)
        if not curves:
            continue
        groups.append((title, curves))
        for key, y in curves.items():
            by_unit.setdefault(r.unit(key[0], key[2]), []).append(y)
    floors = {u: noise_floor(ys) for u, ys in by_unit.items()}
    rows = []
    for title, curves in groups:
        units = sorted({r.unit(k, p) for k, _, p in curves})
        if len(units) > 1:  # displacements: lengths and angles apart
            split = {u: {k: y for k, y in curves.items() if r.unit(k[0], k[2]) == u} for u in units}
        else:
            split = {units[0]: curves}
        for unit, part in split.items():
            named, marks = {}, []
            for (_kind, c, p), y in part.items():
                name = f"{c}" + (f" {p}" if p else "")
                pk = peak(f, y, floors[unit])
                named[name] = (f, y)
                value_unit = unit.split("[")[-1].rstrip("]") if "[" in unit else unit
                if pk.at is None:
                    rows.append([title, name, "0", value_unit, "-", "Hz", pk.note])
                else:
                    marks.append((name, pk.at, pk.value))
                    rows.append(
                        [title, name, num(pk.value), value_unit, num(pk.at, 6), "Hz", pk.note]
                    )
            shown = {k: v for k, v in named.items() if np.max(v[1]) > floors[unit]}
            if not shown:
                continue
            dim = unit.split("[")[0].strip()
            label = f"{title}{'' if len(split) == 1 else ', ' + dim} ({unit_text(_bracket(unit))})"
            out.append(
                figure(ctx, figures.spectra(f"{ctx.train.name}: {title}", shown, label, marks))
            )
    out.append("<h3>Peaks</h3>")
    out.append(
        table(["outputs", "output", "peak", "unit", "at", "unit", "note"], rows, numeric=(2, 4))
    )
    return "\n".join(out)


def _bracket(unit: str) -> str:
    return unit.split("[")[-1].rstrip("]") if "[" in unit else unit


@section("runup", "Run-up", 50)
def runup(ctx) -> str | None:
    """The run-up: each mesh's and bearing's force per order against speed, and the
    map of every excitation."""
    if not _needs_input(ctx, "run-up"):
        return None
    try:
        r = ctx.get("runup", lambda: run_runup(ctx.train, input=ctx.input, rpm=ctx.rpm))
    except GearTrainError as err:
        ctx.skip("run-up", str(err))
        return None
    unit = unit_of("force", r.units)
    out = []
    rows = []
    for family, tables in (("mesh", r.mesh_force), ("bearing", r.bearing_force)):
        for comp, per in tables.items():
            if family == "mesh":
                out.append(figure(ctx, figures.runup_orders(r, f"mesh {comp}", per, unit)))
            pk = peak(r.speeds_rpm, per["total"])
            rows.append(
                [
                    f"{family} {comp}",
                    "-" if pk.at is None else num(pk.value),
                    unit,
                    "-" if pk.at is None else num(pk.at),
                    "rpm",
                    pk.note,
                ]
            )
    out.append(figure(ctx, figures.runup_map(r, unit)))
    out.append("<h3>Maxima over the speed range (all orders, power sum)</h3>")
    out.append(table(["force", "maximum", "unit", "at", "unit", "note"], rows, numeric=(1, 3)))
    return "\n".join(out)


#: The headings of the transmission-error table.
TE_HEAD = ["mesh", "torque", "unit", "tooth model", "peak-to-peak STE", "unit",
           "mean stiffness", "unit", "contact loss"]  # fmt: skip


def _contact_meshes(train) -> list:
    """``(mesh, token)`` of every mesh whose STE is the loaded tooth contact's."""
    found = []
    for e in train.elements():
        token = (e.attrs.get("design") or {}).get("ste")
        if isinstance(token, dict) and token.get("model") == "contact":
            found.append((e.name, token))
    return found


@section("te", "Loaded transmission error", 45)
def transmission_error(ctx) -> str | None:
    """Each mesh's loaded STE over its mesh cycle and its harmonics, where a mesh's STE
    is computed from its teeth (``ste = {model = "contact", ...}``)."""
    meshes = _contact_meshes(ctx.train)
    if not meshes:
        why = 'no mesh\'s ste is computed from its teeth (ste = {model = "contact", ...})'
        ctx.skip("transmission error", why)
        return None
    out, rows = [], []
    for name, token in meshes:
        model = token.get("tooth_model", "iso6336")
        # the discretisation the chain used, so that the page shows the STE it computed
        options = {k: token[k] for k in ("tooth_model", "positions", "slices") if k in token}
        try:
            # the token's torque is kept in SI (docs/contact.md): given with its unit
            te = ctx.get(
                f"te {name}",
                lambda n=name, tk=token, o=options: run_contact(
                    ctx.train, n, f"{tk['torque']!r} N m", **o
                ),
            )
        except GearTrainError as err:
            ctx.skip(f"transmission error of {name}", str(err))
            continue
        length = unit_of("length", te.units)
        out.append(
            figure(
                ctx,
                figures.curves(
                    f"{ctx.train.name}: mesh {name}, loaded STE",
                    {"loaded STE": (te.position, te.ste)},
                    "mesh cycle position (cycles)",
                    f"loaded STE ({unit_text(length)})",
                    f"%{{x:.4g}} cycles: %{{y:.4g}} {length}",
                ),
            )
        )
        torque = from_si(te.torque, "torque", te.units)
        rows.append(
            [name, num(torque), unit_text(unit_of("torque", te.units)), model,
             num(te.peak_to_peak), unit_text(length),
             num(te.mean_stiffness), unit_text(unit_of("force/length", te.units)),
             "yes" if te.contact_loss.any() else "no"]
        )  # fmt: skip
        harm = [[num(o, 6), num(a), unit_text(length), num(p, 4)]
                for o, a, p in zip(te.orders[:5], te.amplitude[:5], te.phase[:5])]  # fmt: skip
        out.append(f"<h3>Harmonics of mesh {esc(name)}</h3>")
        out.append(table(["order", "amplitude", "unit", "phase (deg)"], harm, numeric=(0, 1, 3)))
    if not rows:
        return None
    out.insert(
        0,
        table(TE_HEAD, rows, numeric=(1, 4, 6)),
    )
    return "\n".join(out)


@section("noise", "Sound levels", 55)
def sound(ctx) -> str | None:
    """The levels at each receiver per order against speed (:func:`geartrain.noise`),
    where a transfer file is given."""
    if ctx.transfers is None:
        ctx.skip("sound levels", "no transfer file given (--transfers)")
        return None
    if not _needs_input(ctx, "sound levels"):
        return None
    try:
        r = ctx.get(
            "noise", lambda: run_noise(ctx.train, ctx.transfers, input=ctx.input, rpm=ctx.rpm)
        )
    except GearTrainError as err:
        ctx.skip("sound levels", str(err))
        return None
    weighting = "dB(A)" if r.weighting == "A" else "dB"
    out, rows = [], []
    for receiver in r.receivers:
        levels = r.level_db[receiver]
        named = {figures.order_label(k): (r.speeds_rpm, v) for k, v in levels.items()}
        what = "sound power level" if r.kinds.get(receiver) == "power" else "sound pressure level"
        out.append(
            figure(
                ctx,
                figures.curves(
                    f"{ctx.train.name}: {receiver}, {what} per order",
                    named,
                    f"speed of {r.input} (rpm)",
                    f"{what} ({weighting})",
                    f"%{{x:.5g}} rpm: %{{y:.4g}} {weighting}",
                ),
            )
        )
        for pk in r.peaks.get(receiver, [])[:3]:
            rows.append([receiver, num(pk["level_db"], 4), weighting, num(pk["rpm"]), "rpm",
                         str(pk.get("order", "-"))])  # fmt: skip
    out.append("<h3>Highest levels</h3>")
    out.append(table(["receiver", "level", "unit", "at", "unit", "order"], rows, numeric=(1, 3)))
    return "\n".join(out)


@section("stability", "Parametric stability", 60)
def stability(ctx) -> str | None:
    """The Floquet stability against speed, where a stiffness varies in time."""
    if not any(e.attrs.get("variation") for e in ctx.train.elements()):
        ctx.skip("stability", "no element has a stiffness variation")
        return None
    if not _needs_input(ctx, "stability"):
        return None
    try:
        # at rest nothing varies in time: the map starts at the first speed above 0
        rpm = ctx.speeds()[ctx.speeds() > 0]
        s = ctx.get("stability", lambda: run_stability(ctx.train, input=ctx.input, rpm=rpm))
    except GearTrainError as err:
        ctx.skip("stability", str(err))
        return None
    out = [figure(ctx, figures.stability(s))]
    rows = [[r.text(), num(r.rpm_from), num(r.rpm_to), "rpm"] for r in s.regions]
    if rows:
        out.append(table(["unstable region", "from", "to", "unit"], rows, numeric=(1, 2)))
    else:
        out.append("<p>Stable over the whole speed range.</p>")
    return "\n".join(out)


@section("warnings", "Warnings and sections left out", 1000)
def raised(ctx) -> str:
    """Every warning an analysis raised, and the sections that did not apply."""
    out = []
    if ctx.warnings:
        rows = [[a, m] for a, m in ctx.warnings]
        out.append(table(["analysis", "warning"], rows))
    else:
        out.append("<p>No analysis raised a warning.</p>")
    if ctx.skipped:
        out.append("<h3>Sections left out</h3>")
        out.append(table(["section", "why"], ctx.skipped))
    return "\n".join(out)
