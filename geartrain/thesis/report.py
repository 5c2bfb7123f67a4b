"""The thesis's conclusions (spec Sec. 7), checked against our models with numbers.

Each ``conclusion_N`` returns a dict with ``claim``, ``verdict`` (``"reproduced"``,
``"partly reproduced"`` or ``"not reproduced"``), ``numbers`` and ``note``; the report
is their Markdown rendering. Nothing here is tuned: the verdicts follow from the
models of Table 3.1 as they are.
"""

from __future__ import annotations

import numpy as np

from geartrain.analysis.excitation import Excitation
from geartrain.analysis.labels import label_modes
from geartrain.thesis import studies as ts
from geartrain.thesis.models import FIRST_MESH, NOMINAL_STE

MESH_BAND = (5000.0, 10000.0)
BELOW_SUPPORT = (10.0, 1000.0)


def _band(f, lo, hi):
    return (f >= lo) & (f <= hi)


def _log_mean(f, y, lo, hi):
    m = _band(f, lo, hi)
    return float(np.exp(np.mean(np.log(np.abs(y[m])))))


def conclusion_1(responses) -> dict:
    nums = {}
    for k, r in responses.items():
        f, s = r.frequency_hz, r.bearing_force_sum()
        nums[f"{k}: peak summed bearing force (lbf)"] = float(s.max())
        nums[f"{k}: peak in {MESH_BAND[0]:g}-{MESH_BAND[1]:g} Hz (lbf)"] = float(
            s[_band(f, *MESH_BAND)].max()
        )
        nums[f"{k}: log-mean over 10-20,000 Hz (lbf)"] = _log_mean(f, s, 10, 20000)
    band = {k: nums[f"{k}: peak in {MESH_BAND[0]:g}-{MESH_BAND[1]:g} Hz (lbf)"] for k in "ABC"}
    mean = {k: nums[f"{k}: log-mean over 10-20,000 Hz (lbf)"] for k in "ABC"}
    larger = band["B"] > band["A"] and band["C"] > band["A"]
    much = min(band["B"], band["C"]) / band["A"] >= 1.5
    return {
        "claim": "Dual-mesh summed bearing forces are much larger than the single-mesh one.",
        "verdict": "reproduced"
        if larger and much
        else ("partly reproduced" if larger else "not reproduced"),
        "numbers": nums,
        "note": (
            f"Near the mesh modes B and C exceed A by {band['B'] / band['A']:.2f}x and "
            f"{band['C'] / band['A']:.2f}x; over the whole band (log-mean) by "
            f"{mean['B'] / mean['A']:.2f}x and {mean['C'] / mean['A']:.2f}x. Larger, as the "
            "thesis says; 'much larger' holds for the broadband level only where the "
            "ratio is well above 1."
        ),
    }


def _peaks_in_band(f, y, lo, hi):
    from scipy.signal import find_peaks

    m = _band(f, lo, hi)
    peaks, _ = find_peaks(y[m], prominence=0.05 * y[m].max())
    return [float(x) for x in f[m][peaks]]


def conclusion_2(responses) -> dict:
    nums = {}
    for k, r in responses.items():
        nums[f"{k}: peaks of summed bearing force in {MESH_BAND[0]:g}-{MESH_BAND[1]:g} Hz"] = [
            round(x) for x in _peaks_in_band(r.frequency_hz, r.bearing_force_sum(), *MESH_BAND)
        ]
    counts = {k: len(v) for k, v in zip("ABC", nums.values())}
    ok = counts["B"] == 2 and counts["C"] == 2 and counts["A"] == 1
    return {
        "claim": "Each dual-mesh model shows two peaks in the mesh-mode range "
        "(the 20 % softer second mesh).",
        "verdict": "reproduced" if ok else "not reproduced",
        "numbers": nums,
        "note": "Model B's pair sits further apart than C's because the idler couples the "
        "two meshes (docs/thesis.md).",
    }


def _peak(result, name, part="magnitude"):
    return float(np.abs(result.case(name).bearing_force(ts.INPUT_PINION, part)).max())


def conclusion_3() -> dict:
    nums, ok = {}, True
    for model in ("B", "C"):
        r = ts.run("3.3", model)
        base = _peak(r, r.names[0])
        for name, expect in zip(r.names[1:], (">", ">", "<")):
            ratio = _peak(r, name) / base
            nums[f"{model}: peak input-pinion bearing force, {name} / I"] = round(ratio, 3)
            ok &= ratio > 1 if expect == ">" else ratio < 1
    return {
        "claim": "Raising mu or epsilon, or lowering zeta, raises the input-pinion bearing force.",
        "verdict": "reproduced" if ok else "not reproduced",
        "numbers": nums,
        "note": "mu x5 raises only the friction (OLOA) part, so its effect on the magnitude "
        "is largest where OLOA dominates; eps x5 scales every part x5 with the "
        "default friction reading; zeta x5 lowers the resonant peaks.",
    }


#: The claim of conclusion 4 holds under a reading of Eq. 2.2 when STE x5 scales the LOA
#: peak by 5 within this tolerance and leaves the OLOA peak unchanged within OLOA_TOL.
LOA_TOL, OLOA_TOL = 0.05, 1e-6


def conclusion_4() -> dict:
    nums = {}
    fixed = Excitation(friction_load="normal", normal_load=FIRST_MESH * NOMINAL_STE)
    readings = {"F_f = mu k eps": None, "F_f = mu W, W fixed": fixed}
    ratios: dict[str, dict[str, list[float]]] = {r: {"loa": [], "oloa": []} for r in readings}
    for model in ("B", "C"):
        for reading, exc in readings.items():
            r = ts.run("3.4", model, excitation=exc)
            i, iii = r.names[0], r.names[2]
            for part in ("loa", "oloa"):
                ratio = _peak(r, iii, part) / _peak(r, i, part)
                ratios[reading][part].append(ratio)
                nums[f"{model}, {reading}: {part.upper()} peak, eps x5 / nominal"] = round(ratio, 3)
    holds = {
        reading: all(abs(v / 5 - 1) <= LOA_TOL for v in rs["loa"])
        and all(abs(v - 1) <= OLOA_TOL for v in rs["oloa"])
        for reading, rs in ratios.items()
    }
    default, alternative = readings
    if holds[default]:
        verdict = "reproduced"
    elif holds[alternative]:
        verdict = "partly reproduced"
    else:
        verdict = "not reproduced"
    loa = ratios[default]["loa"] + ratios[alternative]["loa"]
    oloa_ste, oloa_w = ratios[default]["oloa"], ratios[alternative]["oloa"]
    return {
        "claim": "STE affects the LOA bearing force; only friction affects the OLOA one.",
        "verdict": verdict,
        "numbers": nums,
        "note": (
            f"STE x5 scales the LOA force by {min(loa):.2f}-{max(loa):.2f} under both "
            f"readings. With Eq. 2.2 read as F_f = mu k_m eps (the default) the OLOA force "
            f"grows {min(oloa_ste):.2f}x as well, so 'only friction affects the OLOA' "
            f"{'holds' if holds[default] else 'does not hold'}; with a fixed normal load W "
            f"(= k_m x 50 micro-inch, the nominal friction force) it changes by "
            f"{max(abs(v - 1) for v in oloa_w):.1e}: the claim "
            f"{'holds' if holds[alternative] else 'does not hold'} for that reading."
        ),
    }


def conclusion_5() -> dict:
    nums = {}
    ok = True
    for model in ("B", "C"):
        r = ts.run("3.5", model)
        f = r.response.frequency_hz
        level = {
            n: _log_mean(f, r.case(n).bearing_force(ts.INPUT_PINION), *BELOW_SUPPORT)
            for n in r.names
        }
        first = level[r.names[1]] / level[r.names[0]]
        second = level[r.names[2]] / level[r.names[0]]
        nums[f"{model}: input-pinion force below 1 kHz, first-mesh mu x5 / I"] = round(first, 3)
        nums[f"{model}: input-pinion force below 1 kHz, second-mesh mu x5 / I"] = round(second, 3)
        ok &= first > 1.5 and abs(second - 1) < 0.1
    return {
        "claim": "Friction at the first mesh changes the input-pinion bearing force below the "
        "support modes; friction at the second mesh barely changes it.",
        "verdict": "reproduced" if ok else "not reproduced",
        "numbers": nums,
        "note": "Levels are log-means over 10-1,000 Hz.",
    }


def conclusion_6() -> dict:
    nums, ok = {}, True
    for model in ("B", "C"):
        train = ts.MODELS[model]()
        families = [lb.family for lb in label_modes(train)]
        r = ts.run("3.6", model, grid=())
        nominal, stiff = r.frequencies_hz[1], r.frequencies_hz[2]
        support = [i for i, fam in enumerate(families) if fam == "bending"]
        mesh = [i for i, fam in enumerate(families) if fam == "mesh"]
        rise = 100 * (stiff[support] / nominal[support] - 1)
        shift = 100 * np.abs(stiff[mesh] / nominal[mesh] - 1)
        nums[f"{model}: support-mode rise with bearings x1.2 (%)"] = [
            round(float(x), 2) for x in rise
        ]
        nums[f"{model}: mesh-mode shift with bearings x1.2 (%)"] = [
            round(float(x), 3) for x in shift
        ]
        ok &= bool(np.all(rise > 0) and np.all(shift < 1))
    return {
        "claim": "Stiffer bearings move the support modes up and leave the mesh modes in place.",
        "verdict": "reproduced" if ok else "not reproduced",
        "numbers": nums,
        "note": "Support and mesh modes are told apart by the automatic labels.",
    }


def all_conclusions(responses) -> list[dict]:
    return [
        conclusion_1(responses),
        conclusion_2(responses),
        conclusion_3(),
        conclusion_4(),
        conclusion_5(),
        conclusion_6(),
    ]


def _shown(value) -> str:
    """Four significant digits: the report is read, the numbers are in ``run()``."""
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_shown(v) for v in value) + "]"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def markdown(conclusions: list[dict]) -> str:
    out = ["# The thesis's conclusions, checked", ""]
    for i, c in enumerate(conclusions, 1):
        out += [f"## {i}. {c['claim']}", "", f"**{c['verdict']}.** {c['note']}", ""]
        out += [f"- {k}: {_shown(v)}" for k, v in c["numbers"].items()]
        out.append("")
    return "\n".join(out)
