import math

import numpy as np
import pytest

import manikin

rng = np.random.default_rng(2026)


def chain3(base=(0.1, -0.2)):
    return manikin.PlanarChain(
        [
            manikin.Segment("a", 1.0, 2.0, 0.5, 0.3),
            manikin.Segment("b", 0.5, 1.0, 0.25),
            manikin.Segment("c", 0.3, 0.5, 0.4),
        ],
        base=base,
    )


def tree5():
    s = [
        manikin.Segment("torso", 0.5, 30.0, 0.4),
        manikin.Segment("arm_r", 0.3, 2.0, 0.45),
        manikin.Segment("arm_l", 0.3, 2.0, 0.45),
        manikin.Segment("forearm_r", 0.25, 1.5, 0.43),
        manikin.Segment("head", 0.25, 5.0, 0.5),
    ]
    return manikin.PlanarTree(
        s, [None, "torso", 0, "arm_r", "torso"], base=(0, 1), attach=[1, 0.9, 0.9, 1, 1]
    )


def test_hand_solved_chain():
    chain = chain3()
    theta = [math.pi / 2, 0.0, -math.pi / 4]
    r = 0.3 / math.sqrt(2)
    expected = np.array([[0.1, -0.2], [0.1, 0.8], [0.6, 0.8], [0.6 + r, 0.8 - r]])
    np.testing.assert_allclose(chain.joint_positions(theta), expected, atol=1e-15)
    np.testing.assert_allclose(chain.joint_positions_deg([90, 0, -45]), expected, atol=1e-15)
    com = chain.com_positions(theta)
    np.testing.assert_allclose(com, [[0.1, 0.3], [0.225, 0.8], [0.6 + 0.4 * r, 0.8 - 0.4 * r]], atol=1e-15)


def test_whole_chain_com_against_an_independent_sum():
    chain = chain3()
    theta = rng.uniform(-np.pi, np.pi, size=(50, 3))
    # independent: positions rebuilt with cumulative sums in numpy
    L = np.array([1.0, 0.5, 0.3])
    c = np.array([0.5, 0.25, 0.4])
    m = np.array([2.0, 1.0, 0.5])
    u = np.stack([np.cos(theta), np.sin(theta)], axis=-1)  # (T, N, 2)
    proximal = np.array([0.1, -0.2]) + np.concatenate(
        [np.zeros((50, 1, 2)), np.cumsum(L[:, None] * u, axis=1)[:, :-1]], axis=1
    )
    com = proximal + (c * L)[:, None] * u
    expected = (m[:, None] * com).sum(axis=1) / m.sum()
    np.testing.assert_allclose(chain.com(theta), expected, atol=1e-14)
    np.testing.assert_allclose(chain.com_positions(theta), com, atol=1e-14)


def test_tree_attachment():
    tree = tree5()
    k = tree.kinematics(np.deg2rad([90, -90, -60, 0, 90]))
    np.testing.assert_allclose(k.proximal[1], [0, 1.45], atol=1e-15)
    np.testing.assert_allclose(k.proximal[2], [0, 1.45], atol=1e-15)
    np.testing.assert_allclose(k.proximal[3], k.distal[1], atol=1e-15)
    np.testing.assert_allclose(k.proximal[4], [0, 1.5], atol=1e-15)
    assert tree.path("forearm_r") == [0, 1, 3]
    assert tree.parents == (-1, 0, 0, 1, 0)


@pytest.mark.parametrize("make", [chain3, tree5])
def test_velocities_and_accelerations_against_finite_differences(make):
    tree = make()
    n = len(tree)
    q, w, a = (rng.uniform(-s, s, n) for s in (np.pi, 3.0, 10.0))
    vb, ab = np.array([0.3, -0.1]), np.array([-0.2, 0.5])
    k = tree.kinematics(q, w, a, base_velocity=vb, base_acceleration=ab)
    h = 1e-5

    def state(t):
        # the base moves too: shift the positions by its displacement
        kt = tree.kinematics(q + w * t + 0.5 * a * t * t, w + a * t, base_velocity=vb + ab * t)
        shift = vb * t + 0.5 * ab * t * t
        return kt, shift

    (kp, sp), (km, sm) = state(h), state(-h)
    for pos, vel in (
        ("distal", "distal_velocity"),
        ("com", "com_velocity"),
        ("com_total", "com_total_velocity"),
    ):
        fd = ((getattr(kp, pos) + sp) - (getattr(km, pos) + sm)) / (2 * h)
        np.testing.assert_allclose(getattr(k, vel), fd, atol=1e-8)
    for vel, acc in (
        ("distal_velocity", "distal_acceleration"),
        ("com_velocity", "com_acceleration"),
        ("com_total_velocity", "com_total_acceleration"),
    ):
        fd = (getattr(kp, vel) - getattr(km, vel)) / (2 * h)
        np.testing.assert_allclose(getattr(k, acc), fd, atol=1e-6)


@pytest.mark.parametrize("make", [chain3, tree5])
def test_jacobians_against_finite_differences(make):
    tree = make()
    n = len(tree)
    q = rng.uniform(-np.pi, np.pi, n)
    h = 1e-6
    for seg in range(n):
        for fraction in (0.0, tree.segments[seg].com, 1.0, 1.3):
            J = tree.jacobian(q, seg, fraction)
            fd = np.empty((2, n))
            for j in range(n):
                e = np.zeros(n)
                e[j] = h
                p = [tree.kinematics(q + s * e) for s in (1, -1)]
                point = [kk.proximal[seg] + fraction * (kk.distal[seg] - kk.proximal[seg]) for kk in p]
                fd[:, j] = (point[0] - point[1]) / (2 * h)
            np.testing.assert_allclose(J, fd, atol=1e-8)
    Jc = tree.com_jacobian(q)
    fd = np.column_stack(
        [(tree.com(q + h * np.eye(n)[j]) - tree.com(q - h * np.eye(n)[j])) / (2 * h) for j in range(n)]
    )
    np.testing.assert_allclose(Jc, fd, atol=1e-8)


def test_batched_shapes_match_single_frames():
    chain = chain3()
    theta = rng.uniform(-3, 3, (6, 3))
    omega = rng.uniform(-3, 3, (6, 3))
    alpha = rng.uniform(-3, 3, (6, 3))
    k = chain.kinematics(theta, omega, alpha)
    assert (
        k.distal.shape == (6, 3, 2)
        and k.com_total.shape == (6, 2)
        and k.com_total_acceleration.shape == (6, 2)
    )
    assert chain.joint_positions(theta).shape == (6, 4, 2)
    assert chain.joint_velocities(theta, omega).shape == (6, 4, 2)
    assert chain.joint_accelerations(theta, omega, alpha).shape == (6, 4, 2)
    assert chain.jacobian(theta, "c").shape == (6, 2, 3)
    for t in range(6):
        kt = chain.kinematics(theta[t], omega[t], alpha[t])
        np.testing.assert_array_equal(kt.distal_acceleration, k.distal_acceleration[t])
        np.testing.assert_array_equal(chain.jacobian(theta[t], 2), chain.jacobian(theta, 2)[t])
    # J ω is the velocity of the point
    v = np.einsum("tij,tj->ti", chain.jacobian(theta, "c"), omega)
    np.testing.assert_allclose(v, k.distal_velocity[:, -1], atol=1e-13)
    # degrees at the edge
    kd = chain.kinematics_deg(np.rad2deg(theta), np.rad2deg(omega), np.rad2deg(alpha))
    np.testing.assert_allclose(kd.com_acceleration, k.com_acceleration, atol=1e-12)
    # integer and non-contiguous inputs are accepted
    np.testing.assert_allclose(
        chain.joint_positions(np.array([1, 0, 0])), chain.joint_positions([1.0, 0.0, 0.0])
    )
    wide = rng.uniform(-3, 3, (6, 6))
    np.testing.assert_array_equal(
        chain.joint_positions(wide[:, ::2]), chain.joint_positions(wide[:, ::2].copy())
    )
    assert chain.kinematics(np.empty((0, 3))).distal.shape == (0, 3, 2)


@pytest.mark.parametrize(
    "call, error, message",
    [
        (lambda c: c.kinematics([0, 0]), ValueError, r"theta has shape \(2,\); expected \(3,\) or \(T, 3\)"),
        (lambda c: c.kinematics(np.zeros((2, 2, 3))), ValueError, r"theta has shape \(2, 2, 3\)"),
        (lambda c: c.kinematics([0, math.nan, 0]), ValueError, r"theta\[1\] is nan"),
        (lambda c: c.kinematics([[0, 0, 0], [0, 0, math.inf]]), ValueError, r"theta\[1, 2\] is inf"),
        (lambda c: c.kinematics(["a", "b", "c"]), TypeError, "theta must be an array of real numbers"),
        (lambda c: c.kinematics([True, False, True]), TypeError, "dtype bool"),
        (lambda c: c.kinematics([1j, 0, 0]), TypeError, "dtype complex"),
        (lambda c: c.kinematics([0, 0, 0], [0, 0]), ValueError, "omega has shape"),
        (lambda c: c.kinematics(np.zeros((4, 3)), np.zeros((3, 3))), ValueError, "omega has shape"),
        (lambda c: c.kinematics([0, 0, 0], None, [0, 0, 0]), ValueError, "alpha needs omega"),
        (
            lambda c: c.kinematics([0, 0, 0], [0, 0, 0], base_velocity=[1, 2, 3]),
            ValueError,
            "base_velocity has shape",
        ),
        (lambda c: c.jacobian([0, 0, 0], "z"), ValueError, "no segment named 'z'; the segments are: a, b, c"),
        (lambda c: c.jacobian([0, 0, 0], 3), ValueError, r"segment index 3 is out of range \[0, 3\)"),
        (lambda c: c.jacobian([0, 0, 0], 0, math.nan), ValueError, "fraction is nan"),
    ],
)
def test_bad_kinematics_input(call, error, message):
    with pytest.raises(error, match=message):
        call(chain3())


@pytest.mark.parametrize(
    "build, error, message",
    [
        (lambda s: manikin.PlanarTree(s, [0, 0]), ValueError, r"parents\[0\] is 0"),
        (lambda s: manikin.PlanarTree(s, [None]), ValueError, "parents has 1 entries for 2 segments"),
        (lambda s: manikin.PlanarTree(s, [None, "x"]), ValueError, r"parents\[1\] is 'x'"),
        (lambda s: manikin.PlanarTree(s, [None, 0], attach=[1, 2]), ValueError, r"attach\[1\] is 2"),
        (lambda s: manikin.PlanarTree(s, [None, 0], base=(0, math.nan)), ValueError, r"base\[1\] is nan"),
        (lambda s: manikin.PlanarTree(s, [None, 0], base=(0, 0, 0)), ValueError, "base has shape"),
        (lambda s: manikin.PlanarTree(s, [None, 1.5]), TypeError, r"parents\[1\] must be"),
        (lambda s: manikin.PlanarChain([s[0], s[0]]), ValueError, "segment name 'a' appears twice"),
        (lambda s: manikin.PlanarChain([]), ValueError, "segments is empty"),
        (lambda s: manikin.PlanarChain([s[0], "b"]), TypeError, r"segments\[1\] must be a manikin.Segment"),
    ],
)
def test_bad_trees(build, error, message):
    s = [manikin.Segment("a", 1, 1, 0.5), manikin.Segment("b", 1, 1, 0.5)]
    with pytest.raises(error, match=message):
        build(s)
