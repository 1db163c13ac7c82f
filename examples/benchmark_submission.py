#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Write a benchmark submission from a policy: one trajectory file per test
trace of a benchmark folder (`davn benchmark make`), for `davn benchmark
score`.

    /usr/bin/python3 examples/benchmark_submission.py BENCH_DIR OUT_DIR [--evaluate]

The policy here commands zero velocity at every step, so the UAVs hold the
task's start positions (the hover baseline's points) and the submission
scores exactly as the hover baseline. Replace `policy` with your model: it
gets davn.Env's observation and returns [U, 3] velocity commands in m/s.
--evaluate also prints the leaderboard row davn.benchmark.evaluate gives
for the same policy in the environment, as JSON.
"""
import argparse
import json
import os
import sys

import numpy as np

try:
    import davn
except ImportError:  # run from a source tree without PYTHONPATH
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    import davn


def policy(obs):
    return np.zeros((len(obs["uav"]), 3))


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("bench_dir", help="benchmark folder made by davn benchmark make")
    p.add_argument("out_dir", help="submission folder to write (NAME.csv per test trace)")
    p.add_argument("--evaluate", action="store_true", help="also print davn.benchmark.evaluate's row")
    a = p.parse_args()
    try:
        files = davn.benchmark.write_submission(policy, a.bench_dir, a.out_dir)
    except (OSError, ValueError) as e:
        sys.exit(f"benchmark_submission.py: {e}")
    print(f"benchmark_submission.py: wrote {len(files)} files in {a.out_dir}", file=sys.stderr)
    if a.evaluate:
        name = os.path.basename(os.path.normpath(a.out_dir))
        print(json.dumps(davn.benchmark.evaluate(policy, a.bench_dir, name=name), indent=2, sort_keys=True))


if __name__ == "__main__":
    main()
