"""The results of the contact analysis: :class:`TEResult` (one load) and
:class:`HarrisMap` (many loads)."""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from geartrain.analysis.results import Result, table
from geartrain.quantities.units import unit_of
from geartrain.quantities.values import check_system, rescale


def _order_key(order: float) -> str:
    return f"{order:.10g}"


class _Units:
    """What the contact results share: their quantities in a unit system (the
    train's, as :class:`~geartrain.analysis.response.Response` has them), each field
    of :attr:`dims` scaled by :meth:`to_units`."""

    #: ``{field: dimension}`` of the dimensional fields.
    dims: dict = {}

    def to_units(self, units: str):
        """The same result in unit system ``units`` (``"SI"``, ``"mm-N-s"`` ...).

        Parameters
        ----------
        units : str
            A unit system (:mod:`geartrain.quantities.units`).

        Returns
        -------
        The same kind of result, its dimensional fields scaled.
        """
        units = check_system("units", units)
        out = {}
        for name, dim in self.dims.items():
            x = getattr(self, name)
            if x is not None:
                f = rescale(dim, self.units, units)
                out[name] = x * f if isinstance(x, np.ndarray) else float(x) * f
        return replace(self, units=units, **out)

    def unit(self, name: str) -> str:
        """The unit of field ``name`` in the result's system.

        Parameters
        ----------
        name : str
            A field (``"ste"``, ``"stiffness"``, ``"torque"`` ...).

        Returns
        -------
        str
            Its unit (``"mm"``, ``"N/mm"`` ...); ``""`` for a field without one.
        """
        dim = self.dims.get(name)
        return unit_of(dim, self.units) if dim else ""

    def _um(self, x) -> float:
        """A length of the result's system in micrometres (titles and tables)."""
        return x * rescale("length", self.units, "SI") * 1e6


@dataclass(repr=False)
class TEResult(_Units, Result):
    """Loaded transmission error of a mesh (:func:`geartrain.contact`), in the train's
    units (:attr:`units`; :meth:`to_units` converts; the units below are SI's).

    Attributes
    ----------
    mesh : str
    torque : float
        On gear 1 (the mesh's first end), N m.
    load : float
        Normal load along the transverse line of action ``F_bt = T / r_b1``, N.
    tooth_model : str
    position : ndarray (P,)
        Mesh cycle position (cycles; over a hunting cycle, 0 ... L).
    ste : ndarray (P,)
        Loaded STE delta_0, m (approach along the transverse line of action).
    stiffness : ndarray (P,)
        Tangent loaded mesh stiffness, N/m.
    load_share : ndarray (P, J)
        Share of the load each pair in contact carries (pairs ordered from the
        youngest, nearest A).
    line_load : ndarray (P, J, S)
        Load per unit length of contact line in each slice, N/m.
    pressure : ndarray (P, J, S)
        Hertzian peak pressure of each slice, Pa.
    contact_loss : ndarray (P,) of bool
        A slice on the path carries nothing (relief, crowning, misalignment, errors).
    cycles : int
        Mesh cycles spanned (1, or the hunting cycle with pitch deviations).
    orders, amplitude, phase : ndarray (Q,)
        The STE's harmonics (:func:`harmonics`): mesh orders, m, degrees.
    eps_alpha, eps_beta : float
    units : str
        The unit system of the values (the train's).
    info : dict
        The discretisation: ``positions`` per cycle, ``slices`` per contact line and
        the ``pairs`` in contact.
    """

    mesh: str
    torque: float
    load: float
    tooth_model: str
    position: np.ndarray
    ste: np.ndarray
    stiffness: np.ndarray
    load_share: np.ndarray
    line_load: np.ndarray
    pressure: np.ndarray
    contact_loss: np.ndarray
    cycles: int
    orders: np.ndarray
    amplitude: np.ndarray
    phase: np.ndarray
    eps_alpha: float
    eps_beta: float
    units: str = "SI"
    info: dict = field(default_factory=dict)

    drawer = "transmission_error"
    arrays = ("position", "ste", "stiffness", "load_share", "line_load")
    dims = {
        "torque": "torque",
        "load": "force",
        "ste": "length",
        "stiffness": "force/length",
        "line_load": "force/length",
        "pressure": "pressure",
        "amplitude": "length",
    }

    @property
    def mean_stiffness(self) -> float:
        """The cycle mean of the loaded mesh stiffness (N/m in SI)."""
        return float(np.mean(self.stiffness))

    @property
    def peak_to_peak(self) -> float:
        """``max - min`` of the STE (m in SI)."""
        return float(np.ptp(self.ste))

    def harmonic(self, order: float) -> float:
        """The STE amplitude at mesh order ``order`` (a length; 0 if not sampled).

        Parameters
        ----------
        order : float

        Returns
        -------
        float
        """
        hit = np.isclose(self.orders, order, rtol=0, atol=1e-9)
        return float(self.amplitude[hit][0]) if hit.any() else 0.0

    def _title(self) -> str:
        return (
            f"mesh {self.mesh!r} at {self.torque:g} {self.unit('torque')} ({self.tooth_model}): "
            f"ptp STE {self._um(self.peak_to_peak):.4g} um, mean stiffness "
            f"{self.mean_stiffness:.4g} {self.unit('stiffness')}"
        )

    def summary(self, orders: int = 5) -> str:
        """The headline numbers and the first harmonics.

        Parameters
        ----------
        orders : int
            Harmonics listed.

        Returns
        -------
        str
        """
        L, F, k = self.unit("ste"), self.unit("load"), self.unit("stiffness")
        rows = [
            ["load F_bt", f"{self.load:.6g}", F],
            ["mean STE", f"{np.mean(self.ste):.6g}", L],
            ["peak-to-peak STE", f"{self.peak_to_peak:.6g}", L],
            ["mean stiffness", f"{self.mean_stiffness:.6g}", k],
            ["contact loss", f"{np.mean(self.contact_loss) * 100:.3g} % of the cycle", ""],
        ]
        big = np.argsort(self.amplitude)[::-1][:orders]
        for i in sorted(big, key=lambda i: self.orders[i]):
            rows.append([f"order {self.orders[i]:.6g}", f"{self.amplitude[i]:.6g}", L])
        return f"{self._title()}\n" + table(["quantity", "value", "unit"], rows)

    def to_dict(self) -> dict:
        """Plain data (the CLI's ``--json``): ``mesh``, ``torque``, ``position``
        (mesh cycles), ``ste``, ``stiffness``, ``load_share``, ``peak_to_peak``,
        ``harmonics`` (order -> amplitude), ``contact_loss``, ``units``, and more.

        Returns
        -------
        dict
        """
        return {
            "mesh": self.mesh,
            "torque": self.torque,
            "load": self.load,
            "tooth_model": self.tooth_model,
            "position": self.position.tolist(),
            "ste": self.ste.tolist(),
            "stiffness": self.stiffness.tolist(),
            "mean_stiffness": self.mean_stiffness,
            "load_share": self.load_share.tolist(),
            "peak_to_peak": self.peak_to_peak,
            "harmonics": {_order_key(o): float(a) for o, a in zip(self.orders, self.amplitude)},
            "phases": {_order_key(o): float(p) for o, p in zip(self.orders, self.phase)},
            "contact_loss": self.contact_loss.tolist(),
            "cycles": self.cycles,
            "eps_alpha": self.eps_alpha,
            "eps_beta": self.eps_beta,
            "units": {
                "torque": self.unit("torque"),
                "load": self.unit("load"),
                "position": "mesh cycles",
                "ste": self.unit("ste"),
                "stiffness": self.unit("stiffness"),
                "mean_stiffness": self.unit("stiffness"),
                "load_share": "",
                "peak_to_peak": self.unit("ste"),
                "harmonics": self.unit("ste"),
                "phases": "degrees",
                "contact_loss": "",
                "system": self.units,
            },
        }


@dataclass(repr=False)
class HarrisMap(_Units, Result):
    """Peak-to-peak STE and its first harmonics against load (:func:`harris_map`), in
    the train's units (:attr:`units`; the units below are SI's).

    Attributes
    ----------
    mesh : str
    torque : ndarray (L,)
        Torques on gear 1, N m.
    load : ndarray (L,)
        Normal loads F_bt, N.
    ste : ndarray (L, P)
        STE over the cycle at each load, m.
    peak_to_peak : ndarray (L,)
        m.
    harmonics : ndarray (L, 3)
        Amplitudes of mesh orders 1, 2, 3, m.
    tooth_model : str
    units : str
    """

    mesh: str
    torque: np.ndarray
    load: np.ndarray
    ste: np.ndarray
    peak_to_peak: np.ndarray
    harmonics: np.ndarray
    tooth_model: str
    units: str = "SI"

    drawer = "harris_map"
    arrays = ("torque", "ste", "peak_to_peak", "harmonics")
    dims = {
        "torque": "torque",
        "load": "force",
        "ste": "length",
        "peak_to_peak": "length",
        "harmonics": "length",
    }

    @property
    def best_torque(self) -> float:
        """The torque of the smallest peak-to-peak STE (N m in SI)."""
        return float(self.torque[int(np.argmin(self.peak_to_peak))])

    def _title(self) -> str:
        return (
            f"Harris map of mesh {self.mesh!r}: {len(self.torque)} loads "
            f"{self.torque[0]:g}-{self.torque[-1]:g} {self.unit('torque')}, smallest ptp STE "
            f"at {self.best_torque:.4g} {self.unit('torque')}"
        )

    def summary(self) -> str:
        """One row per load.

        Returns
        -------
        str
        """
        rows = [
            [f"{t:.5g}", f"{self._um(p):.5g}"] + [f"{self._um(h):.5g}" for h in hs]
            for t, p, hs in zip(self.torque, self.peak_to_peak, self.harmonics)
        ]
        heads = [f"torque {self.unit('torque')}", "ptp um", "order 1 um", "order 2 um"]
        heads.append("order 3 um")
        return f"{self._title()}\n" + table(heads, rows)

    def to_dict(self) -> dict:
        """Plain data: ``mesh``, ``loads`` (torques), ``peak_to_peak``, ``harmonics``
        (per load, order -> amplitude), ``units``.

        Returns
        -------
        dict
        """
        return {
            "mesh": self.mesh,
            "loads": self.torque.tolist(),
            "load": self.load.tolist(),
            "peak_to_peak": self.peak_to_peak.tolist(),
            "harmonics": [{str(i + 1): float(a) for i, a in enumerate(h)} for h in self.harmonics],
            "tooth_model": self.tooth_model,
            "units": {
                "loads": self.unit("torque"),
                "load": self.unit("load"),
                "peak_to_peak": self.unit("ste"),
                "harmonics": self.unit("ste"),
                "system": self.units,
            },
        }
