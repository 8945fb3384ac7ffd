"""A two-sided sagittal worker as a planar tree rooted at the hip, from the thesis's anthropometry.

Run: python examples/python/worker_tree.py
"""

from dataclasses import replace

import numpy as np

import manikin

s = manikin.anthropometry.segments("dendamrongvit2002")  # the thesis's subject (89.6 kg)


def sided(name, side):
    return replace(s[name], name=f"{name}_{side}")


tree = manikin.PlanarTree(
    [
        s["torso"],
        s["neck_head"],
        sided("upper_arm", "r"),
        sided("forearm", "r"),
        sided("upper_arm", "l"),
        sided("forearm", "l"),
        sided("thigh", "r"),
        sided("shank", "r"),
        sided("thigh", "l"),
        sided("shank", "l"),
    ],
    # torso on the hip (the base); head and upper arms on the torso's top, forearms on the upper arms;
    # thighs on the hip, shanks on the thighs. Parents may be given by name.
    parents=[None, "torso", "torso", "upper_arm_r", "torso", "upper_arm_l", None, "thigh_r", None, "thigh_l"],
    base=(0.0, 0.0),
)
upright = np.deg2rad([90, 90, -90, -90, -90, -90, -90, -90, -90, -90])
k = tree.kinematics(upright)
print(tree)
print(f"mass without hands and feet {tree.total_mass:.2f} kg; COM {k.com_total.round(4)} m from the hip")
print(
    f"ankle at {k.distal[tree.index('shank_r')].round(4)} m; head top at {k.distal[tree.index('neck_head')].round(4)} m"
)

# Bend forward at the hip by 30°: how far does the COM move forward, and how fast per radian?
bent = upright.copy()
bent[0] = np.deg2rad(60)
J = tree.com_jacobian(bent)
print(f"COM after a 30° trunk flexion {tree.com(bent).round(4)} m; dCOMx/dθ_torso {J[0, 0]:.4f} m/rad")
