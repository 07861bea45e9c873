"""Contact tables interpolated in s along the switch panel (numba kernel on the stacked series)."""

import numpy as np
import pytest

from railsim_cli.sim.contact.geometry import nominal_offset
from railsim_cli.sim.core import contact_table as ct
from railsim_cli.sim.core.track_switch_contact import OFF_PANEL, switch_panel_lookup
from railsim_cli.sim.profiles.library import load_profile
from railsim_cli.sim.profiles.profile import LABEL_CODE
from railsim_cli.sim.track import load_track


@pytest.fixture(scope="module")
def series():
    track = load_track("turnout_60E1-190-1_9")
    wheel = load_profile("S1002", kind="wheel")
    ss = track.switch_panel.series_s
    # the sections from the toe to 3 m past it (coarse grid: a test, not a simulation)
    chosen = [i for i, s in enumerate(ss) if 0.0 <= s <= 3.0]
    stack, grid, panel_s = track.contact_table_series(wheel, indices=chosen, q_step=2e-4,
                                                      roll_range=(-0.002, 0.002))
    q0 = nominal_offset(wheel, track.rail_profile_object())
    return track, stack, grid, panel_s, q0


def _look(series, zone, s, dq=0.0):
    track, stack, grid, panel_s, q0 = series
    out = np.zeros(ct.N_FIELDS)
    tmp = np.zeros(ct.N_FIELDS)
    st = switch_panel_lookup(stack, grid, panel_s, zone, s, q0 + dq, 0.0, out, tmp)
    return st, out


def test_on_a_section_the_lookup_is_that_table(series):
    track, stack, grid, panel_s, q0 = series
    k = 5
    st, out = _look(series, 0, panel_s[k])
    ref = np.zeros(ct.N_FIELDS)
    assert ct.lookup(stack[k], grid, 0, q0, 0.0, ref) == 1 and st == 1
    np.testing.assert_allclose(out, ref)


def test_between_sections_the_fields_blend_linearly(series):
    track, stack, grid, panel_s, q0 = series
    k = 10
    a, b = np.zeros(ct.N_FIELDS), np.zeros(ct.N_FIELDS)
    ct.lookup(stack[k], grid, 1, q0 + 0.008, 0.0, a)
    ct.lookup(stack[k + 1], grid, 1, q0 + 0.008, 0.0, b)
    s = panel_s[k] + 0.3 * (panel_s[k + 1] - panel_s[k])
    st, out = _look(series, 1, s, 0.008)
    assert st == 1
    for f in (ct.F_GAP, ct.F_ANGLE, ct.F_RADIUS, ct.F_Y_RAIL):
        assert out[f] == pytest.approx(0.7 * a[f] + 0.3 * b[f], rel=1e-12, abs=1e-15)
    assert out[ct.F_LABEL] == a[ct.F_LABEL]


def test_off_the_panel(series):
    assert _look(series, 0, -5.0)[0] == OFF_PANEL
    assert _look(series, 0, 3.5)[0] == OFF_PANEL  # past the last section of this series


def _rigid(series, s, dq):
    """The carrying point at (s, q0 + dq): the zone with the smaller gap (rigid contact)."""
    best = None
    for zone in range(ct.N_ZONES):
        st, c = _look(series, zone, s, dq)
        if st == 1 and (best is None or c[ct.F_GAP] < best[ct.F_GAP]):
            best = c
    return best


def _max_flange_angle(series, s):
    """Largest contact angle of the carrying point over lateral shifts 0 ... 16 mm (the flange
    angle the wheel meets before it climbs: Nadal's beta)."""
    best = 0.0
    for dq in np.arange(0.0, 0.016, 2e-4):
        c = _rigid(series, s, dq)
        if c is not None:
            best = max(best, c[ct.F_ANGLE])
    return best


def test_along_s_the_flange_meets_the_tip_and_the_tread_transfers(series):
    stock, switch = LABEL_CODE["stock"], LABEL_CODE["switch"]
    s_last = series[3][-1]  # last section of this series (2.975 m)
    # the centred wheel's tread stays on the stock rail while the blade is lowered and moves to the
    # switch rail once the blade reaches the stock rail's height (2.6 m)
    for s in (0.0, 0.5, 1.0, 2.0):
        assert _rigid(series, s, 0.0)[ct.F_LABEL] == stock
    for s in (2.6, s_last):
        assert _rigid(series, s, 0.0)[ct.F_LABEL] == switch
    # the flange: on the stock rail at the toe (60E1 gauge face, ~70 deg); on the thin, lowered tip
    # a flatter flank (lower Nadal limit); back to ~70 deg once the blade has grown
    a_toe, a_tip, a_full = (_max_flange_angle(series, s) for s in (0.0, 0.4, s_last))
    assert a_toe > 1.2 and a_full > 1.2
    assert a_tip < a_toe - 0.1
    c = _rigid(series, 0.4, 0.010)
    assert c[ct.F_LABEL] == switch and c[ct.F_ANGLE] > 0.9  # flange contact on the blade
