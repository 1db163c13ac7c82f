# SPDX-License-Identifier: MIT
"""Placement benchmarks in Python (docs/BENCHMARK.md): run a policy over a
task's test traces in davn.Env and get its leaderboard row, or write its
positions as a submission for `davn benchmark score`.

    row = davn.benchmark.evaluate(lambda obs: np.zeros((4, 3)), "bench/ring")
    row["reward"]["mean"], row["reward"]["low"], row["reward"]["high"]
    davn.benchmark.write_submission(policy, "bench/ring", "my-submission")

A policy is a callable from an observation (davn.Env's) to an action, [U, 3]
velocity commands in m/s. Each test trace is one episode over the whole
trace, from its first step, with the UAVs at the task's start positions:
the hover baseline's points (D31). So a policy that always commands zero
velocity scores exactly as the hover baseline does.
"""
import csv
import json
import os
import shutil
import tempfile

from davn.trace import open_trace


FORMAT = "davn-benchmark/1"


def read_task(directory):
    """DIR/task.json of `davn benchmark make` as a dict; ValueError naming
    the file for another format."""
    path = os.path.join(os.fspath(directory), "task.json")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no task.json; make the benchmark folder with 'davn benchmark make'")
    with open(path) as f:
        task = json.load(f)
    if task.get("format") != FORMAT:
        raise ValueError(f"{path}: format {task.get('format')!r}; davn.benchmark reads {FORMAT!r}")
    return task


def _episodes(policy, directory):
    """(trace entry, env) per test trace, each env run to the trace's end
    by the policy; yields after every step with the step's time."""
    from davn.env import Env

    directory = os.fspath(directory)
    task = read_task(directory)
    weights = task["metric"]["reward_weights"]
    for trace in task["traces"]:
        if trace["split"] != "test":
            continue
        path = os.path.join(directory, trace["path"])
        with open_trace(path) as t:
            times = t.time[...]
        # The start positions are where the hover baseline has its UAVs at the first step.
        env = Env(path, config=os.path.join(directory, task["config"]), config_overrides={"trajectory.policy": "hover"},
                  episode_steps=max(1, len(times) - 1), reward=weights)
        obs, info = env.reset(options={"start": 0})
        yield trace, env, times[0], obs
        for t in range(1, len(times)):
            obs, reward, terminated, truncated, info = env.step(policy(obs))
            yield trace, env, times[t], obs
            if terminated or truncated:
                break


def evaluate(policy, directory, name="policy"):
    """The leaderboard row of `policy` over the test traces of the benchmark
    folder `directory`: the same dict as the "submission" of `davn benchmark
    score --json` for a submission of the same positions."""
    from davn import _davn

    rows, last = [], None
    for trace, env, time, obs in _episodes(policy, directory):
        if last is not None and trace is not last[0]:
            rows.append(last[1]._core.episode_score())
        last = (trace, env)
    if last is not None:
        rows.append(last[1]._core.episode_score())
    return json.loads(_davn.benchmark_row(os.fspath(directory), name, rows))


def write_submission(policy, directory, output):
    """Runs `policy` as evaluate() does and writes the UAVs' positions, one
    OUTPUT/NAME.csv per test trace (docs/PLACEMENT.md's trajectory file),
    for `davn benchmark score DIR OUTPUT`. The folder is written under a
    temporary name and renamed when complete: OUTPUT must not exist yet.
    Returns the files written."""
    from davn.env import FEATURES

    output = os.fspath(output)
    if os.path.exists(output):
        raise FileExistsError(f"{output}: exists; write a submission to a new folder")
    parent = os.path.dirname(os.path.abspath(output))
    temp = tempfile.mkdtemp(prefix=f".{os.path.basename(output)}.tmp-", dir=parent)
    ix, iy, iz = (FEATURES.index(f) for f in ("x", "y", "z"))
    names, writer, handle, current = [], None, None, None
    try:
        for trace, env, time, obs in _episodes(policy, directory):
            if trace is not current:
                if handle is not None:
                    handle.close()
                current = trace
                names.append(trace["name"] + ".csv")
                handle = open(os.path.join(temp, names[-1]), "w", newline="")
                writer = csv.writer(handle)
                writer.writerow(["time", "uav", "x", "y", "z"])
            for u, row in enumerate(obs["uav"], start=1):
                # repr: the shortest text that reads back as the same double.
                writer.writerow([repr(float(time)), u, repr(float(row[ix])), repr(float(row[iy])), repr(float(row[iz]))])
        if handle is not None:
            handle.close()
            handle = None
        os.rename(temp, output)
    finally:
        if handle is not None:
            handle.close()
        if os.path.isdir(temp):
            shutil.rmtree(temp)
    return [os.path.join(output, n) for n in names]
