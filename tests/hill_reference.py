"""An independent periodic steady state for tests: time integration of the linear
time-varying train with scipy's solve_ivp.

The equations come straight from :func:`geartrain.numeric.parametric.parametric` (its
reduced M, K_0, K_e and channels), the damping matrix from scipy's own eigensolver;
nothing of the harmonic balance is used. The stiffness is integrated piece by piece
between its switching times (a rectangular stiffness jumps), and the Fourier
coefficients of the final period are Gauss-Legendre quadratures over those pieces, so
that a jump in a mesh force costs no accuracy.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import eigh

from geartrain.numeric.parametric import parametric

GAUSS = np.polynomial.legendre.leggauss(24)


class TimeModel:
    """``M q'' + C q' + K(t) q = F(t)`` of a train at one speed.

    Parameters
    ----------
    train : GearTrain
    zeta : float or sequence
        Modal damping ratio of the mean system (per mode, rigid modes undamped).
    mesh_hz : dict
        Each varying element's mesh frequency.
    lines : list of (frequency_hz, {(component, input): complex amplitude})
        Inputs ``Re(a exp(i 2 pi f t))``.
    """

    def __init__(self, train, zeta, mesh_hz, lines, element_damping=False):
        P = self.P = parametric(train)
        ch = P.channels
        self.n = P.n
        self.M, self.K0 = P.M, P.K0
        lam, V = eigh(P.K, P.M)
        rigid = lam < 1e-9 * lam.max()
        z = np.broadcast_to(np.asarray(zeta, dtype=float), lam.shape)
        c = np.where(rigid, 0.0, 2 * z * np.sqrt(np.abs(lam)))
        self.C = P.C if element_damping else P.M @ (V * c) @ V.T @ P.M
        self.Minv = np.linalg.inv(P.M)
        self.f_e = np.array([mesh_hz[e.name] for e in P.elements])
        idx = {(comp, inp): j for j, (_, comp, inp) in enumerate(ch.inputs)}
        n_in = len(ch.inputs)
        self.lines = []
        for f, amps in lines:
            u = np.zeros(n_in, dtype=complex)
            for key, a in amps.items():
                u[idx[key]] = a
            self.lines.append((2 * np.pi * f, u))
        vary = np.zeros(n_in, dtype=bool)
        self.GVe = []
        for e in P.elements:
            m = np.zeros(n_in, dtype=bool)
            m[e.inputs] = True
            vary |= m
            self.GVe.append(P.T.T @ np.where(m[None, :], ch.G_V, 0.0))
        self.Gc = P.T.T @ (ch.G - np.where(vary[None, :], ch.G_V, 0.0))
        rate = ch.G_R if element_damping else np.zeros_like(ch.G_R)
        self.Grate = P.T.T @ rate
        self.ch = ch
        self.element_damping = element_damping
        # absolute tolerances: a fraction of the static deflection the inputs give, and
        # of its rate at the highest natural frequency
        load = max(np.abs(P.T.T @ ch.G @ a).max() for _, a in self.lines)
        q = load / np.abs(np.diag(P.K)).max()
        self.scale = np.concatenate([np.full(self.n, q), np.full(self.n, q * np.sqrt(lam.max()))])

    def settling_periods(self, f_hz: float, decay: float = 17.0) -> int:
        """Periods of ``f_hz`` for the slowest decaying transient of the mean system to
        fall by ``exp(-decay)`` (rigid-body modes, which do not decay, left out)."""
        A, _, _ = self.piece(np.ones(len(self.P.elements)))
        ev = np.linalg.eigvals(A)
        rate = -ev.real[np.abs(ev) > 1e-6 * np.abs(ev).max()].max()
        return int(np.ceil(decay / rate * f_hz)) + 1

    def u(self, t):
        """Input amplitudes and rates at times ``t``: ``(n_t, n_in)`` each."""
        t = np.atleast_1d(t)
        u = np.zeros((len(t), len(self.ch.inputs)))
        du = np.zeros_like(u)
        for w, a in self.lines:
            e = np.exp(1j * w * t)[:, None]
            u += (a[None, :] * e).real
            du += (1j * w * a[None, :] * e).real
        return u, du

    def rho(self, t):
        """``(n_t, n_elements)``."""
        t = np.atleast_1d(t)
        return np.stack(
            [e.variation.relative(f * t) for e, f in zip(self.P.elements, self.f_e)], -1
        ).reshape(len(t), len(self.P.elements))

    def piece(self, rho):
        """``(A, B, B_rate, w, a)`` of ``x' = A x + B u + B_rate u'`` where the
        stiffness is ``K_0 + sum rho_e K_e``, with the input lines."""
        n = self.n
        K = self.K0 + sum(r * e.K for r, e in zip(rho, self.P.elements))
        G = self.Gc + sum(r * Ge for r, Ge in zip(rho, self.GVe))
        A = np.zeros((2 * n, 2 * n))
        A[:n, n:] = np.eye(n)
        A[n:, :n] = -self.Minv @ K
        A[n:, n:] = -self.Minv @ self.C
        w = np.array([w for w, _ in self.lines])
        amps = np.array([a for _, a in self.lines])  # (lines, n_in)
        b = self.Minv @ (G @ amps.T + 1j * w[None, :] * (self.Grate @ amps.T))  # (n, lines)
        return A, b, w

    @staticmethod
    def rhs(t, x, A, b, w):
        f = (b @ np.exp(1j * w * t)).real
        out = A @ x
        out[len(f) :] += f
        return out

    @property
    def smooth(self) -> bool:
        """Some stiffness varies smoothly (not piecewise constant)."""
        return any(e.variation.pieces() is None for e in self.P.elements)

    def rhs_smooth(self, t, x):
        """The right-hand side with every ``rho_e(t)`` evaluated at ``t``: the system is
        affine in rho, ``A = A_0 + sum rho_e (A_e - A_0)`` from pieces at rho = 0, e_i."""
        if not hasattr(self, "_affine"):
            E = len(self.P.elements)
            A0, b0, w = self.piece(np.zeros(E))
            parts = [self.piece(np.eye(E)[i]) for i in range(E)]
            self._affine = (A0, b0, w, [(A - A0, b - b0) for A, b, _ in parts])
        A0, b0, w, parts = self._affine
        rho = [e.variation.relative(f * t) for e, f in zip(self.P.elements, self.f_e)]
        A = A0 + sum(r * dA for r, (dA, _) in zip(rho, parts))
        b = b0 + sum(r * db for r, (_, db) in zip(rho, parts))
        return self.rhs(t, x, A, b, w)

    def edges(self, t0, t1):
        """Times in ``[t0, t1]`` where some stiffness jumps, with both ends."""
        out = [t0, t1]
        for e, f in zip(self.P.elements, self.f_e):
            pieces = e.variation.pieces()
            if pieces is None:
                continue
            cuts = np.cumsum([0.0] + [d for d, _ in pieces])
            for n in range(int(np.floor(t0 * f)) - 1, int(np.ceil(t1 * f)) + 2):
                out += [(n + cc) / f for cc in cuts]
        out = np.array(sorted(x for x in out if t0 <= x <= t1))
        return out[np.concatenate([[True], np.diff(out) > 1e-12 * max(t1, 1e-300)])]

    def integrate(self, x0, t0, t1, nodes=None, rtol=1e-10):
        """State at ``t1`` from ``x0`` at ``t0``, and (with ``nodes``, a number of
        sub-intervals) the states at the Gauss nodes of every piece, each cut into
        ``nodes`` parts of the span: ``(x1, [(times, weights, states, rho)])``."""
        x = np.asarray(x0, dtype=float)
        out = []
        e = self.edges(t0, t1)
        if nodes:
            e = np.unique(np.concatenate([e, np.linspace(t0, t1, nodes + 1)]))
            e = e[np.concatenate([[True], np.diff(e) > 1e-12 * t1])]
        for a, b in zip(e[:-1], e[1:]):
            rho = self.rho(0.5 * (a + b))[0]
            fun, args = (self.rhs_smooth, ()) if self.smooth else (self.rhs, self.piece(rho))
            tn = None
            if nodes:
                g, wg = GAUSS
                tn = a + (b - a) * (g + 1) / 2
            sol = solve_ivp(
                fun,
                (a, b),
                x,
                method="DOP853",
                rtol=rtol,
                atol=rtol * self.scale * 1e-3,
                t_eval=None if tn is None else np.append(tn, b),
                args=args,
            )
            assert sol.success, sol.message
            if nodes:
                rho = self.rho(tn).T if self.smooth else rho[:, None]
                out.append((tn, wg * (b - a) / 2, sol.y[:, :-1].T, rho))
            x = sol.y[:, -1]
        return x, out

    def outputs(self, t, states, rho, rows, scaled_rows):
        """Output rows ``rows`` of the channels at times ``t``: elastic part of the
        varying elements' force rows times ``rho`` (``scaled_rows``: {row: element})."""
        P, ch = self.P, self.ch
        q = states[:, : self.n] @ P.T.T
        v = states[:, self.n :] @ P.T.T
        u, du = self.u(t)
        elastic = q @ ch.Cq[rows].T + u @ ch.D[rows].T
        for i, row in enumerate(rows):
            if row in scaled_rows:
                elastic[:, i] *= rho[scaled_rows[row]]
        if self.element_damping:
            elastic += v @ ch.Cv[rows].T + du @ ch.D_rate[rows].T
        return elastic

    def fourier(self, period, n_periods, rows, harmonics, base_hz, x0=None):
        """Run ``n_periods`` from rest (or ``x0``), then return the one-sided Fourier
        amplitudes ``Y[h, row]`` at ``h base_hz`` over the last ``period``."""
        scaled = {}
        for i, e in enumerate(self.P.elements):
            for j in e.forces:
                scaled[int(j)] = i
        x = np.zeros(2 * self.n) if x0 is None else x0
        t_end = (n_periods - 1) * period
        x, _ = self.integrate(x, 0.0, t_end)
        _, pieces = self.integrate(x, t_end, t_end + period, nodes=32)
        Y = np.zeros((len(harmonics), len(rows)), dtype=complex)
        for tn, wg, states, rho in pieces:
            y = self.outputs(tn, states, rho, rows, scaled)
            for a, h in enumerate(harmonics):
                ph = np.exp(-2j * np.pi * h * base_hz * tn)
                Y[a] += (wg * ph) @ y
        Y /= period
        Y[np.array(harmonics) > 0] *= 2
        return Y, x

    def periodic_start(self, period):
        """The state on the periodic orbit at ``t = 0`` by shooting: one period of the
        state and of its transition matrix (solve_ivp on both), then
        ``x0 = (I - Phi)^+ x_p(T)`` (least squares: a rigid-body mode is free)."""
        assert not self.smooth, "shooting here takes piecewise-constant stiffness"
        m = 2 * self.n
        X = np.concatenate([np.zeros((m, 1)), np.eye(m)], axis=1)
        for a, b in zip(self.edges(0.0, period)[:-1], self.edges(0.0, period)[1:]):
            A, bb, w = self.piece(self.rho(0.5 * (a + b))[0])

            def rhs(t, x, A=A, bb=bb, w=w):
                Z = A @ x.reshape(m, m + 1)
                Z[self.n :, 0] += (bb @ np.exp(1j * w * t)).real
                return Z.reshape(-1)

            atol = np.concatenate([self.scale[:, None], np.ones((m, m)) * 1e-3], 1) * 1e-15
            sol = solve_ivp(
                rhs, (a, b), X.reshape(-1), method="DOP853", rtol=1e-12, atol=atol.reshape(-1)
            )
            assert sol.success, sol.message
            X = sol.y[:, -1].reshape(m, m + 1)
        xp, Phi = X[:, 0], X[:, 1:]
        return np.linalg.lstsq(np.eye(m) - Phi, xp, rcond=1e-12)[0]
