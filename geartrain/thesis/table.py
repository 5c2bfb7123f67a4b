"""The thesis's published numbers, and their reproduction by the generic builder.

``TABLE_3_2`` is the thesis's Table 3.2 (natural frequencies, Hz) as printed, with
its mode descriptions; ``None`` where a model has no such mode. It is data from the
publication, used as the independent reference in tests and reports.
"""

from __future__ import annotations

from dataclasses import dataclass

from geartrain.analysis.labels import label_modes
from geartrain.thesis import models

#: (description, Model A, Model B, Model C), Hz, as printed in Table 3.2.
TABLE_3_2: list[tuple[str, float | None, float | None, float | None]] = [
    ("rigid body", 0, 0, 0),
    ("torsional (intermediate shaft)", None, None, 5),
    ("motor torsional", 13, 13, 13),
    ("load torsional", 15, 16, 16),
    ("out-of-phase bending, second gear and pinion shaft, LOA", None, None, 1216),
    ("bending of second gear, OLOA", None, None, 1299),
    ("out-of-phase bending, first gear and pinion shaft, LOA", 1359, 1150, 1359),
    ("bending of first gear, OLOA", 1452, 1452, 1452),
    ("in-phase bending, second gear and pinion shaft, LOA", None, 1584, 1583),
    ("bending of second pinion, OLOA", None, 1649, 1649),
    ("in-phase bending, first gear and pinion shaft, LOA", 1770, 1769, 1770),
    ("bending of first pinion, OLOA", 1844, 1844, 1844),
    ("coupled torsional/bending, second mesh", None, 6886, 6887),
    ("coupled torsional/bending, first mesh", 7700, 7700, 7700),
]


def printed(model: str) -> list[tuple[str, float]]:
    """``(description, Hz)`` of every printed mode of ``model`` ("A", "B" or "C"), ascending."""
    col = "ABC".index(model) + 1
    rows = [(r[0], float(r[col])) for r in TABLE_3_2 if r[col] is not None]
    return sorted(rows, key=lambda r: r[1])


@dataclass(frozen=True)
class ModeRow:
    model: str
    mode: int
    description: str
    printed_hz: float
    computed_hz: float
    label: str = ""

    @property
    def difference_percent(self) -> float | None:
        if self.printed_hz == 0:
            return None
        return 100.0 * (self.computed_hz - self.printed_hz) / self.printed_hz


def reproduce_table_3_2() -> list[ModeRow]:
    """Compute every model's modes and pair them, in ascending order, with Table 3.2."""

    rows = []
    for model, build in models.THESIS_MODELS.items():
        train = build()
        modes = train.modes()
        f, labels = modes.frequencies_hz, label_modes(train, modes)
        ref = printed(model)
        if len(ref) != len(f):
            raise AssertionError(f"Model {model}: {len(f)} modes but {len(ref)} printed")
        rows += [
            ModeRow(model, i + 1, desc, hz, float(fi), lb.text)
            for i, ((desc, hz), fi, lb) in enumerate(zip(ref, f, labels))
        ]
    return rows


def table_3_2_markdown(rows: list[ModeRow] | None = None) -> str:
    """Table 3.2, printed beside computed, as a Markdown table."""
    rows = reproduce_table_3_2() if rows is None else rows
    out = [
        "| model | mode | thesis description | automatic label | printed (Hz) | computed (Hz) "
        "| difference |",
        "|---|---:|---|---|---:|---:|---:|",
    ]
    for r in rows:
        d = r.difference_percent
        diff = "-" if d is None else f"{d:+.2f} %"
        out.append(
            f"| {r.model} | {r.mode} | {r.description} | {r.label} | {r.printed_hz:g} | "
            f"{r.computed_hz:.1f} | {diff} |"
        )
    return "\n".join(out)
