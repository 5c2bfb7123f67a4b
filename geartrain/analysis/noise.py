"""From bearing force to sound: levels per excitation order against speed
(``docs/acoustics.md``).

The run-up (:func:`geartrain.analysis.runup.runup`) gives, per excitation (mesh order
``k`` of a mesh line group, or a shaft-order source) and per speed, the complex bearing
force phasors ``F_b = (F_x, F_y)`` (peak, the force the support takes) at the
excitation's frequency ``f``; a 3-D train's bearings also carry the axial force
``F_z`` and the moments ``M_x``, ``M_y`` (helical meshes, tilting), which a transfer
file may take as the components ``z``, ``mx``, ``my``. A transfer file
(:mod:`geartrain.quantities.transfer_files`) gives ``H_{r,b,c}(f)`` from each
bearing-load component to each receiver ``r``: a microphone's pressure (Pa/N, Pa/(N m)
from a moment) or a surface patch's normal velocity ((m/s)/N). Then:

- **within one excitation** the paths add coherently: ``p_r = sum_b sum_c H_{r,b,c}
  F_{b,c}`` (the path of bearing ``b`` alone is ``p_{r,b} = sum_c H_{r,b,c} F_{b,c}``);
- **levels**: a microphone ``L_p = 20 log10(|p| / (sqrt 2 * 20 uPa))``; the patches
  together radiate ``ERP = RLF * 1/2 rho c sum_i sigma_i A_i |v_i|^2``, ``L_W = 10
  log10(ERP / 1 pW)`` (the receiver ``"ERP"``); weighted at ``f`` (A by default);
- **across excitations** (the mesh line groups of one order run at different
  frequencies, and different orders and shaft sources are independent) the weighted
  energies add: per order, and in total.

A path's contribution (``paths``) is its level alone, energies added over the
excitations; a source's (``sources``) is one excitation's level. At each peak of a
receiver's total the top contributors (paths, sources) are named (``peaks``).

The run-up is solved once for every speed (vectorised over speeds by the FRF engine);
this module only interpolates the transfer functions and forms the sums.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass, field, replace
from fractions import Fraction
from pathlib import Path
from typing import Any, ClassVar

import numpy as np

from geartrain.analysis.damping import SPEED_DAMPING
from geartrain.analysis.harmonic import output_channels
from geartrain.analysis.results import Result, table
from geartrain.analysis.runup import RunupResult, runup
from geartrain.errors import GearTrainError, ParameterError
from geartrain.numeric.dimension import dimension_of
from geartrain.quantities import acoustics as ac
from geartrain.quantities.files import write_atomic
from geartrain.quantities.speeds import Sweep
from geartrain.quantities.transfer_files import (
    COMPONENTS,
    OUTPUT_OF,
    Receiver,
    Transfers,
    read_transfers,
)
from geartrain.quantities.values import rescale

#: The receiver that holds the sound power of every velocity patch (ERP).
ERP = "ERP"
#: How many contributors a peak names, and how many peaks per receiver.
TOP = 3
PEAKS = 3


@dataclass(repr=False)
class NoiseResult(Result):
    """Sound levels per excitation order against speed (:func:`noise`).

    Attributes
    ----------
    train, input : str
    speeds_rpm : ndarray (n_speeds,)
    orders : tuple of int
    receivers : list of str
        Microphones, then ``"ERP"`` when the transfers have velocity patches.
    kinds : dict
        ``{receiver: "pressure" or "power"}``.
    level_db : dict
        ``{receiver: {order: array, shaft source name: array, "total": array}}``, dB
        (weighted): energies added over each order's mesh line groups, and over all.
    paths : dict
        ``{receiver: {bearing: array}}``, dB: each bearing path alone (energies added
        over the excitations).
    sources : dict
        ``{receiver: {excitation name: array}}``, dB: each excitation alone (coherent
        over its paths).
    frequency_hz : dict
        ``{excitation name: array}``: its frequency at each speed (the colour map's
        ordinate).
    peaks : dict
        ``{receiver: [{"rpm", "level_db", "order", "paths", "sources"}]}``: the largest
        local maxima of the total and, at each, the top contributors ``[name, dB]``.
    weighting : {"A", "Z"}
    runup : RunupResult
        The run-up it was built on.
    units : str
        ``"SI"``: levels are dB; their references are SI.
    coupled : list of str
        The housings coupled at the bearings.
    source_detail : dict
        With ``sources="detail"``: ``{receiver: {"STE MESH": array, "friction MESH":
        array, shaft component: array}}``, dB, each source alone over every order.
    """

    train: str
    input: str
    speeds_rpm: np.ndarray
    orders: tuple
    receivers: list[str]
    kinds: dict[str, str]
    level_db: dict[str, dict]
    paths: dict[str, dict[str, np.ndarray]]
    sources: dict[str, dict[str, np.ndarray]]
    frequency_hz: dict[str, np.ndarray]
    peaks: dict[str, list]
    weighting: str = "A"
    runup: RunupResult | None = None
    units: str = "SI"
    coupled: list[str] = field(default_factory=list)
    source_detail: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    drawer: ClassVar[str] = "noise"
    arrays: ClassVar[tuple[str, ...]] = ("speeds_rpm", "receivers", "level_db")

    def _title(self) -> str:
        n = self.speeds_rpm
        return (
            f"{self.train!r}, {self.input!r} at {n[0]:g}-{n[-1]:g} rpm ({len(n)} speeds), "
            f"orders {', '.join(map(str, self.orders))}, {len(self.receivers)} receivers, "
            f"dB({self.weighting})"
        )

    def reference(self, receiver: str) -> str:
        """``"20 uPa"`` (a microphone's L_p) or ``"1 pW"`` (the patches' L_W).

        Parameters
        ----------
        receiver : str

        Returns
        -------
        str
        """
        return "1 pW" if self.kinds[receiver] == "power" else "20 uPa"

    def third_octaves(self, receiver: str, fmin: float = 10.0, fmax: float = 20000.0):
        """One-third-octave band levels (IEC 61260-1 base 10) at each speed: every
        excitation is a line at its frequency, and a band sums the energies of its lines
        (:func:`~geartrain.quantities.acoustics.band_levels`).

        Parameters
        ----------
        receiver : str
        fmin, fmax : float
            The bands overlapping ``[fmin, fmax]`` Hz.

        Returns
        -------
        (ndarray, ndarray)
            Band centres (Hz) and levels ``(n_speeds, n_bands)``, dB (weighted, the
            receiver's reference; ``-inf`` for a band without lines).
        """
        if receiver not in self.receivers:
            raise ParameterError(f"no receiver {receiver!r} (receivers: {self.receivers})")
        centres = ac.third_octave_centres(fmin, fmax)
        lo, hi = ac.third_octave_edges(centres)
        names = list(self.sources[receiver])
        f = np.stack([self.frequency_hz[s] for s in names], axis=1)  # (n_speeds, lines)
        e = 10.0 ** (np.stack([self.sources[receiver][s] for s in names], axis=1) / 10.0)
        inside = (f[:, :, None] >= lo) & (f[:, :, None] < hi)  # (speeds, lines, bands)
        with np.errstate(divide="ignore"):
            return centres, 10 * np.log10(np.einsum("nl,nlb->nb", e, inside))

    def summary(self) -> str:
        """Each receiver's loudest total, its speed, its order and top path.

        Returns
        -------
        str
        """
        rows = []
        for r in self.receivers:
            total = self.level_db[r]["total"]
            i = int(np.argmax(total))
            top = self.peaks[r][0] if self.peaks[r] else {}
            path = top.get("paths", [["-", 0]])[0][0] if top else "-"
            q = "L_W" if self.kinds[r] == "power" else "L_p"
            rows.append(
                [
                    r,
                    f"{q}{self.weighting}",
                    f"{total[i]:.1f}",
                    f"{self.speeds_rpm[i]:.5g}",
                    str(top.get("order", "-")),
                    path,
                    self.reference(r),
                ]
            )
        head = f"{self._title()}"
        return (
            head
            + "\n"
            + table(
                ["receiver", "level", "max dB", "at rpm", "order", "top path", "re"],
                rows,
                left=(0, 1, 4, 5, 6),
            )
        )

    def to_dict(self) -> dict:
        """Plain data, what ``geartrain noise --json`` prints: ``speeds_rpm``,
        ``receivers``, ``level_db`` (``{receiver: {"1": [...], ..., "total": [...]}}``,
        orders keyed as the run-up's JSON keys them), ``weighting``, ``reference``
        (``{receiver: "20 uPa" or "1 pW"}``), ``orders``, ``paths`` (``{receiver:
        {bearing: [...]}}``, dB), ``units``; and ``sources``, ``peaks``, ``kinds``,
        ``frequency_hz``, ``train``, ``input``, ``coupled`` (housings).

        Returns
        -------
        dict
        """

        def lists(d):
            return {str(k): _finite(v) for k, v in d.items()}

        return {
            "train": self.train,
            "input": self.input,
            "speeds_rpm": self.speeds_rpm.tolist(),
            "receivers": list(self.receivers),
            "kinds": dict(self.kinds),
            "level_db": {r: lists(self.level_db[r]) for r in self.receivers},
            "weighting": self.weighting,
            "reference": {r: self.reference(r) for r in self.receivers},
            # a hunting order as the run-up's JSON names it ("1/25": JSON has no fractions)
            "orders": [str(k) if isinstance(k, Fraction) else k for k in self.orders],
            "paths": {r: lists(self.paths[r]) for r in self.receivers},
            "sources": {r: lists(self.sources[r]) for r in self.receivers},
            "frequency_hz": lists(self.frequency_hz),
            "peaks": self.peaks,
            "coupled": list(self.coupled),
            **(
                {"source_detail": {r: lists(v) for r, v in self.source_detail.items()}}
                if self.source_detail
                else {}
            ),
            "units": {
                "system": self.units,
                "speeds_rpm": "rpm of the input body",
                "level_db": f"dB({self.weighting}) re reference: L_p of a microphone "
                "(peak phasors: |p|^2/2 is the mean square), L_W of the patches (ERP); "
                "orders add as energies",
                "paths": f"dB({self.weighting}): each bearing path alone",
                "sources": f"dB({self.weighting}): each excitation alone",
                "frequency_hz": "Hz",
                "silent": f"{SILENT_DB} dB stands for no sound (no excitation at that speed)",
            },
        }

    def to_csv(self, path, *, overwrite: bool = False) -> None:
        """One row per speed: ``speed_rpm``, then per receiver its levels per order and
        in total, and each path's (atomically; refused if ``path`` exists unless
        ``overwrite``).

        Parameters
        ----------
        path : str or Path
        overwrite : bool
        """
        cols = [("speed_rpm", self.speeds_rpm)]
        for r in self.receivers:
            for k, v in self.level_db[r].items():
                cols.append((f"{r}:{k}_db{self.weighting}", v))
            for b, v in self.paths[r].items():
                cols.append((f"{r}:path {b}_db{self.weighting}", v))

        def write(fh):
            w = csv.writer(fh, lineterminator="\n")
            w.writerow([c for c, _ in cols])
            for i in range(len(self.speeds_rpm)):
                w.writerow([repr(float(np.maximum(v[i], SILENT_DB))) for _, v in cols])

        write_atomic(Path(path), write, overwrite=overwrite)


#: The level written for silence (-inf dB) in JSON and CSV.
SILENT_DB = -999.0


def _finite(v) -> list:
    return np.maximum(np.asarray(v, dtype=float), SILENT_DB).tolist()


def _source_phasors(train, ru, comps, kw) -> dict[str, tuple]:
    """Each mesh's STE and friction apart: ``{"STE m": (phasors, phasors_3d),
    "friction m": (...)}``, each a list over ``comps`` of ``{bearing: (n, 2)}`` and of
    ``{bearing: {"z", "mx", "my": (n,)}}`` (empty on a planar train). Two run-ups per
    mesh with the STE of that mesh alone: without any friction and with it (the
    response is linear in both, so the friction's share is their difference)."""
    meshes = list(dict.fromkeys(c for _, c, _ in output_channels(train, "mesh_force")))
    quiet = train.copy()
    for m in meshes:
        try:
            quiet.set(m, "friction", 0.0)
        except GearTrainError:  # an element without friction
            pass
    excited = list(dict.fromkeys(m for c_ in comps if c_.key != c_.name for m in c_.meshes))
    out = {}
    for m in excited:
        alone = {k: {mm: 0.0 for mm in meshes if mm != m} for k in ru.orders}
        r_ste = {c_.name: c_ for c_ in runup(quiet, ste=alone, **kw).components}
        r_all = {c_.name: c_ for c_ in runup(train, ste=alone, **kw).components}
        ste, fr, ste3, fr3 = [], [], [], []
        for c_ in comps:
            zero = {b: np.zeros_like(v) for b, v in c_.bearing_phasors.items()}
            zero3 = {b: {q: np.zeros_like(v) for q, v in per.items()}
                     for b, per in c_.bearing_phasors_3d.items()}  # fmt: skip
            if c_.key == c_.name or m not in c_.meshes:
                ste.append(zero)
                fr.append(zero)
                ste3.append(zero3)
                fr3.append(zero3)
                continue
            a, b = r_ste[c_.name].bearing_phasors, r_all[c_.name].bearing_phasors
            ste.append(a)
            fr.append({k: b[k] - a[k] for k in a})
            a3, b3 = r_ste[c_.name].bearing_phasors_3d, r_all[c_.name].bearing_phasors_3d
            ste3.append(a3)
            fr3.append({k: {q: b3[k][q] - v for q, v in per.items()} for k, per in a3.items()})
        out[f"STE {m}"] = (ste, ste3)
        if any(np.any(p[k]) for p in fr for k in p) or any(
            np.any(v) for p in fr3 for per in p.values() for v in per.values()
        ):
            out[f"friction {m}"] = (fr, fr3)
    return out


def _load_outputs(train) -> list[str]:
    """The bearing outputs a transfer path may start from on ``train``: the bearing
    forces, and a 3-D train's bearing moments."""
    return ["bearing_force"] + (["bearing_moment"] if dimension_of(train) == "3d" else [])


def _local_peaks(y: np.ndarray, count: int) -> list[int]:
    """The ``count`` largest local maxima of ``y`` (ends included), largest first."""
    if y.size == 0 or not np.any(np.isfinite(y)):
        return []
    left = np.r_[-np.inf, y[:-1]]
    right = np.r_[y[1:], -np.inf]
    idx = np.flatnonzero((y >= left) & (y > right) & np.isfinite(y))
    return [int(i) for i in idx[np.argsort(-y[idx])][:count]]


def noise(
    train,
    transfers,
    *,
    input: str,
    rpm=Sweep(100.0, 6000.0, 300),  # noqa: B008  (frozen)
    orders=None,
    ste=None,
    damping: Any = SPEED_DAMPING,
    receivers=None,
    weighting: str = "A",
    sense: int = 1,
    rlf: float = 1.0,
    rho: float = ac.RHO_AIR,
    c: float = ac.C_AIR,
    sources: str = "excitations",
) -> NoiseResult:
    """Sound levels of ``train``'s run-up at receivers (module docstring).

    Parameters
    ----------
    train : GearTrain
    transfers : str, Path or Transfers
        The transfer-function file (CSV, or UFF 58 with pyuff), or one already read.
    input : str
        The body driven.
    rpm : float, array_like or Sweep
        Input speeds, as for :func:`~geartrain.runup`.
    orders, ste, damping, sense
        As for :func:`~geartrain.runup`.
    receivers : sequence of str, optional
        Report only these (microphone names, or ``"ERP"``); default all.
    weighting : {"A", "Z"}
        Frequency weighting of the levels (default A).
    rlf, rho, c : float
        The ERP's radiation loss factor and the fluid (default air at 20 degC).
    sources : {"excitations", "detail"}
        ``"detail"`` also splits every mesh's STE from its friction
        (:attr:`NoiseResult.source_detail`): two more run-ups per mesh (the STE of that
        mesh alone, with and without friction; linear, so friction is their
        difference); ``ste`` must then be the meshes' own.

    Returns
    -------
    NoiseResult

    Raises
    ------
    TrainFileError
        A transfer file that breaks its contract, names a bearing the train lacks, or
        does not cover the run-up's frequencies (file, line and column named).
    ParameterError
        A bad weighting or receiver, and what :func:`~geartrain.runup` refuses.
    """
    if weighting not in ac.WEIGHTINGS:
        raise ParameterError(
            f"noise: weighting must be one of {', '.join(ac.WEIGHTINGS)}, got {weighting!r}"
        )
    declared = getattr(train, "receivers", {}) or {}
    if not isinstance(transfers, Transfers):
        transfers = read_transfers(transfers)
    # the train file's [receivers.NAME] win (on a copy: the caller's Transfers is kept)
    transfers = replace(
        transfers,
        receivers={n: declared.get(n, r) for n, r in transfers.receivers.items()},
    )
    mics = [n for n, r in transfers.receivers.items() if r.kind == "pressure"]
    patches = [n for n, r in transfers.receivers.items() if r.kind == "velocity"]
    shown = mics + ([ERP] if patches else [])
    if receivers is not None:
        receivers = [receivers] if isinstance(receivers, str) else list(receivers)
        for r in receivers:
            if r not in shown:
                raise ParameterError(
                    f"noise: no receiver {r!r} in {transfers.path} (receivers: {shown})"
                )
        shown = [r for r in shown if r in receivers]

    # the paths' bearings and components before any numerics: the bearing outputs of
    # the train (z, mx, my only where it is 3-D)
    carried: dict[str, list] = {}
    for kind_, b, part in output_channels(train, _load_outputs(train)):
        for comp, out in OUTPUT_OF.items():
            if out == (kind_, part):
                carried.setdefault(b, []).append(comp)
    transfers.check_bearings(
        dict.fromkeys(c for _, c, _ in output_channels(train, "bearing_force"))
    )
    transfers.check_components(carried)
    if sources not in ("excitations", "detail"):
        raise ParameterError(f"noise: sources must be 'excitations' or 'detail', got {sources!r}")
    if sources == "detail" and ste is not None:
        raise ParameterError("noise: sources='detail' takes the meshes' own STE (no ste=)")
    kw = dict(input=input, rpm=rpm, orders=orders, damping=damping, sense=sense)
    ru = runup(train, ste=ste, **kw)
    speeds = ru.speeds_rpm
    n = len(speeds)
    to_newton = rescale("force", ru.units, "SI")
    to_newton_metre = rescale("torque", ru.units, "SI")
    comps = ru.components
    # every excitation at every speed where it sounds, interpolated in one call
    ons = [c_.frequency_hz > 0 for c_ in comps]
    freqs = np.concatenate([c_.frequency_hz[on] for c_, on in zip(comps, ons)] or [np.zeros(0)])
    H = transfers.matrix(freqs)  # (receivers, file bearings, components, n_all)
    recv = list(transfers.receivers)
    brg = list(transfers.bearings)
    out_of_plane = transfers.components[len(COMPONENTS):]  # z, mx, my: a 3-D train's
    ci = np.concatenate([np.full(int(on.sum()), i) for i, on in enumerate(ons)] or [[]])
    si = np.concatenate([np.flatnonzero(on) for on in ons] or [[]])
    ci, si = ci.astype(np.intp), si.astype(np.intp)
    gain = 10.0 ** (ac.weighting(weighting, freqs) / 10.0) if freqs.size else freqs
    rows = [recv.index(r) for r in shown if r != ERP]
    ref2 = np.full(len(rows), ac.P_REF**2)
    weight = None
    if ERP in shown:
        patch_rows = [recv.index(p) for p in patches]
        weight = np.array([transfers.receivers[p].sigma * transfers.receivers[p].area
                           for p in patches]) * (rlf * 0.5 * rho * c)  # fmt: skip
        ref2 = np.append(ref2, ac.W_REF)
    R, B, C = len(shown), len(brg), len(comps)

    def energies(phasors, phasors_3d=None):
        """Weighted energies of the receivers shown from the components' bearing force
        phasors ``[{bearing: (n, 2)}]`` (and a 3-D train's out-of-plane ones
        ``[{bearing: {"z", "mx", "my": (n,)}}]``): per component and speed ``(R, C, n)``
        and per path and speed ``(R, B, n)``."""
        F = np.zeros((len(brg), len(transfers.components), len(freqs)), dtype=complex)
        for j, b in enumerate(brg):
            F[j, :2] = np.concatenate(
                [ph[b][on].T * to_newton for ph, on in zip(phasors, ons)] or [np.zeros((2, 0))],
                axis=1,
            )
            for q, name in enumerate(out_of_plane, start=2):
                unit = to_newton if name == "z" else to_newton_metre
                F[j, q] = np.concatenate(
                    [ph3[b][name][on] * unit for ph3, on in zip(phasors_3d, ons)]
                    or [np.zeros(0)]
                )
        per_path = (H * F[None]).sum(axis=2)  # (receivers, bearings, n_all): coherent
        e_tot = 0.5 * np.abs(per_path[rows].sum(axis=1)) ** 2
        e_path = 0.5 * np.abs(per_path[rows]) ** 2
        if weight is not None:
            erp_tot = weight @ (np.abs(per_path[patch_rows].sum(axis=1)) ** 2)
            erp_path = np.einsum("p,pbf->bf", weight, np.abs(per_path[patch_rows]) ** 2)
            e_tot = np.concatenate([e_tot, erp_tot[None]])
            e_path = np.concatenate([e_path, erp_path[None]])
        src = np.zeros((R, C, n))
        src[:, ci, si] = e_tot * gain
        path_e = np.zeros((R, B, C, n))
        path_e[:, :, ci, si] = e_path * gain
        return src, path_e.sum(axis=2)

    src, path_e = energies(
        [c_.bearing_phasors for c_ in comps], [c_.bearing_phasors_3d for c_ in comps]
    )
    detail = {}  # {source: (R, n)}: each mesh's STE and friction apart, energies over orders
    if sources == "detail":
        for name, (phasors, phasors_3d) in _source_phasors(train, ru, comps, kw).items():
            detail[name] = energies(phasors, phasors_3d)[0].sum(axis=1)
        for i, c_ in enumerate(comps):
            if c_.key == c_.name:
                detail[c_.name] = src[:, i]  # a shaft-order component as it is
    keys = list(dict.fromkeys([*ru.orders, *(c_.key for c_ in comps)]))
    member = np.zeros((len(keys), C))
    for i, c_ in enumerate(comps):
        member[keys.index(c_.key), i] = 1.0
    per_key = np.einsum("kc,rcn->rkn", member, src)
    total = per_key.sum(axis=1)
    with np.errstate(divide="ignore"):
        scale = 10 * np.log10(ref2)[:, None, None]
        db_key = 10 * np.log10(per_key) - scale
        db_total = 10 * np.log10(total) - scale[:, 0]
        db_path = 10 * np.log10(path_e) - scale
        db_src = 10 * np.log10(src) - scale

    level_db, paths, by_source, peaks, kinds, source_detail = {}, {}, {}, {}, {}, {}
    names = [c_.name for c_ in comps]
    detail_names = list(detail)
    if detail:
        detail_e = np.stack([detail[d] for d in detail_names], axis=1)  # (R, S, n)
        with np.errstate(divide="ignore"):
            db_detail = 10 * np.log10(detail_e) - scale
    for q, r in enumerate(shown):
        kinds[r] = "power" if r == ERP else "pressure"
        level_db[r] = {**dict(zip(keys, db_key[q])), "total": db_total[q]}
        paths[r] = dict(zip(brg, db_path[q]))
        by_source[r] = dict(zip(names, db_src[q]))
        if detail:
            source_detail[r] = dict(zip(detail_names, db_detail[q]))
        found = []
        for i in _local_peaks(db_total[q], PEAKS):
            top_p = np.argsort(-path_e[q, :, i], kind="stable")[:TOP]
            top_s = np.argsort(-src[q, :, i], kind="stable")[:TOP]
            extra = {}
            if detail:
                top_d = np.argsort(-detail_e[q, :, i], kind="stable")[:TOP]
                extra["source_detail"] = [
                    [detail_names[j], float(db_detail[q, j, i])] for j in top_d
                ]
            found.append(
                {
                    "rpm": float(speeds[i]),
                    "level_db": float(db_total[q, i]),
                    "order": str(keys[int(np.argmax(per_key[q, :, i]))]),
                    "paths": [[brg[j], float(db_path[q, j, i])] for j in top_p],
                    "sources": [[names[j], float(db_src[q, j, i])] for j in top_s],
                    **extra,
                }
            )
        peaks[r] = found
    return NoiseResult(
        ru.train,
        input,
        speeds,
        ru.orders,
        shown,
        kinds,
        level_db,
        paths,
        by_source,
        {c_.name: c_.frequency_hz for c_ in comps},
        peaks,
        weighting=weighting,
        source_detail=source_detail,
        runup=ru,
        coupled=sorted(getattr(train, "housings", {}) or {}),
    )


__all__ = ["NoiseResult", "Receiver", "noise"]
