"""6-DOF rigid-body equations of motion and the fixed-step RK4 integrator.

State vector (13,), written once here and in ``docs/frames.md``::

    index  0  1  2 | 3  4  5 | 6  7  8  9 | 10   11   12
           x  y  z | vx vy vz | w  x  y  z | w_x  w_y  w_z
           r_E     | v_E      | q          | omega_B

* ``r_E``     position of the mass centre in the earth frame [m] (``y_E`` up, depth ``H = -y_E``);
* ``v_E``     velocity of the mass centre in the earth frame [m/s];
* ``q``       attitude quaternion body -> earth, scalar first, ``v_E = R(q) v_B`` [1];
* ``omega_B`` angular velocity of the body relative to the earth, in body axes [rad/s]
  (``omega_z > 0`` pitches the nose up).

The slices :data:`POSITION_E`, :data:`VELOCITY_E`, :data:`ATTITUDE`, :data:`ANGULAR_VELOCITY_B`
name the blocks; use them instead of numbers.

Equations (the loads are given; this module knows no hydrodynamics):

* Newton in the earth frame (taken as inertial):  ``m dv_E/dt = F_E``,  ``dr_E/dt = v_E``.
* Euler's equations in body axes at the mass centre, any constant inertia tensor ``I_B``:
  ``I_B domega_B/dt + omega_B x (I_B omega_B) = M_B``  ([LL] sections 34 and 36; [SL] ch. 1
  for the general tensor).
* Quaternion kinematics: ``dq/dt = 1/2 q (x) (0, omega_B)``  ([SL] ch. 1, [K]).

No added mass: the body runs in a cavity, the wetted elements (cavitator, planing zone, fins)
supply the loads (``shared/design/physics-notes.md`` section 5). The loads and the gravity force
are the caller's (``dynamics.py``).

References
----------
[LL]  Landau, L. D., Lifshitz, E. M., *Mechanics*, 3rd ed., Pergamon 1976, sections 32-37.
[SL]  Stevens, B. L., Lewis, F. L., Johnson, E. N., *Aircraft Control and Simulation*, 3rd ed.,
      Wiley 2016, ch. 1 (rigid-body equations, quaternion kinematics).
[K]   Kuipers, J. B., *Quaternions and Rotation Sequences*, Princeton 1999.
[HNW] Hairer, E., Norsett, S. P., Wanner, G., *Solving Ordinary Differential Equations I*,
      2nd ed., Springer 1993, section II.1 (the classical 4-stage Runge-Kutta method).
"""

from __future__ import annotations

import math

import numpy as np

from .checks import ParameterError, check_finite, check_positive
from .fast_paths import jitable
from .frames import _rotate, _unpack

__all__ = [
    "STATE_SIZE",
    "POSITION_E",
    "VELOCITY_E",
    "ATTITUDE",
    "ANGULAR_VELOCITY_B",
    "STATE_NAMES",
    "make_state",
    "RigidBody",
    "rigid_body_derivative",
    "rk4_step",
]

#: Length of the rigid-body state vector.
STATE_SIZE = 13
#: Position of the mass centre in the earth frame r_E [m].
POSITION_E = slice(0, 3)
#: Velocity of the mass centre in the earth frame v_E [m/s].
VELOCITY_E = slice(3, 6)
#: Attitude quaternion body -> earth (w, x, y, z) [1].
ATTITUDE = slice(6, 10)
#: Angular velocity in body axes omega_B [rad/s].
ANGULAR_VELOCITY_B = slice(10, 13)
#: Name and unit of each component, in state order (for results tables and FMU descriptions).
STATE_NAMES = (
    "x_E [m]", "y_E [m]", "z_E [m]",
    "v_xE [m/s]", "v_yE [m/s]", "v_zE [m/s]",
    "q_w [1]", "q_x [1]", "q_y [1]", "q_z [1]",
    "omega_x [rad/s]", "omega_y [rad/s]", "omega_z [rad/s]",
)

#: Relative asymmetry |I - I^T| / |I| accepted in an inertia tensor (rounding of input data).
_INERTIA_SYMMETRY_TOLERANCE = 1e-9


def make_state(position_E=(0.0, 0.0, 0.0), velocity_E=(0.0, 0.0, 0.0),
               attitude=(1.0, 0.0, 0.0, 0.0), angular_velocity_B=(0.0, 0.0, 0.0)):
    """Assemble the state vector (13,) from its blocks; the quaternion is normalised.

    Parameters
    ----------
    position_E : array_like, shape (3,)
        Mass-centre position in the earth frame [m].
    velocity_E : array_like, shape (3,)
        Mass-centre velocity in the earth frame [m/s].
    attitude : array_like, shape (4,)
        Attitude quaternion body -> earth, any non-zero norm [1]
        (e.g. :func:`supercav_fmu.frames.quaternion_from_euler`).
    angular_velocity_B : array_like, shape (3,)
        Angular velocity in body axes [rad/s].

    Returns
    -------
    ndarray, shape (13,)
    """
    where = "make_state"
    r = _unpack("position_E", position_E, 3, where)
    v = _unpack("velocity_E", velocity_E, 3, where)
    w, x, y, z = _unpack("attitude", attitude, 4, where)
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    if norm < 1e-12:
        raise ParameterError(
            f"{where}: attitude = {[w, x, y, z]!r} has norm {norm:g}, outside the valid range "
            f"[1e-12, inf)")
    omega = _unpack("angular_velocity_B", angular_velocity_B, 3, where)
    return np.array(r + v + [w / norm, x / norm, y / norm, z / norm] + omega)


def _check_state(state, where):
    """The state as a list of 13 floats (ParameterError on a wrong shape or a non-finite value)."""
    return _unpack("state", state, STATE_SIZE, where)


def _check_inertia(inertia, where):
    """Validate a 3x3 symmetric positive-definite inertia tensor; return it symmetrised."""
    tensor = np.array(inertia, dtype=float)
    if tensor.shape == (3,):
        tensor = np.diag(tensor)
    if tensor.shape != (3, 3):
        raise ParameterError(
            f"{where}: inertia has shape {tensor.shape}, expected (3, 3) or (3,) principal moments")
    check_finite("inertia", tensor, where)
    scale = float(np.max(np.abs(tensor)))
    asymmetry = float(np.max(np.abs(tensor - tensor.T)))
    if scale == 0.0 or asymmetry > _INERTIA_SYMMETRY_TOLERANCE * scale:
        raise ParameterError(
            f"{where}: inertia is not symmetric: max|I - I^T| = {asymmetry:g} kg m^2 is outside "
            f"the valid range [0, {_INERTIA_SYMMETRY_TOLERANCE:g} * max|I|]")
    tensor = 0.5 * (tensor + tensor.T)
    smallest = float(np.linalg.eigvalsh(tensor)[0])
    if smallest <= 0.0:
        raise ParameterError(
            f"{where}: inertia is not positive definite: smallest principal moment "
            f"= {smallest:g} is outside the valid range (0, inf) kg m^2")
    return tensor


class RigidBody:
    """A rigid body of constant mass and inertia: the 6-DOF state derivative and its invariants.

    Parameters
    ----------
    mass : float
        Mass m [kg], > 0.
    inertia : array_like, shape (3, 3) or (3,)
        Inertia tensor I_B about the mass centre in body axes [kg m^2]: any symmetric
        positive-definite matrix (products of inertia allowed), or the three principal moments
        ``(I_x, I_y, I_z)`` when the body axes are principal. The axisymmetric ``I_y = I_z`` of the
        paper's vehicle (section 5: I_x = 8, I_y = I_z = 900 kg m^2) is a special case, not an
        assumption. The triangle inequalities of a physical body (I_x <= I_y + I_z, ...) are not
        enforced.

    Attributes
    ----------
    mass : float
        [kg]
    inertia : ndarray, shape (3, 3)
        I_B [kg m^2] (read-only copy).
    inverse_inertia : ndarray, shape (3, 3)
        I_B^-1 [1/(kg m^2)].
    """

    def __init__(self, mass, inertia):
        where = "RigidBody"
        check_positive("mass", mass, where, "kg")
        self.mass = float(mass)
        tensor = _check_inertia(inertia, where)
        self.inertia = tensor
        self.inertia.setflags(write=False)
        self.inverse_inertia = np.linalg.inv(tensor)
        self.inverse_inertia.setflags(write=False)
        # Plain-float copies for the per-step arithmetic.
        self._inertia_rows = tuple(tuple(row) for row in tensor.tolist())
        self._inverse_inertia_rows = tuple(tuple(row) for row in self.inverse_inertia.tolist())

    def __repr__(self):
        return f"RigidBody(mass={self.mass!r}, inertia={self.inertia.tolist()!r})"

    def derivative(self, state, force_E=(0.0, 0.0, 0.0), moment_B=(0.0, 0.0, 0.0), force_B=None):
        """Time derivative of the state (13,) under the given loads.

        ``dr_E/dt = v_E``; ``dv_E/dt = (F_E + R(q) F_B) / m``;
        ``dq/dt = 1/2 q (x) (0, omega_B)`` ([SL] ch. 1);
        ``domega_B/dt = I_B^-1 (M_B - omega_B x I_B omega_B)`` ([LL] section 36, [SL] ch. 1).

        Parameters
        ----------
        state : array_like, shape (13,)
            ``[r_E, v_E, q, omega_B]`` (module docstring). ``q`` is used as given (the RK4 step
            renormalises it); for a unit ``q`` the derivative keeps ``|q|`` constant.
        force_E : array_like, shape (3,)
            Resultant force in earth axes [N] (e.g. gravity ``(0, -m g, 0)``).
        moment_B : array_like, shape (3,)
            Resultant moment about the mass centre in body axes [N m].
        force_B : array_like, shape (3,), optional
            Further resultant force in body axes [N] (hydrodynamic loads), rotated to earth axes
            with the state's attitude and added to ``force_E``.

        Returns
        -------
        ndarray, shape (13,)
            dstate/dt in the units of the state per second.
        """
        where = "RigidBody.derivative"
        (_, _, _, vx, vy, vz, qw, qx, qy, qz, wx, wy, wz) = _check_state(state, where)
        fx, fy, fz = _unpack("force_E", force_E, 3, where)
        mx, my, mz = _unpack("moment_B", moment_B, 3, where)
        if force_B is not None:
            bx, by, bz = _unpack("force_B", force_B, 3, where)
            n2 = qw * qw + qx * qx + qy * qy + qz * qz
            if n2 < 1e-24:
                raise ParameterError(f"{where}: state quaternion has zero norm")
            ex, ey, ez = _rotate(qw, qx, qy, qz, n2, bx, by, bz)
            fx, fy, fz = fx + ex, fy + ey, fz + ez
        return derivative_kernel(vx, vy, vz, qw, qx, qy, qz, wx, wy, wz, fx, fy, fz, mx, my, mz, self.mass,
                                 self._inertia_rows, self._inverse_inertia_rows)

    def kinetic_energy(self, state):
        """Kinetic energy ``T = 1/2 m |v_E|^2 + 1/2 omega_B . I_B omega_B`` [J] ([LL] section 32).

        Parameters
        ----------
        state : array_like, shape (13,)

        Returns
        -------
        float
            T [J].
        """
        s = _check_state(state, "RigidBody.kinetic_energy")
        vx, vy, vz = s[3:6]
        omega = np.array(s[10:13])
        return 0.5 * self.mass * (vx * vx + vy * vy + vz * vz) + 0.5 * float(
            omega @ self.inertia @ omega)

    def angular_momentum_earth(self, state):
        """Angular momentum about the mass centre in earth axes ``L_E = R(q) I_B omega_B``
        [kg m^2/s] ([LL] section 33). Constant for a torque-free body.

        Parameters
        ----------
        state : array_like, shape (13,)

        Returns
        -------
        ndarray, shape (3,)
            L_E [kg m^2/s].
        """
        where = "RigidBody.angular_momentum_earth"
        s = _check_state(state, where)
        qw, qx, qy, qz = s[6:10]
        n2 = qw * qw + qx * qx + qy * qy + qz * qz
        if n2 < 1e-24:
            raise ParameterError(f"{where}: state quaternion has zero norm")
        hx, hy, hz = (self.inertia @ np.array(s[10:13])).tolist()
        return np.array(_rotate(qw, qx, qy, qz, n2, hx, hy, hz))

    def linear_momentum_earth(self, state):
        """Linear momentum ``p_E = m v_E`` [kg m/s].

        Parameters
        ----------
        state : array_like, shape (13,)

        Returns
        -------
        ndarray, shape (3,)
        """
        s = _check_state(state, "RigidBody.linear_momentum_earth")
        return self.mass * np.array(s[3:6])


def rigid_body_derivative(state, force_E, moment_B, mass, inertia_B, force_B=None):
    """Functional form of :meth:`RigidBody.derivative` (the signature of ``docs/architecture.md``).

    Builds a :class:`RigidBody` on every call (validation and inversion of the inertia, tens of
    microseconds); in a time loop create the :class:`RigidBody` once and call its ``derivative``.

    Parameters
    ----------
    state : array_like, shape (13,)
    force_E : array_like, shape (3,)
        Force in earth axes [N].
    moment_B : array_like, shape (3,)
        Moment about the mass centre in body axes [N m].
    mass : float
        [kg]
    inertia_B : array_like, shape (3, 3) or (3,)
        [kg m^2]
    force_B : array_like, shape (3,), optional
        Force in body axes [N], added to ``force_E`` after rotation.

    Returns
    -------
    ndarray, shape (13,)
    """
    return RigidBody(mass, inertia_B).derivative(state, force_E, moment_B, force_B)


def rk4_step(f, t, y, h, quaternion_slice=ATTITUDE):
    """One step of the classical 4-stage Runge-Kutta method ([HNW] section II.1, Table 1.2).

    ``k1 = f(t, y)``, ``k2 = f(t + h/2, y + h/2 k1)``, ``k3 = f(t + h/2, y + h/2 k2)``,
    ``k4 = f(t + h, y + h k3)``, ``y_new = y + h/6 (k1 + 2 k2 + 2 k3 + k4)``;
    then the quaternion block is divided by its norm (projection back onto |q| = 1; the sign is
    kept so that q(t) stays continuous). Global error O(h^4); exact (up to rounding) when the
    solution is a polynomial in t of degree <= 4.

    The caller's ``f`` evaluates the loads at each stage. The caller keeps time as
    ``t = t0 + n h`` (architecture: no accumulated rounding); this function does not return it.

    Parameters
    ----------
    f : callable
        ``f(t, y) -> dy/dt``, array of the shape of ``y``.
    t : float
        Time at the start of the step [s].
    y : array_like, shape (n,)
        State at ``t``. The simulation's state starts with the 13 rigid-body components and may
        carry further states (gas, controller) after them.
    h : float
        Step [s], > 0.
    quaternion_slice : slice or None
        Where the attitude quaternion sits in ``y`` (default :data:`ATTITUDE`, ``6:10``); ``None``
        for a state without one.

    Returns
    -------
    ndarray, shape (n,)
        State at ``t + h``. Non-finite values coming from ``f`` are returned as they are (the
        quaternion is then left unnormalised); the caller decides what to do
        (the simulation stops with a reason).
    """
    where = "rk4_step"
    if not (isinstance(h, (int, float)) and math.isfinite(h) and h > 0.0):
        check_positive("h", h, where, "s")  # raises unless an exotic but valid number type
    if not (isinstance(t, (int, float)) and math.isfinite(t)):
        check_finite("t", t, where)
    y = np.asarray(y, dtype=float)

    def stage(t_stage, y_stage, _arguments):
        k = np.asarray(f(t_stage, y_stage), dtype=float)
        if k.shape != y.shape:
            raise ParameterError(f"{where}: f returned shape {k.shape}, expected {y.shape}")
        return k

    if quaternion_slice is None:
        return rk4_kernel(stage, t, y, h, (), 0, 0)
    start, stop, _ = quaternion_slice.indices(y.shape[0])
    return rk4_kernel(stage, t, y, h, (), start, stop)


@jitable
def derivative_kernel(vx, vy, vz, qw, qx, qy, qz, wx, wy, wz, fx, fy, fz, mx, my, mz, mass, inertia_rows,
                      inverse_inertia_rows):
    """Kernel of :meth:`RigidBody.derivative` on floats, without its checks (the time loop's fast
    path; compiled there): the state's velocity, quaternion and rates, the force in earth axes and
    the moment in body axes; the inertia tensor and its inverse as rows (3-tuples). Returns the
    derivative (13,)."""
    inv_m = 1.0 / mass

    # Angular momentum in body axes h = I_B omega_B and the gyroscopic term omega x h.
    (i00, i01, i02), (i10, i11, i12), (i20, i21, i22) = inertia_rows
    hx = i00 * wx + i01 * wy + i02 * wz
    hy = i10 * wx + i11 * wy + i12 * wz
    hz = i20 * wx + i21 * wy + i22 * wz
    tx = mx - (wy * hz - wz * hy)
    ty = my - (wz * hx - wx * hz)
    tz = mz - (wx * hy - wy * hx)
    (j00, j01, j02), (j10, j11, j12), (j20, j21, j22) = inverse_inertia_rows

    return np.array([
        vx, vy, vz,
        fx * inv_m, fy * inv_m, fz * inv_m,
        # 1/2 q (x) (0, omega): Hamilton product with a pure quaternion.
        0.5 * (-qx * wx - qy * wy - qz * wz),
        0.5 * (qw * wx + qy * wz - qz * wy),
        0.5 * (qw * wy - qx * wz + qz * wx),
        0.5 * (qw * wz + qx * wy - qy * wx),
        j00 * tx + j01 * ty + j02 * tz,
        j10 * tx + j11 * ty + j12 * tz,
        j20 * tx + j21 * ty + j22 * tz,
    ])


@jitable
def rk4_kernel(f, t, y, h, arguments, quaternion_start, quaternion_stop):
    """Kernel of :func:`rk4_step` (no checks): ``f(t, y, arguments) -> dy/dt``; the quaternion is
    ``y[quaternion_start:quaternion_stop]`` (an empty range for none)."""
    return rk4_kernel_from(f, t, y, h, arguments, f(t, y, arguments), quaternion_start, quaternion_stop)


@jitable
def rk4_kernel_from(f, t, y, h, arguments, k1, quaternion_start, quaternion_stop):
    """:func:`rk4_kernel` with the first stage's derivative ``k1`` = f(t, y) given (the time loop,
    ``dynamics._rk4_in_cavity``, has it from the loads it records). Compiled with a compiled ``f``."""
    half = 0.5 * h
    k2 = f(t + half, y + half * k1, arguments)
    k3 = f(t + half, y + half * k2, arguments)
    k4 = f(t + h, y + h * k3, arguments)
    y_new = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    if quaternion_stop > quaternion_start:
        norm_squared = 0.0
        for i in range(quaternion_start, quaternion_stop):
            norm_squared += y_new[i] * y_new[i]
        norm = math.sqrt(norm_squared)
        if math.isfinite(norm) and norm > 0.0:
            for i in range(quaternion_start, quaternion_stop):
                y_new[i] = y_new[i] / norm
    return y_new
