"""The result of a forced response: complex spectra labelled by component.

A :class:`Response` holds the frequencies, one complex column per output channel
``(kind, component, part)`` and what it needs to present them: units, and the lines
of action of the bodies whose vector outputs (bearing forces, in global ``x`` and
``y``) may be read along the LOA and OLOA. A batch of cases (a study) adds leading
axes to ``values`` and to everything the accessors return.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from geartrain.analysis.results import Result, draw, noise_floor, peak
from geartrain.components import output_dimension
from geartrain.errors import GearTrainError, ParameterError, TopologyError
from geartrain.numeric import kernels
from geartrain.numeric.channels import DISPLACEMENT
from geartrain.numeric.channels import same_direction as _same_direction
from geartrain.quantities.files import write_atomic
from geartrain.quantities.units import unit_of
from geartrain.quantities.validation import check_number
from geartrain.quantities.values import check_system, rescale

#: The output kind of every DOF's own response (a coordinate, not a vector part).

#: Parts of a vector output in the global frame.
VECTOR = ("x", "y")


#: The most points a ``(fmin, fmax, n)`` grid may have (8 MB of frequencies; the
#: responses are as many rows again for every output).
MAX_POINTS = 1_000_000

#: The frequency range (Hz) whose angular frequency squared is a normal, finite float:
#: outside it ``omega^2`` underflows to zero or overflows, and the response is 0/0.
F_LIMITS = (np.sqrt(np.finfo(float).tiny) / (2 * np.pi), np.sqrt(np.finfo(float).max) / (2 * np.pi))


def _check_range(f: np.ndarray, what: str) -> None:
    lo, hi = F_LIMITS
    if np.any(f < lo) or np.any(f > hi):
        bad = f[(f < lo) | (f > hi)][0]
        raise ParameterError(
            f"{what}: {bad:g} Hz is outside {lo:.3g}-{hi:.3g} Hz, where (2 pi f)^2 is a "
            "normal, finite floating-point number"
        )


def frequency_grid(frequencies=None, *, fmin=10.0, fmax=20000.0, points=1000) -> np.ndarray:
    """Frequencies in Hz: an explicit array, a ``(fmin, fmax, n)`` tuple, or the keywords.

    Tuples and keywords give ``n`` log-spaced points, ``fmin`` and ``fmax`` included.

    Parameters
    ----------
    frequencies : array_like, tuple or None
        A 1-D array of real frequencies > 0 Hz (numbers, not strings or booleans), or
        ``(fmin, fmax, n)`` with an integer ``2 <= n <=`` :data:`MAX_POINTS`.
    fmin, fmax, points
        The grid when ``frequencies`` is None.

    Returns
    -------
    ndarray of float

    Raises
    ------
    ParameterError
        Naming the argument, for any other value; every frequency must lie within
        :data:`F_LIMITS`.
    """

    if isinstance(frequencies, tuple) and len(frequencies) != 3:
        # a tuple is a grid; (10, 5) read as two frequencies would pass silently
        raise ParameterError(
            f"frequencies: a tuple is the grid (fmin, fmax, n), got {frequencies!r}; give "
            "a list or an array for explicit frequencies"
        )
    if frequencies is not None and not isinstance(frequencies, tuple):
        shape = "a 1-D array of numbers or (fmin, fmax, n)"
        if isinstance(frequencies, (str, bytes, dict, set, frozenset)) or (
            isinstance(frequencies, (list, tuple))
            and any(isinstance(x, (bool, np.bool_, str, bytes)) for x in frequencies)
        ):
            raise ParameterError(f"frequencies must be {shape}, got {frequencies!r}")
        try:
            f = np.asarray(frequencies)
        except (TypeError, ValueError):  # ragged nesting, say
            raise ParameterError(f"frequencies must be {shape}, got {frequencies!r}") from None
        if f.dtype.kind not in "iuf":
            raise ParameterError(
                f"frequencies must be {shape} (real numbers in Hz), got an array of "
                f"{f.dtype} {frequencies!r}"
            )
        if f.ndim != 1:
            raise ParameterError(
                f"frequencies must be {shape}, got an array of shape {f.shape}"
                + (" (give [f] for one frequency)" if f.ndim == 0 else "")
            )
        f = f.astype(float)
        if f.size == 0:
            raise ParameterError("frequencies: empty array")
        if not np.all(np.isfinite(f)) or np.any(f <= 0):
            raise ParameterError("frequencies must be finite and > 0 Hz")
        _check_range(f, "frequencies")
        return f
    if frequencies is not None:
        fmin, fmax, points = frequencies
    fmin = check_number("frequency grid", "fmin", fmin)
    fmax = check_number("frequency grid", "fmax", fmax)
    if fmax < fmin:
        raise ParameterError(f"frequency grid: fmax ({fmax:g}) < fmin ({fmin:g})")
    _check_range(np.array([fmin, fmax]), "frequency grid")
    if (
        isinstance(points, (bool, np.bool_))
        or not isinstance(points, (int, np.integer))
        or points < 2
    ):
        raise ParameterError(f"frequency grid: points must be an integer >= 2, got {points!r}")
    if points > MAX_POINTS:
        raise ParameterError(
            f"frequency grid: points must be at most {MAX_POINTS:,}, got {points:,}"
            if points < 10**30
            else f"frequency grid: points must be at most {MAX_POINTS:,}, got an integer "
            f"of {len(str(int(points)))} digits"
        )
    return np.geomspace(fmin, fmax, int(points))


@dataclass(repr=False)
class Response(Result):
    """Complex frequency responses, labelled by component.

    ``values`` and the accessors :meth:`mesh_force`, :meth:`dte`, :meth:`shaft_torque`,
    :meth:`displacement` and :meth:`output` are **complex** amplitudes;
    :meth:`bearing_force` is the real **magnitude** ``sqrt(|F_x|^2 + |F_y|^2)`` unless
    a part is asked for (complex ``"x"``, ``"y"``, ``"loa"``, ``"oloa"``), and
    :meth:`bearing_force_sum` a real magnitude too. :meth:`magnitude` gives any output's
    real magnitude, :meth:`complex_amplitude` its complex value, whatever its kind.

    Attributes
    ----------
    frequency_hz : ndarray, shape (n_f,)
    outputs : list of (kind, component, part)
        Label of each column of ``values``. Bearing-force parts are ``"x"`` and ``"y"``
        (global frame); displacement parts are the coordinate (``"x"``, ``"theta"``);
        others ``None``.
    values : ndarray, complex, shape (..., n_f, n_outputs)
    info : dict
        How it was computed (train, damping, method).
    lines : dict
        ``{component: {element: psi}}``: the LOA angles (radians) of the elements with a
        line of action at the body of each vector output (a bearing's gear and its
        meshes), for the ``"loa"``/``"oloa"`` parts.
    units : str
        The unit system of the values (the train's; :meth:`to_units` converts).
    contributions : ndarray or None
        With ``response(..., contributions=True)``: each input's share of each output,
        ``(n_f, n_outputs, n_inputs)``, summing to ``values`` over the last axis.
    inputs : list of (kind, component, input)
        Labels of the last axis of ``contributions`` (the inputs that act).
    """

    frequency_hz: np.ndarray
    outputs: list[tuple[str, str, str | None]]
    values: np.ndarray
    info: dict = field(default_factory=dict)
    lines: dict = field(default_factory=dict)
    units: str = ""
    contributions: np.ndarray | None = None
    inputs: list = field(default_factory=list)

    drawer: ClassVar[str] = "spectra"
    arrays: ClassVar[tuple[str, ...]] = ("frequency_hz", "values", "contributions")

    def __post_init__(self):
        self._index = {o: i for i, o in enumerate(self.outputs)}

    def _title(self) -> str:
        batch = self.values.shape[:-2]
        kinds: dict[str, set] = {}
        for k, c, _ in self.outputs:
            kinds.setdefault(k, set()).add(c)
        f = self.frequency_hz
        span = f"{f[0]:g}-{f[-1]:g} Hz" if len(f) else "no frequencies"
        cases = f", {int(np.prod(batch))} cases" if batch else ""
        shown = ", ".join(f"{len(n)} {k}" for k, n in kinds.items())
        method = self.info.get("method")
        return (
            f"{self.info.get('train', '')!r}: {len(f)} points, {span}{cases}; "
            f"{shown}; units {self.units or '?'}{f'; {method}' if method else ''}"
        )

    def peaks(self) -> str:
        """The table of ``geartrain frf``: the peak of the summed and of every bearing
        force (magnitudes), and of every mesh force and DTE (moduli of the complex
        amplitudes), with its frequency and unit.

        Returns
        -------
        str
        """
        if self.values.ndim > 2:
            raise ParameterError("peaks of one case at a time: response.case(i).peaks()")
        force = self.unit("bearing_force") if self.components("bearing_force") else ""
        rows = []
        if self.components("bearing_force"):
            rows.append(("summed bearing force", self.bearing_force_sum(), force))
        rows += [
            (f"bearing force {g}", self.bearing_force(g), force)
            for g in self.components("bearing_force")
        ]
        rows += [
            (f"mesh force {m}", abs(self.mesh_force(m)), self.unit("mesh_force"))
            for m in self.components("mesh_force")
        ]
        rows += [(f"DTE {m}", abs(self.dte(m)), self.unit("dte")) for m in self.components("dte")]
        f = self.frequency_hz
        # an output below the noise floor of its dimension (the largest of the outputs
        # of that unit) is rounding noise: zero, no peak; the others refined off the grid
        floors = {u: noise_floor([y for _, y, uu in rows if uu == u]) for _, _, u in rows}
        lines = [f"{'output':<28} {'peak':>12} {'at (Hz)':>10}  unit"]
        for name, y, unit in rows:
            pk = peak(f, y, floors[unit])
            if pk.at is None:
                lines.append(f"{name:<28} {0:>12} {'-':>10}  {unit}  ({pk.note})")
                continue
            note = f"  ({pk.note})" if pk.note else ""
            lines.append(f"{name:<28} {pk.value:>12.5g} {pk.at:>10.1f}  {unit}{note}")
        return "\n".join(lines)

    def summary(self) -> str:
        """What the response is and its :meth:`peaks` table (for a batch, the cases'
        count: ``response.case(i)`` is one case).

        Returns
        -------
        str
        """
        head = f"Response {self._title()}"
        if self.values.ndim > 2:
            return head + "\none table per case: response.case(i).summary()"
        return head + "\n" + self.peaks()

    # ------------------------------------------------------------------ access
    def _column(self, kind: str, component: str, part: str | None = None) -> np.ndarray:
        return self.values[..., self._position(kind, component, part)]

    def _position(self, kind: str, component: str, part: str | None = None) -> int:
        """The column of an output, or a TopologyError naming what there is."""
        i = self._index.get((kind, component, part))
        if i is None:
            known = sorted({c for k, c, _ in self.outputs if k == kind})
            if not known:
                kinds = sorted({k for k, _, _ in self.outputs})
                raise TopologyError(f"response has no output kind {kind!r} (it has: {kinds})")
            # the part only when the component exists: 'zz' is unknown, not its 'x'
            shown = f" part {part!r}" if part and component in known else ""
            raise TopologyError(
                f"response has no {kind} output for {component!r}{shown} (available: {known})"
            )
        return i

    def components(self, kind: str) -> list[str]:
        """Components that have an output of ``kind``, in order.

        Parameters
        ----------
        kind : str
            An output kind (``"bearing_force"``, ``"mesh_force"``, ``"dte"``,
            ``"displacement"`` ...).

        Returns
        -------
        list of str
            Their names, in output order (empty if the kind has no output).
        """
        seen = []
        for k, c, _ in self.outputs:
            if k == kind and c not in seen:
                seen.append(c)
        return seen

    def line_of_action(self, component: str, element: str | None = None):
        """The LOA angle (radians) along which ``component``'s vector output is read:
        that of ``element``, or the one LOA all elements at its body share.

        Parameters
        ----------
        component : str
            A component with a vector output (a gear's bearing).
        element : str, optional
            One element at its body with a line of action (a mesh); default None:
            the LOA all of them share.

        Returns
        -------
        float or ndarray
            The LOA angle psi in radians (an array over the cases of a batch).

        Raises
        ------
        TopologyError
            If the body's elements have different LOAs (name them and the per-element
            form ``loa:ELEMENT``), or none.
        """
        lines = self.lines.get(component, {})
        if element is not None:
            if element not in lines:
                raise TopologyError(
                    f"{component!r}: no line of action of {element!r} at its body "
                    f"(elements with one: {sorted(lines)})"
                )
            return lines[element]
        if not lines:
            raise TopologyError(
                f"{component!r}: its body has no mesh, so no line of action: use the "
                "global parts 'x' and 'y'"
            )
        values = list(lines.values())
        first = np.asarray(values[0])
        if all(np.all(_same_direction(first, v)) for v in values):
            return first
        shown = ", ".join(f"{m} at {np.degrees(v).round(6).tolist()} deg" for m, v in lines.items())
        raise TopologyError(
            f"{component!r}: the meshes at its body have different lines of action "
            f"({shown}); "
            f"give one with 'loa:MESH' or 'oloa:MESH', e.g. 'loa:{next(iter(lines))}', "
            "or use the global parts 'x' and 'y'"
        )

    def has_line_of_action(self, component: str) -> bool:
        """Whether the elements at ``component``'s body share one line of action.

        Parameters
        ----------
        component : str
            A component with a vector output (a gear's bearing).

        Returns
        -------
        bool
            True if :meth:`line_of_action` gives one angle for it (its parts
            ``"loa"``, ``"oloa"`` exist), False if it has no LOA or several.
        """
        try:
            self.line_of_action(component)
        except TopologyError:
            return False
        return True

    def vector(self, kind: str, component: str, part: str = "magnitude") -> np.ndarray:
        """A vector output's part: complex ``"x"``, ``"y"`` (global), ``"loa"``,
        ``"oloa"`` (along and across the line of action; ``"loa:MESH"`` for one mesh's),
        or the real ``"magnitude"`` ``sqrt(|F_x|^2 + |F_y|^2)``.

        Parameters
        ----------
        kind : str
            A vector output kind (``"bearing_force"``).
        component : str
            Its component (a gear's bearing name).
        part : str, optional
            ``"x"``, ``"y"``, ``"loa"``, ``"oloa"``, ``"loa:MESH"``, ``"oloa:MESH"``
            or ``"magnitude"`` (default).

        Returns
        -------
        ndarray, shape (..., n_f)
            Complex for the directional parts, real for ``"magnitude"``, in the
            response's units.
        """
        if not isinstance(part, str):
            raise ParameterError(
                f"{kind} {component!r}: part must be a string (x, y, loa, oloa, loa:MESH, "
                f"oloa:MESH or magnitude), got {part!r}"
            )
        if part == "magnitude":
            self._position(kind, component, "x")  # names the component if it has none
            return self._magnitudes(kind, [component])[0][..., 0]
        if part in VECTOR or (kind, component, part) in self._index:
            return self._column(kind, component, part)  # (a 3-D bearing's "z" too)
        head, colon, element = part.partition(":")
        if head not in ("loa", "oloa") or (colon and not element):
            own = [p for k, c, p in self.outputs if k == kind and c == component]
            extra = "".join(f"{p}, " for p in own if p not in VECTOR)
            raise ParameterError(
                f"{kind} part must be x, y, {extra}loa, oloa, loa:MESH, oloa:MESH or magnitude, "
                f"got {part!r}"
            )
        x, y = self._column(kind, component, "x"), self._column(kind, component, "y")
        psi = np.asarray(self.line_of_action(component, element or None))[..., None]
        c, s = np.cos(psi), np.sin(psi)
        if c.ndim == 1 and c[0] == 1.0 and s[0] == 0.0:  # the thesis's LOA along x
            return x if head == "loa" else y
        return c * x + s * y if head == "loa" else c * y - s * x

    def bearing_force(self, gear: str, part: str = "magnitude") -> np.ndarray:
        """Dynamic bearing force of ``gear`` (its bearing's name): complex parts ``"x"``,
        ``"y"``, ``"loa"``, ``"oloa"`` (``"loa:MESH"``), or the real ``"magnitude"``
        ``sqrt(|F_loa|^2 + |F_oloa|^2)`` (Eqs. 2.12-2.14).

        Parameters
        ----------
        gear : str
            The gear (its bearing's name).
        part : str, optional
            A part of :meth:`vector`; default ``"magnitude"``.

        Returns
        -------
        ndarray, shape (..., n_f)
            Force in the response's units: complex for ``"x"``, ``"y"``, ``"loa"``,
            ``"oloa"``, real magnitudes for ``"magnitude"``.
        """
        return self.vector("bearing_force", gear, part)

    def bearing_force_parts(self, gear: str) -> dict[str, np.ndarray]:
        """The real amplitudes ``|F_part|`` of ``gear``'s bearing force: ``x``, ``y``
        (global), and ``loa``, ``oloa`` where the gear's meshes share a line of action
        (the parts of ``geartrain frf --json`` but its ``magnitude``).

        Parameters
        ----------
        gear : str

        Returns
        -------
        dict of str to ndarray of float
        """
        parts = VECTOR + (("loa", "oloa") if self.has_line_of_action(gear) else ())
        return {p: np.abs(self.bearing_force(gear, p)) for p in parts}

    def bearing_force_sum(self) -> np.ndarray:
        """Sum of every bearing-force magnitude (thesis Fig. 3.4).

        Returns
        -------
        ndarray, shape (..., n_f)
            Real, in the response's force unit.
        """
        return self._magnitudes("bearing_force", self.components("bearing_force"), each=False)[1]

    def _magnitudes(
        self, kind: str, names: list[str], each: bool = True
    ) -> tuple[np.ndarray | None, np.ndarray]:
        """``sqrt(|F_x|^2 + |F_y|^2)`` of ``names``, shape ``(..., n_f, len(names))``
        (None unless ``each``), and its sum over them, shape ``(..., n_f)``."""

        xs = np.array([self._index[(kind, g, "x")] for g in names], np.intp)
        ys = np.array([self._index[(kind, g, "y")] for g in names], np.intp)
        if not names:  # a train without one (no bearing at all): the empty sum, 0
            shape = self.values.shape[:-1]
            return np.zeros(shape + (0,)), np.zeros(shape)
        fused = self._fused_magnitudes(xs, ys, each)
        if fused is not None:
            return fused
        values = np.ascontiguousarray(self.values)
        batch, (n_f, n_out) = values.shape[:-2], values.shape[-2:]
        parts = values.view(float).reshape(-1, n_f, 2 * n_out)  # interleaved re, im
        out = np.empty(parts.shape[:2] + (len(names),))
        total = np.empty(parts.shape[:2])
        with np.errstate(over="ignore"):  # an overflow is caught just below
            kernels.pair_magnitudes(parts, xs, ys, out, total)
        if not np.isfinite(total).all():  # |F|^2 overflowed: hypot, which scales first
            out = np.hypot(np.abs(values[..., xs]), np.abs(values[..., ys])).reshape(out.shape)
            total = np.zeros(out.shape[:2])
            for j in range(out.shape[2]):  # in the kernel's order
                total += out[:, :, j]
            if not np.isfinite(total).all():
                raise GearTrainError(
                    f"{kind} magnitudes overflow double precision (beyond 1.8e308): "
                    "rescale the train's units"
                )
        return out.reshape(batch + out.shape[1:]), total.reshape(batch + (n_f,))

    def _fused_magnitudes(self, xs, ys, each: bool):
        """The magnitudes computed without the values (a deferred response), or None."""
        return None

    def magnitude(self, kind: str, component: str, part: str | None = None) -> np.ndarray:
        """The real magnitude of any output: ``|output(kind, component, part)|``, and for
        a vector output without a part ``sqrt(|F_x|^2 + |F_y|^2)``.

        Parameters
        ----------
        kind, component, part : str
            As :meth:`output`.

        Returns
        -------
        ndarray of float
        """
        if part is None and (kind, component, "x") in self._index and kind != DISPLACEMENT:
            return self.vector(kind, component, "magnitude")
        return np.abs(self.output(kind, component, part))

    def complex_amplitude(self, kind: str, component: str, part: str | None = None):
        """The complex amplitude of any output (a vector output's parts ``"x"``, ``"y"``,
        ``"loa"``, ``"oloa"``; its magnitude is real: :meth:`magnitude`).

        Parameters
        ----------
        kind, component, part : str
            As :meth:`output`.

        Returns
        -------
        ndarray of complex
        """
        if part == "magnitude":
            raise ParameterError(
                f"{kind} {component!r}: the magnitude is real, not a complex amplitude: "
                "use magnitude()"
            )
        if part is None and (kind, component, "x") in self._index and kind != DISPLACEMENT:
            raise ParameterError(
                f"{kind} {component!r} is a vector: give its part (x, y, loa, oloa)"
            )
        return self.output(kind, component, part)

    def mesh_force(self, mesh: str) -> np.ndarray:
        """Complex dynamic mesh force (Eq. 2.16); its magnitude is ``abs()`` of it.

        Parameters
        ----------
        mesh : str
            The mesh's name.

        Returns
        -------
        ndarray, complex, shape (..., n_f)
            Force in the response's units.
        """
        return self._column("mesh_force", mesh)

    def dte(self, mesh: str) -> np.ndarray:
        """Complex dynamic transmission error (Eq. 2.15).

        Parameters
        ----------
        mesh : str
            The mesh's name.

        Returns
        -------
        ndarray, complex, shape (..., n_f)
            Length along the line of action, in the response's units.
        """
        return self._column("dte", mesh)

    def shaft_torque(self, shaft: str) -> np.ndarray:
        """Complex dynamic shaft torque.

        Parameters
        ----------
        shaft : str
            The shaft's name.

        Returns
        -------
        ndarray, complex, shape (..., n_f)
            Torque in the response's units.
        """
        return self._column("shaft_torque", shaft)

    def displacement(self, dof: str) -> np.ndarray:
        """Complex response of the DOF ``dof`` (e.g. ``"p1.x"``).

        Parameters
        ----------
        dof : str
            A DOF name, ``"node.coord"``; the response must have been computed with
            displacement outputs.

        Returns
        -------
        ndarray, complex, shape (..., n_f)
            Length (``x``, ``y``) or angle (``theta``, rad), in the response's units.
        """
        if not isinstance(dof, str):
            raise TopologyError(f"displacement: a DOF is named 'node.coord', got {dof!r}")
        node, _, coord = dof.rpartition(".")
        return self._column("displacement", node, coord)

    def output(self, kind: str, component: str, part: str | None = None) -> np.ndarray:
        """Any output: ``output("mesh_force", "p1-g1")``, ``output("bearing_force",
        "p1", "loa")``; vector outputs take the parts of :meth:`vector`.

        Parameters
        ----------
        kind : str
            The output kind (``"mesh_force"``, ``"bearing_force"``, ``"dte"``,
            ``"displacement"`` ...).
        component : str
            The component's name (a node's for ``"displacement"``).
        part : str, optional
            The part: a vector part of :meth:`vector`, a displacement's coordinate,
            or a kind's named part (a pin force's ``"radial"``); default None for
            scalar outputs.

        Returns
        -------
        ndarray, shape (..., n_f)
            Complex values, real for a ``"magnitude"`` part.
        """
        if kind != DISPLACEMENT and (kind, component, "x") in self._index:
            if part not in (None, "x", "y"):
                return self.vector(kind, component, part)
        return self._column(kind, component, part)

    def contribution(self, kind: str, component: str, input: str, part: str | None = None):
        """The share of every output that one input causes: ``contribution("mesh",
        "p1-g1", "friction_ste")[:, j]`` is output ``j``'s (``outputs[j]``).

        Parameters
        ----------
        kind : str
            The kind of the component the input acts on (``"mesh"``).
        component : str
            That component's name.
        input : str
            Its input (``"ste"``, ``"friction_ste"`` ...), as in :attr:`inputs`.
        part : str, optional
            Not used: every output's column is returned.

        Returns
        -------
        ndarray, complex, shape (..., n_f, n_outputs)
            Summed over every input in :attr:`inputs`, this is ``values``.

        Raises
        ------
        ParameterError
            If the response was computed without ``contributions=True``.
        """
        if self.contributions is None:
            raise ParameterError("computed without contributions=True")
        try:
            j = self.inputs.index((kind, component, input))
        except ValueError:
            raise TopologyError(
                f"no acting input {input!r} of {kind} {component!r} (inputs: {self.inputs})"
            ) from None
        return self.contributions[..., j]

    def case(self, index) -> Response:
        """One case of a batched response.

        Parameters
        ----------
        index : int
            The case, in ``[-n, n)`` for a batch of ``n``.

        Returns
        -------
        Response
            That case's response (frequencies, outputs, units shared).
        """
        if self.values.ndim < 3:
            raise ParameterError("case(): this response is one train's, not a batch of cases")
        n = self.values.shape[0]
        if (
            isinstance(index, (bool, np.bool_))
            or not isinstance(index, (int, np.integer))
            or not -n <= index < n
        ):
            raise ParameterError(f"case(): index must be an integer in [0, {n}), got {index!r}")
        lines = {
            c: {m: np.asarray(v)[index] if np.ndim(v) else v for m, v in ls.items()}
            for c, ls in self.lines.items()
        }
        return Response(
            self.frequency_hz, self.outputs, self.values[index], dict(self.info), lines, self.units
        )

    # ------------------------------------------------------------------ export
    def unit(self, kind: str, part: str | None = None) -> str:
        """The unit of an output kind: its dimension and the unit of that in the
        response's system (``"force [lbf]"``, ``"length [m]"``, ``"angle [rad]"``).

        Parameters
        ----------
        kind : str
            An output kind (``"bearing_force"``, ``"dte"``, ``"displacement"`` ...).
        part : str, optional
            Its part, where the dimension depends on it (a displacement's ``"x"`` or
            ``"theta"``); default None.

        Returns
        -------
        str
            ``"dimension [unit]"``.
        """

        q = output_dimension(kind, part)
        return f"{q} [{unit_of(q, self.units)}]"

    def to_units(self, units: str) -> Response:
        """The same response in unit system ``units`` (``"SI"``, ``"in-lbf-s"`` ...):
        each output column scaled by the factor of its dimension (frequencies stay Hz,
        phases unchanged).

        Parameters
        ----------
        units : str
            A unit system (:mod:`geartrain.quantities.units`).

        Returns
        -------
        Response
            A new response; this one is unchanged.

        Raises
        ------
        ParameterError
            If ``units`` is not a known system.
        """

        units = check_system("units", units)
        scale = np.array(
            [rescale(output_dimension(k, p), self.units, units) for k, _, p in self.outputs]
        )
        same = bool(np.all(scale == 1.0))
        values = self.values if same else self.values * scale
        contributions = self.contributions
        if contributions is not None and not same:
            contributions = contributions * scale[:, None]
        return Response(
            self.frequency_hz,
            self.outputs,
            values,
            dict(self.info),
            self.lines,
            units,
            contributions,
            list(self.inputs),
        )

    def to_dict(self) -> dict:
        """Magnitudes (moduli of the complex amplitudes), what ``geartrain frf --json``
        prints; a batch gives one list per case.

        Every gear's bearing force has ``x``, ``y`` (global) and ``magnitude``, and
        ``loa``, ``oloa`` too where the gear's meshes share a line of action (the thesis
        models); ``units`` names the unit of every key.

        Returns
        -------
        dict
            ``frequency_hz``, ``bearing_force`` (``{gear: {part: [...]}}``),
            ``bearing_force_sum``, one entry per other output kind (``mesh_force``,
            ``dte``, ``shaft_torque`` ...: ``{component: [...]}`` or ``{component:
            {part: [...]}}``), and ``units``.
        """
        out: dict[str, Any] = {"frequency_hz": self.frequency_hz.tolist()}
        gears = self.components("bearing_force")
        if gears:
            out["bearing_force"] = {}
            for g in gears:
                parts = {p: v.tolist() for p, v in self.bearing_force_parts(g).items()}
                parts["magnitude"] = self.bearing_force(g).tolist()
                out["bearing_force"][g] = parts
            out["bearing_force_sum"] = self.bearing_force_sum().tolist()
        # every other reported kind, in output order: a scalar per component (mesh_force,
        # dte, shaft_torque ...) or its parts (a pin's radial and tangential force)
        kinds = [k for k in dict.fromkeys(o[0] for o in self.outputs)]
        for kind in kinds:
            if kind in ("bearing_force", DISPLACEMENT):
                continue
            out[kind] = {}
            for i, (k, comp, part) in enumerate(self.outputs):
                if k != kind:
                    continue
                col = np.abs(self.values[..., i]).tolist()
                if part is None:
                    out[kind][comp] = col
                else:
                    out[kind].setdefault(comp, {})[part] = col
        out["units"] = self._json_units(out)
        return out

    def _json_units(self, out: dict) -> dict:
        """The unit of each quantity key of ``out`` (from :meth:`unit`), and the unit
        system."""
        units = {"system": self.units, "frequency_hz": "Hz"}
        for key in out:
            if key != "frequency_hz":
                try:
                    units[key] = self.unit("bearing_force" if key == "bearing_force_sum" else key)
                except TopologyError:  # a key that is no output kind: no unit to name
                    pass
        return units

    def to_csv(self, path: str | Path, *, overwrite: bool = False) -> None:
        """One row per frequency (and case, for a batch); magnitude and phase (degrees)
        of every output. Written atomically; an existing file is kept unless
        ``overwrite``.

        Parameters
        ----------
        path : str or Path
            The CSV file to write.
        overwrite : bool, optional
            Replace an existing file; default False (a GearTrainError instead).
        """
        batch = self.values.shape[:-2]
        header = (["case"] if batch else []) + ["frequency_hz"]
        for kind, comp, part in self.outputs:
            label = f"{kind}:{comp}" + (f":{part}" if part else "")
            header += [f"{label}:abs", f"{label}:phase_deg"]
        values = self.values.reshape((-1,) + self.values.shape[-2:])
        cases = list(np.ndindex(*batch)) if batch else [None]

        def write(fh):
            w = csv.writer(fh)
            w.writerow(header)
            for c, block in zip(cases, values):
                mag, ph = np.abs(block), np.degrees(np.angle(block))
                for i, f in enumerate(self.frequency_hz):
                    row = ([",".join(map(str, c))] if c is not None else []) + [repr(float(f))]
                    for j in range(len(self.outputs)):
                        row += [repr(float(mag[i, j])), repr(float(ph[i, j]))]
                    w.writerow(row)

        write_atomic(path, write, overwrite=overwrite)

    def plot(self, *outputs: str, ax=None, path=None, title: str = "", overwrite: bool = False):
        """Magnitudes on log axes: ``plot("bearing_force:p1", "mesh_force:p1-g1")``;
        with no argument, the summed bearing force and every mesh force.

        Parameters
        ----------
        *outputs : str
            ``"kind:component"`` or ``"kind:component:part"``, one curve each (a
            bearing force's magnitude unless a part is given).
        ax : matplotlib.axes.Axes, optional
            Draw into it; default None: a new figure.
        path : str or Path, optional
            Save the figure there.
        title : str, optional
            Default: the train's name.
        overwrite : bool, optional
            Replace an existing ``path``; default False.

        Returns
        -------
        matplotlib.axes.Axes
        """

        if self.values.ndim > 2:
            raise ParameterError("plot one case at a time: response.case(i).plot(...)")
        f = self.frequency_hz
        curves = {}
        if not outputs:
            if self.components("bearing_force"):
                curves["summed bearing force"] = (f, self.bearing_force_sum())
            outputs = tuple(f"mesh_force:{m}" for m in self.components("mesh_force"))
        kinds = set()
        for item in outputs:
            kind, _, rest = str(item).partition(":")
            comp, _, part = rest.partition(":")
            y = self.output(kind, comp, part or ("magnitude" if kind == "bearing_force" else None))
            curves[f"{kind.replace('_', ' ')} {comp}" + (f" {part}" if part else "")] = (f, y)
            kinds.add(kind)
        kinds = kinds or {"bearing_force"}
        ylabel = " / ".join(sorted({self.unit(k) for k in kinds}))
        title = title or self.info.get("train", "")
        return draw(
            "spectra", curves, ylabel=ylabel, title=title, ax=ax, path=path, overwrite=overwrite
        )


class _DeferredResponse(Response):
    """A :class:`Response` whose ``values`` are computed when first read: a batch of
    variants (:meth:`geartrain.analysis.harmonic.HarmonicAnalysis.response`), whose
    study may reduce it to bearing-force magnitudes alone, which ``magnitudes`` gives
    straight from the modal data, the same numbers bit for bit. Once the values are
    read (any accessor but the magnitudes, ``repr``, a pickle) it is a plain response."""

    _compute = None
    _fused = None

    @property
    def values(self):
        v = self.__dict__.get("_values")
        if v is None and self._compute is not None:
            v = self.__dict__["_values"] = self._compute()
            self._compute = self._fused = None
        return v

    @values.setter
    def values(self, v):
        self.__dict__["_values"] = v

    def _fused_magnitudes(self, xs, ys, each: bool):
        if self._fused is None or self.__dict__.get("_values") is not None:
            return None
        return self._fused(xs, ys, each)

    def __reduce__(self):
        # pickled as the plain response it stands for, its values computed
        fields = (self.frequency_hz, self.outputs, self.values, self.info, self.lines)
        return Response, fields + (self.units, self.contributions, self.inputs)


# what it is to its reader (its repr, its messages): a Response
_DeferredResponse.__name__ = "Response"


def deferred_response(f, outputs, compute, magnitudes, info, lines, units) -> Response:
    """A response whose values ``compute()`` gives when first read, and whose vector
    magnitudes ``magnitudes(first, second, each)`` gives until then (``(each or None,
    total)`` as :meth:`Response._magnitudes`, or None to compute the values instead).

    Parameters
    ----------
    f : ndarray
        Frequencies, Hz.
    outputs : list of (kind, component, part)
    compute : callable
        ``compute() -> values``, complex, shape ``(..., n_f, n_outputs)``.
    magnitudes : callable
        See above.
    info, lines, units
        As :class:`Response`.

    Returns
    -------
    Response
    """
    r = _DeferredResponse(f, outputs, None, info, lines, units)
    r._compute, r._fused = compute, magnitudes
    return r
