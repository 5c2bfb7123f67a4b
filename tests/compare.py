"""Comparing two responses the way their physics allows."""

import numpy as np

from geartrain.components import output_dimension as _dimension


def kind_scaled_error(r1, r2):
    """Max difference relative to the peak of the outputs of the same kind and part.

    An output far below its siblings (an OLOA force that only a tiny mesh angle
    reaches, or none) is judged against 1e-5 of the peak of its physical dimension
    (forces, lengths, angles, torques), not against its own rounding noise; a
    dimension with no response at all against 1e-9 of the response's largest value.
    """
    floor = 1e-9 * np.abs(r2.values).max()
    dim_peak = {}
    for i, (k, _, p) in enumerate(r2.outputs):
        d = _dimension(k, p)
        dim_peak[d] = max(dim_peak.get(d, 0.0), np.abs(r2.values[:, i]).max())
    worst = 0.0
    for key in {(k, p) for k, _, p in r2.outputs}:
        cols = [i for i, (k, _, p) in enumerate(r2.outputs) if (k, p) == key]
        scale = max(np.abs(r2.values[:, cols]).max(), 1e-5 * dim_peak[_dimension(*key)], floor)
        if scale > 0:
            worst = max(worst, np.abs(r1.values[:, cols] - r2.values[:, cols]).max() / scale)
    return float(worst)
