"""Interference (Campbell) diagrams: natural frequencies and excitation lines against
the input speed, and where they cross.

Every excitation line here is linear in the input speed ``n`` (rpm, ``n >= 0``):
``f(n) = a n + b``, with ``a`` from the train's kinematics at unit input speed
(:func:`geartrain.numeric.kinematics.speeds`, ratios from the teeth where given, else the
base radii) and ``b = 0`` except for a combination line. So a crossing of a line with a
mode of constant frequency ``f_r`` is solved exactly, ``n* = (f_r - b) / a``, and kept
when ``n*`` lies inside the speed range (ends included).

**Natural frequencies at speed.** Where a planetary carrier turns (its set's members
analysed in the carrier's turning frame, :mod:`geartrain.numeric.gyroscopic`), every mode's
frequency depends on the speed: the gyroscopic eigenproblem is solved at every speed of
the sweep at once (:func:`geartrain.analysis.speed_modes.speed_frequencies`: the state
matrices stacked over speed, one batched Hermitian ``eigh``), the modes sorted by
frequency at each speed (so the curves of two modes that cross exchange indices), and
the result says so (``gyroscopic`` True; the frequencies of the set's members are those
of the carrier frame). A crossing is then found on the sampled curve: where the mode's
frequency minus the line's changes sign between two speeds, at the speed interpolated
linearly between them; its ``energy_fraction`` and the whirl of its label (``forward``
or ``backward`` for a translational pair that speed splits) come from the modes solved
at that speed. A train without a turning carrier keeps one eigen-solution, broadcast
over the speeds, and its crossings are solved exactly (below).

**3-D trains.** Where rotors spin (:mod:`geartrain.numeric.spin`: every body and
beam element whose kind declares a spin, at its speed ratio), the natural frequencies
at every speed include their gyroscopic terms ``Omega G`` (fixed frame, no centripetal
term), by the same batched eigenproblem as a turning carrier's, so the whirl pairs
split into forward and backward branches (``spinning`` names the spinning bodies). A
crossing's label is that of the mode at rest the mode at speed continues (by shape,
:func:`geartrain.analysis.speed_modes.counterparts`), with its whirl: ``"bending of
s.n6 (backward whirl)"`` (the ``, x`` or ``, y`` its at-rest shape happened to pick is
dropped: a whirl turns through both); axial and tilting modes keep their 3-D labels. A
3-D train whose tilts are all held (the planar limit) has no gyroscopic term: its
diagram is the planar one, crossings solved exactly.

**Lines** (``kind``, ``order``, frequency in Hz at input speed ``n``):

* ``shaft``: ``f = |n_b| / 60`` for each distinct speed ``|n_b|`` of the bodies that
  turn (bodies at one speed, such as the gears of a compound shaft, give one line), named
  ``1x <body>`` after the first of them in the train's order; order 1. A body with
  torque ripple orders (``torque_orders``, :mod:`geartrain.analysis.orders`) adds the line
  ``f = k |n_b| / 60`` of each order ``k > 1``, named ``kx <body>``, order ``k``.
* ``mesh``: ``f = k f_mesh`` for every order ``k`` of ``orders``, ``f_mesh = z |n -
  n_frame| / 60`` (wave2 spec §4). Meshes with teeth on at least one end only. Meshes
  that share a body and have the same tooth-pass frequency (an idler's two meshes, the
  sun and ring meshes of the planets of one set) are one excitation and give one line,
  named ``kx mesh <first>`` (``kx meshes <first> +N`` for N more).
* ``parametric``: ``f = l f_mesh / 2`` for ``l = 1, 2`` (order ``l / 2``: 0.5, 1.0; named
  ``parametric 1/2x ...``, ``parametric 1x ...``): a
  mode at half a mesh frequency or at a mesh frequency is where the mesh's varying
  stiffness can make it unstable (principal parametric resonance ``2 f_r = l f_mesh``).
* ``combination`` (only with ``combination=True``): for every mesh line group, ``l = 1,
  2`` and every flexible mode ``m``, the line ``f = l f_mesh - f_m``, named ``combination
  lx mesh <first> - f<m>`` (``m`` 1-based); its crossing with a higher mode ``n > m`` is
  the combination resonance ``l f_mesh = f_m + f_n``. It is negative below ``l f_mesh =
  f_m`` (only its crossings, at positive frequency, matter).

**Crossings**: for each line and each flexible mode (rigid-body modes are left out) the
input speed where they meet, the mode's label
(:func:`geartrain.analysis.labels.label_modes`), the frequency, and ``energy_fraction``:
the share of the mode's strain energy (``1/2 delta^T H delta`` of every element,
:func:`geartrain.numeric.energy.deflection_energies`, over their sum) in

* the line's meshes, for mesh and parametric lines;
* the shafts, bearings, pins and torsional supports (every element that is no mesh)
  with an end on one of the line's bodies, for shaft lines;
* for a combination line, ``sqrt(e_m e_n)`` of the two modes' mesh shares ``e``.

Each is in [0, 1]; the mesh shares of one mode over the mesh lines of one order sum to
at most 1.

**The figure** (:func:`plot_campbell`, matplotlib imported when drawn): natural
frequencies are horizontal lines, the excitation lines fan out from the origin (shaft
orders thin and grey, mesh orders solid, parametric lines dashed, combination lines
dotted), and every crossing is a marker whose area grows with its ``energy_fraction``.

This module is a view of the modes and the kinematics (it labels modes and reads
element kinds), so it sits beside :mod:`geartrain.analysis.labels`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from geartrain.analysis.labels import label_modes
from geartrain.analysis.results import Result
from geartrain.analysis.speed_modes import counterparts, solve_at, speed_frequencies, speed_problem
from geartrain.errors import ParameterError, TopologyError
from geartrain.model.beam_shafts import input_body
from geartrain.numeric.assembly import assemble, frozen
from geartrain.numeric.energy import deflection_energies
from geartrain.quantities.memory import require
from geartrain.quantities.order_tables import TORQUE_ORDERS
from geartrain.quantities.progress import stage
from geartrain.quantities.speeds import Sweep, check_rpm
from geartrain.quantities.validation import shown

if TYPE_CHECKING:
    from geartrain.model.train import GearTrain

#: Two speeds (or mesh frequencies per rpm) agree when within this relative tolerance.
SAME_SPEED = 1e-9
#: The parametric orders ``l`` of ``l f_mesh / 2``, and the ``l`` of combination lines.
PARAMETRIC = (1, 2)


@dataclass
class Line:
    """One excitation line: ``frequency_hz = slope * rpm + offset``.

    ``bodies`` are the bodies of a shaft line, ``meshes`` the meshes of a mesh,
    parametric or combination line; ``mode`` the anchor mode (0-based) of a
    combination line."""

    name: str
    kind: str
    order: float
    slope: float
    offset: float = 0.0
    bodies: tuple[str, ...] = ()
    meshes: tuple[str, ...] = ()
    mode: int | None = None
    #: the line's frequency at every speed where it is not linear (a combination line
    #: of a speed-dependent mode); None: ``slope * rpm + offset``
    values: np.ndarray | None = None


@dataclass
class Crossing:
    """Where a line meets a mode: ``mode`` is 1-based (as ``geartrain modes`` prints
    it)."""

    line: str
    mode: int
    label: str
    rpm: float
    frequency_hz: float
    energy_fraction: float


#: The units of ``geartrain campbell --json`` (:meth:`CampbellResult.to_dict`), by key.
CAMPBELL_UNITS = {
    "speeds_rpm": "rpm of the input body",
    "natural_frequencies_hz": "Hz (speeds x modes)",
    "frequency_hz": "Hz",
    "rpm": "rpm of the input body",
    "energy_fraction": "share of the mode's strain energy in the line's mesh or shaft, 0-1",
    "order": "multiple of the line's base frequency (shaft speed, mesh frequency)",
    "mode": "mode number, 1-based, as geartrain modes prints it",
}


@dataclass(repr=False)
class CampbellResult(Result):
    """An interference diagram (:func:`campbell`).

    Attributes
    ----------
    train, input : str
    speeds_rpm : ndarray (n_speeds,)
        The input speeds, rpm.
    natural_frequencies_hz : ndarray (n_speeds, n_modes)
        Every mode's frequency at every speed (rigid-body modes included, at 0): the
        same row at every speed unless a carrier turns (module docstring).
    labels : list of str
        Every mode's label.
    lines : list of Line
    crossings : list of Crossing
        Sorted by line, then speed.
    gyroscopic : bool
        Whether the natural frequencies include a turning carrier's gyroscopic and
        centripetal terms (True where a planetary set's carrier turns).
    turning_carriers : list of str
        Bodies that carry meshes round (planet carriers) and turn at a nonzero input
        speed.
    untoothed : list of str
        Meshes without teeth on either end: no mesh frequency, no line.
    units : str
        The train's unit system (every value here is a speed in rpm, a frequency in Hz
        or dimensionless).
    spinning : dict of str to float
        3-D trains: each spinning body's speed per input rpm (signed), whose gyroscopic
        terms the natural frequencies include (fixed frame; whirl modes split forward
        and backward, and a crossing's label says which); empty otherwise.

    Every value is real. ``print()`` shows the crossings table of ``geartrain campbell``
    (:meth:`summary`), :meth:`to_dict` its ``--json``.
    """

    train: str
    input: str
    speeds_rpm: np.ndarray
    natural_frequencies_hz: np.ndarray
    labels: list[str]
    lines: list[Line]
    crossings: list[Crossing]
    gyroscopic: bool = False
    turning_carriers: list[str] = field(default_factory=list)
    untoothed: list[str] = field(default_factory=list)
    units: str = ""
    spinning: dict[str, float] = field(default_factory=dict)

    drawer: ClassVar[str] = "campbell"
    arrays: ClassVar[tuple[str, ...]] = (
        "speeds_rpm",
        "natural_frequencies_hz",
        "lines",
        "crossings",
    )

    def _title(self) -> str:
        n = self.speeds_rpm
        span = f"{n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds)" if len(n) else "no speeds"
        return (
            f"{self.train!r}, {self.input!r} at {span}, {self.natural_frequencies_hz.shape[-1]} "
            f"modes, {len(self.lines)} lines, {len(self.crossings)} crossings"
        )

    def summary(self, top: int | None = 20) -> str:
        """The text of ``geartrain campbell``: the sweep, notes on turning carriers and
        untoothed meshes, and the ``top`` strongest crossings (None: all) in a table of
        line, mode, rpm, frequency, energy fraction and label.

        Parameters
        ----------
        top : int or None

        Returns
        -------
        str
        """
        n = self.speeds_rpm
        lines = [
            f"{self.train}: {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds), "
            f"{len(self.lines)} lines, {len(self.crossings)} crossings"
        ]
        if self.turning_carriers:
            lines.append(
                f"note: carrier(s) {', '.join(self.turning_carriers)} turn; the natural "
                "frequencies "
                + (
                    "are those at speed, in the carrier frame (gyroscopic terms)"
                    if self.gyroscopic
                    else "are those at rest (no gyroscopic terms)"
                )
            )
        if self.spinning:
            lines.append(
                f"note: {len(self.spinning)} bodies spin (3-D): the natural frequencies are "
                "those at speed with their gyroscopic terms (fixed frame), whirl modes "
                "split forward/backward"
            )
        if self.untoothed:
            lines.append(
                f"note: no teeth on mesh(es) {', '.join(self.untoothed)}: no mesh lines for them"
            )
        rows = self.strongest(top)
        if not rows:
            lines.append("no line crosses a mode in this speed range")
            return "\n".join(lines)
        lines.append(
            f"strongest crossings by energy fraction{'' if top is None else f' (top {top})'}:"
        )
        wl = max([len("line")] + [len(x.line) for x in rows])
        lines.append(
            f"{'line':<{wl}}  {'mode':>4}  {'rpm':>10}  {'freq (Hz)':>10}  {'energy':>6}  label"
        )
        for x in rows:
            lines.append(
                f"{x.line:<{wl}}  {x.mode:>4}  {x.rpm:>10.5g}  {x.frequency_hz:>10.5g}  "
                f"{x.energy_fraction:>6.1%}  {x.label}"
            )
        return "\n".join(lines)

    def line_frequency_hz(self, line: Line) -> np.ndarray:
        """The line's frequency at every speed, Hz.

        Parameters
        ----------
        line : Line
            One of :attr:`lines`.

        Returns
        -------
        ndarray, shape (n_speeds,)
            Its frequency at each of :attr:`speeds_rpm`, Hz.
        """
        if line.values is not None:
            return line.values
        return line.slope * self.speeds_rpm + line.offset

    def plot(self, ax=None, path=None, overwrite: bool = False, **options):
        """The figure: :func:`~geartrain.views.campbell.plot_campbell`.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
        path : str or Path, optional
            Also save it there (atomically).
        overwrite : bool
            Replace an existing ``path``.
        **options
            ``fmax``: the top of the frequency axis, Hz.

        Returns
        -------
        matplotlib.axes.Axes
        """
        return super().plot(ax=ax, path=path, overwrite=overwrite, **options)

    def strongest(self, n: int | None = None) -> list[Crossing]:
        """The crossings by energy fraction, largest first.

        Parameters
        ----------
        n : int, optional
            At most this many; default None: every crossing.

        Returns
        -------
        list of Crossing
            Sorted by energy fraction (descending), then speed.
        """
        out = sorted(self.crossings, key=lambda c: (-c.energy_fraction, c.rpm))
        return out if n is None else out[:n]

    def to_dict(self) -> dict:
        """Plain data (the JSON contract): ``speeds_rpm``, ``natural_frequencies_hz``
        (speeds x modes), ``lines`` (``name``, ``kind``, ``order``, ``frequency_hz`` per
        speed), ``crossings`` (``line``, ``mode``, ``label``, ``rpm``, ``frequency_hz``,
        ``energy_fraction``), and ``train``, ``input``, ``labels``, ``gyroscopic``,
        ``spinning_rpm`` (3-D: each spinning body's speed per input rpm),
        ``turning_carriers``, ``untoothed``, ``units`` (of each key): what ``geartrain
        campbell --json`` prints.

        Returns
        -------
        dict
            JSON-ready; frequencies in Hz, speeds in rpm of the input body.
        """
        return {
            "train": self.train,
            "input": self.input,
            "gyroscopic": self.gyroscopic,
            "turning_carriers": list(self.turning_carriers),
            "untoothed": list(self.untoothed),
            "spinning_rpm": dict(self.spinning),
            "labels": list(self.labels),
            "speeds_rpm": self.speeds_rpm.tolist(),
            "natural_frequencies_hz": self.natural_frequencies_hz.tolist(),
            "lines": [
                {
                    "name": ln.name,
                    "kind": ln.kind,
                    "order": ln.order,
                    "frequency_hz": self.line_frequency_hz(ln).tolist(),
                }
                for ln in self.lines
            ],
            "crossings": [
                {
                    "line": c.line,
                    "mode": c.mode,
                    "label": c.label,
                    "rpm": c.rpm,
                    "frequency_hz": c.frequency_hz,
                    "energy_fraction": c.energy_fraction,
                }
                for c in self.crossings
            ],
            "units": {"system": self.units, **CAMPBELL_UNITS},
        }


#: The highest mesh order a line or a run-up excites (a tooth-mesh harmonic past a few
#: dozen carries nothing a model of mesh stiffness resolves).
MAX_ORDER = 1000


def check_orders(orders, hunting: bool = False) -> tuple[int, ...]:
    """Mesh orders: positive whole numbers (field ``orders``); with ``hunting`` also
    positive ``Fraction`` values (hunting orders ``q / L``, kept as fractions)."""
    if isinstance(orders, (int, np.integer, Fraction)) and not isinstance(orders, bool):
        orders = (orders,)
    if not isinstance(orders, (tuple, list)) or not orders:
        raise ParameterError(f"orders must be a non-empty list of whole numbers, got {orders!r}")
    out = []
    for k in orders:
        if hunting and isinstance(k, Fraction) and k.denominator != 1:
            if k <= 0 or k > MAX_ORDER:
                raise ParameterError(f"orders must be in 0 ... {MAX_ORDER:,}, got {k}")
            out.append(k)
            continue
        if isinstance(k, Fraction):
            k = int(k) if k.denominator == 1 else k
        ok = not isinstance(k, bool) and (
            isinstance(k, (int, np.integer)) or (isinstance(k, float) and k.is_integer())
        )
        if not ok:
            raise ParameterError(f"orders must be whole numbers, got {k!r}")
        if int(k) <= 0:
            raise ParameterError(f"orders must be > 0, got {k!r}")
        if int(k) > MAX_ORDER:
            raise ParameterError(f"orders must be at most {MAX_ORDER:,}, got {shown(int(k))}")
        out.append(int(k))
    return tuple(dict.fromkeys(out))


def _mesh_groups(train, meshes: dict[str, float]) -> list[list[str]]:
    """Meshes that share a body and have the same frequency per rpm, joined."""
    names = list(meshes)
    parent = {m: m for m in names}

    def root(m):
        while parent[m] != m:
            parent[m] = parent[parent[m]]
            m = parent[m]
        return m

    ends = {m: set(train.element(m).ends) for m in names}
    for i, a in enumerate(names):
        for b in names[i + 1 :]:
            same = abs(meshes[a] - meshes[b]) <= SAME_SPEED * max(meshes[a], meshes[b])
            if same and ends[a] & ends[b]:
                parent[root(b)] = root(a)
    groups: dict[str, list[str]] = {}
    for m in names:
        groups.setdefault(root(m), []).append(m)
    return list(groups.values())


def _strain_shares(system, modes):
    """Per element (kind, name): its share of every mode's strain energy (n_modes,),
    and the element's ends and whether it is a mesh."""

    shapes = modes.shapes
    energies = deflection_energies(system.groups, shapes.real)
    if np.iscomplexobj(shapes):  # a complex mode's (cycle-averaged) energy: both parts
        imag = deflection_energies(system.groups, shapes.imag)
        energies = {k: e + imag[k] for k, e in energies.items()}
    total = sum(e.sum(axis=(0, 1)) for e in energies.values())
    total = np.where(total > 0, total, 1.0)
    out = {}
    for kname, e in energies.items():
        grp = system.groups[kname]
        for i, name in enumerate(grp.names):
            out[(kname, name)] = (
                e[i].sum(axis=0) / total,
                tuple(grp.ends[i]),
                grp.kind.family == "mesh",
            )
    return out


def torque_order_lines(train, unit, groups) -> list[Line]:
    """The ``shaft`` lines ``k x`` of the torque ripple orders ``k > 1`` of every body
    with a ``torque_orders`` table (:mod:`geartrain.analysis.orders`): ``f = k |n_b| / 60``,
    named ``kx <first body at that speed>`` (order 1 is the body's ``1x`` line
    already), one line per order and shaft speed."""

    out: list[Line] = []
    seen = set()
    for b in train.bodies:
        table = train.body(b).get(TORQUE_ORDERS)
        r = abs(unit.ratios.get(b, 0.0))
        if table is None or r <= SAME_SPEED:
            continue
        members = next(
            (m for speed, m in groups if abs(speed - r) <= SAME_SPEED * max(speed, r)), [b]
        )
        for k in table["order"]:
            if k == 1 or (members[0], k) in seen:
                continue
            seen.add((members[0], k))
            out.append(Line(f"{k}x {members[0]}", "shaft", k, k * r / 60.0, bodies=tuple(members)))
    return out


def mesh_name(ms) -> str:
    """The name of a mesh line group: ``mesh <name>``, or ``meshes`` and every member,
    names that differ only in consecutive trailing numbers written once as a range
    (``meshes s1.sun-p1..p3, s1.ring-p1..p3``: a planetary set's six meshes)."""
    if len(ms) == 1:
        return f"mesh {ms[0]}"
    runs: dict[str, list[str]] = {}
    for m in ms:
        stem = m.rstrip("0123456789")
        runs.setdefault(stem, []).append(m[len(stem) :])
    parts = []
    for stem, numbers in runs.items():
        whole = [int(n) for n in numbers if n]
        steps = len(whole) == len(numbers) > 1 and whole == list(range(whole[0], whole[-1] + 1))
        if steps:  # consecutive: p1..p3
            # the stem's last letters name the numbered body (p in sun-p): repeat them
            word = stem[len(stem.rstrip("abcdefghijklmnopqrstuvwxyz")) :]
            parts.append(f"{stem}{numbers[0]}..{word}{numbers[-1]}")
        else:
            parts += [stem + n for n in numbers]
    return "meshes " + ", ".join(parts)


def mesh_line_groups(train, input: str, *, who: str = "campbell"):
    """The kinematics at unit input speed and the mesh line groups of ``train``.

    Returns ``(unit, toothed, untoothed, groups)``: the :meth:`GearTrain.speeds` result
    at 1 rpm of ``input``, ``{mesh: f_mesh per rpm (Hz/rpm)}`` of the meshes with teeth
    (and a nonzero frequency), the meshes without teeth, and the groups of meshes that
    share a body and a tooth-pass frequency (one excitation, one line each; module
    docstring). ``who`` prefixes the errors.

    Raises
    ------
    TopologyError
        An unknown input body, or a train whose speed ratios cannot be found.
    """
    input = input_body(train, input)  # a beam shaft by its name: its first node
    if not isinstance(input, str) or input not in train.bodies:
        raise TopologyError(
            f"{who}: train {train.name!r}: unknown input body {input!r} (bodies: "
            f"{', '.join(repr(b) for b in train.bodies)})"
        )
    try:
        unit = train.speeds(input=input, rpm=1.0)
    except TopologyError as err:
        raise TopologyError(f"{who}: the speed ratios cannot be found: {err}") from None
    toothed = {m: f for m, f in unit.mesh_hz.items() if f is not None and f > 0}
    untoothed = [m for m, f in unit.mesh_hz.items() if f is None]
    return unit, toothed, untoothed, _mesh_groups(train, toothed)


def campbell(
    train: GearTrain,
    *,
    input: str,
    rpm=Sweep(0.0, 6000.0, 600),  # noqa: B008  (frozen: one shared default is safe)
    orders=(1, 2, 3),
    parametric: bool = True,
    combination: bool = False,
    at_speed: bool = True,
) -> CampbellResult:
    """The interference (Campbell) diagram of ``train`` driven at ``input``.

    Parameters
    ----------
    train : GearTrain
    input : str
        The body driven.
    rpm : float, array_like or Sweep
        Input speeds, rpm, >= 0: one, an ascending array of them, or
        :class:`~geartrain.Sweep` ``(start, stop, points)``
        (:mod:`geartrain.quantities.speeds`).
    orders : sequence of int or Fraction
        The mesh orders ``k`` of the ``k f_mesh`` lines (> 0); a ``Fraction(q, L)`` is
        a hunting order (pitch deviations, ``docs/contact.md``), its line named
        ``"q/Lx mesh ..."``.
    parametric : bool
        Add the parametric lines ``l f_mesh / 2``, ``l = 1, 2``.
    combination : bool
        Add the combination lines ``l f_mesh - f_m`` (crossing ``f_n``: ``l f_mesh =
        f_m + f_n``).
    at_speed : bool
        Where a carrier turns, solve the modes at every speed with its turning-frame
        terms (default). False keeps the modes at rest (the turning-frame terms
        neglected): the diagram of a train the analysis at speed refuses (a set member
        joined in x, y to a body outside the set, an anisotropic bearing on a member).

    Returns
    -------
    CampbellResult
        Lines, their definitions and the energy fractions: module docstring.

    Raises
    ------
    ParameterError
        A bad ``rpm`` or ``orders`` (naming the field).
    TopologyError
        An unknown input body, or a train whose speed ratios cannot be found.

    Examples
    --------
    >>> import geartrain as gt
    >>> t = gt.GearTrain("pair")
    >>> t.add_gear("p", mass=1, inertia=2e-4, base_radius=0.02, teeth=20,
    ...            bearing={"kx": 1e8, "ky": 1e8})
    >>> t.add_gear("g", mass=2, inertia=4e-3, base_radius=0.06, teeth=60,
    ...            bearing={"kx": 1e8, "ky": 1e8})
    >>> t.add_mesh("p", "g", stiffness=2e8)
    >>> c = gt.campbell(t, input="p", rpm=gt.Sweep(0, 6000, 61), orders=(1,))
    >>> [ln.name for ln in c.lines if ln.kind == "mesh"]
    ['1x mesh p-g']
    """
    # the speeds first: a bad rpm is refused before the train is read
    speeds_rpm = check_rpm("campbell", rpm, why=" (speeds are magnitudes here)")

    train = frozen(train)  # read once: a prepared system or a snapshot
    input = input_body(train, input)  # a beam shaft by its name: its first node

    orders = check_orders(orders, hunting=True)
    for name, flag in (("parametric", parametric), ("combination", combination)):
        if not isinstance(flag, (bool, np.bool_)):
            raise ParameterError(f"{name} must be True or False, got {flag!r}")
    unit, toothed, untoothed, mesh_groups = mesh_line_groups(train, input, who="campbell")

    lines: list[Line] = []
    # shaft lines: one per distinct speed
    groups: list[tuple[float, list[str]]] = []
    for b in train.bodies:
        r = abs(unit.ratios.get(b, 0.0))
        if r <= SAME_SPEED:
            continue
        for speed, members in groups:
            if abs(speed - r) <= SAME_SPEED * max(speed, r):
                members.append(b)
                break
        else:
            groups.append((r, [b]))
    for r, members in groups:
        lines.append(Line(f"1x {members[0]}", "shaft", 1, r / 60.0, bodies=tuple(members)))
    lines += torque_order_lines(train, unit, groups)
    # mesh lines
    for ms in mesh_groups:
        f1 = toothed[ms[0]]
        for k in orders:
            order = float(k) if isinstance(k, Fraction) else k  # a hunting order: q/L
            lines.append(Line(f"{k}x {mesh_name(ms)}", "mesh", order, order * f1, meshes=tuple(ms)))
        if parametric:
            for ell in PARAMETRIC:
                lines.append(
                    Line(
                        f"parametric {'1/2' if ell == 1 else ell // 2}x {mesh_name(ms)}",
                        "parametric",
                        ell / 2,
                        ell * f1 / 2,
                        meshes=tuple(ms),
                    )
                )

    # a carrier that turns carries its planets' meshes round (their frame turns)
    turning = (
        sorted(
            {b for b in train.bodies if train.body(b)["kind"] == "carrier"}
            & {b for b, r in unit.ratios.items() if abs(r) > SAME_SPEED}
        )
        if any(f != 0 for f in unit.frame_rpm.values())
        else []
    )

    # modes at rest, their labels and energy shares

    system = assemble(train)
    # (3-D: a set whose carrier turns in its carrier's frame, as the modes at speed)
    problem = speed_problem(train, input, system=system, check=at_speed, carriers=True)
    # (a 3-D train whose spinning rotors' tilts are all held has no gyroscopic term:
    # its problem at speed is the one at rest)
    gyroscopic = problem.moving and at_speed
    spinning = dict(getattr(problem.frame, "spinning", {})) if gyroscopic else {}
    modes = problem.static
    labels = [lb.text for lb in label_modes(train, modes)]
    shares = _strain_shares(system, modes)
    n_modes = len(modes)
    zero = np.zeros(n_modes)

    def mesh_share(ms, shares=shares):
        return sum((s for (k, n), (s, _, mesh) in shares.items() if mesh and n in ms), zero)

    def body_share(bodies, shares=shares):
        b = set(bodies)
        return sum(
            (s for (k, n), (s, ends, mesh) in shares.items() if not mesh and b & set(ends)),
            zero,
        )

    freqs = np.asarray(modes.frequencies_hz, dtype=float)

    # the frequencies of every mode at every speed, a few copies; at speed, a complex
    # eigenproblem of the state (2 N) per speed, solved a block of speeds at a time
    require(
        8.0 * len(speeds_rpm) * n_modes * (4 + len(lines)),
        f"campbell: {len(speeds_rpm)} speeds x {n_modes} modes x {len(lines)} lines",
        "ask for fewer speeds (rpm points) or fewer orders",
    )
    if gyroscopic:
        nat = speed_frequencies(problem, speeds_rpm)
    else:
        nat = np.broadcast_to(freqs, (len(speeds_rpm), n_modes)).copy()
    flexible = [r for r in range(n_modes) if not modes.rigid[r] and freqs[r] > 0]
    if combination:
        for ms in mesh_groups:
            f1 = toothed[ms[0]]
            for ell in PARAMETRIC:
                for m in flexible:
                    lines.append(
                        Line(
                            f"combination {ell}x {mesh_name(ms)} - f{m + 1}",
                            "combination",
                            ell,
                            ell * f1,
                            -freqs[m],
                            meshes=tuple(ms),
                            mode=m,
                            values=ell * f1 * speeds_rpm - nat[:, m] if gyroscopic else None,
                        )
                    )

    if gyroscopic:
        crossings = _curve_crossings(
            problem, lines, flexible, labels, speeds_rpm, nat, mesh_share, body_share
        )
    else:
        crossings = _exact_crossings(lines, flexible, labels, speeds_rpm, freqs, mesh_share,
                                     body_share)  # fmt: skip
    return CampbellResult(
        train.name,
        input,
        speeds_rpm,
        nat,
        labels,
        lines,
        crossings,
        gyroscopic=gyroscopic,
        turning_carriers=turning,
        untoothed=untoothed,
        units=train.units,
        spinning=spinning,
    )


def _exact_crossings(lines, flexible, labels, speeds_rpm, freqs, mesh_share, body_share):
    """Crossings of the (linear) lines with constant-frequency modes, solved exactly:
    ``n* = (f_r - b) / a`` inside the speed range (module docstring)."""
    lo, hi = speeds_rpm[0], speeds_rpm[-1]
    crossings: list[Crossing] = []
    for ln in lines:
        if ln.kind == "shaft":
            share = body_share(ln.bodies)
        else:
            share = mesh_share(ln.meshes)
        for r in flexible:
            if ln.kind == "combination" and r <= ln.mode:
                continue
            n_star = (freqs[r] - ln.offset) / ln.slope
            if not (lo <= n_star <= hi):
                continue
            if ln.kind == "combination":
                frac = math.sqrt(max(share[ln.mode], 0.0) * max(share[r], 0.0))
            else:
                frac = float(share[r])
            crossings.append(
                Crossing(
                    ln.name,
                    r + 1,
                    labels[r],
                    float(n_star),
                    float(freqs[r]),
                    float(min(max(frac, 0.0), 1.0)),
                )
            )
    return crossings


#: The coordinate a label of a mode at rest ends with, which a whirl at speed turns
#: through (one of a pair that speed splits): dropped from the label of the whirl.
WHIRL_COORDS = (", x", ", y", ", theta_x", ", theta_y")


def whirl_label(label: str, direction: str, spinning: bool) -> str:
    """The label of a mode at speed: its label at rest and its whirl, ``"bending of p,
    x (forward)"``; a 3-D train's spinning rotor (``spinning``): ``"bending of p
    (forward whirl)"``, without the coordinate the pair's at-rest shape happened to
    pick (a whirl turns through both).

    Parameters
    ----------
    label : str
        The mode's label at rest.
    direction : str
        ``"forward"``, ``"backward"`` or ``""``.
    spinning : bool
        A 3-D train's spinning rotors (fixed frame).

    Returns
    -------
    str
    """
    if not direction:
        return label
    if not spinning:
        return f"{label} ({direction})"
    for tail in WHIRL_COORDS:
        if label.endswith(tail):
            label = label[: -len(tail)]
            break
    return f"{label} ({direction} whirl)"


def _curve_crossings(problem, lines, flexible, labels, n, nat, mesh_share, body_share):
    """Crossings of the lines with speed-dependent natural frequencies (module
    docstring): bracketed on the sampled curves, interpolated linearly, and weighted by
    the energy shares of the modes solved at each crossing speed."""

    found = []  # (line, mode, rpm)
    for li, ln in enumerate(lines):
        lf = ln.values if ln.values is not None else ln.slope * n + ln.offset
        for r in flexible:
            if ln.kind == "combination" and r <= ln.mode:
                continue
            d = nat[:, r] - lf
            hit = np.flatnonzero((d[:-1] == 0) | (d[:-1] * d[1:] < 0))
            for k in hit:
                t = 0.0 if d[k] == 0 else d[k] / (d[k] - d[k + 1])
                found.append((li, r, float(n[k] + t * (n[k + 1] - n[k]))))
            if d[-1] == 0:
                found.append((li, r, float(n[-1])))

    speeds = sorted({c[2] for c in found})
    size = 2 * problem.Kt.shape[-1]
    stage(
        "campbell",
        f"{len(found)} crossings: the modes at {len(speeds)} speeds (turning frame)",
        work=30.0 * len(speeds) * size**3,
    )
    at: dict[float, tuple] = {}
    for rpm in speeds:
        m = solve_at(problem, rpm)
        shares = _strain_shares(problem.system, m)
        # 3-D: each mode at speed carries the label of the mode at rest it continues (by
        # shape), not of the one at its index: a whirl branch that falls below another
        # mode takes its label along (the planar turning frame keeps the index)
        own = counterparts(m, problem.static)[0] if m.spinning else None
        at[rpm] = (m, shares, own)
    crossings = []
    for li, r, rpm in found:
        ln = lines[li]
        m, shares, own = at[rpm]
        zero = np.zeros(len(m))
        if ln.kind == "shaft":
            share = body_share(ln.bodies, shares)
        else:
            share = mesh_share(ln.meshes, shares)
        share = share if np.ndim(share) else zero
        if ln.kind == "combination":
            frac = math.sqrt(max(share[ln.mode], 0.0) * max(share[r], 0.0))
        else:
            frac = float(share[r])
        label = whirl_label(labels[r if own is None else own[r]], m.direction[r],
                            bool(m.spinning))  # fmt: skip
        if ln.values is not None:
            f = float(np.interp(rpm, n, ln.values))
        else:
            f = ln.slope * rpm + ln.offset
        crossings.append(
            Crossing(ln.name, r + 1, label, rpm, float(f), float(min(max(frac, 0.0), 1.0)))
        )
    crossings.sort(key=lambda c: ([ln.name for ln in lines].index(c.line), c.rpm))
    return crossings
