"""The revised NIOSH lifting equation (manikin.ergonomics.lifting_equation) against the multiplier tables
the Applications Manual prints (DHHS (NIOSH) Pub. 94-110, Tables 1-5), and the multi-task procedure
against its formula written out here. The printed tables are read from public copies of the manual's
worksheet and tables (docs/ergonomics.md, "Provenance"); each value is compared to the precision printed."""

import math

import pytest

import manikin.ergonomics as me
import manikin.posture as mp

# Tables 1-4 as printed (metric: cm; U.S.: in), two decimals.
HM_CM = {25: 1.00, 28: .89, 30: .83, 32: .78, 34: .74, 36: .69, 38: .66, 40: .63, 42: .60, 44: .57, 46: .54,
         48: .52, 50: .50, 52: .48, 54: .46, 56: .45, 58: .43, 60: .42, 63: .40, 64: .00}
HM_IN = {10: 1.00, 11: .91, 12: .83, 13: .77, 14: .71, 15: .67, 16: .63, 17: .59, 18: .56, 19: .53, 20: .50,
         21: .48, 22: .46, 23: .44, 24: .42, 25: .40, 26: .00}
VM_CM = {0: .78, 10: .81, 20: .84, 30: .87, 40: .90, 50: .93, 60: .96, 70: .99, 80: .99, 90: .96, 100: .93,
         110: .90, 120: .87, 130: .84, 140: .81, 150: .78, 160: .75, 170: .72, 175: .70, 176: .00}
VM_IN = {0: .78, 5: .81, 10: .85, 15: .89, 20: .93, 25: .96, 30: 1.00, 35: .96, 40: .93, 45: .89, 50: .85,
         55: .81, 60: .78, 65: .74, 70: .70, 71: .00}
DM_CM = {25: 1.00, 40: .93, 55: .90, 70: .88, 176: .00}
DM_IN = {10: 1.00, 15: .94, 20: .91, 25: .89, 71: .00}
AM_DEG = {0: 1.00, 15: .95, 30: .90, 45: .86, 60: .81, 75: .76, 90: .71, 105: .66, 120: .62, 135: .57, 136: .00}
CM, INCH = 0.01, 0.0254
# The two cells of the printed U.S. Table 1 that are 0.01 above 10/H (0.4545, 0.4348): the equation rules.
PRINTED_DIFFERS = {("us", 22): 0.46, ("us", 23): 0.44}


def _printed(x):
    """Rounded as the manual prints: two decimals, halves up."""
    return math.floor(x * 100 + 0.5 + 1e-9) / 100


def _lift(**kw):
    base = dict(horizontal=0.25, vertical=0.75, travel=0.25)
    base.update(kw)
    return me.lifting_task(10.0, **base)


@pytest.mark.parametrize("units, length, hm, vm, dm", [("metric", CM, HM_CM, VM_CM, DM_CM),
                                                      ("us", INCH, HM_IN, VM_IN, DM_IN)])
def test_the_multipliers_are_the_manuals_tables(units, length, hm, vm, dm):
    for h, value in hm.items():
        got = me.lifting_equation(_lift(horizontal=h * length), units=units).hm
        if (units, h) in PRINTED_DIFFERS:
            assert _printed(got) == pytest.approx(value - 0.01) and got == pytest.approx(10 / h)
        else:
            assert _printed(got) == value, h
    for v, value in vm.items():
        assert _printed(me.lifting_equation(_lift(vertical=v * length), units=units).vm) == value, v
    for d, value in dm.items():
        assert _printed(me.lifting_equation(_lift(travel=d * length), units=units).dm) == value, d
    for a, value in AM_DEG.items():
        assert _printed(me.lifting_equation(_lift(asymmetry_deg=a), units=units).am) == value, a


def test_the_frequency_and_coupling_tables():
    # Table 5's first rows as the manual prints them: <=0.2 and 0.5 lifts/min, every duration and height
    printed = {0.2: (1.00, 1.00, .95, .95, .85, .85), 0.5: (.97, .97, .92, .92, .81, .81),
               0.1: (1.00, 1.00, .95, .95, .85, .85)}
    for f, row in printed.items():
        got = [me.lifting_equation(_lift(vertical=v, lifts_per_minute=f, duration=d)).fm
               for d in ("short", "moderate", "long") for v in (0.5, 0.8)]
        assert got == list(row), f
    # the cells where the table ends (0.00): low hands end sooner than high ones, longer work sooner
    for d, last_low, last_high in (("short", 12, 15), ("moderate", 10, 12), ("long", 8, 10)):
        assert me.lifting_equation(_lift(vertical=0.5, lifts_per_minute=last_low, duration=d)).fm > 0
        assert me.lifting_equation(_lift(vertical=0.5, lifts_per_minute=last_low + 1, duration=d)).fm == 0
        assert me.lifting_equation(_lift(vertical=0.8, lifts_per_minute=last_high, duration=d)).fm > 0
        assert me.lifting_equation(_lift(vertical=0.8, lifts_per_minute=last_high + 1, duration=d)).fm == 0
    # never more with more lifts or longer work; between rows the next row (smaller), or interpolated
    for v in (0.5, 0.8):
        for d in ("short", "moderate", "long"):
            fms = [me.lifting_equation(_lift(vertical=v, lifts_per_minute=f, duration=d)).fm for f in range(0, 17)]
            assert all(a >= b for a, b in zip(fms, fms[1:]))
    between = _lift(lifts_per_minute=2.5)
    assert me.lifting_equation(between).fm == me.lifting_equation(_lift(lifts_per_minute=3)).fm == 0.88
    assert me.lifting_equation(between, interpolate_frequency=True).fm == pytest.approx((0.91 + 0.88) / 2)
    # Table 7: good 1.00 / 1.00, fair 0.95 below 75 cm else 1.00, poor 0.90 / 0.90
    for coupling, low, high in (("good", 1.0, 1.0), ("fair", 0.95, 1.0), ("poor", 0.90, 0.90)):
        assert me.lifting_equation(_lift(vertical=0.5, coupling=coupling)).cm == low
        assert me.lifting_equation(_lift(vertical=0.75, coupling=coupling)).cm == high


def test_rwl_li_and_the_equations_range():
    t = me.lifting_task(12.0, horizontal=0.40, vertical=0.30, travel=0.50, asymmetry_deg=30.0, lifts_per_minute=3.0,
                        duration="moderate", coupling="fair")
    r = me.lifting_equation(t)
    by_hand = 23 * (25 / 40) * (1 - 0.003 * 45) * (0.82 + 4.5 / 50) * (1 - 0.0032 * 30) * 0.79 * 0.95
    assert r.rwl == pytest.approx(by_hand, rel=1e-12) and r.li == pytest.approx(12.0 / by_hand, rel=1e-12)
    assert r.firwl == pytest.approx(by_hand / 0.79, rel=1e-12) and r.outside == ""
    us = me.lifting_equation(t, units="us")
    by_hand_us = 51 * 0.45359237 * (10 / (40 / 2.54)) * (1 - 0.0075 * abs(30 / 2.54 - 30)) * (0.82 + 1.8 / (50 / 2.54)) \
        * (1 - 0.0032 * 30) * 0.79 * 0.95
    assert us.rwl == pytest.approx(by_hand_us, rel=1e-12) and abs(us.rwl / r.rwl - 1) < 0.05
    far = me.lifting_equation(me.lifting_task(5.0, horizontal=0.70, vertical=1.80, travel=1.9, asymmetry_deg=140,
                                              lifts_per_minute=16))
    assert far.rwl == 0 and math.isinf(far.li)
    for var in ("H 70", "V 180", "D 190", "A 140", "F 16"):
        assert var in far.outside, far.outside
    for bad, match in ((dict(vertical=-0.1), "vertical"), (dict(horizontal=float("nan")), "horizontal"),
                       (dict(duration="hours"), "duration"), (dict(coupling="ok"), "coupling"),
                       (dict(asymmetry_deg=-5), "asymmetry_deg")):
        with pytest.raises(ValueError, match=match):
            _lift(**bad)
    with pytest.raises(ValueError, match="units"):
        me.lifting_equation(t, units="imperial")
    with pytest.raises(TypeError, match="LiftingTask"):
        me.lifting_equation({"load": 1})


def test_the_composite_lifting_index_of_a_job():
    a = me.lifting_task(12.0, horizontal=0.40, vertical=0.30, travel=0.5, lifts_per_minute=3, duration="moderate")
    b = me.lifting_task(6.0, horizontal=0.30, vertical=0.80, travel=0.3, lifts_per_minute=2, duration="moderate")
    c = me.lifting_task(9.0, horizontal=0.50, vertical=1.00, travel=0.4, lifts_per_minute=1, duration="moderate")
    job = me.composite_lifting_index([b, a, c])
    single = [me.lifting_equation(t) for t in (b, a, c)]
    assert job.strwl == pytest.approx([s.rwl for s in single]) and job.firwl == pytest.approx([s.firwl for s in single])
    assert job.stli == pytest.approx([s.li for s in single])
    assert job.fili == pytest.approx([t.mass / s.firwl for t, s in zip((b, a, c), single)])
    order = sorted(range(3), key=lambda i: -job.stli[i])
    assert list(job.order) == order
    # CLI = STLI1 + FILI2 (1/FM(F1+F2) - 1/FM(F1)) + FILI3 (1/FM(F1+F2+F3) - 1/FM(F1+F2)), by hand from Table 5
    freqs, low = [3 if i == 1 else 2 if i == 0 else 1 for i in order], [i == 1 for i in order]
    moderate = {1: 0.88, 2: 0.84, 3: 0.79, 4: 0.72, 5: 0.60, 6: 0.50}  # Table 5, 1-2 h: both heights alike here
    fm = {(f, low_): v for f, v in moderate.items() for low_ in (True, False)}
    cum, any_low, cli = freqs[0], low[0], job.stli[order[0]]
    for k in (1, 2):
        before = fm[(cum, any_low)]
        cum, any_low = cum + freqs[k], any_low or low[k]
        cli += job.fili[order[k]] * (1 / fm[(cum, any_low)] - 1 / before)
    assert job.cli == pytest.approx(cli, rel=1e-12)
    assert me.composite_lifting_index([a]).cli == pytest.approx(job.stli[1])
    with pytest.raises(ValueError, match="durations"):
        me.composite_lifting_index([a, me.lifting_task(1.0, horizontal=0.3, vertical=0.8, duration="long")])
    with pytest.raises(ValueError, match="empty"):
        me.composite_lifting_index([])


def test_the_lifting_task_of_a_predicted_posture():
    body = mp.thesis_body()
    r = mp.predict(body, mp.Task(0.6, (0.0, -60.0), hand_distance=0.35))
    t = me.lifting_task_from_posture(r, travel=0.4, lifts_per_minute=1.0)
    hands = (r.hand_r + r.hand_l) / 2
    ankles = (r.distal["shank_r"] + r.ankle_l) / 2
    assert t.horizontal == pytest.approx(abs(hands[0] - ankles[0])) and t.vertical == pytest.approx(0.6)
    assert t.mass == pytest.approx(120.0 / 9.81) and t.travel == 0.4
    with pytest.raises(ValueError, match="mass="):
        me.lifting_task_from_posture(mp.predict(body, mp.Task(1.0, (30.0, 0.0))))
    assert me.lifting_task_from_posture(mp.predict(body, mp.Task(1.0, (30.0, 0.0))), mass=5.0).mass == 5.0


def test_the_lifting_mass_is_called_mass():
    """``load`` is a force in N everywhere in manikin; the lifting equation's object is a ``mass`` in kg, and the
    old ``load=`` says how to migrate."""
    assert me.lifting_task(15.0, horizontal=0.4, vertical=0.3).mass == 15.0
    with pytest.raises(TypeError, match=r"lifting_task\(load=\) is now lifting_task\(mass=\), in kg"):
        me.lifting_task(horizontal=0.4, vertical=0.3, mass=None, load=15.0)
    r = mp.predict(mp.thesis_body(), mp.Task(1.0, (0.0, -50.0)), starts=1)
    with pytest.raises(TypeError, match=r"lifting_task_from_posture\(load=\) is now"):
        me.lifting_task_from_posture(r, load=5.0)
