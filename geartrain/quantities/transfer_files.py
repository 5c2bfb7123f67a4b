"""Complex frequency-response tables read from files: transfer functions from bearing
forces to receivers, and housing receptances at bearing points (``docs/acoustics.md``).

**Column contract** (CSV, comma-separated, one header line, ``#`` comment lines
allowed before it): a ``frequency_hz`` column, strictly increasing, and per path the
pair of columns ``re(SOURCE->TARGET)`` and ``im(SOURCE->TARGET)``:

- transfer functions: ``SOURCE = BEARING:COMPONENT`` (``x`` or ``y``, the global
  in-plane components of the bearing force, the force the support takes; on a 3-D
  train also ``z``, the axial force, and ``mx``, ``my``, the bearing's moments about
  the global x and y), ``TARGET = a receiver``: ``re(p1:x->mic)``, Pa/N (a microphone)
  or (m/s)/N (a surface patch's normal velocity), per N m for ``mx`` and ``my``. A
  bearing's path to a receiver gives ``x`` with ``y`` and ``mx`` with ``my`` (either
  pair, or ``z``, may be left out: no path);
- receptances: ``SOURCE = POINT:DIRECTION`` (the force), ``TARGET =
  POINT:DIRECTION`` (the displacement): ``re(p1:x->p2:y)``, m/N. Reciprocity fills a
  pair given one way only; a pair given neither way is an error.

Values are SI and complex **peak** amplitudes per unit force. Between the file's lines
a path is interpolated linearly in magnitude and in unwrapped phase over log frequency
(:func:`interpolate`); an analysis frequency outside the file's band is an error. Every
error names the file, the line and the column.

UFF 58 (universal file, function records) is read through ``pyuff`` when it is
installed (the ``uff`` extra): :func:`read_uff58`.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from geartrain.errors import ParameterError, TrainFileError
from geartrain.quantities.files import write_atomic

FREQUENCY = "frequency_hz"
_COLUMN = re.compile(r"^(re|im)\(\s*([^()]+?)\s*->\s*([^()]+?)\s*\)$")
COMPONENTS = ("x", "y")
#: The bearing-load components a transfer path may start from, in the order of
#: :meth:`Transfers.matrix`: the in-plane forces, then (3-D trains) the axial force and
#: the moments about x and y. ``x``, ``y`` and ``mx``, ``my`` come in pairs.
TRANSFER_COMPONENTS = ("x", "y", "z", "mx", "my")
_PAIRS = (("x", "y"), ("mx", "my"))
#: Each component's bearing output, ``(output kind, part)``, as the FRF names it.
OUTPUT_OF = {
    "x": ("bearing_force", "x"),
    "y": ("bearing_force", "y"),
    "z": ("bearing_force", "z"),
    "mx": ("bearing_moment", "x"),
    "my": ("bearing_moment", "y"),
}
#: Suffixes read as universal files (UFF 58, through pyuff).
UFF_SUFFIXES = (".unv", ".uff")


#: A transfer-function or receptance file that breaks its contract (the message names
#: the file, the line and the column): a train-file error, as the files a train names are.
TransferFileError = TrainFileError


@dataclass
class Table:
    """A parsed complex table: ``frequency_hz`` and ``paths`` ``{(source, target):
    complex array}``; ``columns`` ``{(source, target): (1-based column of re(...),
    header)}`` and ``lines`` (the 1-based file line of each frequency) for messages."""

    path: str
    frequency_hz: np.ndarray
    paths: dict[tuple[str, str], np.ndarray]
    columns: dict[tuple[str, str], tuple[int, str]] = field(default_factory=dict)
    lines: list[int] = field(default_factory=list)
    header_line: int = 1

    def where(self, key: tuple[str, str]) -> str:
        """Where a path's header is in the file, for messages.

        Parameters
        ----------
        key : (str, str)
            The path, ``(source, target)``.

        Returns
        -------
        str
            ``FILE, line L, column C 're(...)'``.
        """
        col, head = self.columns[key]
        return f"{self.path}, line {self.header_line}, column {col} {head!r}"

    def check_band(self, f, what: str = "the analysis") -> None:
        """Refuse frequencies ``f`` (Hz) outside the table's band, naming the file, the
        lines of its first and last frequency and the column.

        Parameters
        ----------
        f : array_like
            The frequencies an analysis needs, Hz.
        what : str
            The analysis, for the message.

        Raises
        ------
        TransferFileError
            Some of ``f`` outside the band (beyond a relative 1e-12 of its top).
        """
        f = np.asarray(f, dtype=float)
        lo, hi = self.frequency_hz[0], self.frequency_hz[-1]
        tol = 1e-12 * hi
        if f.size and (f.min() < lo - tol or f.max() > hi + tol):
            col = self.columns.get(FREQUENCY, (1, FREQUENCY))[0]
            raise TransferFileError(
                f"{self.path}, lines {self.lines[0]}-{self.lines[-1]}, column {col} "
                f"{FREQUENCY!r}: the file covers {lo:g}-{hi:g} Hz, {what} needs "
                f"{f.min():g}-{f.max():g} Hz (give the file the whole band, or narrow "
                "the speeds or orders)"
            )


def read_table(path, what: str = "transfer file") -> Table:
    """Read a complex table CSV (module docstring).

    Parameters
    ----------
    path : str or Path
    what : str
        What the file is, for messages.

    Returns
    -------
    Table

    Raises
    ------
    TransferFileError
        A missing file, a bad header or value, an unpaired ``re``/``im`` column, a
        frequency column that is not strictly increasing or not > 0.
    """
    p = Path(path)
    name = str(path)
    if p.suffix.lower() in UFF_SUFFIXES:
        return read_uff58(path, what)
    try:
        # utf-8-sig: a spreadsheet's "CSV UTF-8" starts with a byte-order mark, which
        # is not part of the header's first name
        text = p.read_text(encoding="utf-8-sig")
    except FileNotFoundError:
        raise TransferFileError(f"{name}: {what} not found") from None
    except OSError as err:
        raise TransferFileError(f"{name}: cannot read {what}: {err.strerror or err}") from None
    except UnicodeDecodeError as err:
        raise TransferFileError(f"{name}: not a UTF-8 text file ({err.reason})") from None
    rows = [(i + 1, r) for i, r in enumerate(csv.reader(text.splitlines()))]
    rows = [(n, r) for n, r in rows if r and not (len(r) == 1 and not r[0].strip())]
    rows = [(n, r) for n, r in rows if not r[0].lstrip().startswith("#")]
    if not rows:
        raise TransferFileError(f"{name}: {what} is empty (no header line)")
    header_line, header = rows[0]
    header = [h.strip() for h in header]
    if FREQUENCY not in header:
        raise TransferFileError(
            f"{name}, line {header_line}: no {FREQUENCY!r} column (header: {header})"
        )
    fcol = header.index(FREQUENCY)
    parts: dict[tuple[str, str], dict[str, int]] = {}
    for j, h in enumerate(header):
        if j == fcol:
            continue
        m = _COLUMN.match(h)
        if not m:
            raise TransferFileError(
                f"{name}, line {header_line}, column {j + 1} {h!r}: not 're(SOURCE->TARGET)' "
                f"or 'im(SOURCE->TARGET)' (nor {FREQUENCY!r})"
            )
        key = (m.group(2), m.group(3))
        got = parts.setdefault(key, {})
        if m.group(1) in got:
            raise TransferFileError(
                f"{name}, line {header_line}, column {j + 1} {h!r}: a second "
                f"{m.group(1)}({key[0]}->{key[1]}) column (first: column {got[m.group(1)] + 1})"
            )
        got[m.group(1)] = j
    for key, got in parts.items():
        for half, other in (("re", "im"), ("im", "re")):
            if half in got and other not in got:
                j = got[half]
                raise TransferFileError(
                    f"{name}, line {header_line}, column {j + 1} {header[j]!r}: no "
                    f"{other}({key[0]}->{key[1]}) column beside it (a path needs both)"
                )
    data = rows[1:]
    if len(data) < 2:
        raise TransferFileError(
            f"{name}: {what} needs at least two frequency lines, got {len(data)}"
        )
    values = np.empty((len(data), len(header)))
    for i, (n, r) in enumerate(data):
        if len(r) != len(header):
            raise TransferFileError(f"{name}, line {n}: {len(r)} values for {len(header)} columns")
        for j, cell in enumerate(r):
            try:
                v = float(cell)
            except ValueError:
                v = math.nan
            if not math.isfinite(v):
                raise TransferFileError(
                    f"{name}, line {n}, column {j + 1} {header[j]!r}: {cell.strip()!r} is "
                    "not a finite number"
                )
            values[i, j] = v
    f = values[:, fcol]
    lines = [n for n, _ in data]
    if f[0] <= 0:
        raise TransferFileError(
            f"{name}, line {lines[0]}, column {fcol + 1} {FREQUENCY!r}: frequencies must be "
            f"> 0 Hz, got {f[0]:g}"
        )
    steps = np.flatnonzero(np.diff(f) <= 0)
    if steps.size:
        i = int(steps[0]) + 1
        raise TransferFileError(
            f"{name}, line {lines[i]}, column {fcol + 1} {FREQUENCY!r}: frequencies must "
            f"increase strictly, got {f[i]:g} Hz after {f[i - 1]:g} Hz"
        )
    paths = {k: values[:, g["re"]] + 1j * values[:, g["im"]] for k, g in parts.items()}
    columns = {k: (g["re"] + 1, header[g["re"]]) for k, g in parts.items()}
    columns[FREQUENCY] = (fcol + 1, FREQUENCY)
    return Table(name, f, paths, columns, lines, header_line)


def polar(h) -> tuple[np.ndarray, np.ndarray]:
    """``(|h|, unwrapped phase of h)`` along the last axis: what :func:`interpolate`
    interpolates (computed once per file by its users).

    Parameters
    ----------
    h : array_like, complex

    Returns
    -------
    (ndarray, ndarray)
    """
    h = np.asarray(h, dtype=complex)
    return np.abs(h), np.unwrap(np.angle(h), axis=-1)


def interpolate(f_file, h, f, *, polar_form=None) -> np.ndarray:
    """A complex path ``h`` given at ``f_file`` at the frequencies ``f``: linear in
    magnitude and in unwrapped phase over log frequency.

    Parameters
    ----------
    f_file : ndarray, shape (n,)
        Strictly increasing, > 0 Hz.
    h : ndarray, complex, shape (..., n)
    f : array_like
        Within ``[f_file[0], f_file[-1]]`` (checked by the caller, which names the file).
    polar_form : (ndarray, ndarray), optional
        ``polar(h)``, when the caller keeps it (``h`` is then not read).

    Returns
    -------
    ndarray, complex, shape (..., len(f))
    """
    x = np.log(np.asarray(f_file, dtype=float))
    xi = np.log(np.clip(np.asarray(f, dtype=float), f_file[0], f_file[-1]))
    mag, phase = polar(h) if polar_form is None else polar_form
    # one set of brackets and weights for every path (np.interp's rule, vectorised)
    j = np.clip(np.searchsorted(x, xi, side="right"), 1, len(x) - 1)
    t = (xi - x[j - 1]) / (x[j] - x[j - 1])
    m = mag[..., j - 1] * (1 - t) + mag[..., j] * t
    p = phase[..., j - 1] * (1 - t) + phase[..., j] * t
    out = np.empty(m.shape, dtype=complex)
    out.real = m * np.cos(p)
    out.imag = m * np.sin(p)
    # an exact zero stays exactly zero (a rigid housing), whatever its phase
    return out


@dataclass
class Receiver:
    """A receiver: a microphone (``kind="pressure"``, Pa) or a surface patch
    (``kind="velocity"``, normal velocity m/s, of ``area`` m^2, radiating with efficiency
    ``sigma`` (1 by default))."""

    name: str
    kind: str = "pressure"
    area: float | None = None
    sigma: float = 1.0


def check_receiver(name: str, kind: str = "pressure", area=None, sigma=1.0) -> Receiver:
    """A :class:`Receiver`, checked.

    Parameters
    ----------
    name : str
    kind : {"pressure", "velocity"}
    area : float, optional
        m^2, > 0; required for ``"velocity"``.
    sigma : float
        Radiation efficiency, >= 0.

    Returns
    -------
    Receiver
    """
    where = f"receiver {name!r}"
    if kind not in ("pressure", "velocity"):
        raise ParameterError(f"{where}: kind must be 'pressure' or 'velocity', got {kind!r}")
    if kind == "velocity":
        if isinstance(area, bool) or not isinstance(area, (int, float)) or not area > 0:
            raise ParameterError(f"{where}: area must be a number > 0 (m^2), got {area!r}")
        if not math.isfinite(area):
            raise ParameterError(f"{where}: area must be finite, got {area!r}")
        area = float(area)
    elif area is not None:
        raise ParameterError(f"{where}: a pressure receiver (microphone) takes no area")
    if isinstance(sigma, bool) or not isinstance(sigma, (int, float)) or not sigma >= 0:
        raise ParameterError(f"{where}: sigma must be a number >= 0, got {sigma!r}")
    return Receiver(name, kind, area, float(sigma))


@dataclass
class Transfers:
    """Transfer functions from bearing-force components to receivers
    (:func:`read_transfers`).

    Attributes
    ----------
    table : Table
        The file as read.
    bearings : tuple of str
        The bearings named, in file order.
    receivers : dict of str to Receiver
        Every receiver the file names (a microphone unless told otherwise).
    """

    table: Table
    bearings: tuple[str, ...]
    receivers: dict[str, Receiver]

    @property
    def path(self) -> str:
        """The file the paths were read from."""
        return self.table.path

    @property
    def components(self) -> tuple[str, ...]:
        """The bearing-load components the paths start from, in
        :data:`TRANSFER_COMPONENTS` order: ``("x", "y")`` for a planar file (always
        both), then ``"z"``, ``"mx"``, ``"my"`` where some path starts there."""
        used = {key[0].rpartition(":")[2] for key in self.table.paths}
        return tuple(c for c in TRANSFER_COMPONENTS if c in COMPONENTS or c in used)

    def check_components(self, available) -> None:
        """Refuse a path from a component its bearing does not have (``z``, ``mx``,
        ``my`` on a planar train), naming the file, line and column, the bearing and
        the component.

        Parameters
        ----------
        available : mapping of str to collection of str
            ``{bearing: components}`` the train's bearings carry
            (:data:`TRANSFER_COMPONENTS` names).

        Raises
        ------
        TransferFileError
            A path from a component its bearing does not carry.
        """
        for key in self.table.paths:
            b, _, c = key[0].rpartition(":")
            have = available.get(b, ())
            if c not in have:
                raise TransferFileError(
                    f"{self.table.where(key)}: bearing {b!r} has no component {c!r} (it "
                    f"carries {', '.join(have)}; z, mx and my are a 3-D train's: "
                    'dimension = "3d")'
                )

    def check_bearings(self, bearings) -> None:
        """Refuse a path whose bearing is not one of ``bearings``, naming the file, line
        and column.

        Parameters
        ----------
        bearings : iterable of str
            The train's bearings.

        Raises
        ------
        TransferFileError
            A path from a bearing not among them.
        """
        known = list(bearings)
        for key in self.table.paths:
            b = key[0].rpartition(":")[0]
            if b not in known:
                raise TransferFileError(
                    f"{self.table.where(key)}: {b!r} names no bearing of the train "
                    f"(bearings: {known})"
                )

    def matrix(self, f) -> np.ndarray:
        """The paths at the frequencies ``f`` (Hz): ``H[receiver, bearing, component,
        f]`` (components :attr:`components`: x, y, and z, mx, my where the file has
        them), interpolated (:func:`interpolate`); refused outside the band.

        Parameters
        ----------
        f : array_like, shape (n_f,)

        Returns
        -------
        ndarray, complex, shape (n_receivers, n_bearings, n_components, n_f)
        """
        f = np.asarray(f, dtype=float)
        self.table.check_band(f)
        recv, brg, comps = list(self.receivers), list(self.bearings), list(self.components)
        order = {}
        for key in self.table.paths:
            b, _, c = key[0].rpartition(":")
            order[(recv.index(key[1]), brg.index(b), comps.index(c))] = key
        shape = (len(recv), len(brg), len(comps))
        if len(order) == int(np.prod(shape)):  # every path given: interpolated in place
            keys = [order[i] for i in np.ndindex(*shape)]
            vals = interpolate(self.table.frequency_hz, [self.table.paths[k] for k in keys], f)
            return vals.reshape(shape + (f.size,))
        H = np.zeros(shape + (f.size,), dtype=complex)
        idx = list(order)
        vals = interpolate(self.table.frequency_hz, [self.table.paths[order[i]] for i in idx], f)
        for i, v in zip(idx, vals):
            H[i] = v
        return H


def read_transfers(path, receivers=None) -> Transfers:
    """Read a transfer-function CSV (module docstring): ``re(BEARING:x->RECEIVER)``,
    ``im(...)`` per path (``x``, ``y``; on a 3-D train also ``z``, ``mx``, ``my``).

    Parameters
    ----------
    path : str or Path
    receivers : mapping of str to Receiver or dict, optional
        Receivers declared elsewhere (a train file's ``[receivers.NAME]``: ``kind``,
        ``area``, ``sigma``); every other receiver the file names is a microphone.

    Returns
    -------
    Transfers

    Raises
    ------
    TransferFileError
        As :func:`read_table`; a source that is not ``BEARING:COMPONENT`` of
        :data:`TRANSFER_COMPONENTS`; a missing path: a bearing with a path to a
        receiver in one component of a pair (x, y or mx, my) and not the other.
    """
    t = read_table(path, "transfer file")
    bearings: list[str] = []
    names: list[str] = []
    have: dict[tuple[str, str], set] = {}
    for key in t.paths:
        src, dst = key
        b, sep, c = src.rpartition(":")
        if not sep or not b or c not in TRANSFER_COMPONENTS:
            raise TransferFileError(
                f"{t.where(key)}: the source must be BEARING:x or BEARING:y (a bearing "
                "force component; on a 3-D train also BEARING:z, BEARING:mx, BEARING:my), "
                f"got {src!r}"
            )
        if ":" in dst:
            raise TransferFileError(
                f"{t.where(key)}: the target must be a receiver's name, got {dst!r}"
            )
        bearings += [b] if b not in bearings else []
        names += [dst] if dst not in names else []
        have.setdefault((b, dst), set()).add(c)
    for (b, dst), got in have.items():
        # x with y (as ever; a bearing's out-of-plane paths alone may leave them out),
        # and mx with my: a pair given half is a missing path
        for pair in [p for p in _PAIRS if set(p) & got]:
            if not set(pair) <= got:
                (c,) = set(pair) - got
                (g,) = set(pair) & got
                what = "force" if pair == COMPONENTS else "moment"
                raise TransferFileError(
                    f"{t.where((f'{b}:{g}', dst))}: missing path {b}:{c}->{dst} (columns "
                    f"re({b}:{c}->{dst}) and im({b}:{c}->{dst})): each bearing's path to a "
                    f"receiver needs both {what} components ({' and '.join(pair)})"
                )
    declared = {}
    for n, r in dict(receivers or {}).items():
        declared[n] = r if isinstance(r, Receiver) else check_receiver(n, **r)
    for n in declared:
        if n not in names:
            raise TransferFileError(
                f"{t.path}, line {t.header_line}: receiver {n!r} is declared but the file "
                f"has no path to it (receivers in the file: {names})"
            )
    recv = {n: declared.get(n) or Receiver(n) for n in names}
    return Transfers(t, tuple(bearings), recv)


@dataclass
class Receptance:
    """A housing's receptance at its points (:func:`read_receptance`): ``Y[f, i, j]``,
    the displacement of coordinate ``i`` per force at coordinate ``j``, coordinates
    ``(point, direction)`` in :attr:`coords` order (``p1:x, p1:y, p2:x, ...``), m/N."""

    path: str
    points: tuple[str, ...]
    frequency_hz: np.ndarray
    values: np.ndarray  # (n_f, 2 P, 2 P)
    table: Table | None = None
    _polar: tuple | None = field(default=None, repr=False, compare=False)

    @property
    def coords(self) -> list[str]:
        """The coordinates ``point:direction`` of ``Y``'s rows and columns, in order."""
        return [f"{p}:{c}" for p in self.points for c in COMPONENTS]

    def at(self, f) -> np.ndarray:
        """``Y`` at the frequencies ``f`` (Hz), interpolated (:func:`interpolate`);
        refused outside the band, naming the file.

        Parameters
        ----------
        f : array_like
            Frequencies, Hz.

        Returns
        -------
        ndarray, complex, shape (n_f, 2 P, 2 P)
            The receptance at each frequency, m/N, in :attr:`coords` order.
        """
        f = np.asarray(f, dtype=float)
        if self.table is not None:
            self.table.check_band(f, "the coupled response")
        else:
            Table(self.path, self.frequency_hz, {}, lines=[0, 0]).check_band(f)
        n = self.values.shape[-1]
        if self._polar is None:  # once per receptance: every analysis frequency reads it
            flat = np.moveaxis(self.values.reshape(len(self.frequency_hz), n * n), 0, -1)
            self._polar = polar(flat)
        out = interpolate(self.frequency_hz, None, f, polar_form=self._polar)
        return np.moveaxis(out, -1, 0).reshape(f.size, n, n)


def read_receptance(path, points) -> Receptance:
    """Read a housing's receptance CSV (module docstring): ``re(p1:x->p2:y)`` the
    displacement at ``p2`` along ``y`` per force at ``p1`` along ``x``.

    Parameters
    ----------
    path : str or Path
    points : sequence of str
        The housing's points, in order.

    Returns
    -------
    Receptance

    Raises
    ------
    TransferFileError
        As :func:`read_table`; a coordinate that names no point; a pair of coordinates
        given in neither order (reciprocity fills one given in one order only).
    """
    t = read_table(path, "receptance file")
    points = tuple(points)
    coords = [f"{p}:{c}" for p in points for c in COMPONENTS]
    n = len(coords)
    Y = np.zeros((len(t.frequency_hz), n, n), dtype=complex)
    given = np.zeros((n, n), dtype=bool)
    for key, h in t.paths.items():
        for end in key:
            if end not in coords:
                raise TransferFileError(
                    f"{t.where(key)}: {end!r} is not POINT:x or POINT:y of a point of the "
                    f"housing (points: {list(points)})"
                )
        j, i = coords.index(key[0]), coords.index(key[1])  # force at j, displacement at i
        Y[:, i, j] = h
        given[i, j] = True
    for i in range(n):
        for j in range(n):
            if not given[i, j]:
                if not given[j, i]:
                    raise TransferFileError(
                        f"{t.path}, line {t.header_line}: missing pair {coords[j]}->"
                        f"{coords[i]} (columns re({coords[j]}->{coords[i]}) and "
                        f"im(...), or the reciprocal {coords[i]}->{coords[j]})"
                    )
                Y[:, i, j] = Y[:, j, i]  # reciprocity: Y_ij = Y_ji
    return Receptance(t.path, points, t.frequency_hz, Y, t)


def write_table(path, frequency_hz, paths: dict, *, overwrite: bool = False) -> None:
    """Write a complex table in the column contract (atomically, refusing to overwrite
    unless told).

    Parameters
    ----------
    path : str or Path
    frequency_hz : array_like, shape (n,)
    paths : dict of (source, target) to complex array, shape (n,)
    overwrite : bool

    Returns
    -------
    None
    """
    f = np.asarray(frequency_hz, dtype=float)

    def write(fh):
        w = csv.writer(fh, lineterminator="\n")
        heads = [FREQUENCY]
        for s, d in paths:
            heads += [f"re({s}->{d})", f"im({s}->{d})"]
        w.writerow(heads)
        cols = [np.asarray(h, dtype=complex) for h in paths.values()]
        for i, fi in enumerate(f):
            row = [repr(float(fi))]
            for h in cols:
                row += [repr(float(h[i].real)), repr(float(h[i].imag))]
            w.writerow(row)

    write_atomic(path, write, overwrite=overwrite)


def _entity(record: dict, end: str) -> str:
    """A UFF record end's name: its entity name, else its node number."""
    name = str(record.get(f"{end}_ent_name", "")).strip()
    return name if name and name.upper() != "NONE" else str(record[f"{end}_node"])


# UFF direction codes 1-5: X, Y, Z, RX, RY (a 3-D train's z and moments mx, my)
_UFF_DIRECTIONS = {1: "x", 2: "y", 3: "z", 4: "mx", 5: "my"}


def _uff_direction(code) -> tuple[str, int]:
    """The component and sign of a UFF direction code.

    Parameters
    ----------
    code : int
        The record's ``ref_dir`` or ``rsp_dir``: 1-5 for X, Y, Z, RX, RY, -1..-5 for the
        same axes negative, 0 for a scalar (a pressure).

    Returns
    -------
    component : str
        ``x``, ``y``, ``z``, ``mx`` or ``my``; an unknown code (0 included) as its
        number, so a file naming it is reported rather than raising a KeyError.
    sign : int
        -1 for a negative code (the data along it are the component's negated), else 1.
    """
    code = int(code)
    name = _UFF_DIRECTIONS.get(abs(code))
    if name is None:
        return str(code), 1
    return name, -1 if code < 0 else 1


def read_uff58(path, what: str = "transfer file") -> Table:
    """Read the function records (dataset 58) of a universal file through ``pyuff``
    (the optional ``uff`` extra) as a :class:`Table`: a record's reference (the force)
    is the source, its response the target, each named by its entity name
    (``ref_ent_name``, ``rsp_ent_name``: the bearing, point or receiver) or, without
    one, its node number; directions 1 and 2 are ``x`` and ``y`` (3, 4, 5: ``z``,
    ``mx``, ``my``, a 3-D train's axial force and moments; -1 to -5 the same
    components with the data negated), and a response of direction 0 (a scalar: a
    pressure) is the receiver itself.

    Parameters
    ----------
    path : str or Path
    what : str

    Returns
    -------
    Table

    Raises
    ------
    TransferFileError
        Without pyuff, or for records on different frequency lines.
    """
    try:
        import pyuff
    except ImportError:
        raise TransferFileError(
            f"{path}: reading UFF 58 needs pyuff (pip install 'geartrain[uff]'); or give "
            "the paths as CSV"
        ) from None
    try:
        sets = pyuff.UFF(str(path)).read_sets()
    except Exception as err:  # pyuff raises bare exceptions for bad files
        raise TransferFileError(f"{path}: cannot read {what} as UFF: {err}") from None
    sets = [sets] if isinstance(sets, dict) else list(sets)
    records = [s for s in sets if s.get("type") == 58]
    if not records:
        raise TransferFileError(f"{path}: no dataset 58 (function) records")
    f = np.asarray(records[0]["x"], dtype=float)
    paths, columns = {}, {}
    for k, r in enumerate(records):
        if not np.array_equal(np.asarray(r["x"], dtype=float), f):
            raise TransferFileError(f"{path}, record {k + 1}: its frequency lines differ")
        ref, ref_sign = _uff_direction(r["ref_dir"])
        rd = int(r["rsp_dir"])
        rsp, rsp_sign = _uff_direction(rd)
        src = f"{_entity(r, 'ref')}:{ref}"
        dst = _entity(r, "rsp") if rd == 0 else f"{_entity(r, 'rsp')}:{rsp}"
        # a record along a negative axis is the positive component's function negated
        # (once per negated end: -x force to -y response is the +x to +y function)
        paths[(src, dst)] = ref_sign * rsp_sign * np.asarray(r["data"], dtype=complex)
        columns[(src, dst)] = (k + 1, f"record {k + 1}")
    columns[FREQUENCY] = (0, FREQUENCY)
    return Table(str(path), f, paths, columns, list(range(1, len(f) + 1)), 0)
