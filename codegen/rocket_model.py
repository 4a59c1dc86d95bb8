"""The single symbolic definition of the planar rocket model.

Everything the firmware and the host tools know about the continuous dynamics is generated from
this file: the C++ right-hand side, its Jacobians, the Hessian of lambda^T f and the forward
sensitivity product used by the RK4 integrator (see generate.py / cxx_emit.py).

Frames and signs (docs/conventions.md):
  world x right, y up [m]; y is the height of the centre of mass above its height when the
  vehicle stands upright on the pad.
  s = [x, y, alpha, vx, vy, alpha_rate]   alpha [rad] positive clockwise from vertical
  u = [F, theta]                          F [N] thrust, theta [rad] nozzle angle, positive clockwise
  p = [mass, length, gravity, d_x, d_y, d_alpha]
                                          [kg], [m], [m/s^2], disturbance [m/s^2, m/s^2, rad/s^2]

  x''     =  F/m sin(alpha + theta) + d_x
  y''     =  F/m cos(alpha + theta) - g + d_y
  alpha'' = -(r/I) F sin(theta) + d_alpha  r = L/2 (nozzle below the centre of mass), I = m L^2/12

d = [d_x, d_y, d_alpha] is the unmodelled acceleration (wind, drag, thrust misalignment) that the
navigation filter estimates and the MPC's prediction model carries (offset-free MPC,
docs/estimation.md); 0 for the nominal model.

The seed paper prints +(r/I) F sin(theta); its text and rigid-body mechanics give the negative
sign used here (the thrust acts below the centre of mass, so deflecting it clockwise pushes the
tail clockwise-sideways and turns the body counter-clockwise).
"""

import sympy as sp

STATE_NAMES = ("x", "y", "alpha", "vx", "vy", "alpha_rate")
STATE_ENUM = ("kX", "kY", "kAlpha", "kVx", "kVy", "kAlphaRate")
STATE_UNITS = ("m", "m", "rad", "m/s", "m/s", "rad/s")
INPUT_NAMES = ("thrust", "nozzle")
INPUT_ENUM = ("kThrust", "kNozzle")
INPUT_UNITS = ("N", "rad")
PARAM_NAMES = ("mass", "length", "gravity", "disturbance_x", "disturbance_y", "disturbance_alpha")
PARAM_ENUM = ("kMass", "kLength", "kGravity", "kDisturbanceX", "kDisturbanceY", "kDisturbanceAlpha")
PARAM_UNITS = ("kg", "m", "m/s^2", "m/s^2", "m/s^2", "rad/s^2")

NX = len(STATE_NAMES)
NU = len(INPUT_NAMES)
NP = len(PARAM_NAMES)
NZ = NX + NU


class RocketModel:
    """Symbols and expressions of the continuous model sdot = f(s, u; p)."""

    def __init__(self):
        self.s = sp.Matrix(sp.symbols("x y alpha vx vy alpha_rate", real=True))
        self.u = sp.Matrix(sp.symbols("F theta", real=True))
        self.p = sp.Matrix(
            list(sp.symbols("m L g", positive=True)) + list(sp.symbols("d_x d_y d_alpha", real=True))
        )
        x, y, alpha, vx, vy, alpha_rate = self.s
        thrust, theta = self.u
        mass, length, gravity, d_x, d_y, d_alpha = self.p

        # Derived quantities.
        self.arm = length / 2  # [m] r: nozzle distance below the centre of mass
        self.inertia = mass * length**2 / 12  # [kg m^2] I: slender rod about its centre

        self.f = sp.Matrix(
            [
                vx,
                vy,
                alpha_rate,
                thrust / mass * sp.sin(alpha + theta) + d_x,
                thrust / mass * sp.cos(alpha + theta) - gravity + d_y,
                -(self.arm / self.inertia) * thrust * sp.sin(theta) + d_alpha,
            ]
        )
        self.z = sp.Matrix.vstack(self.s, self.u)

    def jacobians(self):
        """A = df/ds (6x6), B = df/du (6x2)."""
        return self.f.jacobian(self.s), self.f.jacobian(self.u)

    def parameter_jacobian(self):
        """P = df/dp (6 x np): the navigation filter's derivative with respect to mass and disturbance."""
        return self.f.jacobian(self.p)

    def lagrangian_hessian(self):
        """lambda symbols and H = d^2(lambda^T f)/dz^2 (8x8), z = [s; u]."""
        lam = sp.Matrix(sp.symbols("lambda0:%d" % NX, real=True))
        lagrangian = (lam.T * self.f)[0, 0]
        return lam, sp.hessian(lagrangian, list(self.z))

    def forward_sensitivity(self):
        """S symbols (6 x 8, ds/dz of the evaluation point) and dS = A S + B [0 I] (6 x 8).

        The input is held constant over an interval, so du/dz = [0 I]. Structural zeros of A and B
        drop out symbolically, which is what makes the generated product cheap.
        """
        sens = sp.Matrix(NX, NZ, lambda i, j: sp.Symbol("S_%d_%d" % (i, j), real=True))
        a_mat, b_mat = self.jacobians()
        du_dz = sp.Matrix.hstack(sp.zeros(NU, NX), sp.eye(NU))
        return sens, a_mat * sens + b_mat * du_dz
