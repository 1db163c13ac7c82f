# SPDX-License-Identifier: MIT
"""davn.Env against `davn replay` of the same trace and trajectory, and its
Gym-style API. The trace is the ring-small fixture (150 steps, 40 vehicles)."""
import os
import subprocess

import h5py
import numpy as np
import pytest

import davn
from conftest import PYTHON, SOURCE, davn_binary, run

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
    # reset() without a seed goes on with the next seed, also after a given
    # start: splitmix64's next output after state 9 (computed here).
    def splitmix64_next(s):
        z = (s + 0x9E3779B97F4A7C15) % 2**64
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) % 2**64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) % 2**64
        return z ^ (z >> 31)
    assert davn.env._davn.Core.next_episode_seed(9) == splitmix64_next(9)
    env.reset(seed=9)
    _, info = env.reset()
    assert info["step"] == env.start_for_seed(splitmix64_next(9))
    env.reset(seed=4, options={"start": 3})
    _, info = env.reset()
    assert info["step"] == env.start_for_seed(splitmix64_next(4))
    # The sequences of seeds s and s + 1 share no seed: VectorEnv's
    # environments i and i + 1 never play one episode's start twice.
    a, b = [9], [10]
    for _ in range(50):
        a.append(splitmix64_next(a[-1]))
        b.append(splitmix64_next(b[-1]))
    assert not set(a) & set(b)


@pytest.mark.parametrize("grid", [0, 4])
def test_observations_have_their_spaces_dtypes_and_shapes(replayed, grid):
    env = davn.Env(replayed[0], seed=2, episode_steps=40, density_grid=grid)
    env.action_space.seed(2)
    space = env.observation_space
    obs, _ = env.reset()
    checked = 0
    for i in range(300):
        assert set(obs) == set(space), i
        assert space.contains(obs), i
        for k in space:
            assert isinstance(obs[k], np.ndarray), (i, k, type(obs[k]))
            assert (obs[k].dtype, obs[k].shape) == (space[k].dtype, space[k].shape), (i, k)
        checked += 1
        obs, _, _, truncated, _ = env.step(env.action_space.sample())
        if truncated:
            obs, _ = env.reset()
    assert checked == 300


def test_action_samples_fill_the_speed_disc_and_are_never_clipped(replayed):
    env = davn.Env(replayed[0], episode_steps=100)
    h, v = env.action_space.high[:, 0], env.action_space.high[:, 2]
    assert len(set(h)) > 1  # the UAVs' horizontal speeds differ (report D5)
    env.action_space.seed(11)
    samples = np.array([env.action_space.sample() for _ in range(2000)])
    env.action_space.seed(11)
    np.testing.assert_array_equal(samples, [env.action_space.sample() for _ in range(2000)])
    env.action_space.seed(12)
    assert not np.array_equal(samples[0], env.action_space.sample())

    env.reset(seed=1)
    for a in samples:
        assert a.dtype == np.float64 and env.action_space.contains(a)
        _, _, _, truncated, info = env.step(a)
        assert not info["uav"]["clipped"].any(), a
        if truncated:
            env.reset()
    # Uniform over each disc: P(r > 0.9 R) = 1 - 0.81; the quadrants alike;
    # vz uniform over +-v. 8000 draws: a standard error near 0.005.
    r = np.hypot(samples[:, :, 0], samples[:, :, 1]) / h
    assert r.max() <= 1.0
    assert (r > 0.9).mean() == pytest.approx(0.19, abs=0.02)
    assert (r < 0.5).mean() == pytest.approx(0.25, abs=0.02)
    assert (samples[:, :, 0] > 0).mean() == pytest.approx(0.5, abs=0.02)
    assert (samples[:, :, 1] > 0).mean() == pytest.approx(0.5, abs=0.02)
    assert np.abs(samples[:, :, 2]).max() <= v.min()
    assert (np.abs(samples[:, :, 2]) > v / 2).mean() == pytest.approx(0.5, abs=0.02)
    # The box's corner is beyond the disc, and the environment says so.
    _, _, _, _, info = env.step(env.action_space.high)
    assert info["uav"]["clipped"].all()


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


# Any scenario (D31): the environment over a trace's road. The highway's
# trace (conftest.highway) has its road, 2 km x 120 m; the released
# trace-v1 (tests/formats/released) has none and keeps the ring's rules.

RELEASED_V1 = os.path.join(SOURCE, "tests/formats/released/trace-v1.h5")


def grid_of(xy, area, cells, counts_outside):
    """The density grid by hand: cells along x (columns) and y (rows) over
    `area`; outside it either the nearest cell or nothing."""
    x0, y0, x1, y1 = area
    inside = (xy[:, 0] >= x0) & (xy[:, 0] <= x1) & (xy[:, 1] >= y0) & (xy[:, 1] <= y1)
    if not counts_outside:
        xy = xy[inside]
    col = np.clip(np.floor((xy[:, 0] - x0) / ((x1 - x0) / cells)), 0, cells - 1).astype(int)
    row = np.clip(np.floor((xy[:, 1] - y0) / ((y1 - y0) / cells)), 0, cells - 1).astype(int)
    grid = np.zeros((cells, cells))
    np.add.at(grid, (row, col), 1.0)
    return grid


def test_over_a_highway_the_density_grid_spans_the_roads_area(highway):
    trace = highway[0]
    with h5py.File(trace, "r") as f:
        area = tuple(float(v) for v in f["road/area"][...])
    assert area == (0.0, 0.0, 2000.0, 120.0)
    env = davn.Env(trace, episode_steps=10, density_grid=8)
    assert tuple(env.density_area) == area == tuple(env.road.area)
    for start in (0, 60, 120):
        obs, info = env.reset(options={"start": start})
        assert env.observation_space.contains(obs)
        xy = env.vehicle_positions()
        # Every vehicle on the road counts, one on a lane beyond the area
        # (an edge's outer lane at its border) in the nearest cell.
        assert obs["density"].sum() == info["vehicles"] > 0
        np.testing.assert_array_equal(obs["density"], grid_of(xy, area, 8, counts_outside=True))


def test_a_density_box_given_counts_the_vehicles_inside_it(highway):
    trace = highway[0]
    box = (0.0, 0.0, 1000.0, 120.0)
    env = davn.Env(trace, episode_steps=10, density_grid=4, density_area=box)
    assert tuple(env.density_area) == box
    obs, info = env.reset(options={"start": 30})
    want = grid_of(env.vehicle_positions(), box, 4, counts_outside=False)
    np.testing.assert_array_equal(obs["density"], want)
    assert 0 < want.sum() < info["vehicles"]
    square = davn.Env(trace, episode_steps=10, density_grid=4, grid_half_width_m=500)
    assert tuple(square.density_area) == (-500.0, -500.0, 500.0, 500.0)
    with pytest.raises(ValueError, match="density_area or grid_half_width_m, not both"):
        davn.Env(trace, density_grid=4, density_area=box, grid_half_width_m=500)
    with pytest.raises(ValueError, match="x_min < x_max and y_min < y_max"):
        davn.Env(trace, density_grid=4, density_area=(0, 0, 1000, 0))
    with pytest.raises(ValueError, match=r"density_area must be \(x_min, y_min, x_max, y_max\)"):
        davn.Env(trace, density_grid=4, density_area=(0, 0, 1000))


def test_an_area_without_extent_takes_no_grid_but_a_box(tmp_path):
    # An FCD without a network: the area is the vehicles' extent, here a
    # line along x (trace-v2 attribute source "vehicles").
    fcd = tmp_path / "line.xml"
    fcd.write_text('<fcd-export>\n' + "".join(
        f'<timestep time="{0.4 * t:.2f}"><vehicle id="v0" x="{10 + 4 * t}.00" y="5.00" angle="90.00" type="car" '
        f'speed="10.00" pos="{10 + 4 * t}.00" lane="e_0"/></timestep>\n' for t in range(3)) + '</fcd-export>\n')
    run([davn_binary(), "ingest", str(fcd), "-o", str(tmp_path / "line.h5")])
    road = davn.read_road(tmp_path / "line.h5")
    assert road.area_source == "vehicles" and len(road) == 0
    assert tuple(road.area) == (10.0, 5.0, 18.0, 5.0)
    with pytest.raises(ValueError, match="no extent along y; give the grid's box"):
        davn.Env(tmp_path / "line.h5", episode_steps=1, density_grid=4)
    env = davn.Env(tmp_path / "line.h5", episode_steps=1, density_grid=4, density_area=(0, 0, 40, 40))
    obs, info = env.reset(options={"start": 0})
    assert obs["density"].sum() == 1


def test_over_a_highway_the_uavs_start_where_its_hover_replay_has_them(highway):
    # davn replay --config (policy hover) over the same trace: the road's
    # k-means hover points (D31), from the same effective config.
    trace, dataset = highway
    with h5py.File(dataset, "r") as f:
        want = f["observations"][...]
    ds = davn.open_dataset(dataset)
    env = davn.Env(trace, config={"trajectory.policy": "hover"}, episode_steps=10, seed=11)
    assert env.config["trajectory"]["hover_x_m"] == davn.config(ds)["trajectory"]["hover_x_m"]
    assert env.config["trajectory"]["hover_y_m"] == davn.config(ds)["trajectory"]["hover_y_m"]
    x, y = (davn.FEATURES.index(n) for n in ("x", "y"))
    a = env.road.area
    assert ((want[0, :, x] > a.x_min) & (want[0, :, x] < a.x_max)).all()  # over the highway, not the ring
    for start in (0, 37, 140):
        obs, info = env.reset(options={"start": start})
        np.testing.assert_array_equal(obs["uav"][:, [x, y]], want[0][:, [x, y]])
        # Hovering UAVs: the whole observation is the replay's at that step.
        np.testing.assert_array_equal(obs["uav"], want[start])
    # Without a config the scenario's default (hover, D31) starts them there too.
    obs, _ = davn.Env(trace, episode_steps=10).reset(options={"start": 0})
    np.testing.assert_array_equal(obs["uav"], want[0])


def test_over_a_highway_two_environments_step_alike(highway):
    trace = highway[0]

    def episode():
        env = davn.Env(trace, seed=3, episode_steps=25, density_grid=6)
        rng = np.random.default_rng(7)
        obs, info = env.reset()
        out, rewards, done = [obs], [], False
        while not done:
            obs, reward, _, done, info = env.step(rng.uniform(env.action_space.low, env.action_space.high))
            out.append(obs)
            rewards.append(reward)
        return out, rewards, info["step"]

    (a, ra, ta), (b, rb, tb) = episode(), episode()
    assert ta == tb and len(a) == len(b) == 26
    for oa, ob in zip(a, b):
        for k in ("uav", "density"):
            np.testing.assert_array_equal(oa[k], ob[k])
        assert oa["collisions"] == ob["collisions"]
    np.testing.assert_array_equal(ra, rb)


def test_a_trace_v1_keeps_the_rings_square_and_starts(tmp_path):
    # No road: the grid over |x|, |y| <= 700 m with the vehicles outside it
    # not counted, and the UAVs where the replay of that trace has them.
    run([davn_binary(), "replay", RELEASED_V1, "-o", str(tmp_path / "v1.h5"), "-q"])
    with h5py.File(tmp_path / "v1.h5", "r") as f:
        want = f["observations"][...]
    env = davn.Env(RELEASED_V1, episode_steps=5, density_grid=4)
    assert env.road is None
    assert tuple(env.density_area) == (-700.0, -700.0, 700.0, 700.0)
    for start in (0, 7):
        obs, info = env.reset(options={"start": start})
        np.testing.assert_array_equal(obs["uav"], want[start])
        np.testing.assert_array_equal(
            obs["density"], grid_of(env.vehicle_positions(), (-700, -700, 700, 700), 4, counts_outside=False))
        assert obs["density"].sum() == info["vehicles"] == 40
    np.testing.assert_array_equal(
        davn.Env(RELEASED_V1, episode_steps=5, density_grid=4, grid_half_width_m=700.0)
        .reset(options={"start": 7})[0]["density"], obs["density"])
    hover = davn.Env(RELEASED_V1, config={"trajectory.policy": "hover"}, episode_steps=5)
    obs, _ = hover.reset(options={"start": 0})
    np.testing.assert_allclose(obs["uav"][:, :2], [[637, 0], [0, 637], [-637, 0], [0, -637]], rtol=0, atol=1e-9)
