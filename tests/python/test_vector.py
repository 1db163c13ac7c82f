# SPDX-License-Identifier: MIT
"""davn.VectorEnv against lone davn.Env: each of its environments gives
exactly (bit for bit) what a lone environment reset with its seed and given
the same actions gives, on any number of threads; and its Gymnasium and
EnvPool forms. The traces are the ring-small fixture (150 steps, 40
vehicles) and, for a second trace, the ring-collision fixture."""
import os

import h5py
import numpy as np
import pytest

import davn
from conftest import SOURCE, run

FIELDS = ("step", "episode_step", "time", "vehicles", "uncovered_vehicles")


@pytest.fixture(scope="module")
def traces(tmp_path_factory, davn):
    d = tmp_path_factory.mktemp("vector")
    a, b = d / "small.h5", d / "short.h5"
    run([davn, "ingest", os.path.join(SOURCE, "data/fixtures/ring-small"), "-o", str(a)])
    run([davn, "ingest", os.path.join(SOURCE, "data/fixtures/ring-collision"), "-o", str(b)])
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        assert fa.attrs["fcd_sha256"] != fb.attrs["fcd_sha256"]  # two traces, not one twice
    return a, b


def same(a, b):
    """Bit for bit, NaN included (details are compared field by field: a
    record's padding bytes are not its values)."""
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.names:
        assert a.dtype == b.dtype
        for f in a.dtype.names:
            same(a[f], b[f])
        return
    assert a.shape == b.shape and a.dtype == b.dtype, (a.shape, b.shape, a.dtype, b.dtype)
    assert a.tobytes() == b.tobytes()


def check_row(obs, reward, truncated, info, i, lone_obs, lone_reward, lone_truncated, lone_info):
    same(obs["uav"][i], lone_obs["uav"])
    same(obs["collisions"][i], lone_obs["collisions"])
    if "density" in lone_obs:
        same(obs["density"][i], lone_obs["density"])
    assert reward[i] == lone_reward or (np.isnan(reward[i]) and np.isnan(lone_reward))
    assert bool(truncated[i]) == lone_truncated
    for k in FIELDS:
        assert info[k][i] == lone_info[k], k
    same(info["uav"][i], lone_info["uav"])


@pytest.mark.parametrize("threads", [1, 2, 3, 8])
def test_each_environment_is_a_lone_env_bit_for_bit(traces, threads):
    a, b = traces
    N, L = 6, 9  # short episodes: every environment autoresets several times
    kw = dict(episode_steps=L, density_grid=4)
    vec = davn.VectorEnv([a, b], num_envs=N, num_threads=threads, **kw)
    assert vec.num_threads == min(threads, N)
    lone = [davn.Env([a, b][i % 2], **kw) for i in range(N)]
    obs, info = vec.reset(seed=100)
    for i, env in enumerate(lone):  # reset(seed=s) seeds environment i with s + i
        o, inf = env.reset(seed=100 + i)
        check_row(obs, np.zeros(N), np.zeros(N, bool), info, i, o, 0.0, False, inf)
    rng = np.random.default_rng(threads)
    ended = [False] * N
    resets = 0
    for k in range(3 * L + 2):
        actions = rng.uniform(-12, 12, size=(N, vec.uavs, 3))
        obs, reward, terminated, truncated, info = vec.step(actions)
        assert not terminated.any()
        for i, env in enumerate(lone):
            if ended[i]:  # next-step autoreset: a reset without a seed, reward 0
                o, inf = env.reset()
                r, tr = 0.0, False
                resets += 1
            else:
                o, r, te, tr, inf = env.step(actions[i])
            ended[i] = tr
            check_row(obs, reward, truncated, info, i, o, r, tr, inf)
    assert resets >= 2 * N


def test_thread_counts_give_the_same_bytes(traces):
    a, _ = traces
    out = []
    for threads in (1, 2, 5):
        vec = davn.VectorEnv(a, num_envs=5, num_threads=threads, episode_steps=12, seed=3)
        vec.reset()
        rng = np.random.default_rng(9)
        rows = []
        for _ in range(30):
            obs, reward, _, truncated, info = vec.step(rng.uniform(-15, 15, size=(5, vec.uavs, 3)))
            rows.append(obs["uav"].tobytes() + reward.tobytes() + truncated.tobytes() + info["step"].tobytes())
        out.append(rows)
    assert out[0] == out[1] == out[2]


def test_spaces_metadata_and_copies(traces):
    a, _ = traces
    vec = davn.VectorEnv(a, num_envs=3, num_threads=2, density_grid=3)
    U, F = vec.uavs, len(davn.FEATURES)
    assert vec.single_observation_space["uav"].shape == (U, F)
    assert vec.observation_space["uav"].shape == (3, U, F)
    assert vec.observation_space["collisions"].shape == (3,)
    assert vec.observation_space["density"].shape == (3, 3, 3)
    assert vec.action_space.shape == (3, U, 3)
    assert vec.single_action_space.shape == (U, 3)
    assert str(vec.metadata["autoreset_mode"]).endswith("NextStep") or "NEXT_STEP" in str(vec.metadata["autoreset_mode"])
    obs, info = vec.reset(seed=0)
    for k, space in vec.observation_space.items():
        assert obs[k].dtype == space.dtype and obs[k].shape == space.shape, k
    assert vec.observation_space.contains(obs)
    assert info["_step"].all() and info["uav"].shape == (3, U)
    first = obs["uav"].copy()
    obs2, *_ = vec.step(np.zeros((3, U, 3)))
    same(obs["uav"], first)  # copy=True (the default): a result is the caller's
    shared = davn.VectorEnv(a, num_envs=3, num_threads=2, copy=False)
    o1, _ = shared.reset(seed=0)
    o2, *_ = shared.step(np.full((3, U, 3), 5.0))
    assert o1["uav"] is o2["uav"] or np.shares_memory(o1["uav"], o2["uav"])  # copy=False: the buffers themselves


def test_reset_options_mask_start_and_positions(traces):
    a, _ = traces
    vec = davn.VectorEnv(a, num_envs=3, num_threads=2, episode_steps=20)
    lone = davn.Env(a, episode_steps=20)
    U = vec.uavs
    pos = np.stack([np.column_stack([np.full(U, 10.0 * i), np.zeros(U), np.full(U, 120.0)]) for i in range(3)])
    obs, info = vec.reset(seed=5, options={"start": [3, 4, 5], "positions": pos})
    assert list(info["step"]) == [3, 4, 5]
    o, inf = lone.reset(seed=6, options={"start": 4, "positions": pos[1]})
    same(obs["uav"][1], o["uav"])
    vec.step(np.zeros((3, U, 3)))
    obs, info = vec.reset(options={"reset_mask": [False, True, False], "start": 7})
    assert list(info["step"]) == [4, 7, 6] and list(info["episode_step"]) == [1, 0, 1]
    with pytest.raises(ValueError, match="reset_mask must have shape"):
        vec.reset(options={"reset_mask": [True]})
    with pytest.raises(ValueError, match="unknown reset options"):
        vec.reset(options={"begin": 1})
    with pytest.raises(ValueError, match="positions must have shape"):
        vec.reset(options={"positions": pos[0]})


def test_bad_actions_name_the_environment(traces):
    a, _ = traces
    vec = davn.VectorEnv(a, num_envs=4, num_threads=2)
    vec.reset(seed=1)
    U = vec.uavs
    with pytest.raises(ValueError, match=r"actions must have shape \(4, "):
        vec.step(np.zeros((3, U, 3)))
    bad = np.zeros((4, U, 3))
    bad[2, 0, 1] = np.nan
    with pytest.raises(ValueError, match="environment 2: action of UAV 1 .* is not finite"):
        vec.step(bad)
    obs, reward, _, truncated, info = vec.step(np.zeros((4, U, 3)))  # still usable afterwards
    assert info["episode_step"][2] == 1 and info["episode_step"][0] == 2


def test_send_and_recv_as_envpool(traces):
    a, _ = traces
    vec = davn.VectorEnv(a, num_envs=4, num_threads=2, episode_steps=50)
    ref = davn.VectorEnv(a, num_envs=4, num_threads=1, episode_steps=50)
    vec.reset(seed=2)
    ref.reset(seed=2)
    U = vec.uavs
    rng = np.random.default_rng(4)
    for _ in range(5):
        actions = rng.uniform(-10, 10, size=(4, U, 3))
        vec.send(actions[[3, 0]], env_ids=[3, 0])
        vec.send(actions[[1, 2]], env_ids=[1, 2])
        obs, reward, terminated, truncated, info = vec.recv()
        assert list(info["env_id"]) == [3, 0, 1, 2]
        robs, rreward, *_ = ref.step(actions)
        order = info["env_id"]
        same(obs["uav"], robs["uav"][order])
        same(reward, rreward[order])
    vec.send(np.zeros((1, U, 3)), env_ids=[1])
    with pytest.raises(ValueError, match="environment 1 was sent already"):
        vec.send(np.zeros((1, U, 3)), env_ids=[1])
    with pytest.raises(ValueError, match="environment 7 does not exist"):
        vec.send(np.zeros((1, U, 3)), env_ids=[7])
    vec.recv()
    with pytest.raises(ValueError, match="nothing was sent"):
        vec.recv()
    vec.close()
    with pytest.raises(RuntimeError, match="closed"):
        vec.step(np.zeros((4, U, 3)))


def test_environments_of_different_shapes_are_refused(traces):
    a, _ = traces
    with pytest.raises(ValueError, match="must be a whole number >= 1"):
        davn.VectorEnv(a, num_envs=0)
    # Two traces, one config: one shape. Another UAV count would not stack.
    five = davn.Env(a, config={"uav.count": 5, "uav.speeds_kmh": [40.0] * 5,
                               "trajectory.center_x_m": [0.0] * 5, "trajectory.center_y_m": [0.0] * 5,
                               "trajectory.semi_axis_a_m": [300.0] * 5, "trajectory.semi_axis_b_m": [300.0] * 5,
                               "trajectory.rotation_deg": [0.0] * 5})
    four = davn.Env(a)
    with pytest.raises(ValueError, match="must have one shape"):
        davn._davn.VectorCore([four._core, five._core], 2, 1, 0)


def test_vector_rollout_example_runs(traces):
    import subprocess
    from conftest import PYTHON
    r = subprocess.run([PYTHON, os.path.join(SOURCE, "examples/vector_rollout.py"), str(traces[0]), "--envs", "3",
                        "--steps", "40", "--episode-steps", "15", "--updates", "2"],
                       capture_output=True, text=True, env=os.environ.copy())
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert [x.split(":")[0] for x in lines[:2]] == ["update 0", "update 1"]
    ended = int(lines[0].split("episodes ended")[1])
    assert ended == 3 * 2  # 40 steps of 15-step episodes (and their autoreset steps): 2 ends per environment
    assert "3 environments on" in lines[-1] and "steps/s" in lines[-1]


def test_the_batched_action_space_samples_each_speed_disc(traces):
    a, _ = traces
    vec = davn.VectorEnv(a, num_envs=4, num_threads=2, episode_steps=100)
    vec.reset(seed=3)
    vec.action_space.seed(7)
    clipped = 0
    for _ in range(60):
        actions = vec.action_space.sample()
        assert actions.shape == (4, vec.uavs, 3) and vec.action_space.contains(actions)
        obs, reward, terminated, truncated, info = vec.step(actions)
        clipped += int(info["uav"]["clipped"].sum())
    assert clipped == 0  # the box's corners would be clipped about a fifth of the time


def test_send_refuses_repeats_and_other_calls_wait_for_recv(traces):
    a, _ = traces
    vec = davn.VectorEnv(a, num_envs=3, num_threads=3)
    vec.reset(seed=0)
    U = vec.uavs
    with pytest.raises(ValueError, match="environment 0 was sent already"):
        vec.send(np.zeros((2, U, 3)), env_ids=[0, 0])
    vec.send(np.zeros((1, U, 3)), env_ids=[2])
    with pytest.raises(ValueError, match="step: 1 environments were sent and not received"):
        vec.step(np.zeros((3, U, 3)))
    with pytest.raises(ValueError, match="reset: 1 environments were sent"):
        vec.reset()
    _, _, _, _, info = vec.recv()
    assert list(info["env_id"]) == [2] and info["episode_step"][0] == 1
    vec.step(np.zeros((3, U, 3)))  # after the recv, as usual


def test_every_kernel_path_replays_the_same_bytes(traces, davn, tmp_path):
    """DAVN_ISA forces a path of the step kernel (docs/MODEL.md); each path
    this CPU has gives the same dataset, byte for byte, and a name that is
    no path is refused."""
    import subprocess
    flags = open("/proc/cpuinfo").read().split()
    paths = ["reference", "baseline"] + [p for p, f in (("avx2", "avx2"), ("avx512", "avx512f")) if f in flags]
    out = {}
    for p in paths:
        ds = tmp_path / f"{p}.h5"
        run([davn, "replay", str(traces[0]), "-o", str(ds), "-q"], env={**os.environ, "DAVN_ISA": p})
        out[p] = ds.read_bytes()
    assert all(b == out["reference"] for b in out.values()), [p for p in out if out[p] != out["reference"]]
    r = subprocess.run([davn, "replay", str(traces[0]), "-o", str(tmp_path / "x.h5"), "-q"],
                       env={**os.environ, "DAVN_ISA": "avx1024"}, capture_output=True, text=True)
    assert r.returncode != 0 and "cannot use DAVN_ISA=avx1024" in r.stderr
    assert not (tmp_path / "x.h5").exists()
