"""Scale a body from de Leva (1996), build an arm chain and compute its kinematics.

Run: python examples/python/scaled_arm.py
"""

import numpy as np

import manikin

body = manikin.anthropometry.segments("deleva_male", mass=80.0, stature=1.80)
arm = manikin.PlanarChain([body["upper_arm"], body["forearm"], body["hand"]], base=(0.0, 1.45))

# A reach over one second: shoulder from -90° to 0°, elbow and wrist straightening.
t = np.linspace(0.0, 1.0, 101)
theta_deg = np.column_stack([-90 + 90 * t, -30 + 30 * t, -30 + 30 * t])  # (T, N) absolute angles
omega_deg = np.gradient(theta_deg, t, axis=0)
k = arm.kinematics_deg(theta_deg, omega_deg)

tip = k.distal[:, -1]  # (T, 2) fingertip, m
speed = np.linalg.norm(k.distal_velocity[:, -1], axis=1)
print(f"arm mass {arm.total_mass:.3f} kg; fingertip from {tip[0].round(4)} m to {tip[-1].round(4)} m")
print(f"peak fingertip speed {speed.max():.3f} m/s; arm COM at the end {k.com_total[-1].round(4)} m")

# The Jacobian maps angular velocities to the fingertip velocity.
J = arm.jacobian(np.deg2rad(theta_deg), "hand")  # (T, 2, N), m/rad
v = np.einsum("tij,tj->ti", J, np.deg2rad(omega_deg))
assert np.allclose(v, k.distal_velocity[:, -1], atol=1e-12)
print("J·ω matches the fingertip velocity at every frame")
