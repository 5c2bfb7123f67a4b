"""LaTeX of a train's symbolic model (:mod:`geartrain.numeric.symbolic`).

Matrices are written entry by entry with ``sympy.latex`` and the model's symbol names,
one LaTeX row per DOF. Wide matrices are split into column blocks (``split`` columns
each), which keeps Model C's 14 x 14 on a landscape page; ``style="small"`` uses
``smallmatrix``. Zero entries print as ``0`` or blank (``zeros="blank"``).
"""

from __future__ import annotations

from geartrain.errors import ParameterError

MATRICES = ("M", "C", "K", "F", "q")
STYLES = ("bmatrix", "small")


def _entry(expr, names, zeros: str) -> str:
    import sympy as sp

    if expr == 0:
        return "0" if zeros == "0" else ""
    return sp.latex(expr, symbol_names=names)


def _environment(rows: list[list[str]], style: str) -> str:
    body = " \\\\\n".join(" & ".join(r) for r in rows)
    if style == "small":
        return "\\left[\\begin{smallmatrix}\n" + body + "\n\\end{smallmatrix}\\right]"
    return "\\begin{bmatrix}\n" + body + "\n\\end{bmatrix}"


def matrix_latex(
    model, name: str, *, style: str = "bmatrix", zeros: str = "0", split: int | None = None
) -> str:
    """``name = [...]`` as one or more display-math lines (column blocks if ``split``)."""
    if name not in MATRICES:
        raise ParameterError(f"latex: matrix must be one of {MATRICES}, got {name!r}")
    if style not in STYLES:
        raise ParameterError(f"latex: style must be one of {STYLES}, got {style!r}")
    if zeros not in ("0", "blank"):
        raise ParameterError(f"latex: zeros must be '0' or 'blank', got {zeros!r}")
    if split is not None and (isinstance(split, bool) or not isinstance(split, int) or split < 1):
        raise ParameterError(f"latex: split must be a positive integer, got {split!r}")
    mat = getattr(model, name)
    names = model.latex_names
    rows, cols = mat.shape
    symbol = "\\mathbf{" + name + "}"
    width = cols if split is None else split
    blocks = []
    for start in range(0, cols, width):
        stop = min(cols, start + width)
        cells = [[_entry(mat[i, j], names, zeros) for j in range(start, stop)] for i in range(rows)]
        label = symbol if stop - start == cols else f"{symbol}_{{:,{start + 1}\\ldots{stop}}}"
        blocks.append(f"{label} = {_environment(cells, style)}")
    return "\n".join(f"\\begin{{equation*}}\n{b}\n\\end{{equation*}}" for b in blocks)


def equation_of_motion() -> str:
    return (
        "\\begin{equation*}\n\\mathbf{M}\\ddot{\\mathbf{q}} + \\mathbf{C}\\dot{\\mathbf{q}}"
        " + \\mathbf{K}\\mathbf{q} = \\mathbf{F}\n\\end{equation*}"
    )


def to_latex(
    model,
    what: str = "all",
    *,
    style: str = "bmatrix",
    zeros: str = "0",
    split: int | None = None,
    standalone: bool = False,
    title: str = "",
) -> str:
    """LaTeX of ``what`` (``"M"``, ``"K"``, ``"C"``, ``"F"``, ``"q"``, ``"eom"`` or ``"all"``;
    ``"all"`` leaves out ``C`` when no element carries damping).

    ``standalone=True`` wraps it in a complete landscape ``article`` (amsmath, geometry)
    that compiles with ``pdflatex``.
    """
    if what == "eom":
        parts = [equation_of_motion()]
    elif what == "all":
        shown = [m for m in ("q", "M", "C", "K", "F") if m != "C" or any(model.C)]
        parts = [equation_of_motion()] + [
            matrix_latex(model, m, style=style, zeros=zeros, split=split) for m in shown
        ]
    else:
        parts = [matrix_latex(model, what, style=style, zeros=zeros, split=split)]
    body = "\n\n".join(parts)
    if not standalone:
        return body
    head = (
        "\\documentclass[10pt]{article}\n"
        "\\usepackage{amsmath}\n"
        "\\usepackage[landscape,margin=1cm]{geometry}\n"
        "\\setcounter{MaxMatrixCols}{64}\n"
        "\\begin{document}\n"
    )
    if title:
        head += f"\\section*{{{title}}}\n"
    return head + body + "\n\\end{document}\n"
