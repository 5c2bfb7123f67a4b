"""The STE's harmonics, and what a mesh's ``ste = { model = "contact" }`` gives the
dynamics (its mesh orders and its loaded stiffness over the cycle)."""

from __future__ import annotations

import numpy as np

from geartrain.geometry.contact.cycle import prepared
from geartrain.geometry.contact.solve import solve


def harmonics(ste, cycles: int = 1):
    """Amplitudes and phases of a periodic signal sampled uniformly over ``cycles``
    mesh cycles, by FFT: ``ste(tau) = mean + sum_q A_q cos(2 pi (q / cycles) tau -
    phi_q)``, ``tau`` in mesh cycles. Parseval (``docs/contact.md``): ``sum A_q^2 / 2``
    over the orders below the Nyquist one plus ``A_Nyq^2`` (a sampled cosine at the
    Nyquist rate has mean square ``A^2``) equals the mean square of ``ste - mean``.

    Parameters
    ----------
    ste : ndarray (..., P)
        Samples at ``tau_n = n cycles / P``.
    cycles : int
        Mesh cycles spanned (1; or the hunting cycle).

    Returns
    -------
    orders : ndarray (Q,)
        ``q / cycles``, q = 1 ... P // 2 (mesh orders).
    amplitude, phase : ndarray (..., Q)
        m and degrees.
    """
    x = np.asarray(ste, dtype=float)
    P = x.shape[-1]
    X = np.fft.rfft(x, axis=-1) / P
    q = np.arange(1, P // 2 + 1)
    amp = 2 * np.abs(X[..., 1:])
    if P % 2 == 0:
        amp[..., -1] /= 2  # the Nyquist bin is its own conjugate
    return q / cycles, amp, -np.degrees(np.angle(X[..., 1:]))


def contact_series(cm, torque: float, *, orders: int, model: str, positions: int, slices: int):
    """What ``ste = { model = "contact" }`` gives a mesh's dynamics: the loaded STE's
    mesh orders 1 ... ``orders`` (as an ``ste_orders`` table: ``amplitude`` m,
    ``phase`` degrees), the loaded stiffness over the cycle relative to its mean
    (``values``, ``positions + 1`` samples, as a ``table`` variation), with the mean
    (``mean_stiffness``, N/m), and with pitch deviations the hunting orders
    (``hunting``, below; else None).

    With pitch deviations the STE repeats only over the hunting cycle of ``L =
    lcm(z_1, z_2)`` mesh cycles: its harmonics sit at the **hunting orders** ``q / L``
    of the mesh frequency (``q / z_2`` ... of gear 1's rotation: ``q gcd(z_1, z_2) /
    z_2`` times its speed). The mesh orders are the terms ``q = h L`` (``ste_orders``,
    read as any mesh's); ``hunting = {"cycles": L, "amplitude": [...], "phase": [...]}``
    lists every term ``q = 1 ... orders L`` (mesh orders among them) for the
    analyses that take hunting orders. The stiffness table is the mean over the
    hunting cycle of each cycle position (the stiffness does not depend on the pitch
    deviations unless contact is lost).

    Parameters
    ----------
    cm : ContactMesh
    torque : float
        On gear 1, N m (> 0).
    orders : int
    model : {"iso6336", "potential_energy"}
    positions, slices : int

    Returns
    -------
    dict
    """
    _, L, k, e = prepared(cm, positions, slices, model)
    delta, stiff = solve(k, e, torque / cm.gears[0].base_radius)
    _, amp, phase = harmonics(delta, L)
    mesh = np.arange(1, len(amp) // L + 1) * L - 1  # the terms q = h L
    n = min(orders, len(mesh))
    rel = stiff.reshape(L, -1).mean(axis=0)
    rel = rel / np.mean(rel)
    hunting = None
    if L > 1:
        m = min(orders * L, len(amp))
        hunting = {
            "cycles": int(L),
            "amplitude": [float(a) for a in amp[:m]],
            "phase": [float(p) for p in phase[:m]],
        }
    return {
        "amplitude": [float(a) for a in amp[mesh[:n]]],
        "phase": [float(p) for p in phase[mesh[:n]]],
        "values": [float(v) for v in rel] + [float(rel[0])],
        "mean_stiffness": float(np.mean(stiff)),
        "hunting": hunting,
    }
