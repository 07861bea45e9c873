"""Within one turnout run the statics, the lift reference and the integration use one table
(code review fix): the model's plain-rail table is block 0 of the switch-panel run layout."""

import numpy as np
import pytest

from railsim_cli.sim.core import vehicle_layout as L
from railsim_cli.sim.core.contact_table import N_ZONES
from railsim_cli.sim.scenario import load_scenario
from railsim_cli.sim.track.run_setup import prepare_track_run
from railsim_cli.sim.vehicle.model import build_model

pytestmark = pytest.mark.slow


def test_statics_and_integration_share_the_switch_panel_table():
    scen = load_scenario("y25_tare_turnout190_40kmh", [])
    model = build_model(scen)
    run = prepare_track_run(model, scen)
    assert model.pair.source == "switch_panel"
    # the statics' table is the run layout's block 0 (float32 values, run grid)
    assert np.array_equal(model.tab, np.asarray(run.tab[0:N_ZONES], dtype=np.float64))
    assert np.array_equal(model.grid, run.grid[:6])
    assert np.array_equal(model.rig, run.rig)
    # h0 and the lift reference come from it: centred rigid tape height = -rigid gap at the centre
    d, origin = model.p[L.P_PC_D], model.p[L.P_PC_ORIGIN]
    assert model.p[L.P_PC_H0] == pytest.approx(-model.pair.rigid_gap(d - origin, 0.0), abs=0.0)
