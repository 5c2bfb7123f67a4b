"""Values at the boundary: unit systems and unit strings, single-field validation, input
speeds (``gt.Sweep`` and the one ``rpm`` validator), the excitation and stiffness tables'
parsing, resource estimates and atomic file writing.

The lowest layer beside :mod:`geartrain.geometry`: it imports only
:mod:`geartrain.errors` (and pint, lazily). Nothing here knows a component kind or a
train.
"""
