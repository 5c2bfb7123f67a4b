"""Command-line interface: ``geartrain modes|frf|speeds|campbell|runup|stability|simulate|
latex|thesis|te|study ...``."""

from __future__ import annotations

import argparse
import csv
import json
import os
import shutil
import sys
import warnings
from pathlib import Path

from geartrain.analysis.damping import SPEED_DAMPING
from geartrain.errors import GearTrainError
from geartrain.model.train import GearTrain
from geartrain.quantities.speeds import Sweep
from geartrain.thesis.models import BUILTIN


def _strict_json(data, **kw) -> str:
    """JSON without NaN or Infinity (which strict parsers reject): a non-finite result
    is an error, named."""
    try:
        return json.dumps(data, allow_nan=False, **kw)
    except ValueError:
        raise GearTrainError(
            "the result has non-finite values (NaN or infinity), which JSON cannot hold; "
            "check the train's parameters (see the warnings above)"
        ) from None


def resolve_train(spec: str) -> GearTrain:
    """A built-in name (``model-a`` ...) or the path of a ``.toml`` train file, as the
    frozen snapshot every analysis of one command reads: the train is checked, grouped
    and assembled once however many analyses the command runs (modes and their labels).
    """
    if spec.lower() in BUILTIN:
        return BUILTIN[spec.lower()]().snapshot()
    path = Path(spec)
    if path.suffix.lower() == ".toml" or path.exists():
        from geartrain.model.trainfile import load

        return load(path).snapshot()
    raise GearTrainError(
        f"unknown train {spec!r}: give a .toml file or one of {', '.join(BUILTIN)}"
    )


def _cmd_modes_at_speed(args, train) -> int:
    """``modes --input BODY --rpm N``: the modes at that speed (carrier frame where a
    planetary carrier turns), beside those at rest and their labels."""
    if args.input is None or args.rpm is None:
        raise GearTrainError("modes at speed: give both --input BODY and --rpm N")
    at = train.modes(input=args.input, rpm=args.rpm)
    if args.json:
        print(_strict_json(at.to_dict(), indent=2))
        return 0
    print(at.summary())
    return 0


def _cmd_modes(args) -> int:
    train = resolve_train(args.train)
    if args.beam_forces and (not args.json or args.input is not None or args.rpm is not None):
        raise GearTrainError("modes: --beam-forces is read only with --json, at rest")
    if args.input is not None or args.rpm is not None:
        return _cmd_modes_at_speed(args, train)
    modes = train.modes()
    if args.json:
        print(_strict_json(modes.to_dict(beam_forces=args.beam_forces), indent=2))
        return 0
    print(modes.summary())
    return 0


def _cmd_frf(args) -> int:
    from geartrain.analysis.harmonic import frf
    from geartrain.quantities.files import check_targets

    # --unbalance's companions are None unless given, so a flag the run would ignore
    # is refused rather than silently dropped
    if args.unbalance is not None and not args.unbalance.strip():
        raise GearTrainError("frf: --unbalance needs a body's name, got an empty one")
    if args.unbalance is None and args.unbalance_sense is not None:
        raise GearTrainError("frf: --unbalance-sense is read only with --unbalance BODY")
    if args.unbalance is not None and args.harmonic is not None:
        raise GearTrainError(
            "frf: --harmonic has no meaning with --unbalance (the unbalance drives its "
            "body's own 1x, no mesh harmonic): give one of them"
        )
    train = resolve_train(args.train)
    # every output refused before any numerics, --force for all of them together
    check_targets((args.csv, args.plot), overwrite=args.force)
    from geartrain.analysis.excitation import Excitation

    excitation = Excitation(harmonic=1 if args.harmonic is None else args.harmonic)
    if args.unbalance is not None:  # a body's unbalance alone, against its own 1x frequency
        sense = 1 if args.unbalance_sense is None else args.unbalance_sense
        excitation = Excitation.unbalance_only(args.unbalance, sense)
    r = frf(train, (args.fmin, args.fmax, args.points), excitation=excitation, damping=args.damping)
    if args.units:
        r = r.to_units(args.units)
    if args.csv:
        r.to_csv(args.csv, overwrite=args.force)
    if args.plot:
        from geartrain.views.plotting import axis_label, plot_spectra

        curves = {"summed bearing force": (r.frequency_hz, r.bearing_force_sum())}
        curves.update(
            {
                f"mesh force {m}": (r.frequency_hz, r.mesh_force(m))
                for m in r.components("mesh_force")
            }
        )
        plot_spectra(
            curves,
            ylabel=axis_label("force", r.units),
            title=f"{train.name}: dynamic forces (zeta = {args.damping:g})",
            path=args.plot,
            overwrite=args.force,
        )
    if args.json:
        print(_strict_json(r.to_dict()))
        return 0
    f = r.frequency_hz
    print(
        f"{train.name}: {len(f)} points, {f[0]:g}-{f[-1]:g} Hz, modal damping "
        f"{args.damping:g}, {r.info['method']} solution"
    )
    print(r.peaks())
    if args.csv:
        print(
            f"wrote CSV: {args.csv} (frequency_hz in Hz, *:abs in the units above, "
            "*:phase_deg in degrees)"
        )
    if args.plot:
        print(f"wrote plot: {args.plot}")
    return 0


def _cmd_speeds(args) -> int:
    train = resolve_train(args.train)
    s = train.speeds(input=args.input, rpm=args.rpm)
    if args.json:
        print(_strict_json(s.to_dict(), indent=2))
        return 0
    print(f"{train.name}: {args.input!r} at {args.rpm:g} rpm (signed: + counter-clockwise)")
    width = max([len("body")] + [len(b) for b in s.rpm])
    print(f"{'body':<{width}}  {'speed (rpm)':>14}  {'ratio':>12}")
    for b, n in s.rpm.items():
        print(f"{b:<{width}}  {n:>14.6g}  {s.ratios[b]:>12.6g}")
    if not s.mesh_hz:
        return 0
    width = max([len("mesh")] + [len(m) for m in s.mesh_hz])
    print()
    print(
        f"{'mesh':<{width}}  {'teeth':>9}  {'ratio from':<10}  {'carrier (rpm)':>13}  "
        "frequency (Hz)"
    )
    for m, f in s.mesh_hz.items():
        teeth = "/".join(str(z) if z else "-" for z in s.teeth[m])
        hz = "unknown (no teeth)" if f is None else f"{f:.6g}"
        print(f"{m:<{width}}  {teeth:>9}  {s.ratio_from[m]:<10}  {s.frame_rpm[m]:>13.6g}  {hz}")
    return 0


def _sweep_arguments(p, train_help: str, rpm_default: str) -> None:
    """The train, the driven body and the speed sweep of a command over input speed
    (``campbell``, ``runup``): one wording of the ``--rpm`` syntax that
    :func:`_parse_rpm` reads."""
    p.add_argument("train", help=train_help)
    p.add_argument("--input", required=True, help="the body driven (a gear, inertia ...)")
    p.add_argument(
        "--rpm",
        default=rpm_default,
        help="input speeds, rpm: START:STOP:POINTS (POINTS evenly spaced, ends included, "
        "START < STOP, POINTS >= 2), one speed N, or speeds N,N,N in ascending order "
        "(default %(default)s)",
    )


def _units_argument(p) -> None:
    """``--units SYSTEM``: print (and write) a command's dimensional results in another
    unit system than the train's (frequencies stay Hz, speeds rpm)."""
    from geartrain.quantities.units import UNIT_SYSTEMS

    p.add_argument(
        "--units",
        choices=list(UNIT_SYSTEMS),
        metavar="SYSTEM",
        help="unit system of the printed and written results: "
        f"{', '.join(UNIT_SYSTEMS)} (default: the train's own)",
    )


def _parse_rpm(text: str):
    """``--rpm`` of a command over input speed, as the analyses take it
    (:mod:`geartrain.quantities.speeds`): ``START:STOP:POINTS`` a
    :class:`~geartrain.Sweep`, ``N`` one speed, ``N,N,N`` those speeds. The analysis
    checks the values."""
    shape = "START:STOP:POINTS (e.g. 0:6000:600), one speed N or speeds N,N,N"
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise GearTrainError(f"--rpm must be {shape}, got {text!r}")
        try:
            start, stop = float(parts[0]), float(parts[1])
        except ValueError:
            raise GearTrainError(f"--rpm START and STOP must be numbers, got {text!r}") from None
        try:
            points = int(parts[2])
        except ValueError:
            raise GearTrainError(f"--rpm POINTS must be a whole number, got {parts[2]!r}") from None
        return Sweep(start, stop, points)
    try:
        speeds = [float(v) for v in text.split(",")]
    except ValueError:
        raise GearTrainError(f"--rpm must be {shape}, got {text!r}") from None
    return speeds[0] if len(speeds) == 1 else speeds


def _parse_damping(text: str):
    """``--damping`` of ``stability``: a modal damping ratio, or ``element``."""
    if text == "element":
        return text
    try:
        return float(text)
    except ValueError:
        raise GearTrainError(
            f"--damping must be a modal damping ratio or 'element', got {text!r}"
        ) from None


def _parse_orders(text: str, fractions: bool = False):
    """``1,2,3`` of ``--orders``; with ``fractions`` also hunting orders ``q/L``
    (``1/50,3/50,1,2``: Fractions, as the Python API takes them)."""
    if not fractions:
        try:
            return tuple(int(k) for k in text.split(","))
        except ValueError:
            raise GearTrainError(
                f"--orders must be whole numbers separated by commas (e.g. 1,2,3), got {text!r}"
            ) from None
    from fractions import Fraction

    out = []
    for part in text.split(","):
        num, _, den = part.strip().partition("/")
        try:  # digits only: "1e3", "0x10", "1.5" are no orders
            if not num.isdigit() or (den and not den.isdigit()):
                raise ValueError
            k = Fraction(int(num), int(den) if den else 1)
        except (ValueError, ZeroDivisionError):
            raise GearTrainError(
                "--orders must be whole numbers or hunting orders q/L (whole q and L), "
                f"separated by commas (e.g. 1/50,3/50,1,2): part {part!r} of {text!r} is neither"
            ) from None
        if k <= 0:
            raise GearTrainError(f"--orders: part {part!r} of {text!r}: orders must be > 0")
        out.append(int(k) if k.denominator == 1 else k)
    return tuple(out)


def _parse_load(text: str):
    """``N`` or ``MESH=N,MESH=N`` of ``runup --load`` (each a bare number or with a unit,
    ``500 N``), or ``BODY=T,BODY=T`` (constant torques: the keys decide, in runup)."""

    def number(v: str):
        v = v.strip()
        value = _bare_or_unit(v)
        # a number with a unit starts with its number ("500 N", "-3 N", ".5 kN")
        if isinstance(value, str) and not v.lstrip("+-.")[:1].isdigit():
            raise GearTrainError(
                f"--load must be a number, MESH=N,MESH=N (static mesh forces) or "
                f"BODY=T,BODY=T (constant torques), got {text!r}"
            )
        return value

    if "=" not in text:
        return number(text)
    out = {}
    for item in text.split(","):
        m, eq, v = item.partition("=")
        if not eq or not m.strip() or not v.strip():
            raise GearTrainError(
                f"--load must be a number, MESH=N,MESH=N (static mesh forces) or "
                f"BODY=T,BODY=T (constant torques), got {text!r}"
            )
        out[m.strip()] = number(v)
    return out


def _refuse_plot_target(args) -> None:
    """Refuse an existing ``--plot`` file without ``--force`` before any numerics."""
    if args.plot:
        from geartrain.quantities.files import check_target

        check_target(args.plot, overwrite=args.force)


def _write_plot(args, result) -> None:
    """Write ``--plot`` by the result's own :meth:`plot` (matplotlib is loaded only by a
    command that draws)."""
    if args.plot:
        result.plot(path=args.plot, overwrite=args.force)


def _cmd_runup(args) -> int:
    from geartrain.analysis.runup import runup

    train = resolve_train(args.train)
    rpm = _parse_rpm(args.rpm)
    orders = None if args.orders is None else _parse_orders(args.orders, fractions=True)
    load = None if args.load is None else _parse_load(args.load)
    if args.torque is not None:
        if load is not None:
            raise GearTrainError("--torque and --load: give one (torques, or mesh forces)")
        load = _parse_torques(args.torque, "--torque")
        unknown = [b for b in load if b not in train.bodies]
        if unknown:
            raise GearTrainError(
                f"--torque: unknown body {unknown[0]!r} (bodies: {', '.join(train.bodies)})"
            )
    if args.time_varying and not any(e.attrs.get("variation") for e in train.elements()):
        raise GearTrainError(
            f"--time-varying: no mesh of train {train.name!r} has a stiffness `variation` "
            "(without one the run-up is the constant-stiffness one: drop --time-varying)"
        )
    _refuse_plot_target(args)
    r = runup(
        train,
        input=args.input,
        rpm=rpm,
        orders=orders,
        damping=args.damping,
        load=load,
        sense=args.sense,
        time_varying=args.time_varying,
        reaction=args.reaction,
        # issue 27: beam outputs beside the forces
        outputs=None if args.outputs is None else [o.strip() for o in args.outputs.split(",")],
    )
    if args.units:
        r = r.to_units(args.units)
    _write_plot(args, r)
    if args.json:
        print(_strict_json(r.to_dict(), indent=2))
        return 0
    print(r.summary())
    return 0


def _cmd_noise(args) -> int:
    from geartrain.analysis.noise import noise

    train = resolve_train(args.train)
    rpm = _parse_rpm(args.rpm)
    orders = None if args.orders is None else _parse_orders(args.orders, fractions=True)
    _refuse_plot_target(args)
    r = noise(
        train,
        args.transfer,
        input=args.input,
        rpm=rpm,
        orders=orders,
        damping=args.damping,
        receivers=args.receiver,
        weighting=args.weighting,
        sources=args.sources,
    )
    if args.plot:
        r.plot(path=args.plot, overwrite=args.force)
    if args.json:
        print(_strict_json(r.to_dict(), indent=2))
        return 0
    print(r.summary())
    return 0


def _cmd_stability(args) -> int:
    from geartrain.analysis.stability import stability

    train = resolve_train(args.train)
    rpm = _parse_rpm(args.rpm)
    _refuse_plot_target(args)
    r = stability(train, input=args.input, rpm=rpm, damping=_parse_damping(args.damping))
    _write_plot(args, r)
    if args.json:
        print(_strict_json(r.to_dict(), indent=2))
        return 0
    print(r.summary())
    return 0


def _parse_torques(text: str, option: str = "--load") -> dict[str, float | str]:
    """``BODY=T,BODY=T`` of ``simulate --load`` (``runup --torque``): each torque a bare
    number (in the train's system) or a string with a unit (``driver=100 N m``)."""
    out = {}
    for item in text.split(","):
        body, eq, value = item.partition("=")
        if not eq or not body.strip() or not value.strip():
            raise GearTrainError(
                f"{option} must be BODY=TORQUE,BODY=TORQUE (constant torques; one alone is "
                f"balanced at the output or at --reaction), got {text!r}"
            )
        out[body.strip()] = _bare_or_unit(value.strip())
    return out


def _bare_or_unit(text: str | None):
    """An option's value: a bare number (in the train's system) or a string with a unit."""
    if text is None:
        return None
    try:
        return float(text)
    except ValueError:
        return text


def _cmd_simulate(args) -> int:
    from geartrain.analysis.simulate import simulate

    train = resolve_train(args.train)
    load = None if args.load is None else _parse_torques(args.load)
    s = simulate(
        train,
        args.duration,
        input=args.input,
        rpm=args.rpm,
        backlash=_bare_or_unit(args.backlash),
        load=load,
        damping=args.damping,
        steps_per_period=args.steps,
        allow_coarse=args.allow_coarse,
        rtol=args.rtol,
        reaction=args.reaction,
    )
    if args.json:
        print(_strict_json(s.to_dict(series=args.series), indent=2))
        return 0
    print(s.table())
    return 0


def _cmd_campbell(args) -> int:
    from geartrain.analysis.campbell import campbell

    train = resolve_train(args.train)
    rpm = _parse_rpm(args.rpm)
    orders = _parse_orders(args.orders, fractions=True)
    if args.top < 0:
        raise GearTrainError(f"--top must be >= 0 (0: every crossing), got {args.top}")
    _refuse_plot_target(args)
    c = campbell(
        train,
        input=args.input,
        rpm=rpm,
        orders=orders,
        parametric=not args.no_parametric,
        combination=args.combination,
        at_speed=not args.at_rest,
    )
    _write_plot(args, c)
    if args.json:
        print(_strict_json(c.to_dict(), indent=2))
        return 0
    print(c.summary(None if args.top == 0 else args.top))
    if args.plot and c.crossings:
        print(f"wrote plot: {args.plot}")
    return 0


def _cmd_latex(args) -> int:
    from geartrain.numeric.symbolic import symbolic_model
    from geartrain.views.latex import to_latex

    train = resolve_train(args.train)
    if args.output:  # refused before the (symbolic, slow) model is built
        from geartrain.quantities.files import check_target

        check_target(Path(args.output), overwrite=args.force)
    model = symbolic_model(train)
    text = to_latex(
        model,
        "all" if args.matrix == "all" else args.matrix,
        style=args.style,
        zeros=args.zeros,
        split=args.split,
        standalone=args.standalone,
        title=train.name,
    )
    if args.output:
        from geartrain.quantities.files import write_text

        write_text(Path(args.output), text, overwrite=args.force)
        print(f"wrote {args.output}")
    else:
        print(text)
    return 0


def _cmd_report(args) -> int:
    from geartrain.quantities.files import check_target
    from geartrain.webreport import report

    check_target(Path(args.out), overwrite=args.force)  # before any numerics
    train = resolve_train(args.train)
    path = report(train, args.out, input=args.input, rpm=_parse_rpm(args.rpm),
                  overwrite=args.force, transfers=args.transfers)  # fmt: skip
    print(f"wrote report: {path} ({path.stat().st_size / 1e6:.1f} MB)")
    return 0


def _cmd_thesis(args) -> int:
    from geartrain.thesis.table import reproduce_table_3_2, table_3_2_markdown

    if args.out:  # the folder is checked before any numerics
        _check_out_dir(Path(args.out), args.force)
    rows = reproduce_table_3_2()
    text = "## Table 3.2: natural frequencies, printed vs computed\n\n"
    text += table_3_2_markdown(rows) + "\n"
    print(text)
    if not args.out:
        return 0
    from geartrain.thesis import figures as thesis_figures
    from geartrain.thesis import report as thesis_report
    from geartrain.thesis import studies as thesis_studies

    final = Path(args.out)
    _check_out_dir(final, args.force)
    from geartrain.quantities.files import publish_dir, release, temp_dir

    out = temp_dir(final)
    try:
        names = _write_thesis(out, text, rows, thesis_figures, thesis_report, thesis_studies)
        (out / MANIFEST).write_text("\n".join(names) + "\n", encoding="utf-8")
        publish_dir(out, final)
    except BaseException:
        shutil.rmtree(out, ignore_errors=True)
        release(out)
        raise
    for name in names:
        print(f"wrote {final / name}")
    return 0


#: The file listing what `geartrain thesis --out` wrote, so a rerun may replace them.
MANIFEST = ".geartrain-thesis"


def _check_out_dir(final: Path, force: bool) -> None:
    """Before any numerics: the results folder may be new, or hold only what an
    earlier run wrote (its manifest), unless ``--force``."""
    if not final.parent.is_dir():
        raise GearTrainError(f"{final}: its folder {final.parent} does not exist")
    if final.exists() and not final.is_dir():
        raise GearTrainError(f"{final}: exists and is not a directory")
    if final.is_dir() and not force:
        listed = set()
        if (final / MANIFEST).is_file():
            listed = set((final / MANIFEST).read_text(encoding="utf-8").split()) | {MANIFEST}
        foreign = sorted(p.name for p in final.iterdir() if p.name not in listed)
        if foreign:
            raise GearTrainError(
                f"{final}: holds files an earlier 'geartrain thesis' run did not write "
                f"({', '.join(foreign[:5])}{' ...' if len(foreign) > 5 else ''}); "
                "pass --force to replace the folder, or choose another --out"
            )


def _write_thesis(out: Path, text, rows, thesis_figures, thesis_report, thesis_studies):
    """Every result file into ``out``; their names."""
    (out / "table_3_2.md").write_text(text, encoding="utf-8")
    with open(out / "table_3_2.csv", "w", encoding="utf-8", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(
            [
                "model",
                "mode",
                "description",
                "label",
                "printed_hz",
                "computed_hz",
                "difference_percent",
            ]
        )
        for r in rows:
            d = "" if r.difference_percent is None else f"{r.difference_percent:.4f}"
            w.writerow(
                [
                    r.model,
                    r.mode,
                    r.description,
                    r.label,
                    f"{r.printed_hz:g}",
                    f"{r.computed_hz:.6f}",
                    d,
                ]
            )
    written = [out / "table_3_2.md", out / "table_3_2.csv"]
    responses = thesis_figures.nominal_responses()  # shared by Figs. 3.4-3.6 and the report
    written += thesis_figures.write_all(out, responses)
    written += list(thesis_studies.write_all(out).values())
    conclusions = thesis_report.all_conclusions(responses)
    (out / "report.md").write_text(thesis_report.markdown(conclusions), encoding="utf-8")
    written.append(out / "report.md")
    for c in conclusions:
        print(f"- {c['verdict']:>17}: {c['claim']}")
    return [Path(p).name for p in written]


def _te_value(text: str):
    """A CLI torque: a bare number (the train's units) or a value with a unit."""
    try:
        return float(text)
    except ValueError:
        return text


def _cmd_te(args) -> int:
    """``geartrain te``: :func:`geartrain.contact` or, with ``--loads``, a Harris map."""
    from geartrain.analysis.contact import contact, harris_map
    from geartrain.quantities.files import check_targets

    train = resolve_train(args.train)
    check_targets((args.plot,), overwrite=args.force)
    if args.loads is not None:
        from geartrain.analysis.contact.analysis import load_range

        r = harris_map(
            train, args.mesh, load_range(train, args.loads), tooth_model=args.tooth_model
        )
    elif args.torque is None:
        raise GearTrainError("te: give --torque T (or --loads START:STOP:POINTS)")
    else:
        r = contact(train, args.mesh, _te_value(args.torque), tooth_model=args.tooth_model)
    if args.plot:
        r.plot(path=args.plot, overwrite=args.force)
    if args.json:
        print(_strict_json(r.to_dict()))
        return 0
    print(r.summary())
    if args.plot:
        print(f"wrote plot: {args.plot}")
    return 0


def _cmd_study(args) -> int:
    """``study TRAIN --vary FIELD=DIST ... --samples N``: statistics of the chosen
    outputs over sampled fields (the logic: :mod:`geartrain.analysis.sampling`)."""
    from geartrain.analysis.sampling import study_command

    result = study_command(resolve_train(args.train), args)
    print(_strict_json(result.to_dict(), indent=2) if args.json else result.summary())
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The ``geartrain`` argument parser: one subcommand per task.

    Every option has a help text giving its unit and default, where it has them.

    Returns
    -------
    argparse.ArgumentParser
    """
    from geartrain.version import __version__

    p = argparse.ArgumentParser(
        prog="geartrain", description="Vibration analysis of parallel-axis gear trains."
    )
    p.add_argument(
        "--version",
        action="version",
        version=f"geartrain {__version__}",
        help="print the version and exit",
    )
    sub = p.add_subparsers(dest="command", required=True)
    train_help = f"a .toml train file or one of {', '.join(BUILTIN)}"
    m = sub.add_parser("modes", help="natural frequencies and dominant DOFs of a train")
    m.add_argument("train", help=train_help)
    m.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (frequencies in Hz; its 'units' field names them)",
    )
    m.add_argument(
        "--input",
        metavar="BODY",
        help="with --rpm: the body driven; the modes at that speed (a turning planetary "
        "carrier's set in its turning frame, gyroscopic)",
    )
    m.add_argument("--rpm", type=float, help="with --input: its speed, rpm")
    # modebeam: each mode's beam internal forces in the JSON (docs/three_d.md)
    m.add_argument(
        "--beam-forces",
        action="store_true",
        help="with --json: add 'beam_forces', each mode's shear, bending moment, axial "
        "force and torque at both faces of every beam element (a 3-D train with beams)",
    )
    m.set_defaults(func=_cmd_modes)
    fr = sub.add_parser("frf", help="forced response to STE and friction excitation")
    fr.add_argument("train", help=train_help)
    fr.add_argument(
        "--fmin", type=float, default=10.0, help="lowest frequency, Hz (default %(default)g)"
    )
    fr.add_argument(
        "--fmax", type=float, default=20000.0, help="highest frequency, Hz (default %(default)g)"
    )
    fr.add_argument(
        "--points",
        type=int,
        default=1000,
        help="number of log-spaced frequencies, ends included (default %(default)d)",
    )
    fr.add_argument(
        "--damping",
        type=float,
        default=0.01,
        help="modal damping ratio of every flexible mode, dimensionless (default %(default)g)",
    )
    fr.add_argument(
        "--harmonic",
        type=int,
        default=None,
        help="mesh harmonic h the STE is at: a mesh with a phase gamma (planet meshes) "
        "lags by exp(-2 pi i h gamma) (default 1; not with --unbalance)",
    )
    fr.add_argument(
        "--unbalance",
        metavar="BODY",
        help="drive the body's unbalance alone (its field unbalance, m e): the frequency "
        "axis is the body's own 1x, the force m e (2 pi f)^2 turning with it",
    )
    fr.add_argument(
        "--unbalance-sense",
        type=int,
        choices=(1, -1),
        default=None,
        help="with --unbalance: the body's sense of rotation, +1 counter-clockwise seen "
        "from +z (default 1)",
    )
    out = fr.add_mutually_exclusive_group()
    out.add_argument(
        "--json",
        action="store_true",
        help="print magnitudes as one JSON object (in the train's units or --units; its "
        "'units' field names them)",
    )
    out.add_argument(
        "--csv",
        metavar="FILE",
        help="write magnitude (train's units or --units) and phase (degrees) of every output, "
        "one row per frequency (Hz)",
    )
    fr.add_argument(
        "--plot",
        metavar="FILE.png",
        help="plot summed bearing and mesh forces (format by suffix: .png, .pdf, .svg ...)",
    )
    fr.add_argument(
        "--force", action="store_true", help="overwrite an existing --csv or --plot file"
    )
    _units_argument(fr)
    fr.set_defaults(func=_cmd_frf)
    sp = sub.add_parser(
        "speeds", help="the speed of every body and each mesh's frequency at one input speed"
    )
    sp.add_argument("train", help=train_help)
    sp.add_argument("--input", required=True, help="the body driven (a gear, inertia ...)")
    sp.add_argument(
        "--rpm",
        type=float,
        required=True,
        help="its speed in rpm, signed: positive counter-clockwise seen from +z",
    )
    sp.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (speeds in rpm, frequencies in Hz; its 'units' field "
        "names them)",
    )
    sp.set_defaults(func=_cmd_speeds)
    cb = sub.add_parser(
        "campbell",
        help="interference (Campbell) diagram: modes, shaft and mesh order lines, crossings",
    )
    _sweep_arguments(cb, train_help, "0:6000:600")
    cb.add_argument(
        "--orders",
        default="1,2,3",
        help="mesh orders k of the k x f_mesh lines, comma-separated (default %(default)s); "
        "a hunting order as q/L (1/50,3/50,1,2)",
    )
    cb.add_argument(
        "--no-parametric",
        action="store_true",
        help="leave out the parametric lines f_mesh/2 and f_mesh",
    )
    cb.add_argument(
        "--combination",
        action="store_true",
        help="add combination lines l f_mesh = f_m + f_n (l = 1, 2)",
    )
    cb.add_argument(
        "--top",
        type=int,
        default=20,
        help="crossings printed, strongest by energy fraction first; 0 for all "
        "(default %(default)d)",
    )
    cb.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (rpm, Hz; its 'units' field names them)",
    )
    cb.add_argument(
        "--plot",
        metavar="FILE.png",
        help="write the diagram (format by suffix: .png, .pdf, .svg ...)",
    )
    cb.add_argument(
        "--at-rest",
        action="store_true",
        help="keep the modes at rest where a carrier turns (neglect its gyroscopic and "
        "centripetal terms)",
    )
    cb.add_argument("--force", action="store_true", help="overwrite an existing --plot file")
    cb.set_defaults(func=_cmd_campbell)
    ru = sub.add_parser(
        "runup",
        help="run-up response: mesh and bearing forces of every mesh order against speed",
    )
    _sweep_arguments(ru, train_help, "100:6000:300")
    ru.add_argument(
        "--orders",
        default=None,
        help="mesh orders k, each excited at k x f_mesh, comma-separated (default 1,2,3, "
        "or 1..N for the longest ste_orders series N); runouts and torque_orders are "
        "excited at their shaft orders as well; a hunting order as q/L (1/50,3/50,1,2)",
    )
    ru.add_argument(
        "--damping",
        type=float,
        default=SPEED_DAMPING,
        help="modal damping ratio of every flexible mode (default %(default)s)",
    )
    ru.add_argument(
        "--load",
        help="static mesh force for K_v = 1 + F_dyn/F_static, in the train's force unit "
        "or with a unit (500 N): one for every mesh with teeth, or MESH=N,MESH=N, or "
        "constant torques BODY=T,BODY=T balanced like simulate's (default: no K_v)",
    )
    ru.add_argument(
        "--sense",
        type=int,
        choices=(1, -1),
        default=1,
        help="the input's sense of rotation, +1 counter-clockwise or -1 clockwise: the "
        "sense in which runouts turn (default %(default)s)",
    )
    ru.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (rpm, Hz, forces; its 'units' field names them)",
    )
    ru.add_argument(
        "--plot",
        metavar="FILE.png",
        help="write the colour map of mesh force against speed and frequency",
    )
    ru.add_argument("--force", action="store_true", help="overwrite an existing --plot file")
    _units_argument(ru)
    ru.add_argument(
        "--time-varying",
        action="store_true",
        help="include the meshes' stiffness variation (periodic state by harmonic balance)",
    )
    # issue 23: torques for the static mesh force, balanced as simulate's --load
    ru.add_argument(
        "--torque",
        help="constant torques BODY=T,BODY=T (a unit allowed: driver=100 N m) giving the "
        "static mesh forces of K_v; one torque alone is balanced by a reaction at the "
        "output (or at --reaction); --load takes the same",
    )
    ru.add_argument(
        "--reaction",
        help="the body whose torque balances --torque (default: the output, with one torque)",
    )
    # issue 27: a beam shaft's stress resultants per order against speed
    ru.add_argument(
        "--outputs",
        help="beam outputs beside the forces, comma-separated: beam_shear, beam_moment, "
        "beam_axial, beam_torque, each or KIND:ELEMENT (beam_moment:s.e2); a 3-D train "
        "with beams; in --json as keys of their own",
    )
    ru.set_defaults(func=_cmd_runup)
    # issue 25: from bearing force to sound
    no = sub.add_parser(
        "noise",
        help="sound per excitation order against speed: the run-up's bearing forces "
        "through transfer functions to receivers, dB(A)",
    )
    _sweep_arguments(no, train_help, "100:6000:300")
    no.add_argument(
        "--transfer",
        required=True,
        metavar="FILE",
        help="transfer functions from bearing forces to receivers: CSV with frequency_hz "
        "and re(BEARING:x->RECEIVER), im(...) columns (x, y; a 3-D train also z, mx, my: "
        "docs/acoustics.md), or UFF 58",
    )
    no.add_argument("--receiver", default=None, help="report this receiver only")
    no.add_argument(
        "--weighting", choices=("A", "Z"), default="A", help="frequency weighting (default A)"
    )
    no.add_argument("--orders", default=None, help="mesh orders, comma-separated (as runup)")
    no.add_argument(
        "--damping",
        type=float,
        default=SPEED_DAMPING,
        help="modal damping ratio of every flexible mode (default %(default)s)",
    )
    no.add_argument(
        "--sources",
        choices=("excitations", "detail"),
        default="excitations",
        help="detail: also each mesh's STE and friction apart (two run-ups per mesh more); "
        "default %(default)s",
    )
    no.add_argument("--json", action="store_true", help="print one JSON object")
    no.add_argument("--plot", metavar="FILE.png", help="write the whine waterfall")
    no.add_argument("--force", action="store_true", help="overwrite an existing --plot file")
    no.set_defaults(func=_cmd_noise)
    st = sub.add_parser(
        "stability",
        help="parametric stability of time-varying mesh stiffness: Floquet multipliers "
        "against speed",
    )
    _sweep_arguments(st, train_help, "100:6000:300")
    st.add_argument(
        "--damping",
        default=str(SPEED_DAMPING),
        help="modal damping ratio Z of the mean system's flexible modes, held over the "
        "period, or 'element': the train's element damping (default %(default)s)",
    )
    st.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object (speeds_rpm, mesh_frequency_hz, max_multiplier, "
        "unstable, regions ...)",
    )
    st.add_argument(
        "--plot",
        metavar="FILE.png",
        help="write the largest multiplier against speed, unstable regions shaded",
    )
    st.add_argument("--force", action="store_true", help="overwrite an existing --plot file")
    st.set_defaults(func=_cmd_stability)
    si = sub.add_parser(
        "simulate",
        help="time-domain simulation with time-varying mesh stiffness and backlash",
    )
    si.add_argument("train", help=train_help)
    si.add_argument("--input", required=True, help="the body whose speed is given")
    si.add_argument("--rpm", type=float, required=True, help="its speed, rpm (> 0)")
    si.add_argument("--duration", type=float, required=True, help="seconds simulated (> 0)")
    si.add_argument(
        "--backlash",
        help='backlash of every mesh (a length, or with a unit: "50 um"; default none)',
    )
    si.add_argument(
        "--load",
        help="constant torques BODY=T,BODY=T (a unit allowed: driver=100 N m); one torque "
        "alone is balanced by a reaction at the output (default none)",
    )
    si.add_argument(
        "--reaction",
        help="the body whose torque balances --load (default: the output, with one torque)",
    )
    si.add_argument(
        "--damping",
        type=float,
        default=SPEED_DAMPING,
        help="modal damping ratio of the mean system (default %(default)s)",
    )
    si.add_argument(
        "--steps",
        type=int,
        help="a fixed step: steps per mesh period, no error estimate (default: as --rtol needs)",
    )
    si.add_argument(
        "--rtol",
        type=float,
        help="accuracy: largest error of a mesh's DTE or force against its range (default 1e-3)",
    )
    si.add_argument(
        "--allow-coarse",
        action="store_true",
        help="accept steps that resolve the highest mode with fewer than 6 per period",
    )
    si.add_argument(
        "--json",
        action="store_true",
        help="print one JSON object: per output the mean, RMS, peak and mesh harmonics",
    )
    si.add_argument(
        "--series", action="store_true", help="with --json: every time series and spectrum too"
    )
    si.set_defaults(func=_cmd_simulate)
    la = sub.add_parser("latex", help="LaTeX of the symbolic M, K, F (and q, C)")
    la.add_argument("train", help=train_help)
    la.add_argument(
        "--matrix",
        choices=["M", "K", "C", "F", "q", "eom", "all"],
        default="all",
        help="what to write: one matrix or vector, the equation of motion (eom), or all "
        "of them (C only if damped) (default %(default)s)",
    )
    la.add_argument("--standalone", action="store_true", help="a complete .tex document (pdflatex)")
    la.add_argument(
        "--style",
        choices=["bmatrix", "small"],
        default="bmatrix",
        help="matrix environment: bmatrix, or small (smallmatrix) for wide trains "
        "(default %(default)s)",
    )
    la.add_argument(
        "--zeros",
        choices=["0", "blank"],
        default="0",
        help="how zero entries are written (default %(default)s)",
    )
    la.add_argument(
        "--split",
        type=int,
        default=None,
        help="columns per block of a wide matrix (default: one block)",
    )
    la.add_argument(
        "-o",
        "--output",
        metavar="FILE",
        help="write the LaTeX to FILE instead of printing it (default: print)",
    )
    la.add_argument("--force", action="store_true", help="overwrite an existing output file")
    la.set_defaults(func=_cmd_latex)
    t = sub.add_parser("thesis", help="reproduce the thesis results (Table 3.2 ...)")
    t.add_argument(
        "--out",
        metavar="DIR",
        help="also write the results (Table 3.2, Figs. 3.4-3.14, report.md) into DIR "
        "(default: print Table 3.2 only)",
    )
    t.add_argument(
        "--force",
        action="store_true",
        help="replace DIR even if it holds files an earlier run did not write",
    )
    t.set_defaults(func=_cmd_thesis)
    # -- study (issue 28): tolerance statistics over sampled fields
    sy = sub.add_parser("study", help="statistics of outputs over sampled field tolerances")
    sy.add_argument("train", help=train_help)
    sy.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="FIELD=DIST",
        help="a field and its distribution, e.g. p1.bearing.kx='normal(82e4, 5%%)', "
        "p1-g1.stiffness='uniform(2.5e6, 3e6)', bearing_scale='normal(1, 0.1, 0.8, 1.2)' "
        "(truncated); values in the train's units or with a unit; repeat for more fields "
        "(default: none; at least one)",
    )
    sy.add_argument("--samples", type=int, default=1000, help="samples (default %(default)d)")
    sy.add_argument(
        "--outputs",
        default="peak_force,mode1_hz",
        help="comma-separated: peak_force (peak summed bearing force), peak_force_hz, "
        "modeK_hz (K-th flexible natural frequency) (default %(default)s)",
    )
    sy.add_argument(
        "--method",
        choices=("lhs", "mc"),
        default="lhs",
        help="Latin hypercube or Monte Carlo (default %(default)s)",
    )
    sy.add_argument("--seed", type=int, default=0, help="of the sampler (default %(default)d)")
    sy.add_argument(
        "--fmin", type=float, default=10.0, help="peak outputs' grid, Hz (default %(default)g)"
    )
    sy.add_argument(
        "--fmax", type=float, default=20000.0, help="peak outputs' grid, Hz (default %(default)g)"
    )
    sy.add_argument(
        "--points", type=int, default=2000, help="peak outputs' grid points (default %(default)d)"
    )
    sy.add_argument("--workers", type=int, default=None, help="worker processes (default: none)")
    sy.add_argument(
        "--scheduler", metavar="ADDRESS", help="a dask scheduler (needs geartrain[parallel])"
    )
    sy.add_argument("--json", action="store_true", help="print one JSON object")
    sy.set_defaults(func=_cmd_study)
    # loaded tooth contact: geartrain te (issue 24)
    te = sub.add_parser("te", help="loaded transmission error of a mesh from its teeth (LTCA)")
    te.add_argument("train", help=train_help)
    te.add_argument("--mesh", required=True, metavar="NAME", help="a mesh with design data")
    te.add_argument(
        "--torque",
        metavar="T",
        help="torque on the mesh's driver, > 0: a number in the train's units or with a "
        "unit ('200 N m'); required unless --loads",
    )
    te.add_argument(
        "--loads",
        metavar="START:STOP:POINTS",
        help="a Harris map: peak-to-peak STE and mesh orders 1-3 at POINTS torques "
        "(START, STOP numbers in the train's units or with a unit: '50 N m:500 N m:10')",
    )
    te.add_argument(
        "--tooth-model",
        choices=("iso6336", "potential_energy"),
        default="iso6336",
        help="single-pair tooth stiffness (default iso6336: c_gamma_alpha / eps_alpha)",
    )
    te.add_argument("--json", action="store_true", help="print one JSON object (SI)")
    te.add_argument("--plot", metavar="FILE.png", help="write the figure there")
    te.add_argument("--force", action="store_true", help="overwrite an existing --plot file")
    te.set_defaults(func=_cmd_te)
    # -- report (issue 26): the train's HTML report
    rp = sub.add_parser("report", help="one self-contained HTML page of a train's analyses")
    rp.add_argument("train", help=train_help)
    rp.add_argument("--out", required=True, metavar="FILE", help="the .html file written")
    rp.add_argument(
        "--input",
        metavar="BODY",
        help="the body driven: adds kinematics, Campbell, run-up and stability (default: "
        "none, those sections left out)",
    )
    rp.add_argument(
        "--rpm",
        default="0:6000:241",
        help="with --input: input speeds, rpm, START:STOP:POINTS, N or N,N,N (default %(default)s)",
    )
    rp.add_argument(
        "--transfers",
        metavar="FILE",
        help="with --input: a transfer-function file (docs/acoustics.md): adds the sound "
        "levels per order at its receivers",
    )
    rp.add_argument("--force", action="store_true", help="overwrite an existing --out file")
    rp.set_defaults(func=_cmd_report)
    return p


def _warning_printer():
    """A :func:`warnings.showwarning` that prints each distinct warning once, as
    ``geartrain: warning: <message>`` on stderr: no Python source line (it would name
    geartrain's internals, or the CLI's own call), and no repeat when a check runs more
    than once in a command (modes, then their labels, each check the train)."""
    from geartrain.errors import GearTrainWarning

    seen: set[tuple[type, str]] = set()

    def show(message, category, filename, lineno, file=None, line=None):
        key = (category, str(message))
        if key in seen:
            return
        seen.add(key)
        kind = "" if issubclass(category, GearTrainWarning) else f"{category.__name__}: "
        print(f"geartrain: warning: {kind}{message}", file=sys.stderr if file is None else file)

    return show


def _join_negative_values(parser: argparse.ArgumentParser, argv: list[str]) -> list[str]:
    """``--rpm -5:10:3`` as ``--rpm=-5:10:3``: argparse takes a value that starts with
    ``-`` and is not a plain number for an option, and refuses the option for want of
    its argument; a value-taking option followed by such a value is joined to it."""
    takes_value = set()
    actions = list(parser._actions)
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            for sub in a.choices.values():
                actions += sub._actions
    for a in actions:
        if a.option_strings and a.nargs is None and not isinstance(a.const, bool):
            takes_value.update(o for o in a.option_strings if o.startswith("--"))
    out: list[str] = []
    i = 0
    while i < len(argv):
        a = argv[i]
        nxt = argv[i + 1] if i + 1 < len(argv) else ""
        if a in takes_value and len(nxt) > 1 and nxt[0] == "-" and nxt[1] in "0123456789.":
            out.append(f"{a}={nxt}")
            i += 2
            continue
        out.append(a)
        i += 1
    return out


def main(argv: list[str] | None = None) -> int:
    """Run the ``geartrain`` command line.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after the program name; ``sys.argv[1:]`` if not given.

    Returns
    -------
    int
        The exit status: 0 on success, 2 for a :class:`~geartrain.errors.GearTrainError`
        (printed as ``geartrain: error: ...``), 141 when the output pipe closed early.
    """
    # the command line draws into files only: no window, whatever the machine has
    os.environ.setdefault("MPLBACKEND", "Agg")
    parser = build_parser()
    argv = _join_negative_values(parser, sys.argv[1:] if argv is None else list(argv))
    args = parser.parse_args(argv)
    if sys.stdout is None:  # started with its output closed (geartrain ... >&-)
        print("geartrain: error: standard output is closed", file=sys.stderr)
        return 2
    from geartrain.quantities import progress

    with warnings.catch_warnings():
        warnings.simplefilter("always")  # every distinct warning, each printed once:
        warnings.showwarning = _warning_printer()  # restored on leaving the block
        progress.enable()  # long runs say what they do on stderr
        try:
            return args.func(args)
        except GearTrainError as err:
            print(f"geartrain: error: {err}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            # Ctrl-C: the writers have removed their temporaries; no traceback
            print("geartrain: interrupted", file=sys.stderr)
            return 130
        except BrokenPipeError:
            # the reader went away (geartrain modes ... | head): stop quietly, and keep
            # Python's own flush at exit from raising the same error again
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
            return 141
        except OSError as err:  # the output cannot be written (a full disk, /dev/full)
            print(f"geartrain: error: cannot write the output: {err}", file=sys.stderr)
            return 2
        finally:
            progress.enable(False)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
