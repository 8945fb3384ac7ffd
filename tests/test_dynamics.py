import math

import numpy as np
import pytest

import manikin

rng = np.random.default_rng(1991)


def chain(n=3):
    segs = [manikin.Segment(f"s{i}", 0.3 + 0.1 * i, 2.0 - 0.4 * i, 0.4 + 0.05 * i, 0.3) for i in range(n)]
    return manikin.PlanarChain(segs, base=(0.2, 1.0))


def test_single_pendulum_by_hand():
    m, L, c, k, g = 3.0, 0.8, 0.4, 0.3, 9.81
    tree = manikin.PlanarChain([manikin.Segment("rod", L, m, c, k)])
    theta, omega, alpha = np.array([[0.7], [-1.2]]), np.array([[1.7], [0.0]]), np.array([[-3.1], [2.0]])
    res = manikin.inverse_dynamics(tree, theta, omega, alpha, gravity=g)
    r = c * L
    I_O = m * ((k * L) ** 2 + r**2)
    np.testing.assert_allclose(
        res.moment[:, 0], I_O * alpha[:, 0] + m * g * r * np.cos(theta[:, 0]), rtol=1e-13
    )
    ax = r * (-alpha[:, 0] * np.sin(theta[:, 0]) - omega[:, 0] ** 2 * np.cos(theta[:, 0]))
    ay = r * (alpha[:, 0] * np.cos(theta[:, 0]) - omega[:, 0] ** 2 * np.sin(theta[:, 0]))
    np.testing.assert_allclose(
        res.force[:, 0], np.column_stack([m * ax, m * ay + m * g]), rtol=1e-13, atol=1e-13
    )


def test_statics_of_a_horizontal_arm_holding_a_load():
    # Horizontal two-link arm from the shoulder, 50 N down at the hand: the moment that holds it up is
    # counter-clockwise (positive), by hand.
    upper, fore = manikin.Segment("upper", 0.3, 2.0, 0.45), manikin.Segment("fore", 0.4, 1.5, 0.43)
    arm = manikin.PlanarChain([upper, fore])
    hand = manikin.ExternalForce("fore", point=(0.7, 0.0), force=(0.0, -50.0))
    res = manikin.statics(arm, [0.0, 0.0], external=[hand])
    g = 9.81
    elbow = 1.5 * g * 0.4 * 0.43 + 50 * 0.4
    shoulder = 2.0 * g * 0.3 * 0.45 + 1.5 * g * (0.3 + 0.4 * 0.43) + 50 * 0.7
    np.testing.assert_allclose(res.moment, [shoulder, elbow], rtol=1e-14)
    np.testing.assert_allclose(res.force[0], [0.0, 3.5 * g + 50], rtol=1e-14)
    df = res.to_dataframe()
    assert list(df["joint"]) == ["upper", "fore"] and df["f"].iloc[0] == pytest.approx(3.5 * g + 50)
    assert res.force_direction_deg[0] == pytest.approx(90.0)


def test_work_energy_balance_over_a_simulated_motion():
    # Σ M_i (ω_i − ω_parent) is the power of the joint moments; on a fixed base it equals dE/dt.
    tree = chain(3)
    t = np.linspace(0, 1, 4001)
    theta = np.column_stack([np.sin(2 * t) - 1.0, 0.5 * np.cos(3 * t), t**2 - 0.5])
    omega = np.column_stack([2 * np.cos(2 * t), -1.5 * np.sin(3 * t), 2 * t])
    alpha = np.column_stack([-4 * np.sin(2 * t), -4.5 * np.cos(3 * t), 2 * np.ones_like(t)])
    res = manikin.inverse_dynamics(tree, theta, omega, alpha)
    rel = omega - np.column_stack([np.zeros_like(t), omega[:, :-1]])
    power = (res.moment * rel).sum(axis=1)
    k = tree.kinematics(theta, omega)
    m = tree.masses
    inertia = np.array([s.inertia for s in tree.segments])
    energy = (
        0.5 * (m * (k.com_velocity**2).sum(-1)).sum(1)
        + 0.5 * (inertia * omega**2).sum(1)
        + 9.81 * (m * k.com[..., 1]).sum(1)
    )
    work = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(t))])
    assert np.max(np.abs(work - (energy - energy[0]))) < 1e-5 * np.max(np.abs(energy - energy[0]))


def test_static_pose_inverse_dynamics_equals_statics_and_shift_invariance():
    tree = chain(4)
    q = rng.uniform(-3, 3, 4)
    a = manikin.inverse_dynamics(tree, q, np.zeros(4), np.zeros(4))
    b = manikin.statics(tree, q)
    np.testing.assert_array_equal(a.moment, b.moment)
    shifted = manikin.PlanarChain(list(tree.segments), base=(5.0, 1.0))
    np.testing.assert_allclose(manikin.statics(shifted, q).moment, b.moment, rtol=1e-12, atol=1e-12)


def test_agrees_with_pinocchio_rnea_on_random_states():
    pin = pytest.importorskip("pinocchio")
    n, g = 5, 9.81
    tree = chain(n)
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, -g, 0.0]), np.zeros(3))
    parent, placement = 0, pin.SE3(np.eye(3), np.array([0.2, 1.0, 0.0]))
    for i, s in enumerate(tree.segments):
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"j{i}")
        inertia = np.diag([1e-3, 1e-3, s.inertia])
        model.appendBodyToJoint(
            jid, pin.Inertia(s.mass, np.array([s.com * s.length, 0.0, 0.0]), inertia), pin.SE3.Identity()
        )
        parent, placement = jid, pin.SE3(np.eye(3), np.array([s.length, 0.0, 0.0]))
    data = model.createData()
    worst = 0.0
    for _ in range(200):
        theta, omega, alpha = (rng.uniform(-s, s, n) for s in (np.pi, 5.0, 20.0))
        rel = lambda x: np.diff(np.concatenate([[0.0], x]))  # noqa: E731 - absolute → relative joint values
        tau = pin.rnea(model, data, rel(theta), rel(omega), rel(alpha))
        ours = manikin.inverse_dynamics(tree, theta, omega, alpha, gravity=g)

        # data.f[j] is the force the parent exerts through joint j, in joint j's frame: rotate it by θ_j.
        local = np.array([data.f[i + 1].linear[:2] for i in range(n)])
        c, s_ = np.cos(theta), np.sin(theta)
        forces = np.column_stack([c * local[:, 0] - s_ * local[:, 1], s_ * local[:, 0] + c * local[:, 1]])
        scale = max(np.abs(tau).max(), np.abs(forces).max())
        worst = max(worst, np.abs(ours.moment - tau).max() / scale, np.abs(ours.force - forces).max() / scale)
    print(f"worst relative difference to Pinocchio over 200 states: {worst:.2e}")
    assert worst < 1e-9, worst


@pytest.mark.parametrize(
    "kwargs, error, message",
    [
        ({"omega": np.zeros(2)}, ValueError, "omega has shape"),
        ({"alpha": [0, math.nan, 0]}, ValueError, r"alpha\[1\] is nan"),
        ({"gravity": -9.81}, ValueError, "gravity is -9.81"),
        (
            {"external": [manikin.ExternalForce("nope", (0, 0), (1, 0))]},
            ValueError,
            "no segment named 'nope'",
        ),
        (
            {"external": [manikin.ExternalForce(7, (0, 0), (1, 0))]},
            ValueError,
            "segment index 7 is out of range",
        ),
        (
            {"external": [manikin.ExternalForce(0, (0, 0, 0), (1, 0))]},
            ValueError,
            r"external\[0\]\.point has shape",
        ),
        (
            {"external": [manikin.ExternalForce(0, (0, 0), (math.inf, 0))]},
            ValueError,
            r"external\[0\]\.force\[0, 0\] is inf",
        ),
        ({"external": [(0, (0, 0), (1, 0))]}, TypeError, "must be a manikin.ExternalForce"),
    ],
)
def test_bad_dynamics_input(kwargs, error, message):
    args = {"theta": np.zeros(3), "omega": np.zeros(3), "alpha": np.zeros(3)}
    args.update({k: v for k, v in kwargs.items() if k in args})
    rest = {k: v for k, v in kwargs.items() if k not in args}
    with pytest.raises(error, match=message):
        manikin.inverse_dynamics(chain(3), args["theta"], args["omega"], args["alpha"], **rest)


def test_segments_without_gyration_work_for_statics_only():
    body = manikin.anthropometry.segments("dendamrongvit2002")
    arm = manikin.PlanarChain([body["upper_arm"], body["forearm"]])
    assert manikin.statics(arm, [-1.0, 0.0]).moment.shape == (2,)
    with pytest.raises(ValueError, match="no radius of gyration"):
        manikin.inverse_dynamics(arm, [-1.0, 0.0], [0.0, 0.0], [1.0, 0.0])


@pytest.mark.parametrize("state", range(5))
def test_double_pendulum_by_hand(state):
    # Closed-form joint moments of a two-link chain on a still base in absolute angles (Newton–Euler written
    # out by hand; u_i × n_j = cos(θ_j − θ_i), u_i × u_j = sin(θ_j − θ_i)).
    m1, L1, c1, k1, m2, L2, c2, k2, g = 2.0, 0.9, 0.45, 0.3, 1.2, 0.7, 0.4, 0.28, 9.81
    chain = manikin.PlanarChain([manikin.Segment("a", L1, m1, c1, k1), manikin.Segment("b", L2, m2, c2, k2)])
    q, w, a = (rng.uniform(-s, s, 2) for s in (np.pi, 4.0, 15.0))
    r1, r2 = c1 * L1, c2 * L2
    I1, I2 = m1 * (k1 * L1) ** 2, m2 * (k2 * L2) ** 2
    d = q[1] - q[0]
    M2 = (
        (I2 + m2 * r2**2) * a[1]
        + m2 * r2 * L1 * (a[0] * np.cos(d) + w[0] ** 2 * np.sin(d))
        + m2 * g * r2 * np.cos(q[1])
    )
    u1_x_aC2 = L1 * a[0] + r2 * a[1] * np.cos(d) - r2 * w[1] ** 2 * np.sin(d)
    M1 = (I1 + m1 * r1**2) * a[0] + m1 * g * r1 * np.cos(q[0]) + M2 + m2 * L1 * (u1_x_aC2 + g * np.cos(q[0]))
    res = manikin.inverse_dynamics(chain, q, w, a, gravity=g)
    np.testing.assert_allclose(res.moment, [M1, M2], rtol=1e-12, atol=1e-12)


def test_thesis_elbow_example_falls_out_of_the_general_pass():
    # Dendamrongvit (2002) §3.5: forearm 0.253 m, 14.06 N, COM 0.39 of its length from the elbow, 30° from the
    # horizontal, 100 N on the hand along the thesis's +x (towards the body). The thesis prints −11.43 N·m;
    # its formula gives −11.45. The thesis's segments point (−cos Q, sin Q) (facing −x): in manikin's frame
    # (facing +x) the forearm is at θ = 30° and the load is (−100, 0) N.
    g = 9.81
    forearm = manikin.Segment("forearm", 0.253, 14.06 / g, 0.39)
    chain = manikin.PlanarChain([forearm])
    hand = chain.joint_positions_deg([30.0])[-1]
    r = manikin.statics(
        chain, np.deg2rad([30.0]), external=[manikin.ExternalForce(0, hand, (-100.0, 0.0))], gravity=g
    )
    printed_formula = 14.06 * 0.39 * 0.253 * math.cos(math.radians(30)) - 100 * 0.253 * math.sin(
        math.radians(30)
    )
    assert r.moment[0] == pytest.approx(printed_formula, rel=1e-12)
    assert r.moment[0] == pytest.approx(-11.45, abs=0.005)
