"""Analyses of an assembled system: modes, damping, excitation, forced response, studies,
modes at speed, Campbell diagrams, run-up, parametric stability, the periodic steady
state, time-domain simulation, and mode labels and families.

Imports :mod:`geartrain.numeric` and the layers below it. Results plot through
:mod:`geartrain.analysis.results`, whose drawing functions :mod:`geartrain.views`
registers: no analysis imports a view.
"""
