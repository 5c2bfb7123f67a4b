"""What every result shares (:class:`Result`), and the drawers through which results plot.

Results live in the analysis layer and draw through functions that
:mod:`geartrain.views` registers here by name (:func:`drawer`), so that no analysis
imports a view: ``result.plot(...)`` calls :func:`draw`, which finds the view's function.
The package imports the views only when a result first draws: it gives :func:`draw` the
function that imports them (:func:`load_drawers_with`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

from geartrain.errors import GearTrainError

_DRAWERS: dict[str, Callable] = {}
#: imports the views (which register the drawers); set by ``geartrain/__init__``
_LOADERS: list[Callable[[], object]] = []


def drawer(name: str) -> Callable[[Callable], Callable]:
    """Register the decorated function as the drawer called ``name``.

    Parameters
    ----------
    name : str
        What results call it by (``"spectra"``, ``"campbell"`` ...).

    Returns
    -------
    callable
        The decorator, which returns the function unchanged.
    """

    def register(fn: Callable) -> Callable:
        _DRAWERS[name] = fn
        return fn

    return register


def load_drawers_with(loader: Callable[[], object]) -> None:
    """Have :func:`draw` call ``loader`` (which imports the views) the first time it
    finds no drawer of a name.

    Parameters
    ----------
    loader : callable
        Without arguments; imports the modules that register drawers.

    Returns
    -------
    None
    """
    _LOADERS.append(loader)


def draw(name: str, *args, **kwargs):
    """Call the drawer ``name`` with the given arguments.

    Parameters
    ----------
    name : str
        A drawer registered with :func:`drawer`.
    *args, **kwargs
        Passed on.

    Returns
    -------
    matplotlib.axes.Axes
        What the drawer returns.
    """
    while name not in _DRAWERS and _LOADERS:
        _LOADERS.pop()()
    try:
        fn = _DRAWERS[name]
    except KeyError:
        raise GearTrainError(
            f"no drawer {name!r}: plotting needs geartrain.views (import geartrain)"
        ) from None
    return fn(*args, **kwargs)


# ------------------------------------------------------------------ the protocol
def shape(x) -> str:
    """The shape of an array (or the length of a list) as ``(3, 16)``, for a repr.

    Parameters
    ----------
    x : array_like, list or dict

    Returns
    -------
    str
    """
    s = getattr(x, "shape", None)
    if s is None:
        if not hasattr(x, "__len__"):  # an object (a study's fold): its type, not a size
            return type(x).__name__
        s = (len(x),)
    return "(" + ", ".join(str(n) for n in s) + ("," if len(s) == 1 else "") + ")"


def table(headers: list[str], rows: list[list[str]], left: tuple[int, ...] = (0,)) -> str:
    """A plain-text table: the header, then one line per row; columns as wide as their
    widest cell, right-aligned (numbers) but for the columns ``left`` (text).

    Parameters
    ----------
    headers : list of str
        The column headings (the labels of the table).
    rows : list of list of str
        The cells, already formatted.
    left : tuple of int
        The columns aligned left.

    Returns
    -------
    str
    """
    widths = [max([len(h)] + [len(r[i]) for r in rows]) for i, h in enumerate(headers)]

    def line(cells):
        out = [
            f"{c:<{w}}" if i in left else f"{c:>{w}}" for i, (c, w) in enumerate(zip(cells, widths))
        ]
        return "  ".join(out).rstrip()

    return "\n".join([line(headers)] + [line(r) for r in rows])


def peaks(curves: dict, x, unit: dict | str = "") -> list[list[str]]:
    """Rows ``name, peak, at x, unit`` of a table of curves' maxima.

    Parameters
    ----------
    curves : dict of str to ndarray
        Real, non-negative curves over ``x``.
    x : ndarray
    unit : str or dict of str to str
        The unit of every curve, or of each by name.

    Returns
    -------
    list of list of str
    """
    import numpy as np

    rows = []
    for name, y in curves.items():
        y = np.asarray(y)
        i = int(np.argmax(y)) if y.size else 0
        u = unit.get(name, "") if isinstance(unit, dict) else unit
        peak = f"{y[i]:.5g}" if y.size else "-"
        at = f"{x[i]:.5g}" if y.size else "-"
        rows.append([name, peak, at, u])
    return rows


#: An output whose largest magnitude is below this fraction of the largest of its
#: dimension in the same result (a bearing force beside the mesh forces) is rounding
#: noise: the in-phase planetary sun's bearing force of 1e-11 N beside mesh forces of
#: 1e4 N. Double precision resolves about 1e-16 of a sum; the margin covers the
#: condition of the solve.
NOISE_FLOOR = 1e-10


@dataclass(frozen=True)
class Peak:
    """The maximum of a sampled curve.

    Attributes
    ----------
    value : float
        The maximum (0.0 where the curve is below its noise floor).
    at : float or None
        Where it is (None: no peak, the curve is zero to within the noise floor).
    where : str
        ``"refined"`` (between grid points: the vertex of the parabola through the
        three points about the largest sample, in ``1 / y^2`` against ``x^2``),
        ``"grid"`` (a sample: the abscissa is not positive or the samples too few),
        ``"start"`` / ``"end"`` (the largest sample is the first / last one: the
        maximum may lie outside the range), or ``"zero"`` (below the noise floor).
    """

    value: float
    at: float | None
    where: str

    @property
    def note(self) -> str:
        """A short remark for tables: ``""``, or why the peak is not an interior one.

        Returns
        -------
        str
        """
        return {
            "start": "at the start of the range (the maximum may lie below it)",
            "end": "at the end of the range (the maximum may lie beyond it)",
            "zero": "no peak: zero to within the numerical noise floor",
        }.get(self.where, "")


def peak(x, y, floor: float = 0.0) -> Peak:
    """The maximum of ``y`` over ``x``, refined between the samples.

    Near a resonance ``1 / |H|^2`` is a quadratic in ``omega^2`` (exactly so for one
    mode: ``(omega_r^2 - omega^2)^2 + (2 zeta omega_r omega)^2``), so the vertex of the
    parabola through the largest sample and its two neighbours, in ``1 / y^2`` against
    ``x^2``, lies much nearer the true peak than the grid point does (within 0.05 % of
    the mode's frequency on a 1,000-point grid: ``tests/test_peaks.py``).

    Parameters
    ----------
    x : array_like
        The abscissa, ascending (frequencies, speeds).
    y : array_like
        Non-negative magnitudes.
    floor : float
        A curve whose largest value is at or below it has no peak (:data:`NOISE_FLOOR`).

    Returns
    -------
    Peak
    """
    import numpy as np

    x = np.asarray(x, dtype=float)
    y = np.abs(np.asarray(y))
    if y.size == 0 or float(y.max()) <= floor:
        return Peak(0.0, None, "zero")
    i = int(np.argmax(y))
    if i == 0 or i == y.size - 1:
        return Peak(float(y[i]), float(x[i]), "start" if i == 0 else "end")
    window = slice(i - 1, i + 2)
    u, v = x[window] ** 2, 1.0 / y[window] ** 2
    if np.any(x[window] < 0) or not np.all(np.isfinite(v)):
        return Peak(float(y[i]), float(x[i]), "grid")
    # the parabola v(u) through the three points, about the middle one
    d0, d2 = u[0] - u[1], u[2] - u[1]
    s0, s2 = (v[0] - v[1]) / d0, (v[2] - v[1]) / d2
    curvature = (s2 - s0) / (d2 - d0)
    if not curvature > 0:  # no minimum of 1/|y|^2 there: the sample is the answer
        return Peak(float(y[i]), float(x[i]), "grid")
    slope = s0 - curvature * d0
    du = min(max(-slope / (2 * curvature), d0), d2)  # within the neighbours
    low = v[1] + slope * du + curvature * du * du
    value = 1.0 / np.sqrt(low) if low > 0 else y[i]
    return Peak(float(max(value, y[i])), float(np.sqrt(u[1] + du)), "refined")


def noise_floor(curves) -> float:
    """The noise floor of a set of curves of one dimension: :data:`NOISE_FLOOR` times
    their largest magnitude.

    Parameters
    ----------
    curves : iterable of array_like

    Returns
    -------
    float
    """
    import numpy as np

    top = max((float(np.max(np.abs(c))) for c in curves if np.size(c)), default=0.0)
    return NOISE_FLOOR * top


class Result:
    """What every result of an analysis offers (``Modes``, ``Response``,
    ``CampbellResult`` ...).

    - ``units``: the unit system of its dimensional values (``"SI"``, ``"in-lbf-s"``;
      frequencies are always Hz and speeds rpm);
    - :meth:`to_dict`: plain data, JSON-ready (lists, floats, str), with a ``units``
      entry naming the unit of each key: exactly what the CLI prints with ``--json``;
    - :meth:`plot`: its figure, drawn by the view registered under :attr:`drawer`;
    - ``repr()``: a few lines (what it is, its sizes, how to get the arrays);
      ``str()`` / :meth:`summary`: a labelled table like the CLI's.

    Subclasses give :meth:`to_dict`, :meth:`_title` (one line: what it is),
    :meth:`summary`, :attr:`arrays` (the attributes the repr sizes) and :attr:`drawer`.
    A dataclass result is declared ``@dataclass(repr=False)`` to keep this repr.
    """

    #: The name of the view that draws it (:func:`drawer`).
    drawer: ClassVar[str] = ""
    #: Attributes holding its arrays, sized in the repr.
    arrays: ClassVar[tuple[str, ...]] = ()

    def to_dict(self) -> dict:  # pragma: no cover - every result defines it
        """Plain data, JSON-ready.

        Returns
        -------
        dict
        """
        raise NotImplementedError

    def to_json(self, indent: int | None = None) -> str:
        """:meth:`to_dict` as strict JSON (no NaN or Infinity).

        Parameters
        ----------
        indent : int, optional
            As :func:`json.dumps`.

        Returns
        -------
        str

        Raises
        ------
        GearTrainError
            If a value is not finite (JSON cannot hold it).
        """
        import json

        try:
            return json.dumps(self.to_dict(), allow_nan=False, indent=indent)
        except ValueError:
            raise GearTrainError(
                f"{type(self).__name__}: the result has non-finite values (NaN or "
                "infinity), which JSON cannot hold"
            ) from None

    def plot(self, ax=None, path=None, overwrite: bool = False, **options):
        """Draw the result.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Drawn into; a new figure otherwise.
        path : str or Path, optional
            Also save the figure there (format by suffix), atomically.
        overwrite : bool
            Replace an existing ``path``.
        **options
            The view's own options (:attr:`drawer`).

        Returns
        -------
        matplotlib.axes.Axes
        """
        return draw(self.drawer, self, ax=ax, path=path, overwrite=overwrite, **options)

    def _title(self) -> str:
        return type(self).__name__

    def summary(self) -> str:
        """A labelled plain-text table of the result (what ``print()`` shows).

        Returns
        -------
        str
        """
        return self._title()

    def __str__(self) -> str:
        return self.summary()

    def __repr__(self) -> str:
        sized = []
        for name in self.arrays:
            value = getattr(self, name, None)
            if value is not None:
                sized.append(f"{name} {shape(value)}")
        lines = [f"<{type(self).__name__}: {self._title()}>"]
        if sized:
            lines.append("  arrays: " + ", ".join(sized))
        lines.append("  print(): its table; .to_dict(): plain data (JSON); .plot(): a figure")
        return "\n".join(lines)
