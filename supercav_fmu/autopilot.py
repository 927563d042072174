"""Motion stabilisation and manoeuvre control (paper sections 7 and 8).

Depth stabilisation, law (16) for beta_n > beta_cr and law (17) for beta_n < beta_cr:

    (16)  delta_z = delta_z* + k1 y + k2 (psi - psi*) - k3 omega_z
    (17)  delta_z = delta_z* - k1 y - k2 (psi - psi*) + k3 omega_z

The law is chosen from the sign of the lift slope c_y0^delta(beta_n) of eq. (2) (law (17) reverses
every feedback sign because the lift of a sharp cone reverses, section 7).

Units and signs, which the paper does not state (physics-notes section 1), chosen here and shown
to give the behaviour of Fig. 9 b in ``tests/acceptance``:

* The law is written in the paper's dimensionless variables: y is the deflection of the mass centre
  from the initial horizontal path divided by the body length L (the paper plots "the dimensionless
  deflection" in Fig. 9), the angles are in radians, and omega_z is made dimensionless with the
  time L / V: ``omega_bar = omega_z L / V``. With these, k = (2, 5, 10) are gains of order one.
* y is positive upwards (above the path), psi positive nose up (docs/architecture.md).
* The paper's omega_z sign: with psi nose-up positive, the printed "- k3 omega_z" of (16) is a
  damping term only if omega_z is positive nose-DOWN (a z axis to port). We take the paper's omega_z
  as -dpsi/dt in our frame, i.e. the rate term damps the pitch motion. The ambiguity is the paper's
  missing axis definition; the choice is the one under which the laws stabilise (section 7 says they do).

Program-path control (end of section 8): delta_z from the depth deviation and the path angle
vartheta = psi - alpha; the vertical fins from the course path angle chi = phi - beta_y.
"""

from __future__ import annotations

from dataclasses import dataclass

from .cavitator import lift_slope_zero_sigma


def law_for_cone_angle(cone_angle: float) -> int:
    """16 when c_y0^delta(beta_n) < 0 (beta_n > beta_cr, disk-like), 17 when it is > 0 (sharp cones)."""
    return 16 if lift_slope_zero_sigma(cone_angle) < 0.0 else 17


@dataclass(frozen=True)
class DepthStabilizer:
    """Feedback laws (16)/(17) of the paper.

    Attributes
    ----------
    delta_z_balanced : float
        delta_z* [rad].
    pitch_balanced : float
        psi* [rad].
    k1, k2, k3 : float
        Feedback gains, >= 0, on the dimensionless variables described in the module docstring.
    law : int
        16 or 17.
    reference_length : float
        L [m] used for y / L and omega_z L / V.
    """

    delta_z_balanced: float
    pitch_balanced: float
    k1: float
    k2: float
    k3: float
    law: int
    reference_length: float

    def command(self, height_deviation: float, pitch: float, pitch_rate: float, speed: float) -> float:
        """Rotary angle delta_z [rad].

        Parameters
        ----------
        height_deviation : float
            Height of the mass centre above the reference path, y [m] (positive up).
        pitch : float
            psi [rad].
        pitch_rate : float
            The pitch rate [rad/s], positive nose up. ``Simulation`` passes the angular velocity's component about
            the earth's horizontal z_E axis, (R omega_B)_z = dpsi/dt cos(phi) - dgamma/dt sin(phi) cos(psi) for the
            yaw-pitch-roll angles of docs/frames.md (checked by finite differences): d psi / dt when the yaw phi is
            0; with no roll rate it differs from it by the factor cos(phi), 0.5 % at 6 deg of yaw (a choice: the
            paper does not define its omega_z's axis).
        speed : float
            V [m/s].
        """
        y_bar = height_deviation / self.reference_length
        # The paper's omega_z is -dpsi/dt in our axes (module docstring).
        omega_bar_paper = -pitch_rate * self.reference_length / max(speed, 1e-9)
        feedback = self.k1 * y_bar + self.k2 * (pitch - self.pitch_balanced) - self.k3 * omega_bar_paper
        sign = 1.0 if self.law == 16 else -1.0
        return self.delta_z_balanced + sign * feedback


@dataclass(frozen=True)
class ProgramPathController:
    """Program-path control of the end of section 8.

    delta_z = delta_z* + s (k_y (y - y_ref) + k_theta (vartheta - vartheta_ref)), s = +1 for law (16)
    and -1 for law (17), y in units of L and angles in radians as for :class:`DepthStabilizer`;
    fin deflection = k_chi (chi - chi_ref) [rad] (sign: :meth:`fin_deflection`).

    The paper gives only the structure ("proportionally to ..."), not gains: the defaults are
    ASSUMPTIONS, chosen by trial on the section 5 vehicle so that a 1 m depth error or a 1 deg path
    angle commands about 1 deg of delta_z (the section 7 gains would saturate the cavitator), and a
    course error of 1 deg about 0.1 deg of fin deflection (larger gains excite the lateral
    tail-slap, docs/vehicle.md).
    """

    delta_z_balanced: float
    law: int
    reference_length: float
    k_y: float = 0.1
    k_theta: float = 1.0
    k_chi: float = 0.1

    def delta_z(self, height_deviation: float, path_angle: float, height_reference: float = 0.0,
                path_angle_reference: float = 0.0) -> float:
        """delta_z [rad] from the height deviation [m] and the path angle vartheta [rad]."""
        sign = 1.0 if self.law == 16 else -1.0
        error = (self.k_y * (height_deviation - height_reference) / self.reference_length
                 + self.k_theta * (path_angle - path_angle_reference))
        return self.delta_z_balanced + sign * error

    def fin_deflection(self, course_path_angle: float, course_reference: float = 0.0) -> float:
        """Vertical-fin deflection [rad] from the course path angle chi [rad].

        A positive deflection turns the fins' leading edges to port (``dynamics``): the tail is pushed
        to port and the nose turns to starboard, chi decreases. So a course to port of the
        reference (chi > chi_ref) is corrected by a positive deflection.
        """
        return self.k_chi * (course_path_angle - course_reference)
