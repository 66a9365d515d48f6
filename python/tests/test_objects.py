"""skyward.Aircraft and skyward.Scenario: documents edited as dicts, validated on use with the
CLI's messages, accepted in place of a path; parameter sweeps without writing files."""

import numpy as np
import pytest

import skyward


def test_aircraft_weight_sweep_equals_the_cli_weight_flag(cli_json):
    """Editing the aircraft's weight in memory is the CLI's --weight-lb on the bundled file."""
    a = skyward.Aircraft.from_path("f15-stol-simple")
    assert a.kind == "aircraft" and a["reference"]["weight_lb"] == 35000.0
    ps = []
    for w in (30000.0, 35000.0, 45000.0):
        a["reference"]["weight_lb"] = w
        p = skyward.perf.point(aircraft=a, mach=0.9, alt_ft=30000, power="mil")
        code, j, _ = cli_json("perf", "point", "--mach", 0.9, "--alt-ft", 30000, "--power", "mil",
                              "--weight-lb", w)
        assert code == 0 and p == j, w
        ps.append(p["ps_fps"]["1"])
    # Heavier: less excess power (P_s = (T − D)·V/W with D growing with W).
    assert ps[0] > ps[1] > ps[2]
    # The unedited file is not changed by the sweep.
    assert skyward.Aircraft.from_path("f15-stol-simple")["reference"]["weight_lb"] == 35000.0


def test_aircraft_edits_are_validated_with_the_cli_message():
    a = skyward.Aircraft.from_path("f15-stol-simple")
    a["reference"]["wing_area_ft3"] = 608.0
    with pytest.raises(skyward.DataError) as e:
        a.validate()
    assert "<toml>:" in str(e.value) and "wing_area_ft3" in str(e.value)
    with pytest.raises(skyward.DataError) as e:
        skyward.perf.point(aircraft=a, mach=0.9, alt_ft=30000, power="mil")
    assert "wing_area_ft3" in str(e.value)
    b = skyward.Aircraft.from_toml(skyward.Aircraft.from_path("b707-320b").to_toml())
    b.validate()
    with pytest.raises(skyward.DataError) as e:
        skyward.perf.point(aircraft=b, mach=0.8, alt_ft=30000, power="mil")
    assert "point-performance" in str(e.value)


def test_nav_scenario_sweep_without_files(root, cli_json, tmp_path):
    path = root / "examples" / "nav" / "test-1a.toml"
    s = skyward.Scenario.from_path(path)
    assert s.kind == "nav" and s.base_dir == str(path.parent)
    ata0 = s["waypoint"]["assigned_time_s"]
    results = {}
    for delay_s in (0.0, 40.0):
        s["waypoint"]["assigned_time_s"] = ata0 + delay_s
        summary, history = skyward.nav.run(s)
        assert summary["ata_s"] == ata0 + delay_s
        assert abs(summary["arrival_error_s"]) < 1.0
        results[delay_s] = summary
    # The one written back to a file and flown by the CLI gives the same figures.
    f = tmp_path / "sweep.toml"
    s2 = s.copy()
    s2["aircraft"]["file"] = str(root / "data" / "aircraft" / "b707-320b.toml")
    f.write_text(s2.to_toml())
    code, j, _ = cli_json("nav", "run", f)
    assert code == 0 and j == results[40.0]
    s["controller"]["no_such_field"] = 1
    with pytest.raises(skyward.DataError) as e:
        s.validate()
    assert "no_such_field" in str(e.value)


def test_engagement_sweep_without_files(root, cli_json):
    base = skyward.Scenario.from_path(root / "examples" / "combat" / "offensive.toml")
    assert base.kind == "engagement"
    base["run"]["t_end_s"] = 30.0
    starts = {}
    for x_ft in (4000.0, 8000.0):
        e = base.copy()
        e["target"]["initial"]["x_ft"] = x_ft
        summary, history = skyward.combat.run(e)
        starts[x_ft] = history["range_ft"][0]
        # The first sample's range is the start geometry's: hypot(x, 1000 ft) at equal altitudes.
        assert history["range_ft"][0] == pytest.approx(np.hypot(x_ft, 1000.0), rel=1e-12)
        assert summary["duration_s"] == 30.0
    b = skyward.combat.batch(base, runs=4, seed=1)
    assert b["requested_runs"] == 4 and b["completed_runs"] + b["failed_runs"] == 4
    base["run"]["dt_s"] = -1.0
    with pytest.raises(skyward.DataError) as e:
        skyward.combat.run(base)
    assert "dt_s" in str(e.value)


def test_documents_round_trip_as_dicts(root):
    s = skyward.Scenario.from_path(root / "examples" / "nesc" / "case-01.toml")
    assert s.kind == "nesc"
    d = s.to_dict()
    d["run"]["duration_s"] = 1.0
    assert s["run"]["duration_s"] != 1.0  # to_dict is a copy
    t = skyward.Scenario.from_dict(d, base_dir=s.base_dir)
    report, history = skyward.nesc.run(t)
    assert report["completed"] and history["time"][-1] == pytest.approx(1.0)
    assert skyward.Scenario.from_toml(s.to_toml(), base_dir=s.base_dir) == s


def test_an_edited_aircraft_flies_inline_in_a_scenario(root, cli_json, tmp_path):
    """Scenario.with_aircraft puts an Aircraft inline: the bundled aircraft inline flies the
    file's flight bit for bit, and an edited one equals the CLI flying the same edit from a
    file (and differs from the bundled one)."""
    path = root / "examples" / "b707" / "cruise-descent.toml"
    s = skyward.Scenario.from_path(path)
    s["duration_s"] = 120.0
    a = skyward.Aircraft.from_path("b707-320b")
    base_summary, base_history = skyward.b707.fly(s)
    inline_summary, inline_history = skyward.b707.fly(s.with_aircraft(a))
    assert inline_summary == base_summary
    assert all(np.array_equal(base_history[k], inline_history[k]) for k in base_history)
    # Edit: 10 % less static thrust per engine (maximum and idle), flown inline and by the CLI
    # from a file.
    a["engines"]["max_thrust"]["thrust_static_sl_lbf"] *= 0.9
    a["engines"]["idle_thrust"]["thrust_static_sl_lbf"] *= 0.9
    edited = s.with_aircraft(a)
    summary, _ = skyward.b707.fly(edited)
    f_ac = tmp_path / "b707-less-thrust.toml"
    f_ac.write_text(a.to_toml())
    s_file = s.copy()
    s_file["aircraft"]["file"] = str(f_ac)
    f = tmp_path / "fly.toml"
    f.write_text(s_file.to_toml())
    code, j, err = cli_json("b707", "fly", f)
    assert code == 0, err
    assert j == summary
    assert summary != base_summary
    # A bad inline field is named where it stands.
    a["engines"]["max_thrust"]["no_such_field"] = 1.0
    with pytest.raises(skyward.DataError) as e:
        skyward.b707.fly(s.with_aircraft(a))
    assert "[aircraft.data]" in str(e.value) and "no_such_field" in str(e.value)


def test_an_edited_fighter_flies_inline_in_an_engagement(root):
    base = skyward.Scenario.from_path(root / "examples" / "combat" / "offensive.toml")
    base["run"]["t_end_s"] = 20.0
    fighter = skyward.Aircraft.from_path("generic-fighter")
    ref, ref_h = skyward.combat.run(base)
    inline, inline_h = skyward.combat.run(base.with_aircraft(fighter))
    assert inline == ref
    assert np.array_equal(ref_h["range_ft"], inline_h["range_ft"])
    both = base.with_aircraft(fighter, side="target")
    assert "aircraft" not in both["target"] and both["attacker"]["aircraft"] == "generic-fighter"
    with pytest.raises(ValueError):
        base.with_aircraft(fighter, side="wingman")


def test_trim_takes_an_aircraft_edited_in_memory(cli_json, tmp_path):
    """b707.trim(aircraft=Aircraft): the bundled aircraft in memory trims as the bundled name;
    an edited engine equals the CLI trimming the same edit from a file, and with 10 % less
    static thrust the same level-flight thrust (= drag at γ = 0) needs more throttle."""
    a = skyward.Aircraft.from_path("b707-320b")
    ref = skyward.b707.trim(alt_ft=30000, mach=0.8)
    assert skyward.b707.trim(alt_ft=30000, mach=0.8, aircraft=a) == ref
    a["engines"]["max_thrust"]["thrust_static_sl_lbf"] *= 0.9
    edited = skyward.b707.trim(alt_ft=30000, mach=0.8, aircraft=a)
    f = tmp_path / "b707-edited.toml"
    f.write_text(a.to_toml())
    code, j, err = cli_json("b707", "trim", "--alt-ft", 30000, "--mach", 0.8, "--aircraft", f)
    assert code == 0, err
    assert j == edited
    # Same drag, less thrust available: a higher throttle setting for the same thrust.
    assert edited["thrust_lbf"] == pytest.approx(ref["thrust_lbf"], rel=1e-6)
    assert edited["throttle"] > ref["throttle"]
