# SPDX-License-Identifier: MIT
"""davn.Env against `davn replay` of the same trace and trajectory, and its
Gym-style API. The trace is the ring-small fixture (150 steps, 40 vehicles)."""
import os
import subprocess

import h5py
import numpy as np
import pytest

import davn
from conftest import PYTHON, SOURCE, run

DETAILS = ["vehicles_in_range", "energy_d2v_mean", "energy_d2v_sum", "energy_d2d", "energy_move",
           "delay_safety_mean", "delay_state_mean", "deadline_miss_share", "queue_sojourn_safety",
           "queue_sojourn_state"]


@pytest.fixture(scope="module")
def replayed(tmp_path_factory, davn):
    """The trace, the report policy's trajectory file, and the replays of
    both the file and the policy."""
    d = tmp_path_factory.mktemp("env")
    trace, traj = d / "small.h5", d / "report.h5"
    run([davn, "ingest", os.path.join(SOURCE, "data/fixtures/ring-small"), "-o", str(trace)])
    run([davn, "trajectories", str(trace), "-o", str(traj), "--policy", "report"])
    run([davn, "replay", str(trace), "-o", str(d / "file.h5"), "--trajectories", str(traj), "-q"])
    run([davn, "replay", str(trace), "-o", str(d / "policy.h5"), "-q"])
    with h5py.File(traj, "r") as f:
        positions = f["position"][...]  # [T, U, 3]
    return trace, positions, d / "file.h5", d / "policy.h5"


def read(path):
    with h5py.File(path, "r") as f:
        return {"observations": f["observations"][...], "collisions": f["collisions"][...],
                **{k: f["details"][k][...] for k in DETAILS}}


def close(a, b):
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=0, equal_nan=True)


def drive(env, positions, start, steps):
    """Episode from `start` with the commands that follow `positions`; yields
    (trace step, obs, info)."""
    obs, info = env.reset(options={"start": start, "positions": positions[start]})
    yield start, obs, info
    for t in range(start, start + steps):
        obs, reward, terminated, truncated, info = env.step((positions[t + 1] - positions[t]) / env.step_s)
        assert not terminated
        yield t + 1, obs, info


def test_the_report_trajectory_gives_the_replay_of_its_file(replayed):
    trace, positions, file_ds, _ = replayed
    want = read(file_ds)
    env = davn.Env(trace, episode_steps=200)
    checked = 0
    for t, obs, info in drive(env, positions, 0, 149):
        close(obs["uav"], want["observations"][t])
        assert obs["collisions"] == want["collisions"][t]
        for k in DETAILS:
            close(info["uav"][k], want[k][t])
        assert not info["uav"]["clipped"].any()  # the report's speeds are within the UAVs'
        checked += 1
    assert checked == 150


def test_an_episode_from_a_later_step_agrees_after_its_first_move(replayed):
    # Placed at step 40, the UAVs have no move into it (heading 0, energy of
    # the move 0, as at a trajectory's first step); from step 41 all agrees.
    trace, positions, file_ds, _ = replayed
    want = read(file_ds)
    env = davn.Env(trace, episode_steps=30)
    for t, obs, info in drive(env, positions, 40, 30):
        if t == 40:
            assert (obs["uav"][:, davn.FEATURES.index("heading")] == 0).all()
            close(obs["uav"][:, :3], want["observations"][t][:, :3])
            continue
        close(obs["uav"], want["observations"][t])


def test_without_positions_an_episode_starts_where_the_policy_is(replayed):
    # The report policy's own replay: the same positions, and its move
    # energy from the nominal speed (D17), so the first observation is the
    # replay's step exactly, energy included.
    trace, positions, _, policy_ds = replayed
    want = read(policy_ds)
    env = davn.Env(trace, episode_steps=10)
    for start in (0, 17, 100):
        obs, info = env.reset(options={"start": start})
        assert info["step"] == start
        np.testing.assert_array_equal(obs["uav"], want["observations"][start])
    # Stepping with the file's commands keeps every feature but the move's
    # energy, which D28 takes from the chord flown rather than the nominal speed.
    e = davn.FEATURES.index("mean_energy")
    keep = [i for i in range(len(davn.FEATURES)) if i != e]
    for t, obs, info in drive(env, positions, 0, 10):
        close(obs["uav"][:, keep], want["observations"][t][:, keep])


def test_spaces_seeds_and_determinism(replayed):
    trace = replayed[0]
    env = davn.Env(trace, seed=5, episode_steps=20, density_grid=4)
    assert env.action_space.shape == (4, 3)
    # UAV 1 flies at 5 km/h, the vertical speed is 10 km/h (report D5, D6).
    assert env.action_space.high[0, 0] == pytest.approx(5 / 3.6)
    assert env.action_space.high[0, 2] == pytest.approx(10 / 3.6)
    obs, info = env.reset()
    assert env.observation_space.contains(obs)
    assert obs["density"].sum() == info["vehicles"] == 40
    assert info["step"] == env.start_for_seed(5)

    def episode(e, seed):
        rng = np.random.default_rng(0)
        o, i = e.reset(seed=seed)
        out = [o["uav"]]
        rewards = []
        done = False
        while not done:
            o, r, term, done, i = e.step(rng.uniform(-10, 10, size=(4, 3)))
            out.append(o["uav"])
            rewards.append(r)
        return np.array(out), np.array(rewards), i

    a, ra, ia = episode(env, 9)
    b, rb, ib = episode(davn.Env(trace, episode_steps=20, density_grid=4), 9)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    assert len(ra) == 20 and ia["episode_step"] == 20
    assert ia["uav"]["clipped"].any()  # +-10 m/s exceeds UAV 1's 1.39 m/s
    # reset() without a seed goes on with seed + 1, also after a given start.
    env.reset(seed=9)
    _, info = env.reset()
    assert info["step"] == env.start_for_seed(10)
    env.reset(seed=4, options={"start": 3})
    _, info = env.reset()
    assert info["step"] == env.start_for_seed(5)


def test_threads_step_environments_alike(replayed):
    # The step runs without the GIL: environments in threads give what they
    # give one after the other, and so does one environment two threads share.
    import threading

    trace = replayed[0]
    commands = np.random.default_rng(3).uniform(-3, 3, size=(40, 4, 3))

    def run_one(env, out):
        env.reset(options={"start": 10})
        out.extend(env.step(c)[0]["uav"] for c in commands)

    alone = []
    run_one(davn.Env(trace, episode_steps=50), alone)
    results = [[], []]
    threads = [threading.Thread(target=run_one, args=(davn.Env(trace, episode_steps=50), r)) for r in results]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(np.array(r), np.array(alone))


def test_config_and_reward_weights(replayed):
    trace = replayed[0]
    env = davn.Env(trace, config={"uav.range_m": 300.0, "trajectory.policy": "hover"},
                   reward={"coverage": 1.0, "energy": 0.0}, episode_steps=5)
    assert env.config["uav"]["range_m"] == 300.0
    obs, info = env.reset(options={"start": 0})
    obs, reward, _, _, info = env.step(np.zeros((4, 3)))
    # With no energy weight the reward is the share of vehicles served (D30).
    assert reward == pytest.approx(obs["uav"][:, davn.FEATURES.index("vehicles")].sum() / info["vehicles"],
                                   rel=1e-12)
    with pytest.raises(ValueError, match="unknown reward weight"):
        davn.Env(trace, reward={"delay": 1.0})
    with pytest.raises(ValueError, match="uav.no_such_key|no_such_key"):
        davn.Env(trace, config={"uav.no_such_key": 1})
    with pytest.raises(ValueError, match=r"shape \(4, 3\)"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match=r"options\['start'\] must be a step >= 0"):
        env.reset(options={"start": -1})
    with pytest.raises(ValueError, match="episode_steps must be a whole number >= 1"):
        davn.Env(trace, episode_steps=0)
    with pytest.raises(ValueError, match="is not finite"):
        env.reset(options={"start": 0})
        env.step(np.full((4, 3), np.nan))
    with pytest.raises(RuntimeError, match="no such file|cannot open"):
        davn.Env(os.path.join(str(replayed[2]) + ".missing"))


def test_vehicle_positions_are_the_traces_at_the_step(replayed):
    trace = replayed[0]
    with h5py.File(trace, "r") as f:
        offset, x, y = f["steps/offset"][...], f["records/x"][...], f["records/y"][...]
    env = davn.Env(trace, episode_steps=5)
    with pytest.raises(ValueError, match="reset"):
        env.vehicle_positions()
    obs, info = env.reset(options={"start": 40})
    for _ in range(4):
        t = info["step"]
        got = env.vehicle_positions()
        a, b = offset[t], offset[t + 1]
        assert got.shape == (b - a, 2) == (info["vehicles"], 2)
        np.testing.assert_array_equal(got, np.stack([x[a:b], y[a:b]], axis=1))
        obs, reward, terminated, truncated, info = env.step(np.zeros((env.uavs, 3)))
    assert info["step"] == 44


def test_random_agent_example_runs(replayed):
    trace = replayed[0]
    r = subprocess.run([PYTHON, os.path.join(SOURCE, "examples/random_agent.py"), str(trace), "--episodes", "2",
                        "--episode-steps", "30"], capture_output=True, text=True, env=os.environ.copy())
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    for name in ("random", "greedy"):
        line = next(x for x in lines if x.strip().startswith(name + ":"))
        assert "mean return" in line and "steps/s" in line
        value = float(line.split("mean return")[1].split()[0])
        assert np.isfinite(value)
