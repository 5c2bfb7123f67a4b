"""A study over micro-geometry: the loaded STE of many flank variants of one mesh,
solved together (one stacked exact solve: the variants' separations stacked along the
position axis; the slice stiffnesses are the same for every variant)."""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from geartrain.analysis.contact.analysis import (
    POSITIONS,
    SLICES,
    _mesh,
    _options,
    _torque,
    check_flank,
)
from geartrain.analysis.contact.result import _Units
from geartrain.analysis.results import Result, table
from geartrain.errors import ParameterError
from geartrain.geometry.contact import cycle as cyc
from geartrain.geometry.contact.series import harmonics
from geartrain.geometry.contact.solve import solve


@dataclass(repr=False)
class ContactStudy(_Units, Result):
    """Loaded STE per flank variant (:func:`contact_study`), in the train's units
    (:attr:`units`; the units below are SI's).

    Attributes
    ----------
    mesh : str
    torque : float
        N m on gear 1.
    variants : list of dict
        Each variant's flank values (as given) per gear: ``{gear: {key: value}}``.
    ste : ndarray (V, P)
        m.
    peak_to_peak : ndarray (V,)
        m.
    harmonics : ndarray (V, 3)
        Mesh orders 1-3, m.
    loads : ndarray (L,) or None
        With ``loads``: the torques of each variant's Harris map, N m.
    harris_peak_to_peak : ndarray (V, L) or None
        Each variant's peak-to-peak STE at each of ``loads``, m.
    harris_harmonics : ndarray (V, L, 3) or None
        Its mesh orders 1-3, m.
    cycles : int
        Mesh cycles spanned: 1, or with pitch deviations on a variant the hunting
        cycle ``lcm(z_1, z_2)``.
    orders : ndarray (Q,) or None
        With pitch deviations: every order of the STE, ``q / cycles`` (mesh orders;
        the hunting orders between them).
    amplitude : ndarray (V, Q) or None
        Each variant's STE amplitude at each of ``orders``, m.
    units : str
    """

    mesh: str
    torque: float
    variants: list
    ste: np.ndarray
    peak_to_peak: np.ndarray
    harmonics: np.ndarray
    loads: np.ndarray | None = None
    harris_peak_to_peak: np.ndarray | None = None
    harris_harmonics: np.ndarray | None = None
    cycles: int = 1
    orders: np.ndarray | None = None
    amplitude: np.ndarray | None = None
    units: str = "SI"

    drawer = "contact_study"
    arrays = ("ste", "peak_to_peak", "harmonics")
    dims = {
        "torque": "torque",
        "ste": "length",
        "peak_to_peak": "length",
        "harmonics": "length",
        "loads": "torque",
        "harris_peak_to_peak": "length",
        "harris_harmonics": "length",
        "amplitude": "length",
    }

    @property
    def best(self) -> dict:
        """The variant of the smallest peak-to-peak STE."""
        return self.variants[int(np.argmin(self.peak_to_peak))]

    def _title(self) -> str:
        return (
            f"{len(self.variants)} flank variants of mesh {self.mesh!r} at {self.torque:g} "
            f"{self.unit('torque')}"
        )

    def summary(self) -> str:
        """One row per variant.

        Returns
        -------
        str
        """
        rows = [
            [str(v), f"{self._um(p):.5g}"] + [f"{self._um(h):.5g}" for h in hs]
            for v, p, hs in zip(self.variants, self.peak_to_peak, self.harmonics)
        ]
        heads = ["variant", "ptp um", "order 1 um", "order 2 um", "order 3 um"]
        return f"{self._title()}\n" + table(heads, rows)

    def to_dict(self) -> dict:
        """Plain data: ``mesh``, ``torque``, ``variants``, ``peak_to_peak``,
        ``harmonics`` (per variant, order -> amplitude), ``units``.

        Returns
        -------
        dict
        """
        out = {
            "mesh": self.mesh,
            "torque": self.torque,
            "variants": [
                {g: {k: v for k, v in f.items()} for g, f in x.items()} for x in self.variants
            ],
            "peak_to_peak": self.peak_to_peak.tolist(),
            "harmonics": [{str(i + 1): float(a) for i, a in enumerate(h)} for h in self.harmonics],
            "units": {
                "torque": self.unit("torque"),
                "peak_to_peak": self.unit("ste"),
                "harmonics": self.unit("ste"),
                "system": self.units,
            },
        }
        if self.orders is not None:  # the hunting orders per variant
            out["cycles"] = self.cycles
            out["hunting"] = [
                {f"{o:.10g}": float(a) for o, a in zip(self.orders, amps)}
                for amps in self.amplitude
            ]
            out["units"]["hunting"] = self.unit("ste")
        if self.loads is not None:  # a Harris map per variant
            out["loads"] = self.loads.tolist()
            out["harris_peak_to_peak"] = self.harris_peak_to_peak.tolist()
            out["harris_harmonics"] = self.harris_harmonics.tolist()
            L = self.unit("ste")
            out["units"] |= {
                "loads": self.unit("torque"),
                "harris_peak_to_peak": L,
                "harris_harmonics": L,
            }
        return out


def contact_study(
    train,
    mesh: str,
    torque,
    grid: Mapping,
    *,
    gears=None,
    loads=None,
    tooth_model: str = "iso6336",
    positions: int = POSITIONS,
    slices: int = SLICES,
) -> ContactStudy:
    """The loaded STE of every combination of flank values (a grid), batched.

    Parameters
    ----------
    train : GearTrain
    mesh : str
    torque : float or str
        On the mesh's driver, > 0.
    grid : mapping
        ``{flank key: [values]}`` (``{"tip_relief": ["6 um", "10 um"],
        "tip_relief_diameter": ["77 mm", "78 mm"]}``): every combination is a variant,
        applied on top of each gear's own flank table.
    gears : sequence of str, optional
        The gears the variant's values go on (default: the mesh's driver only).
        Diameters are a gear's own: with two gears give keys per gear as
        ``{gear: {key: [values]}}`` in ``grid`` instead.
    loads : sequence of float or str, optional
        Torques of a Harris map per variant (peak-to-peak and orders 1-3 at each),
        solved in the same batch.
    tooth_model, positions, slices
        As :func:`geartrain.contact`.

    Returns
    -------
    ContactStudy
        With pitch deviations on a variant (``pitch_deviations`` in the grid, or on a
        gear), every variant over the hunting cycle: ``orders`` and ``amplitude`` hold
        the hunting orders per variant.
    """
    _options(tooth_model, positions, slices)
    T = float(_torque(train, torque)[0])
    base = _mesh(train, mesh, None, None, tooth_model)
    names = [g.name for g in base.gears]
    if not isinstance(grid, Mapping) or not grid:
        raise ParameterError("contact_study: grid must be a non-empty {flank key: [values]}")
    if all(isinstance(v, Mapping) for v in grid.values()):
        per_gear = {g: dict(v) for g, v in grid.items()}
    else:
        per_gear = {g: dict(grid) for g in (gears or names[:1])}
    axes = [(g, k, list(vals)) for g, d in per_gear.items() for k, vals in d.items()]
    for g, k, vals in axes:
        if g not in names:
            raise ParameterError(f"contact_study: {g!r} is not a gear of mesh {mesh!r} ({names})")
        if not vals:
            raise ParameterError(f"contact_study: grid {g}.{k} lists no values")
    variants, meshes = [], []
    for combo in itertools.product(*(vals for _, _, vals in axes)):
        v: dict = {}
        for (g, k, _), x in zip(axes, combo):
            v.setdefault(g, {})[k] = x
        cm = base
        for g, table_ in v.items():
            own = dict(train.design_data(g).get("flank") or {})
            cm = cm.with_flank(g, check_flank(train, g, table_, base=own))
        variants.append(v)
        meshes.append(cm)
    # pitch deviations on any variant: every variant over the hunting cycle (one
    # without them repeats each mesh cycle, so only its mesh orders come out nonzero)
    L = max(cyc.hunting_cycles(cm) if cyc.has_pitch(cm) else 1 for cm in meshes)
    c0 = cyc.build(meshes[0], positions, slices, tooth_model)
    N, J, S = c0.weight.shape
    if len(meshes) * L * N * J * S > cyc.MAX_ENTRIES:
        raise ParameterError(
            f"contact_study: {len(meshes)} variants over {L} mesh cycles at {N} positions "
            f"and {S} slices are {len(meshes) * L * N * J * S:.3g} slice entries (at most "
            f"{cyc.MAX_ENTRIES:.0e}); give fewer variants, positions or slices"
        )
    # the tooth stiffness does not depend on the flank: one k, the separations stacked
    k = np.broadcast_to(c0.stiffness[None], (L, N, J, S)).reshape(L * N, J * S)
    y = c0.y[None, None, :]
    e = np.stack(
        [
            (
                cyc.separation(cm, c0.s, y)[None]
                + cyc.pitch_separation(cm, c0.pairs, L)[:, None, :, None]
            ).reshape(k.shape)
            for cm in meshes
        ]
    )
    V, P, M = e.shape
    Ts = np.concatenate([[T], [] if loads is None else _torque(train, list(loads), "loads")])
    delta, _ = solve(
        np.broadcast_to(k, e.shape).reshape(V * P, M),
        e.reshape(V * P, M),
        Ts / base.gears[0].base_radius,
    )
    delta = delta.reshape(len(Ts), V, P)
    orders, amp_all, _ = harmonics(delta, L)
    at = np.arange(1, 4) * L - 1  # mesh orders 1-3: the terms q = h L
    extra = {}
    if loads is not None:
        extra = {
            "loads": Ts[1:],
            "harris_peak_to_peak": np.ptp(delta[1:], axis=-1).T,
            "harris_harmonics": amp_all[1:, :, at].transpose(1, 0, 2),
        }
    if L > 1:  # the hunting orders per variant
        extra |= {"cycles": int(L), "orders": orders, "amplitude": amp_all[0]}
    delta, amp = delta[0], amp_all[0]
    return ContactStudy(
        mesh=mesh,
        torque=T,
        variants=variants,
        ste=delta,
        peak_to_peak=np.ptp(delta, axis=1),
        harmonics=amp[:, at],
        **extra,
    ).to_units(train.units)
