"""skyward.combat.AmlEnv: the Gymnasium checker, reproducibility, and physics against the CLI's
``combat run`` and the aircraft's own tables."""

import math
import warnings

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import skyward  # noqa: E402
from skyward.combat import AmlEnv  # noqa: E402

FT = 0.3048


@pytest.fixture(scope="module")
def offensive(root):
    return root / "examples" / "combat" / "offensive.toml"


def short(root, t_end_s, **run):
    """The bundled offensive engagement as a dict, cut to ``t_end_s``."""
    e = skyward.load_toml(root / "examples" / "combat" / "offensive.toml")
    e["run"]["t_end_s"] = t_end_s
    e["run"].update(run)
    return e


def episode(env, policy, seed=None):
    obs, info = env.reset(seed=seed)
    rows = [(obs, 0.0, info)]
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs, info))
        rows.append((obs, reward, info))
        if terminated or truncated:
            return rows, terminated, truncated


def test_the_gymnasium_checker_passes(offensive):
    env = AmlEnv(offensive)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the checker's advice on unnormalised Box bounds
        check_env(env, skip_render_check=True)
    assert env.action_space.shape == (3,) and env.observation_space.shape == (34,)
    assert env.observation_names[25] == "range_m"
    # Default step: the side's nominal decision interval DTPR, 1 s = 16 steps of 1/16 s.
    assert (env.steps_per_action, env.decision_interval_s) == (16, 1.0)


def test_reset_with_a_seed_gives_the_same_episode(root):
    env = AmlEnv(short(root, 20.0))
    rng = np.random.default_rng(5)
    actions = [rng.uniform(env.action_space.low, env.action_space.high) for _ in range(20)]

    def play(seed):
        obs, _ = env.reset(seed=seed)
        out = [obs]
        for a in actions:
            obs, r, te, tr, _ = env.step(a)
            out.append(np.append(obs, r))
            if te or tr:
                break
        return np.concatenate(out)

    a, b, c = play(11), play(11), play(12)
    assert np.array_equal(a, b)
    # Another seed: the opponent's randomised decisions differ (RADIFY).
    assert not np.array_equal(a, c)
    # The first observation is the file's initial state, seed or not: 6,083 ft apart.
    obs, _ = env.reset(seed=12)
    assert obs[25] == pytest.approx(math.hypot(6000.0, 1000.0) * FT, abs=1e-9)


def test_the_tacticians_own_steps_are_combat_run_bit_for_bit(root, tmp_path, cli_json):
    import tomli_w

    path = tmp_path / "e.toml"
    path.write_text(tomli_w.dumps(short(root, 30.0)))
    code, cli, err = cli_json("combat", "run", path)
    assert code == 0, err
    env = AmlEnv(path)
    env.reset()
    truncated = False
    while not truncated:
        *_, truncated, info = env.step_tactician()
    # Every key of `combat run --json`, equal as parsed floats: 480 steps, the decisions, the
    # offensive and weapon times, the closest approach, the final states.
    assert env.summary() == cli
    assert cli["steps"] == 480 and cli["attacker"]["offensive_time_s"] > 0


def test_the_tacticians_choices_through_the_action_fly_combat_runs_trajectory(root, tmp_path, cli_json):
    # One integration step per action, the agent flying its tactician's latest choice as an
    # action, with the immediate pipeline (decided and installed in one step, so the plane the
    # action rebuilds from the velocity is the tactician's, bit for bit). The trajectory is
    # `combat run --csv`'s until the tactician repeats its previous choice exactly: combat run
    # re-installs it (a new transition), the action holds it.
    import tomli_w

    path = tmp_path / "e.toml"
    path.write_text(tomli_w.dumps(short(root, 30.0, pipeline="immediate")))
    csv = tmp_path / "e.csv"
    code, cli, err = cli_json("combat", "run", path, "--csv", csv)
    assert code == 0, err
    h = np.genfromtxt(csv, delimiter=",", names=True)
    env = AmlEnv(path, decision_interval_s=1.0 / 16)
    assert env.steps_per_action == 1
    obs, info = env.reset()
    observed, previous, first_repeat = [obs], np.full(3, np.nan), None  # the env holds nothing at first
    for j in range(10_000):
        action = info["tactician_action"]
        if first_repeat is None and info["tactician_fresh"] and np.array_equal(action[:2], previous[:2]):
            first_repeat = j
        previous = action
        obs, _, terminated, truncated, info = env.step(action)
        observed.append(obs)
        if terminated or truncated:
            break
    assert truncated and env.summary()["steps"] == cli["steps"] == 480
    end = len(observed) if first_repeat is None else first_repeat + 1
    o, rows = np.array(observed[:end]), h[:end]
    assert end > 50, end  # 98 steps (6.1 s) for this seed
    n = env.observation_names.index
    assert np.allclose(o[:, n("range_m")], rows["range_ft"] * FT, rtol=1e-12, atol=1e-9)
    assert np.allclose(o[:, n("own_altitude_m")], rows["a_altitude_ft"] * FT, rtol=1e-12, atol=1e-9)
    assert np.allclose(o[:, n("relative_north_m")], (rows["t_x_ft"] - rows["a_x_ft"]) * FT, rtol=1e-9, atol=1e-6)
    assert np.allclose(o[:, n("own_mach")], rows["a_mach"], rtol=1e-12, atol=1e-12)
    assert np.array_equal(o[:, n("own_throttle")], rows["a_throttle"])
    if first_repeat is None:
        # No exact repeat in these 30 s: the whole engagement is combat run's.
        assert env.summary() == cli


def bilinear(rows, cols, table, r, c):
    i = min(max(np.searchsorted(rows, r) - 1, 0), len(rows) - 2)
    j = min(max(np.searchsorted(cols, c) - 1, 0), len(cols) - 2)
    u = (r - rows[i]) / (rows[i + 1] - rows[i])
    v = (c - cols[j]) / (cols[j + 1] - cols[j])
    t = np.asarray(table)
    return (1 - u) * ((1 - v) * t[i, j] + v * t[i, j + 1]) + u * ((1 - v) * t[i + 1, j] + v * t[i + 1, j + 1])


def test_a_full_pull_flies_the_tables_maximum_load_factor(root):
    ac = skyward.load_toml(root / "data" / "aircraft" / "generic-fighter.toml")
    alt_ft, mach = ac["grids"]["lf_alt_ft"], ac["grids"]["lf_mach"]
    env = AmlEnv(short(root, 10.0))
    obs, _ = env.reset()
    o = env.observation_dict()
    # The observation's limits are the tables' at the state: 20,000 ft, Mach 0.9.
    n_max = bilinear(alt_ft, mach, ac["load_factor"]["max_g"], o["own_altitude_m"] / FT, o["own_mach"])
    assert o["own_load_factor_max_g"] == pytest.approx(n_max, rel=1e-12)
    assert n_max == pytest.approx(7.5 - (7.5 - 4.92) / 3, rel=1e-9)  # 1/3 of the way to 30,000 ft
    n_sust = bilinear(alt_ft, mach, ac["load_factor"]["sustained_g"], o["own_altitude_m"] / FT, o["own_mach"])
    assert o["own_load_factor_sustained_g"] == pytest.approx(n_sust, rel=1e-12)
    # Level right turn at the full ratio: after the transition roll the load factor flown is
    # n_max at the state (the table moves by < 1 % over one 1/16-s step).
    for _ in range(4):
        obs, *_ = env.step([math.pi / 2, 1.0, 2.0])
    o = env.observation_dict()
    assert o["own_load_factor_g"] == pytest.approx(o["own_load_factor_max_g"], rel=0.01)
    assert o["own_load_factor_g"] > 5.0
    assert o["own_throttle"] == 2.0
    # Straight at idle: 1 g-ish flight and the throttle observed as commanded.
    for _ in range(3):
        obs, *_ = env.step([0.0, 0.0, 0.0])
    o = env.observation_dict()
    assert o["own_throttle"] == 0.0
    assert abs(o["own_load_factor_g"]) < 1.5


def test_reward_terms_sum_to_the_summarys_times(root):
    weights = {"offensive_s": 1.0, "opponent_offensive_s": 0.0, "weapon_s": 0.0, "min_range_ft": 0.0}
    env = AmlEnv(short(root, 30.0), reward=weights)
    rows, _, truncated = episode(env, lambda obs, info: info["tactician_action"], seed=3)
    assert truncated
    s = env.summary()
    terms = [r[2]["reward_terms"] for r in rows[1:]]
    total = {k: sum(t[k] for t in terms) for k in terms[0]}
    # MEINTL adds whole steps of 1/16 s: the sums are exact.
    assert sum(r[1] for r in rows) == s["attacker"]["offensive_time_s"]
    assert total["offensive_s"] == s["attacker"]["offensive_time_s"] > 0.0
    assert total["opponent_offensive_s"] == s["target"]["offensive_time_s"]
    assert total["weapon_s"] == sum(s["attacker"]["weapon_time_s"])
    initial_ft = math.hypot(6000.0, 1000.0)
    assert total["min_range_ft"] == pytest.approx(initial_ft - s["min_range_ft"], rel=1e-9)
    # The default weights: own minus the opponent's offensive time.
    env = AmlEnv(short(root, 30.0))
    rows, _, _ = episode(env, lambda obs, info: info["tactician_action"], seed=3)
    s = env.summary()
    assert sum(r[1] for r in rows) == s["attacker"]["offensive_time_s"] - s["target"]["offensive_time_s"]


def test_leaving_the_data_terminates_with_the_message(root):
    e = short(root, 60.0)
    e["attacker"]["initial"].update({"altitude_ft": 45000.0, "speed": {"mach": 0.3}, "pitch_deg": 70.0})
    env = AmlEnv(e, controlled="attacker")
    rows, terminated, truncated = episode(env, lambda obs, info: np.array([0.0, 1.0, 2.0]))
    assert terminated and not truncated
    assert "attacker at t =" in rows[-1][2]["message"]
    assert env.summary()["completed"] is False and env.summary()["error"]
    # Stepping a finished episode changes nothing.
    obs, r, te, tr, _ = env.step([0.0, 0.0, 0.0])
    assert (r, te, tr) == (0.0, True, False) and np.array_equal(obs, rows[-1][0])


def test_bad_input_raises_data_error(offensive):
    with pytest.raises(skyward.DataError, match="controlled"):
        AmlEnv(offensive, controlled="wingman")
    with pytest.raises(skyward.DataError, match="decision_interval_s"):
        AmlEnv(offensive, decision_interval_s=-1.0)
    with pytest.raises(ValueError, match="unknown term"):
        AmlEnv(offensive, reward={"kills": 1.0})
    with pytest.raises(skyward.DataError, match="t_end_s|unknown|<toml>"):
        AmlEnv("[run]\nt_end_s = 'soon'\n")


def test_the_target_can_be_controlled_and_ansi_renders(offensive):
    env = AmlEnv(offensive, controlled="target", render_mode="ansi")
    obs, _ = env.reset()
    assert obs[2] == pytest.approx(0.8, abs=1e-12)  # own Mach: the target's
    assert obs[15] == pytest.approx(0.9, abs=1e-12)
    env.step(env.action_space.sample())
    assert env.render().startswith("t=   1.00 s")
