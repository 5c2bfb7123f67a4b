"""Build the report: run the sections in order into one page and write it."""

from __future__ import annotations

import os
from pathlib import Path

from geartrain.errors import GearTrainError
from geartrain.quantities.files import check_target, write_text
from geartrain.quantities.speeds import Sweep
from geartrain.version import __version__
from geartrain.webreport import builtin  # noqa: F401  (registers the built-in sections)
from geartrain.webreport.page import esc, num, page
from geartrain.webreport.sections import Context, ordered

#: The input speeds of the sections over speed when none are given, rpm.
DEFAULT_RPM = Sweep(0.0, 6000.0, 241)


def build(ctx: Context) -> str:
    """The report's HTML: every registered section that applies, in order.

    Parameters
    ----------
    ctx : Context

    Returns
    -------
    str
    """
    done = []
    for s in ordered():
        body = s.fn(ctx)
        if body is not None:
            done.append((s.name, s.title, body))
    # the warnings section reads what the others recorded: it runs last, so build it again
    last = [s for s in ordered() if s.name == "warnings"]
    if last:
        done = [d for d in done if d[0] != "warnings"]
        done.append(("warnings", last[0].title, last[0].fn(ctx)))
    train = ctx.train
    speed = ""
    if ctx.input is not None:
        n = ctx.speeds()
        speed = f"; input {esc(ctx.input)} at {num(n[0])}-{num(n[-1])} rpm ({len(n)} speeds)"
    note = (
        f'<p class="note">geartrain {esc(__version__)} report of {esc(train.name)}: '
        f"{len(train.bodies)} bodies, {len(list(train.elements()))} elements, units "
        f"{esc(train.units or 'SI')}{speed}. Every figure is interactive: hover for "
        "values, drag to zoom, double-click to reset; the page needs no network.</p>"
    )
    return page(f"{train.name}: vibration report", done, note)


def report(
    train,
    path: str | Path,
    *,
    input: str | None = None,
    rpm=None,
    frequencies=(10.0, 20000.0, 1000),
    damping: float = 0.01,
    overwrite: bool = False,
    transfers=None,
) -> Path:
    """Write the HTML report of ``train``: one self-contained page (plotly's JavaScript
    embedded once, no network needed to view it) with a section per analysis that
    applies: the model (topology, parameters with units, design data, kinematics),
    the modes and their shapes, the Campbell diagram, the FRFs with their peaks, the
    loaded transmission error (where a mesh's STE is computed from its teeth), the
    run-up per order, the sound levels (with a transfer file), the stability map (where
    a stiffness varies), and the warnings.

    Parameters
    ----------
    train : GearTrain
    path : str or Path
        The ``.html`` file written (atomically; refused before any numerics if it
        exists, unless ``overwrite``).
    input : str, optional
        The body driven: the sections over speed (kinematics, Campbell, run-up,
        stability) need it and are left out without it.
    rpm : Sweep, float or array_like, optional
        The input speeds, rpm (default ``Sweep(0, 6000, 241)``).
    frequencies : (fmin, fmax, points) or array_like
        The FRFs' frequencies, Hz (default 10-20,000 Hz, 1,000 log-spaced points).
    damping : float
        The FRFs' modal damping ratio (default 0.01).
    overwrite : bool
        Replace an existing file.
    transfers : str, Path or Transfers, optional
        A transfer-function file (docs/acoustics.md), or one already read: adds the
        sound levels per order at its receivers over the speed range (needs ``input``).

    Returns
    -------
    Path
        The file written.

    Raises
    ------
    GearTrainError
        An existing ``path`` without ``overwrite``, an unknown ``input`` body.

    Examples
    --------
    >>> import geartrain as gt, tempfile, pathlib
    >>> out = pathlib.Path(tempfile.mkdtemp()) / "model_a.html"
    >>> gt.report(gt.models.model_a(), out).stat().st_size > 1e6
    True
    """
    path = Path(path)
    check_target(path, overwrite=overwrite)
    if input is not None and input not in train.bodies:
        raise GearTrainError(
            f"report: unknown input body {input!r} of train {train.name!r} (bodies: "
            f"{', '.join(train.bodies)})"
        )
    rpm = DEFAULT_RPM if rpm is None else rpm
    if hasattr(train, "snapshot"):
        train = train.snapshot()
    # a file named is checked here, before any numerics; a Transfers already read is not
    if isinstance(transfers, (str, os.PathLike)) and not Path(transfers).is_file():
        raise GearTrainError(f"report: transfers: no such file {str(transfers)!r}")
    ctx = Context(train, input=input, rpm=rpm, frequencies=frequencies, damping=damping,
                  transfers=transfers)  # fmt: skip
    text = build(ctx)
    write_text(path, text, overwrite=overwrite)
    return path
