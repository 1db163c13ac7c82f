# SPDX-License-Identifier: MIT
"""A benchmark from a clean folder: davn benchmark make on the ring task's
quick version, a hover submission written by examples/benchmark_submission.py,
davn benchmark score beside the four baselines, and davn.benchmark.evaluate
giving the same row; refusals name the file; scoring is deterministic."""
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

import davn as package  # the fixture `davn` is the binary
from conftest import PYTHON, SOURCE, run

TASK = os.path.join(SOURCE, "data/benchmarks/ring-quick.toml")


@pytest.fixture(scope="session")
def bench(tmp_path_factory, davn):
    out = tmp_path_factory.mktemp("bench") / "ring-quick"
    run([davn, "benchmark", "make", TASK, "-o", str(out), "-j", "2", "-q"])
    return out


@pytest.fixture(scope="session")
def hover_submission(bench, tmp_path_factory):
    sub = tmp_path_factory.mktemp("sub") / "hold"
    r = run([PYTHON, os.path.join(SOURCE, "examples/benchmark_submission.py"), str(bench), str(sub), "--evaluate"])
    return sub, json.loads(r.stdout)


def score(davn, bench, sub, *args, check=True):
    r = subprocess.run([davn, "benchmark", "score", str(bench), str(sub), *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(r.stderr)
    return r


def test_task_json_lists_every_trace_and_baseline(bench):
    task = json.loads((bench / "task.json").read_text())
    assert task["format"] == "davn-benchmark/1" and task["task"] == "ring-quick" and len(task["sha256"]) == 64
    # ring-quick.toml: densities 25 and 75, seeds 1 (train), 2 and 3 (test).
    names = {t["name"]: t["split"] for t in task["traces"]}
    assert names == {"d025-s1": "train", "d025-s2": "test", "d025-s3": "test",
                     "d075-s1": "train", "d075-s2": "test", "d075-s3": "test"}
    for t in task["traces"]:
        assert (bench / t["path"]).is_file()
        with package.open_trace(bench / t["path"]) as trace:
            assert trace.attrs["traffic_seed"] == int(t["name"][-1])
            assert trace.step_count == 150  # 60 s of 0.4 s steps
    assert [b["policy"] for b in task["baselines"]] == ["report", "hover", "random-waypoint", "greedy"]
    for b in task["baselines"]:
        assert set(b["datasets"]) == set(names)
        assert all((bench / p).is_file() for p in b["datasets"].values())


def test_hover_submission_scores_as_hover_and_evaluate_agrees(davn, bench, hover_submission):
    sub, evaluated = hover_submission
    assert sorted(os.listdir(sub)) == ["d025-s2.csv", "d025-s3.csv", "d075-s2.csv", "d075-s3.csv"]
    first = score(davn, bench, sub, "--json").stdout
    assert score(davn, bench, sub, "--json").stdout == first  # the same bytes twice
    board = json.loads(first)
    task = json.loads((bench / "task.json").read_text())
    assert board["task"] == {"name": "ring-quick", "version": 1, "sha256": task["sha256"]}
    assert board["davn_version"]
    names = [r["name"] for r in board["leaderboard"]]
    assert sorted(names) == sorted(["hold", "report", "hover", "random-waypoint", "greedy"])
    rewards = [r["reward"]["mean"] for r in board["leaderboard"]]
    assert rewards == sorted(rewards, reverse=True)
    mine = board["submission"]
    assert mine["name"] == "hold" and not mine["baseline"] and mine["traffic_seeds"] == [2, 3] and mine["traces"] == 4
    # Zero velocity is the hover baseline, exactly.
    hover = next(r for r in board["leaderboard"] if r["name"] == "hover")
    assert {**hover, "name": "hold", "baseline": False} == mine
    # The environment's route gives the same row as the files' route.
    assert evaluated == mine
    # The interval, by hand: each seed's mean over its two densities, then over the two seeds with
    # t(0.975, 1) = tan(0.475 pi) = 12.7062 (t with one degree of freedom is the Cauchy distribution).
    rows = json.loads(run([davn, "score", "--json"] + [str(bench / task["baselines"][1]["datasets"][n])
                                                       for n in ("d025-s2", "d075-s2", "d025-s3", "d075-s3")]).stdout)
    per = {r["dataset"]: r["coverage"] for r in rows["scores"]}
    paths = [str(bench / task["baselines"][1]["datasets"][n]) for n in ("d025-s2", "d075-s2", "d025-s3", "d075-s3")]
    seeds = [(per[paths[0]] + per[paths[1]]) / 2, (per[paths[2]] + per[paths[3]]) / 2]
    assert mine["coverage"]["mean"] == pytest.approx(np.mean(seeds), rel=1e-12)
    half = 12.7062 * np.std(seeds, ddof=1) / np.sqrt(2)
    assert mine["coverage"]["high"] - mine["coverage"]["mean"] == pytest.approx(half, rel=1e-4, abs=1e-12)
    md = score(davn, bench, sub).stdout
    assert md.startswith(f"Task `ring-quick` version 1, sha256 `{task['sha256']}`; baselines made by davn ")
    assert "| **hold** |" in md and "| hover (baseline) |" in md and md.count("\n| ") == 6  # header and 5 rows


def test_a_moving_policy_scores_in_both_routes(davn, bench, tmp_path):
    """A policy that moves: the file route and the environment agree to
    rounding (the file's speeds come back from positions, D28)."""
    def east(obs):
        a = np.zeros((len(obs["uav"]), 3))
        a[:, 0] = 1.0
        return a
    sub = tmp_path / "east"
    package.benchmark.write_submission(east, bench, sub)
    evaluated = package.benchmark.evaluate(east, bench, name="east")
    board = json.loads(score(davn, bench, sub, "--json").stdout)
    mine = board["submission"]
    for key in ("reward", "coverage", "mean_delay_s", "energy_j_per_hour_per_uav"):
        assert evaluated[key]["mean"] == pytest.approx(mine[key]["mean"], rel=1e-9), key
    # It moved: it is not the hover baseline.
    assert next(r for r in board["leaderboard"] if r["name"] == "hover")["coverage"] != mine["coverage"]


def test_bad_submissions_are_refused_naming_the_file(davn, bench, hover_submission, tmp_path):
    good, _ = hover_submission
    sub = tmp_path / "sub"

    def refused(message):
        r = score(davn, bench, sub, check=False)
        assert r.returncode == 1, r.stderr
        assert message in r.stderr, r.stderr

    shutil.copytree(good, sub)
    (sub / "d075-s3.csv").unlink()
    refused(f"submission {sub} has no file for test trace 'd075-s3' of task 'ring-quick' (d075-s3.csv or d075-s3.h5)")
    shutil.copy(good / "d075-s3.csv", sub / "d025-s1.csv")
    refused(f"{sub / 'd025-s1.csv'}: 'd025-s1' is a train trace of task 'ring-quick'")
    (sub / "d025-s1.csv").unlink()
    shutil.copy(good / "d075-s3.csv", sub / "d075-s3.csv")
    # A trace of another task: the highway's names are not this task's.
    shutil.copy(good / "d075-s3.csv", sub / "x1-s5.csv")
    refused(f"{sub / 'x1-s5.csv'}: task 'ring-quick' has no test trace 'x1-s5'")
    (sub / "x1-s5.csv").unlink()
    # Positions for another trace's steps (the first 10 s of one): the replay names the file and line.
    lines = (good / "d025-s2.csv").read_text().splitlines()
    (sub / "d025-s2.csv").write_text("\n".join(lines[:101]) + "\n")
    refused("cannot use d025-s2.csv: UAV 1 has no position at step 25 (t = 10 s)")
    # UAVs that start elsewhere than the task's start positions, or jump.
    rows = [line.split(",") for line in lines[1:]]
    moved = [r[:] for r in rows]
    moved[0][2] = repr(float(moved[0][2]) + 1.0)  # UAV 1 at the first step, 1 m off
    (sub / "d025-s2.csv").write_text("\n".join([lines[0]] + [",".join(r) for r in moved]) + "\n")
    refused(f"{sub / 'd025-s2.csv'}: UAV 1 starts at (")
    jump = [r[:] for r in rows]
    jump[4 * 10][2] = repr(float(jump[4 * 10][2]) + 50.0)  # UAV 1 at step 10, 50 m off: faster than 5 km/h
    (sub / "d025-s2.csv").write_text("\n".join([lines[0]] + [",".join(r) for r in jump]) + "\n")
    refused(f"{sub / 'd025-s2.csv'}: UAV 1 moves 50.000 m across and 0.000 m up or down from step 9 to 10 (t = 4 s)")
    assert score(davn, bench, good).returncode == 0


def test_score_as_xarray_matches_davn_score(davn, bench):
    scores = package.score(bench, split="test")
    assert package.score(bench / "index.json", split="test").equals(scores)  # a second call, by the index
    rows = json.loads(run([davn, "score", str(bench), "--split", "test", "--json", "--sort", "coverage"]).stdout)["scores"]
    assert scores.sizes["dataset"] == 16  # 4 test traces x 4 baselines
    by_path = {r["dataset"]: r for r in rows}
    assert set(by_path) == set(scores["dataset"].values)
    for i, path in enumerate(scores["dataset"].values):
        r = by_path[path]
        for key in ("reward", "coverage", "mean_delay_s", "energy_j_per_hour_per_uav"):
            assert scores[key].values[i] == r[key]
        assert scores["trajectory.policy"].values[i] == r["parameters"]["trajectory.policy"]
        assert scores["uav.range_m"].values[i] == 300.0
        assert scores["split"].values[i] == "test"
    assert scores["reward"].attrs["units"] == "1" and "D30" in scores["reward"].attrs["long_name"]
    assert scores.attrs["reward_weight_energy"] == 0.1
