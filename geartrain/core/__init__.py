"""The library core: the train graph, derivation, assembly, modes, forced response,
studies and train files. It names no component kind: what it knows of kinds comes from
the registry (:mod:`geartrain.components`)."""
