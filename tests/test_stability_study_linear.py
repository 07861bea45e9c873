"""``critical_speed`` as a study response with ``stability.method: linear``.

The study's responses must be the linear critical speeds that :mod:`railsim_cli.stability.linear`
computes for the same resolved scenarios (the runner adds nothing to them), every run records
its critical mode, and a rerun simulates nothing.
"""

from __future__ import annotations

import json

import pandas as pd
import yaml
import pytest

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def test_linear_critical_speed_as_a_study_response(tmp_path):
    from railsim_cli.runner import run_study
    from railsim_cli.stability import linear as LN
    from railsim_cli.stability.settings import parse_settings
    from railsim_cli.study import load_study

    data = {
        "name": "stab_linear_tiny",
        "scenario": {"vehicle": "eaos_seed003_loaded", "track": "straight",
                     "contact": {"model": "conical", "conicity": 0.18},
                     "stability": {"method": "linear", "speed_min": 10, "speed_max": 60,
                                   "linear_sweep_step": 5, "linear_tolerance": 0.05}},
        "design": {"type": "full"},
        "factors": [{"key": "A", "label": "equivalent conicity (conical contact)", "set": ["contact.conicity"],
                     "low": 0.10, "high": 0.25}],
        "responses": ["critical_speed"],
        "run": {"jobs": 1},
    }
    study = load_study(data=data, base_dir=tmp_path)
    out = tmp_path / "res"
    first = run_study(study, out, progress=False)
    assert first.ran == 2 and first.counts["completed"] == 2
    table = pd.read_csv(out / "responses.csv").set_index("run_id")
    speeds = {}
    for folder in sorted((out / "runs").iterdir()):
        summary = json.loads((folder / "summary.json").read_text())
        scen = yaml.safe_load((folder / "scenario.yaml").read_text())
        settings = parse_settings(scen["stability"])
        direct = LN.critical_speed(LN.wagon_system(scen), settings["speed_min"], settings["speed_max"],
                                   step=settings["linear_sweep_step"], tolerance=settings["linear_tolerance"],
                                   keep_sweep=False)
        assert summary["stability_method"] == "linear" and summary["critical_speed_bound"] == direct["bound"]
        assert summary["critical_speed"] == pytest.approx(direct["critical_speed"], abs=1e-9)
        assert table.loc[folder.name, "critical_speed"] == pytest.approx(summary["critical_speed"], rel=1e-6)
        assert summary["critical_mode_frequency"] > 0.0 and (folder / "linear.json").is_file()
        speeds[scen["contact"]["conicity"]] = summary["critical_speed"]
    # a lower conicity gives the higher linear critical speed (the kinematic frequency V/lambda grows
    # with sqrt(gamma), so a given mode frequency is reached at a lower speed); the two levels are
    # apart by far more than the 0.05 m/s bisection tolerance
    assert speeds[0.10] > speeds[0.25] + 1.0
    again = run_study(load_study(data=data, base_dir=tmp_path), out, progress=False)
    assert again.ran == 0 and again.skipped == 2


def test_linear_method_rejects_a_curve_radius(tmp_path):
    """stability.radius builds the curve of the transient methods; the linear method (straight track only)
    must refuse it rather than silently return the straight-track speed."""
    from railsim_cli.errors import InputError
    from railsim_cli.sim.scenario import load_scenario
    from railsim_cli.stability.study import critical_speed_run

    scen = load_scenario("stability_eaos_loaded_straight", ["contact.model=conical"])
    scen["stability"] = {"method": "linear", "radius": 2000}
    with pytest.raises(InputError, match="straight track only") as err:
        critical_speed_run(scen, tmp_path / "run", scenario_file="study.yaml")
    assert err.value.key_path == "stability.radius"
