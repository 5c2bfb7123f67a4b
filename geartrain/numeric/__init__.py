"""Numerics of a model: derivation of the kinds' matrices from their energies, the code
cache, assembly into DOF-indexed arrays, rigid constraints and massless condensation,
rigid-mode counts, the kinematics of steady rotation, the turning frame's terms, the
split into constant and varying stiffness, whole-train checks and the compiled kernels.

It may import :mod:`geartrain.model` and the layers below it; never an analysis.
"""
