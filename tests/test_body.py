import math
import pickle

import pytest

import manikin


def test_segment_fields_and_inertia():
    s = manikin.Segment("thigh", 0.4, 8, 0.43, 0.323)
    assert s.mass == 8.0 and isinstance(s.mass, float)
    assert s.com_distance == pytest.approx(0.172)
    assert s.inertia == pytest.approx(8 * (0.323 * 0.4) ** 2, rel=1e-15)
    assert s.inertia_proximal == pytest.approx(s.inertia + 8 * 0.172**2, rel=1e-15)
    assert s.scaled(length=0.5).length == 0.5 and s.scaled(length=0.5).com == 0.43


def test_segment_is_picklable_and_comparable():
    s = manikin.Segment("a", 1.0, 2.0, 0.5, 0.3)
    assert pickle.loads(pickle.dumps(s)) == s


@pytest.mark.parametrize(
    "args, message",
    [
        (("a", -1.0, 1.0, 0.5), "segment 'a': length is -1; it must be > 0"),
        (("a", 0.0, 1.0, 0.5), "segment 'a': length is 0; it must be > 0"),
        (("a", 1.0, 0.0, 0.5), "segment 'a': mass is 0; it must be > 0"),
        (("a", 1.0, -2.0, 0.5), "segment 'a': mass is -2; it must be > 0"),
        (("a", 1.0, 1.0, 1.01), "segment 'a': com is 1.01; it must be in [0, 1]"),
        (("a", 1.0, 1.0, -0.1), "segment 'a': com is -0.1; it must be in [0, 1]"),
        (("a", math.nan, 1.0, 0.5), "segment 'a': length is nan; it must be finite"),
        (("a", 1.0, math.inf, 0.5), "segment 'a': mass is inf; it must be finite"),
        (("a", 1.0, 1.0, 0.5, 0.0), "segment 'a': gyration is 0; it must be > 0"),
        (("a", 1.0, 1.0, 0.5, math.nan), "segment 'a': gyration is nan; it must be finite"),
        (("", 1.0, 1.0, 0.5), "segment name is empty"),
        (
            ("a\x00b", 1.0, 1.0, 0.5),
            "segment name contains the control character \\x00; names must be printable text",
        ),
    ],
)
def test_segment_bad_values(args, message):
    with pytest.raises(ValueError) as info:
        manikin.Segment(*args)
    assert str(info.value) == message
    assert isinstance(info.value, manikin.InvalidArgumentError)


@pytest.mark.parametrize(
    "args", [("a", "1", 1.0, 0.5), ("a", 1.0, True, 0.5), (3, 1.0, 1.0, 0.5), ("a", 1.0, 1.0, None)]
)
def test_segment_bad_types(args):
    with pytest.raises(TypeError):
        manikin.Segment(*args)


def test_inertia_without_gyration_is_a_clear_error():
    s = manikin.Segment("torso", 0.5, 40.0, 0.38)
    with pytest.raises(ValueError, match="no radius of gyration"):
        _ = s.inertia
