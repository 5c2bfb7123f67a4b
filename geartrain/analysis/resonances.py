"""Parametric resonances: the first-order screen, and the labels of unstable regions.

**Screen** (multiple scales to first order, ``docs/time_varying.md``). In the mean
system's flexible modes, the stiffness's harmonic ``j`` of the common period
(frequency ``j Omega_0``, :class:`~geartrain.analysis.floquet.Period`) is
``Lambda^(j) = Phi^T (K_j^c - i K_j^s) Phi = sum_e sum_{l m_e = j} 2 c_l^(e) Phi^T K_e Phi``
(``c_l^(e)`` the complex Fourier coefficients of element ``e``'s ``rho``, phase
included; elements at one frequency add with their phases, so phased planet meshes can
cancel). With ``mu_m = zeta_m omega_m`` (``(Phi^T C Phi)_mm / 2``), a sum-type resonance
``j Omega_0 ~ omega_m + omega_n`` is unstable for ``|j Omega_0 - omega_m - omega_n| < w``:

* primary (``m = n``): ``w^2 = (|Lambda_mm| / (2 omega_m))^2 - (2 mu_m)^2``;
* combination (``m != n``): ``w = |Lambda_mn| / (2 sqrt(omega_m omega_n))`` undamped,
  ``w^2 = (mu_m + mu_n)^2 / (mu_m mu_n) (Gamma^2 - mu_m mu_n)`` damped, with
  ``Gamma = |Lambda_mn| / (4 sqrt(omega_m omega_n))`` (Nayfeh & Mook 1979, 5.7). Where one
  of the two modes has no damping the undamped width is used (the first-order damped
  width grows without bound as one damping tends to 0).

**Repeated frequencies** (the planet and translational modes of a planetary set come
in pairs): the modes of one frequency (to a relative :data:`DEGENERATE_RTOL`) form one
group and are screened together. For groups ``gm`` and ``gn`` the first-order growth
rate is set by the largest singular value of the block ``Lambda_IJ`` in place of
``|Lambda_mn|`` (the amplitude equations of the whole group), and the resonance names
every mode of the groups.

Difference-type combinations (``omega_m - omega_n``) are stable to first order in a
system with symmetric mass, damping and stiffness and are not screened.

**Labels of the exact regions.** An unstable region of the exact Floquet result (a run
of unstable speeds) is labelled at its largest multiplier by that multiplier's
eigenvector: its energy in each flexible mode, ``omega_r^2 |eta_r|^2 + |eta_r'|^2``.
Modes of one frequency are taken together (their energies summed). One group holding
more than four times the energy of any other: ``primary``, its mode(s); else
``combination`` of the two most energetic groups. Its ``harmonic`` is the whole number
``j`` nearest to ``(omega_m + omega_n) / Omega_0`` there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

#: Screened harmonics of each element's stiffness (default).
SCREEN_HARMONICS = 6

#: Second mode's energy share below which an unstable eigenvector is one mode's.
PRIMARY_SHARE = 0.25

#: Natural frequencies this close (relative) are one repeated frequency.
DEGENERATE_RTOL = 1e-6


def frequency_groups(omega: np.ndarray) -> list[np.ndarray]:
    """Indices of ``omega`` (ascending) grouped by repeated frequency."""
    groups: list[list[int]] = []
    for i, w in enumerate(omega):
        if groups and w - omega[groups[-1][0]] <= DEGENERATE_RTOL * max(w, 1e-300):
            groups[-1].append(i)
        else:
            groups.append([i])
    return [np.array(g) for g in groups]


@dataclass(frozen=True)
class Resonance:
    """A parametric resonance: unstable where the excitation ``j Omega_0`` lies within
    ``half_width`` of ``centre`` (both rad/s).

    Attributes
    ----------
    modes : tuple of int
        Mode numbers of the mean system (1-based, rigid-body modes counted, as
        ``geartrain modes`` prints them).
    type : {"primary", "combination"}
    harmonic : int
        ``j``, the harmonic of the common period's frequency ``Omega_0``.
    centre, half_width : float
        rad/s.
    strength : float
        ``|Lambda_mn|``, (rad/s)^2.
    """

    modes: tuple[int, ...]
    type: str
    harmonic: int
    centre: float
    half_width: float
    strength: float

    def rpm(self, per_revolution: float) -> tuple[float, float]:
        """``(rpm_from, rpm_to)`` of the input for ``per_revolution`` periods a revolution."""
        k = 60.0 / (2 * np.pi * self.harmonic * per_revolution)
        return (self.centre - self.half_width) * k, (self.centre + self.half_width) * k


def screen(ms, P, period, harmonics: int = SCREEN_HARMONICS) -> list[Resonance]:
    """The first-order parametric resonances of a modal system.

    Parameters
    ----------
    ms : ModalSystem
    P : Parametric
    period : Period
    harmonics : int
        Harmonics ``l = 1 ... harmonics`` of every element's stiffness.

    Returns
    -------
    list of Resonance
        The resonances whose region is not empty, by centre frequency.
    """
    coeff = {}
    for e, m, We in zip(P.elements, period.cycles, ms.We):
        c = e.variation.harmonics(harmonics)
        for ll in range(1, harmonics + 1):
            j = int(ll * m)
            coeff[j] = coeff.get(j, 0) + 2 * c[ll] * We
    w = ms.omega
    mu = ms.mu
    nums = ms.flexible + 1
    groups = frequency_groups(w)
    out = []
    scale = float(np.max(w) ** 2) if len(w) else 1.0
    for j, L in sorted(coeff.items()):
        for gi, gm in enumerate(groups):
            for gn in groups[gi:]:
                block = L[np.ix_(gm, gn)]
                strength = float(np.linalg.norm(block, 2))
                if strength <= 1e-12 * scale:
                    continue
                wm, wn = w[gm[0]], w[gn[0]]
                gamma = strength / (4 * np.sqrt(wm * wn))
                a, b = float(np.mean(mu[gm])), float(np.mean(mu[gn]))
                if gm is gn:
                    hw2 = 4 * (gamma**2 - a**2)
                elif a > 0 and b > 0 and a * b > 0:
                    hw2 = (a + b) ** 2 / (a * b) * (gamma**2 - a * b)
                else:  # undamped, or damping so light its product underflows
                    hw2 = 4 * gamma**2
                if not math.isfinite(hw2):  # one damping vanishingly light beside the other
                    hw2 = 4 * gamma**2
                if hw2 <= 0:
                    continue
                members = gm if gm is gn else np.concatenate([gm, gn])
                modes = tuple(int(nums[k]) for k in members)
                kind = "primary" if gm is gn else "combination"
                out.append(Resonance(modes, kind, j, float(wm + wn), float(np.sqrt(hw2)), strength))
    return sorted(out, key=lambda r: (r.centre / r.harmonic, r.modes))


def modal_energy(ms, z: np.ndarray) -> np.ndarray:
    """Each flexible mode's share of the energy of state vectors ``z (..., size)``."""
    nf, nr = ms.n_flexible, ms.n_rigid_velocities
    eta, deta = z[..., :nf], z[..., nf + nr :]
    e = ms.omega**2 * np.abs(eta) ** 2 + np.abs(deta) ** 2
    return e / np.maximum(e.sum(-1, keepdims=True), 1e-300)


def label(ms, z: np.ndarray, omega0: float) -> tuple[tuple[int, ...], str, int]:
    """``(modes, type, harmonic)`` of an unstable Floquet eigenvector ``z`` at the
    common frequency ``omega0`` (rad/s); see the module docstring."""
    share = modal_energy(ms, z)
    w = ms.omega
    groups = frequency_groups(w)
    gshare = np.array([share[g].sum() for g in groups])
    order = np.argsort(-gshare)
    nums = ms.flexible + 1
    if len(order) == 1 or gshare[order[1]] < PRIMARY_SHARE * gshare[order[0]]:
        gm = gn = groups[order[0]]
        members, kind = gm, "primary"
    else:
        gm, gn = sorted((groups[order[0]], groups[order[1]]), key=lambda g: g[0])
        members, kind = np.concatenate([gm, gn]), "combination"
    j = max(1, int(round((w[gm[0]] + w[gn[0]]) / omega0)))
    return tuple(int(nums[k]) for k in members), kind, j
