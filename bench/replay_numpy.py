# SPDX-License-Identifier: MIT
"""A lower bound for a replay in numpy, the peer of `davn replay` in
bench/bench-replay: reads the trace's vehicle positions (h5py) and the UAVs'
positions from a davn dataset of it, then evaluates D8-D23 for every
vehicle-UAV link of every step with whole-array numpy operations (chunks of
steps): geometry, LoS, received power, interference and SINR, the serving
UAV, rate, D2V energy, the queues and both request delays, the deadline
miss, and the per-UAV counts and delay sums of each step. It leaves out what
the replay also does (safety states, D2D energy, scores, writing and hashing
the dataset), so its time is below any numpy replay's.

    python3 replay_numpy.py TRACE DATASET   # prints its time and a check
"""
import sys
import time
import tomllib

import h5py
import numpy as np

t0 = time.perf_counter()
trace, dataset = sys.argv[1], sys.argv[2]
with h5py.File(dataset, "r") as d:
    text = d.attrs["config"]
    cfg = tomllib.loads(text.decode() if isinstance(text, bytes) else text)
    names = [n.decode() if isinstance(n, bytes) else n for n in d["feature"][...]]
    obs = d["observations"][...]  # [T, U, F]
    served_by_davn = obs[:, :, names.index("vehicles")]
ux, uy, uz = (obs[:, :, names.index(k)] for k in ("x", "y", "z"))
with h5py.File(trace, "r") as f:
    x = f["records/x"][...]
    y = f["records/y"][...]
    bounds = f["steps/offset"][...].astype(np.int64)  # step t's rows: [bounds[t], bounds[t + 1])
T, U = ux.shape
ch, uav, q, deadline = cfg["channel"], cfg["uav"], cfg["queue"], cfg["delay"]["deadline_s"]
wave = ch["speed_of_light_mps"] / (4 * np.pi * ch["carrier_frequency_hz"])
rx_k = uav["tx_power_w"] * wave * wave
noise = 10 ** ((ch["noise_density_dbm_per_hz"] - 30) / 10) * ch["bandwidth_hz"]
bits, req1, req2 = 8 * ch["message_size_bytes"], 8 * q["safety_size_bytes"], 8 * q["state_size_bytes"]
l1, l2 = q["safety_rate_per_vehicle_hz"], q["state_rate_per_vehicle_hz"]
b1 = req1 / (q["soc_cores"] * q["soc_clock_hz"])
b2 = req2 / (q["soc_cores"] * q["soc_clock_hz"])

served = np.zeros((T, U))
delay_sum = np.zeros((T, U))
chunk = 500
for s0 in range(0, T, chunk):
    s1 = min(T, s0 + chunk)
    a, b = int(bounds[s0]), int(bounds[s1])
    step = np.repeat(np.arange(s0, s1), np.diff(bounds[s0:s1 + 1]))
    vx, vy = x[a:b, None], y[a:b, None]
    dx, dy, z = vx - ux[step], vy - uy[step], uz[step]
    dh = np.sqrt(dx * dx + dy * dy)
    d2 = dh * dh + z * z
    theta = np.degrees(np.arctan2(z, dh))
    plos = 1 / (1 + ch["los_a"] * np.exp(-ch["los_b"] * (theta - ch["los_a"])))
    rx = rx_k / d2 * 10 ** (-(ch["eta_nlos_db"] + plos * (ch["eta_los_db"] - ch["eta_nlos_db"])) / 10)
    sinr = rx / (rx.sum(axis=1, keepdims=True) - rx + noise)
    masked = np.where(dh <= uav["range_m"], sinr, -np.inf)
    best = masked.argmax(axis=1)
    covered = np.isfinite(masked[np.arange(len(best)), best])
    serving = np.where(covered, best, -1)
    flat = (step - s0) * U + serving
    counts = np.bincount(flat[covered], minlength=(s1 - s0) * U).reshape(s1 - s0, U)
    served[s0:s1] = counts
    lam1, lam2 = l1 * counts, l2 * counts
    r1, r2 = lam1 * b1, lam2 * b2
    with np.errstate(divide="ignore", invalid="ignore"):
        w0 = (lam1 * 2 * b1 * b1 + lam2 * b2 * b2) / 2
        soj1 = np.where(r1 + r2 < 1, b1 + lam1 * 2 * b1 * b1 / (2 * (1 - r1)), np.inf)
        soj2 = np.where(r1 + r2 < 1, b2 / (1 - r1) + w0 / ((1 - r1) * (1 - r1 - r2)), np.inf)
    i = np.clip(serving, 0, None)
    s_best = sinr[np.arange(len(i)), i]
    rate = ch["bandwidth_hz"] * np.log2(1 + s_best)
    energy = bits / rate * uav["tx_power_w"]
    prop = np.sqrt(d2[np.arange(len(i)), i]) / ch["speed_of_light_mps"]
    w1 = prop + req1 / rate + soj1.reshape(-1)[(step - s0) * U + i] + prop + bits / rate
    w2 = prop + req2 / rate + soj2.reshape(-1)[(step - s0) * U + i] + prop + bits / rate
    mean = (l1 * w1 + l2 * w2) / (l1 + l2)
    miss = (l1 * (w1 > deadline) + l2 * (w2 > deadline)) / (l1 + l2)
    delay_sum[s0:s1] = np.bincount(flat[covered], weights=mean[covered], minlength=(s1 - s0) * U).reshape(s1 - s0, U)
elapsed = time.perf_counter() - t0
agree = np.mean(served == served_by_davn)
print(f"numpy lower bound: {len(x)} records x {U} UAVs, {T} steps in {elapsed:.3f} s; "
      f"served vehicles per UAV and step agree with davn's dataset in {100 * agree:.2f} % of {T * U}")
