"""Rational state-space form of the cavity's section memory: finite convolutions over the section age.

The linear theory of the breathing mode (``supercav_fmu.cavity_breathing``, docs/rig-runs.md section 12)
needs entire functions of ``s`` built from ``exp(-s a)`` and powers of ``1/s``: the section response
``E(a, s) = (1 - exp(-s a)) / s^2 - a exp(-s a) / s`` and the volume kernel ``G(s)``. Each is a finite
convolution with a polynomial weight (derived here):

* ``E(a, s) u = integral_0^a r u(t - r) dr`` (the section law integrated twice from zero at birth);
* ``(rho / (k V)) G(s) u = integral_0^T (T - r) r u(t - r) dr`` (``E`` integrated over the ages 0..T);
* ``integral_0^T (r^2 / 2) u(t - r) dr``: the volume change of sections born at a perturbed depth (the
  forcing ``k g dy_birth`` is constant over a section's life, so its area changes by ``k g dy a^2 / 2``).

:class:`MemoryLine` realises ``u(t - r)`` on a chain of age cells ``[r_j, r_j+1]`` (nodes chosen by the
caller, e.g. with a node at the transom's age), each cell a Pade approximant of order ``m`` of its own
delay ``exp(-s Delta_j)`` (``p(z) / q(z)``, ``z = s Delta_j``) in controllable form, ``xi_j = u_j / q``.
Inside a cell the weight is expanded about ``r_j`` (exact for polynomials of degree <= 2), and the local
moments ``K_i(s) = integral_0^Delta rho^i exp(-s rho) d rho`` are taken with the same Pade
approximant, ``K_0 = Delta (q - p) / (z q)``, ``K_1 = Delta^2 (q - p (1 + z)) / (z^2 q)``,
``K_2 = Delta^3 (2 q - p (z^2 + 2 z + 2)) / (z^3 q)``, whose numerators are divisible by ``z^(i+1)``
because ``p / q`` matches ``exp(-z)`` through ``z^(2m)``: the division is done exactly (the removable
singularity at s = 0 cancels in the coefficients, so the line has no spurious integrator modes). The
output is then a linear form of the cell states, strictly proper. Error: that of ``N`` Pade
approximants of order ``m`` at ``|s Delta|``, ``~ N (m!)^2 / ((2m)! (2m+1)!) |s Delta|^(2m+1)`` (the
Pade remainder); the unit tests compare the line with the closed forms of ``cavity_breathing``.

All quantities SI: ages and times [s], ``s`` [1/s]; the weight's units set the output's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from supercav_fmu.checks import ParameterError, check_range

#: Pade order of each age cell (CHOICE; convergence with the order and the cell count in the tests and
#: docs/linearisation.md section 6).
DEFAULT_CELL_ORDER = 6
#: Largest |s Delta| of a cell at the highest frequency the line must resolve (CHOICE: the Pade [6/6]
#: remainder at z = 3 is 1.74e-13 x 3^13 = 2.8e-7 per cell).
DEFAULT_CELL_PHASE = 3.0


def pade_coefficients(order: int):
    """(p, q) ascending coefficients of the [m/m] Pade approximant of exp(-z), ``p(z) = q(-z)``,
    ``q_k = (2m - k)! m! / ((2m)! k! (m - k)!)`` (the classical closed form)."""
    check_range("order", order, 1, 12, "memory_line.pade_coefficients", "")
    m = int(order)
    q = np.array([math.factorial(2 * m - k) * math.factorial(m)
                  / (math.factorial(2 * m) * math.factorial(k) * math.factorial(m - k)) for k in range(m + 1)])
    p = q * (-1.0) ** np.arange(m + 1)
    return p, q


def moment_numerators(order: int):
    """Numerators n_i (ascending in z, length m) of the cell moments ``K_i = Delta^(i+1) n_i(z) / q(z)``,
    i = 0, 1, 2 (module docstring): the exact quotients by z^(i+1), the dropped low coefficients being
    zero to round-off (checked here)."""
    p, q = pade_coefficients(order)
    P = np.polynomial.polynomial
    raw = (P.polysub(q, p),
           P.polysub(q, P.polymul(p, [1.0, 1.0])),
           P.polysub(2.0 * q, P.polymul(p, [2.0, 2.0, 1.0])))
    numerators = []
    for i, poly in enumerate(raw):
        poly = np.concatenate([poly, np.zeros(order + 3 - poly.size)])
        if np.max(np.abs(poly[:i + 1])) > 1e-12:
            raise ParameterError(f"memory_line.moment_numerators: order = {order}: the moment {i} is not "
                                 f"divisible by z^{i + 1} (low coefficients {poly[:i + 1]})")
        quotient = poly[i + 1:i + 1 + order]
        if poly[i + 1 + order:].size and np.max(np.abs(poly[i + 1 + order:])) > 1e-12:
            raise ParameterError(f"memory_line.moment_numerators: order = {order}: moment {i} not proper")
        numerators.append(quotient)
    return numerators


def cell_nodes(segments, highest_frequency: float, cell_phase: float = DEFAULT_CELL_PHASE):
    """Age nodes [s] from 0 through the end points of ``segments`` (ascending ages, e.g. (tau, T)), each
    segment cut into equal cells with ``highest_frequency * Delta <= cell_phase`` (at least one cell).

    Parameters
    ----------
    segments : sequence of float
        Ascending ages [s] that must be nodes (the last is the end of the line).
    highest_frequency : float
        |s| [1/s] up to which the line must hold its accuracy.
    cell_phase : float
        Largest |s| Delta of a cell [1].
    """
    nodes = [0.0]
    for end in segments:
        start = nodes[-1]
        if not end > start:
            raise ParameterError(f"memory_line.cell_nodes: segments = {list(segments)!r} are not ascending from 0")
        count = max(1, int(math.ceil((end - start) * highest_frequency / cell_phase)))
        nodes.extend(start + (end - start) * np.arange(1, count + 1) / count)
    return np.array(nodes)


@dataclass
class MemoryLine:
    """A chain of Pade age cells carrying ``u(t - r)`` at the ``nodes`` (module docstring).

    Attributes
    ----------
    nodes : ndarray
        Ages [s], ascending from 0.
    order : int
        Pade order m of each cell.
    A, B : ndarray
        ``dx/dt = A x + B u`` (N m states; cell j's states ``Delta_j^k d^k xi_j / dt^k``, k < m).
    """

    nodes: np.ndarray
    order: int = DEFAULT_CELL_ORDER

    def __post_init__(self):
        self.nodes = np.asarray(self.nodes, dtype=float)
        if self.nodes[0] != 0.0 or np.any(np.diff(self.nodes) <= 0.0):
            raise ParameterError(f"MemoryLine: nodes must ascend from 0 (got {self.nodes[:4]} ...)")
        m = int(self.order)
        p, q = pade_coefficients(m)
        self._numerators = moment_numerators(m)
        cells = self.nodes.size - 1
        n = cells * m
        A, B = np.zeros((n, n)), np.zeros(n)
        node_rows = [np.concatenate([np.zeros(n), [1.0]])]  # u_j as a row over (states, u)
        for j in range(cells):
            delta = self.nodes[j + 1] - self.nodes[j]
            base = j * m
            u_j = node_rows[-1]
            for k in range(m - 1):
                A[base + k, base + k + 1] = 1.0 / delta
            A[base + m - 1, :] = u_j[:n] / (q[m] * delta)
            A[base + m - 1, base:base + m] -= q[:m] / (q[m] * delta)
            B[base + m - 1] = u_j[n] / (q[m] * delta)
            following = (p[m] / q[m]) * u_j.copy()
            following[base:base + m] += p[:m] - p[m] * q[:m] / q[m]
            node_rows.append(following)
        self.A, self.B = A, B
        self._node_rows = node_rows

    @property
    def state_count(self) -> int:
        return self.A.shape[0]

    def delayed(self, age: float):
        """(C row, D) of ``u(t - age)`` at a node ``age`` [s] (the chain of Pade cells up to it)."""
        j = self._node_index(age)
        row = self._node_rows[j]
        return row[:-1].copy(), float(row[-1])

    def convolution(self, weight, end: float):
        """C row of ``integral_0^end w(r) u(t - r) dr`` (strictly proper: no D term).

        Parameters
        ----------
        weight : callable
            ``weight(r) -> (w(r), w'(r), w''(r))``, a polynomial of degree <= 2 on [0, end] [unit of w].
        end : float
            A node [s].
        """
        last = self._node_index(end)
        m = int(self.order)
        row = np.zeros(self.state_count)
        for j in range(last):
            delta = self.nodes[j + 1] - self.nodes[j]
            w, dw, d2w = weight(self.nodes[j])
            coefficients = (w * delta, dw * delta ** 2, 0.5 * d2w * delta ** 3)
            for c, numerator in zip(coefficients, self._numerators):
                row[j * m:(j + 1) * m] += c * numerator
        return row

    def _node_index(self, age: float) -> int:
        matches = np.flatnonzero(np.abs(self.nodes - age) <= 1e-12 * max(self.nodes[-1], 1.0))
        if matches.size != 1:
            raise ParameterError(f"MemoryLine: age = {age!r} s is not a node of the line")
        return int(matches[0])

    def response(self, row, s, feedthrough: float = 0.0) -> complex:
        """Transfer ``row (sI - A)^-1 B + feedthrough`` at complex ``s`` [1/s] (tests, convergence)."""
        n = self.state_count
        return complex(row @ np.linalg.solve(complex(s) * np.eye(n) - self.A, self.B.astype(complex)) + feedthrough)


def section_weight(r):
    """Weight of ``E(a, s)``: w(r) = r [s] (module docstring)."""
    return r, 1.0, 0.0


def volume_weight(lifetime: float):
    """Weight of ``(rho / (k V)) G(s)``: w(r) = (T - r) r [s^2] (module docstring)."""
    return lambda r: ((lifetime - r) * r, lifetime - 2.0 * r, -2.0)


def birth_depth_weight(r):
    """Weight of the birth-depth volume kernel: w(r) = r^2 / 2 [s^2] (module docstring)."""
    return 0.5 * r * r, r, 1.0
