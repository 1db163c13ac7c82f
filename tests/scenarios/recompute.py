#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Recompute a davn dataset from its trace, independently of davn's code.

    /usr/bin/python3 tests/scenarios/recompute.py TRACE.h5 DATASET.h5
        [--expect-hover-kmeans] [--every-uav-serves]

Written from ../shared/MODEL-DECISIONS.md (D-ids) and the documentation of
the files (docs/DATASET.md, schemas/trace-v2.md, docs/MODEL.md for the
details a decision leaves open), numpy and h5py only, never from davn's
C++. It takes the vehicles from the trace (records x, y, speed, leader,
leader_gap, leader_speed per step, CSR by /steps/offset; vehicles'
emergency flags; collisions) and the UAVs' positions (x, y, z per step)
and the effective configuration (root attribute `config`, TOML) from the
dataset, then recomputes every column and compares: integers and flags
exactly, reals to 1e-12 relative (NaN where NaN, +inf where +inf).

Where each expected value comes from:

  /time, /details/vehicles      the trace's /steps/time, offset[t+1] - offset[t]
  x, y, z (policy hover)        constant: trajectory.hover_x_m[i], hover_y_m[i],
                                z0_m of the config (D29), or without those
                                lists the ring of hover_ring_radius_m at
                                360 i / U degrees (to 1e-12 of the radius); with
                                --expect-hover-kmeans also those points
                                recomputed: k-means over the road sample
                                points seeded by stream 64 of D7 (D31,
                                docs/MODEL.md "Road sample points", "k-means")
  z, heading (policy report)    the D6 walk from the D7 stream of each UAV,
                                exactly; x, y on the D4 ellipse, an arc of
                                v_i * step_s per step (D5, to 1e-9)
  heading                       sign(z_t - z_{t-1}), 0 at t = 0 (D6, D28)
  vehicles_in_range             horizontal distance <= uav.range_m (D8)
  vehicles (served)             the in-range UAV of highest SINR, ties to the
                                lowest index (D8), SINR of D9-D13 with every
                                other UAV interfering ("all") or none
  uncovered_vehicles            vehicles in no UAV's range (D8)
  energy_d2v_mean, _sum         E_D2V = 8 S / C p over served vehicles (D14, D18)
  energy_d2d                    sum over m != i of E_D2D_im, 3-D distance,
                                FSPL + eta_D2D, interferers other than i and m,
                                FSPL at 1 m below 1 m (D15, docs/MODEL.md)
  energy_move                   P(v) step_s + W_uav max(dz, 0), 0 at t = 0; v the
                                nominal v_i for the report's policy, else the
                                step's horizontal displacement / step_s (D16,
                                D17, D28)
  mean_energy                   d2v mean + d2d + move (D18)
  queue_sojourn_*, unstable     preemptive or non-preemptive M/G/1 with
                                lambda = rate * served, soc or rate service
                                (D19-D21); +inf and flagged when rho >= 1
  delay_*, mean_delay,          W_k = 2 d / c + 8 s_k / C + S_k + 8 S / C, the
  deadline_miss_share           arrival-weighted mean and miss share, means
                                over served vehicles, NaN with none (D22, D23)
  mean_risky_time,              episodes of D24 (leader within 100 m, TTC < 3 s
  mean_blocking_time            on leaderGap) and D25 (leader of an emergency
                                vehicle within 25 m), durations of D26, means
                                over served vehicles; NaN without leader
                                attributes (docs/DATASET.md)
  collisions                    (collider, victim) pairs beginning at a step (D3)
  /per_vehicle (if present)     vehicle, serving_uav, sinr, rate, delay,
                                risky_time, blocking_time per record

Not recomputed: the positions of random-waypoint and greedy flights (taken
as given, like a trajectory file's), a road without lanes' visited cells
(no such trace here), and the attributes of provenance and layout, which
davn validate checks. The line "exercised:" says which cases the data held
(uncovered vehicles, blocking, unstable queues, ...): a case it did not
hold was checked only as its zeros.

Exits 0 when every column agrees, 1 otherwise, printing each check.
"""
import argparse
import math
import sys
import tomllib

import h5py
import numpy as np

RTOL = 1e-12
MASK64 = (1 << 64) - 1


def text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


# ---- D7: the random streams -------------------------------------------------

def mix(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    return z ^ (z >> 31)


def rotl(x, k):
    return ((x << k) | (x >> (64 - k))) & MASK64


class Stream:
    """xoshiro256** seeded by splitmix64 from mix(s ^ mix(i + 1)) (D7)."""

    def __init__(self, seed, index):
        state = mix((seed & MASK64) ^ mix(index + 1))
        self.s = []
        for _ in range(4):
            state = (state + 0x9E3779B97F4A7C15) & MASK64
            self.s.append(mix(state))

    def next(self):
        s = self.s
        result = (rotl((s[1] * 5) & MASK64, 7) * 9) & MASK64
        t = (s[1] << 17) & MASK64
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result

    def uniform(self):
        return (self.next() >> 11) * 2.0 ** -53


# ---- the checks -------------------------------------------------------------

class Checker:
    def __init__(self):
        self.failures = 0

    def report(self, name, ok, detail):
        print(f"{'ok      ' if ok else 'MISMATCH'} {name}: {detail}")
        if not ok:
            self.failures += 1

    def exact(self, name, got, want):
        got, want = np.asarray(got), np.asarray(want)
        if got.shape != want.shape:
            return self.report(name, False, f"shape {got.shape}, recomputed {want.shape}")
        bad = np.argwhere(got != want)
        detail = f"{want.size} values exact" if not len(bad) else \
            f"{len(bad)} of {want.size} differ, first at {tuple(bad[0])}: {got[tuple(bad[0])]} != {want[tuple(bad[0])]}"
        self.report(name, not len(bad), detail)

    def close(self, name, got, want, rtol=RTOL, atol=0.0):
        got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
        if got.shape != want.shape:
            return self.report(name, False, f"shape {got.shape}, recomputed {want.shape}")
        with np.errstate(invalid="ignore"):
            same_special = (np.isnan(got) & np.isnan(want)) | (np.isinf(got) & (got == want))
            finite = np.isfinite(got) & np.isfinite(want)
            err = np.where(finite, np.abs(got - want), 0.0)
            scale = np.where(finite, np.maximum(np.abs(got), np.abs(want)), 1.0)
            ok = same_special | (finite & (err <= np.maximum(rtol * scale, atol)))
        bad = np.argwhere(~ok)
        if len(bad):
            at = tuple(bad[0])
            detail = f"{len(bad)} of {want.size} differ beyond {rtol:g} relative, first at {at}: {got[at]!r} != {want[at]!r}"
        else:
            rel = np.max(np.where(finite & (scale > 0), err / np.where(scale > 0, scale, 1.0), 0.0), initial=0.0)
            detail = f"{want.size} values within {rtol:g} relative (largest {rel:.1e}; {int(np.sum(~finite))} NaN/inf alike)"
        self.report(name, not len(bad), detail)


# ---- D16: propulsion power --------------------------------------------------

def power(v, e):
    p0, p1, utip, v0 = e["p0_w"], e["p1_w"], e["tip_speed_mps"], e["induced_velocity_mps"]
    d0, rho, s, a = e["fuselage_drag_ratio"], e["air_density_kg_m3"], e["rotor_solidity"], e["rotor_disc_area_m2"]
    return (p0 * (1 + 3 * v ** 2 / utip ** 2)
            + p1 * np.sqrt(np.sqrt(1 + v ** 4 / (4 * v0 ** 4)) - v ** 2 / (2 * v0 ** 2))
            + 0.5 * d0 * rho * s * a * v ** 3)


# ---- D31: road sample points and k-means -----------------------------------

def road_sample_points(road):
    """Every 10 m along each edge's first lane (index 0) by the shape's arc
    length, plus its end points, edges in bytewise id order."""
    first = {}
    for r, (edge, index) in enumerate(zip(road["lane_edge"], road["lane_index"])):
        if index == 0:
            first[edge] = r
    points = []
    off, xs, ys = road["lane_offset"], road["x"], road["y"]
    for edge in sorted(first, key=lambda e: e.encode()):
        r = first[edge]
        x = [float(v) for v in xs[off[r]:off[r + 1]]]
        y = [float(v) for v in ys[off[r]:off[r + 1]]]
        cum = [0.0]
        for j in range(len(x) - 1):
            dx, dy = x[j + 1] - x[j], y[j + 1] - y[j]
            cum.append(cum[-1] + math.sqrt(dx * dx + dy * dy))
        length = cum[-1]
        points.append((x[0], y[0]))
        k, j = 1, 0
        while 10.0 * k < length - 0.001:
            s = 10.0 * k
            while cum[j + 1] < s:
                j += 1
            t = (s - cum[j]) / (cum[j + 1] - cum[j])
            points.append((x[j] + t * (x[j + 1] - x[j]), y[j] + t * (y[j + 1] - y[j])))
            k += 1
        points.append((x[-1], y[-1]))
    return np.array(points)


def nearest(points, centres):
    d2 = np.empty((len(points), len(centres)))
    for c, (cx, cy) in enumerate(centres):
        dx, dy = points[:, 0] - cx, points[:, 1] - cy
        d2[:, c] = dx * dx + dy * dy
    return np.argmin(d2, axis=1), d2  # argmin: a tie to the lower index


def kmeans(points, k, seed):
    """k-means++ from stream 64 of D7 (exactly k draws), then Lloyd
    iterations until no point changes cluster or 100 (D31)."""
    rng = Stream(seed, 64)
    n = len(points)
    centres = [tuple(points[int(math.floor(rng.uniform() * n))])]
    while len(centres) < k:
        u = rng.uniform()
        _, d2 = nearest(points, centres)
        d2 = d2.min(axis=1)
        running = np.cumsum(d2)  # sequential: points in order
        total = running[-1]
        if total == 0:
            pick = int(math.floor(u * n))
        else:
            above = np.nonzero(running > u * total)[0]
            pick = int(above[0]) if len(above) else n - 1
        centres.append(tuple(points[pick]))
    centres = np.array(centres)
    assign, _ = nearest(points, centres)
    iterations = 0
    for iterations in range(1, 101):
        for c in range(k):
            mine = points[assign == c]
            if len(mine):
                centres[c] = (np.cumsum(mine[:, 0])[-1] / len(mine), np.cumsum(mine[:, 1])[-1] / len(mine))
        again, _ = nearest(points, centres)
        changed = np.any(again != assign)
        assign = again
        if not changed:
            break
    return centres, iterations


# ---- D5: arc length on an ellipse ------------------------------------------

def arc(a, b, phi0, phi1):
    nodes, weights = np.polynomial.legendre.leggauss(32)
    if phi1 < phi0:
        phi1 += 2 * np.pi
    u = 0.5 * (phi1 - phi0) * nodes + 0.5 * (phi1 + phi0)
    return 0.5 * (phi1 - phi0) * np.sum(weights * np.sqrt(a ** 2 * np.sin(u) ** 2 + b ** 2 * np.cos(u) ** 2))


# ---- the recomputation ------------------------------------------------------

def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("trace")
    p.add_argument("dataset")
    p.add_argument("--expect-hover-kmeans", action="store_true",
                   help="the policy must be hover, its points D31's k-means over the trace's road")
    p.add_argument("--every-uav-serves", action="store_true",
                   help="every UAV must serve a vehicle at some step (recomputed counts)")
    args = p.parse_args()
    chk = Checker()

    with h5py.File(args.trace, "r") as f:
        tr = {k: f[k][...] for k in ("steps/time", "steps/offset", "records/x", "records/y", "records/speed",
                                     "records/vehicle", "records/leader", "records/leader_gap",
                                     "records/leader_speed", "vehicles/emergency")}
        coll = {k: f["collisions/" + k][...] for k in ("step", "collider", "victim")}
        road = {k: f["road/" + k][...] for k in ("lane_edge", "lane_index", "lane_offset", "x", "y")}
        road["lane_edge"] = [text(e) for e in road["lane_edge"]]
        trace_hash = text(f.attrs["content_hash"])
        leaders = "leader" in [text(a) for a in np.atleast_1d(f.attrs["fcd_attributes"])]
        fragment = text(f.attrs.get("traffic_scenario_replay", ""))
    with h5py.File(args.dataset, "r") as f:
        obs = f["observations"][...]
        features = [text(n) for n in f["observations"].attrs["features"]]
        det = {k: f["details/" + k][...] for k in f["details"].keys()}
        ds_time = f["time"][...]
        collisions = f["collisions"][...]
        cfg = tomllib.loads(text(f.attrs["config"]))
        source = text(f.attrs["trajectory_source"])
        ds_trace_hash = text(f.attrs["trace_content_hash"])
        seed = int(f.attrs["seed"])
        pv = {k: f["per_vehicle/" + k][...] for k in ("offset", "vehicle", "serving_uav", "sinr", "rate", "delay",
                                                      "risky_time", "blocking_time")} if "per_vehicle" in f else None
    F = {n: k for k, n in enumerate(features)}
    chk.exact("trace_content_hash", ds_trace_hash, trace_hash)

    T, U = obs.shape[0], obs.shape[1]
    off = tr["steps/offset"].astype(np.int64)
    chk.exact("/time = the trace's /steps/time", ds_time, tr["steps/time"])
    chk.exact("/details/vehicles = records per step", det["vehicles"], np.diff(off).astype(np.int32))

    uav, traj, ch, en, qu = cfg["uav"], cfg["trajectory"], cfg["channel"], cfg["energy"], cfg["queue"]
    step_s = cfg["scenario"]["step_s"]
    X, Y, Z = obs[:, :, F["x"]], obs[:, :, F["y"]], obs[:, :, F["z"]]
    policy = traj["policy"]
    chk.exact("trajectory_source", source, f"policy {policy}")
    if args.expect_hover_kmeans:
        chk.exact("the policy is hover (D31: the default over this road)", policy, "hover")

    # ---- the UAVs' positions: D29 hover, D4-D7 report ----
    if policy == "hover":
        hx, hy = np.asarray(traj["hover_x_m"], float), np.asarray(traj["hover_y_m"], float)
        if len(hx):
            chk.exact("hover x = config's trajectory.hover_x_m at every step (D29)", X, np.broadcast_to(hx, (T, U)))
            chk.exact("hover y = config's trajectory.hover_y_m at every step (D29)", Y, np.broadcast_to(hy, (T, U)))
        else:
            # D29: none given, the ring of hover_ring_radius_m at 360 i / U degrees.
            r = traj["hover_ring_radius_m"]
            angle = np.radians(360.0 * np.arange(U) / U)
            chk.close("hover x on the ring at 360 i / U degrees (D29)", X, np.broadcast_to(r * np.cos(angle), (T, U)),
                      atol=1e-12 * r)
            chk.close("hover y on the ring at 360 i / U degrees (D29)", Y, np.broadcast_to(r * np.sin(angle), (T, U)),
                      atol=1e-12 * r)
        chk.exact("hover z = trajectory.z0_m (D29)", Z, np.full((T, U), traj["z0_m"]))
        if args.expect_hover_kmeans:
            given = any(k in fragment for k in ("hover_x_m", "hover_ring_radius_m"))
            chk.report("the scenario gives no hover points of its own", not given,
                       "its replay fragment names them" if given else "k-means expected (D31)")
            if len(road["lane_edge"]) == 0:
                chk.report("the trace has road lanes", False, "none: the visited cells are not recomputed")
            else:
                points = road_sample_points(road)
                centres, iterations = kmeans(points, U, seed)
                chk.report("k-means converged", iterations < 100,
                           f"{iterations} Lloyd iterations over {len(points)} points")
                chk.close("hover points = k-means over the road sample points (D31)",
                          np.stack([hx, hy], axis=1), centres)
    elif policy == "report":
        dz = traj["vertical_speed_kmh"] / 3.6 * step_s
        zs = np.empty((T, U))
        for i in range(U):
            rng, level = Stream(seed, i), 0
            zs[0, i] = traj["z0_m"]
            for t in range(1, T):
                u = rng.uniform()
                nxt = level + (1 if u < traj["p_up"] else -1)
                znew = traj["z0_m"] + nxt * dz
                if traj["z_min_m"] <= znew <= traj["z_max_m"]:
                    level = nxt
                zs[t, i] = traj["z0_m"] + level * dz
        chk.close("report z: the D6 walk of the D7 streams", Z, zs)
        # D4, D5: on the ellipse, an arc of v_i * step_s per step from phase 0.
        on, arcs, want_arcs, start = [], [], [], []
        for i in range(U):
            a, b = traj["semi_axis_a_m"][i], traj["semi_axis_b_m"][i]
            rot = math.radians(traj["rotation_deg"][i])
            dx, dy = X[:, i] - traj["center_x_m"][i], Y[:, i] - traj["center_y_m"][i]
            ex, ey = math.cos(rot) * dx + math.sin(rot) * dy, -math.sin(rot) * dx + math.cos(rot) * dy
            on.append((ex / a) ** 2 + (ey / b) ** 2)
            phi = np.arctan2(ey / b, ex / a)
            start.append(phi[0])
            arcs += [arc(a, b, phi[t - 1], phi[t]) for t in range(1, T)]
            want_arcs += [uav["speeds_kmh"][i] / 3.6 * step_s] * (T - 1)
        chk.close("report x, y on the D4 ellipse", np.array(on), np.ones((U, T)), rtol=1e-9)
        chk.close("report phase 0 at t = 0 (D5)", np.array(start) + 1.0, np.ones(U), rtol=1e-9)
        chk.close("report arc per step = v_i step_s (D5)", np.array(arcs), np.array(want_arcs), rtol=1e-9)

    # ---- D6, D28: heading; D16, D17, D28: move energy ----
    heading = np.zeros((T, U))
    heading[1:] = np.sign(Z[1:] - Z[:-1])
    chk.exact("heading (D6, D28)", obs[:, :, F["heading"]], heading)
    move = np.zeros((T, U))
    if policy == "report":
        v = np.broadcast_to(np.asarray(uav["speeds_kmh"], float) / 3.6, (T - 1, U))
    else:
        dx, dy = X[1:] - X[:-1], Y[1:] - Y[:-1]
        v = np.sqrt(dx * dx + dy * dy) / step_s
    move[1:] = power(v, en) * step_s + uav["weight_n"] * np.maximum(Z[1:] - Z[:-1], 0.0)
    chk.close("energy_move (D16, D17, D28)", det["energy_move"], move)

    # ---- constants of D10-D14, D19-D23 ----
    fc, c = ch["carrier_frequency_hz"], ch["speed_of_light_mps"]
    la, lb = ch["los_a"], ch["los_b"]
    B = ch["bandwidth_hz"]
    noise = 10 ** ((ch["noise_density_dbm_per_hz"] - 30) / 10) * B   # D12
    p_tx = uav["tx_power_w"]
    bits = 8 * ch["message_size_bytes"]
    interfere = ch["interference"] == "all"
    R = uav["range_m"]
    if qu["service"] == "soc":
        EB = np.array([8 * qu["safety_size_bytes"], 8 * qu["state_size_bytes"]]) / (qu["soc_cores"] * qu["soc_clock_hz"])
    else:
        EB = np.array([1.0, 1.0]) / qu["service_rate_hz"]
    EB2 = np.array([2 * EB[0] ** 2, EB[1] ** 2])                     # D20
    rates = np.array([qu["safety_rate_per_vehicle_hz"], qu["state_rate_per_vehicle_hz"]])
    req_bits = 8 * np.array([qu["safety_size_bytes"], qu["state_size_bytes"]])
    deadline = cfg["delay"]["deadline_s"]
    sf = cfg["safety"]

    def fspl(d):
        return 20 * np.log10(4 * np.pi * fc * np.maximum(d, 1.0) / c)

    # ---- D24-D26: episode durations per record ----
    risky_t = np.full(len(tr["records/x"]), np.nan)
    block_t = np.full(len(tr["records/x"]), np.nan)
    if leaders:
        nveh = len(tr["vehicles/emergency"])
        last = np.full(nveh, -2)
        rcount, bcount = np.zeros(nveh, np.int64), np.zeros(nveh, np.int64)
        emergency = tr["vehicles/emergency"].astype(bool)
        for t in range(T):
            lo, hi = off[t], off[t + 1]
            veh, lead = tr["records/vehicle"][lo:hi], tr["records/leader"][lo:hi]
            gap, vl, sp = tr["records/leader_gap"][lo:hi], tr["records/leader_speed"][lo:hi], tr["records/speed"][lo:hi]
            with np.errstate(invalid="ignore"):
                risky = (lead >= 0) & (gap >= 0) & (gap <= sf["leader_distance_m"]) & (sp > vl) & \
                        (gap < sf["ttc_s"] * (sp - vl))
                blocker = emergency[veh] & (lead >= 0) & (gap >= 0) & (gap <= sf["blocking_distance_m"])
            blocked_leaders = set(int(v) for v in lead[blocker])
            blocking = np.array([int(v) in blocked_leaders for v in veh], dtype=bool)
            cont = last[veh] == t - 1
            rcount[veh] = np.where(risky, np.where(cont, rcount[veh], 0) + 1, 0)
            bcount[veh] = np.where(blocking, np.where(cont, bcount[veh], 0) + 1, 0)
            last[veh] = t
            risky_t[lo:hi] = rcount[veh] * step_s
            block_t[lo:hi] = bcount[veh] * step_s

    # ---- per step: coverage (D8), D2V (D9-D14), D2D (D15), queue and delay (D19-D23) ----
    names = ("vehicles_in_range", "served", "uncovered", "d2v_mean", "d2v_sum", "d2d", "sojourn1", "sojourn2",
             "unstable", "delay", "delay1", "delay2", "miss", "risky", "blocking")
    out = {n: np.zeros((T, U)) for n in names}
    out["uncovered"] = np.zeros(T)
    n_rec = len(tr["records/x"])
    pv_serving, pv_sinr = np.full(n_rec, -1), np.full(n_rec, np.nan)
    pv_rate, pv_delay = np.full(n_rec, np.nan), np.full(n_rec, np.nan)
    for t in range(T):
        lo, hi = off[t], off[t + 1]
        vx, vy = tr["records/x"][lo:hi], tr["records/y"][lo:hi]
        n = hi - lo
        dx = vx[None, :] - X[t][:, None]
        dy = vy[None, :] - Y[t][:, None]
        dh = np.sqrt(dx * dx + dy * dy)                                      # [U, n]
        z = Z[t][:, None]
        theta = np.degrees(np.arctan2(z, dh))                               # D9
        plos = 1 / (1 + la * np.exp(-lb * (theta - la)))
        d3 = np.sqrt(z * z + dh * dh)
        pl = fspl(d3) + plos * ch["eta_los_db"] + (1 - plos) * ch["eta_nlos_db"]   # D10
        rx = p_tx * 10 ** (-pl / 10)                                        # D11, D13: p G
        sinr = np.empty((U, n))
        for i in range(U):
            others = sum((rx[m] for m in range(U) if m != i), np.zeros(n)) if interfere else 0.0
            sinr[i] = rx[i] / (others + noise)
        rate = B * np.log2(1 + sinr)
        in_range = dh <= R                                                  # D8
        masked = np.where(in_range, sinr, -np.inf)
        best = np.argmax(masked, axis=0)                                    # ties: lowest index
        covered = in_range.any(axis=0)
        serving = np.where(covered, best, -1)
        out["vehicles_in_range"][t] = in_range.sum(axis=1)
        out["uncovered"][t] = np.sum(~covered)
        # D15: D2D between the UAVs.
        for i in range(U):
            total = 0.0
            for m in range(U):
                if m == i:
                    continue

                def gain(a, b):
                    d = math.sqrt((X[t, a] - X[t, b]) ** 2 + (Y[t, a] - Y[t, b]) ** 2 + (Z[t, a] - Z[t, b]) ** 2)
                    return 10 ** (-(fspl(d) + ch["eta_d2d_db"]) / 10)
                interf = sum(p_tx * gain(k, m) for k in range(U) if k not in (i, m)) if interfere else 0.0
                s = p_tx * gain(i, m) / (interf + noise)
                total += bits / (B * math.log2(1 + s)) * p_tx
            out["d2d"][t, i] = total
        rec = np.arange(n)
        for i in range(U):
            mine = rec[serving == i]
            k = len(mine)
            out["served"][t, i] = k
            lam = rates * k                                                  # D19
            rho = lam * EB
            if rho.sum() >= 1:                                               # D21
                S = np.array([np.inf, np.inf])
                out["unstable"][t, i] = 1
            elif qu["discipline"] == "preemptive":
                S = np.array([EB[0] + lam[0] * EB2[0] / (2 * (1 - rho[0])),
                              EB[1] / (1 - rho[0]) + (lam[0] * EB2[0] + lam[1] * EB2[1]) /
                              (2 * (1 - rho[0]) * (1 - rho[0] - rho[1]))])
            else:
                w0 = (lam[0] * EB2[0] + lam[1] * EB2[1]) / 2
                S = np.array([EB[0] + w0 / (1 - rho[0]), EB[1] + w0 / ((1 - rho[0]) * (1 - rho[0] - rho[1]))])
            out["sojourn1"][t, i], out["sojourn2"][t, i] = S
            C = rate[i, mine]
            e = bits / C * p_tx                                              # D14
            out["d2v_sum"][t, i] = e.sum()
            out["d2v_mean"][t, i] = e.mean() if k else 0.0                   # D18
            prop = d3[i, mine] / c
            W1 = prop + req_bits[0] / C + S[0] + prop + bits / C             # D22
            W2 = prop + req_bits[1] / C + S[1] + prop + bits / C
            w = (rates[0] * W1 + rates[1] * W2) / rates.sum()                # D23
            miss = (rates[0] * (W1 > deadline) + rates[1] * (W2 > deadline)) / rates.sum()
            for name, values in (("delay", w), ("delay1", W1), ("delay2", W2), ("miss", miss),
                                 ("risky", risky_t[lo:hi][mine]), ("blocking", block_t[lo:hi][mine])):
                out[name][t, i] = values.mean() if k else np.nan
            pv_serving[lo + mine], pv_sinr[lo + mine] = i, sinr[i, mine]
            pv_rate[lo + mine], pv_delay[lo + mine] = C, w

    chk.exact("vehicles_in_range (D8)", det["vehicles_in_range"], out["vehicles_in_range"].astype(np.int32))
    chk.exact("vehicles: served by the best in-range SINR (D8-D13)", obs[:, :, F["vehicles"]], out["served"])
    chk.exact("uncovered_vehicles (D8)", det["uncovered_vehicles"], out["uncovered"].astype(np.int32))
    chk.close("energy_d2v_mean (D14, D18)", det["energy_d2v_mean"], out["d2v_mean"])
    chk.close("energy_d2v_sum (D14, D18)", det["energy_d2v_sum"], out["d2v_sum"])
    chk.close("energy_d2d (D15)", det["energy_d2d"], out["d2d"])
    chk.close("mean_energy (D18)", obs[:, :, F["mean_energy"]], out["d2v_mean"] + out["d2d"] + move)
    chk.close("queue_sojourn_safety (D19-D21)", det["queue_sojourn_safety"], out["sojourn1"])
    chk.close("queue_sojourn_state (D19-D21)", det["queue_sojourn_state"], out["sojourn2"])
    chk.exact("queue_unstable (D21)", det["queue_unstable"], out["unstable"].astype(np.int8))
    chk.close("mean_delay (D22, D23)", obs[:, :, F["mean_delay"]], out["delay"])
    chk.close("delay_safety_mean (D22)", det["delay_safety_mean"], out["delay1"])
    chk.close("delay_state_mean (D22)", det["delay_state_mean"], out["delay2"])
    chk.close("deadline_miss_share (D23)", det["deadline_miss_share"], out["miss"])
    chk.close("mean_risky_time (D24, D26)", obs[:, :, F["mean_risky_time"]], out["risky"])
    chk.close("mean_blocking_time (D25, D26)", obs[:, :, F["mean_blocking_time"]], out["blocking"])

    # ---- D3: collision events ----
    pairs = {}
    for s, a, b in zip(coll["step"], coll["collider"], coll["victim"]):
        if s >= 0:
            pairs.setdefault((int(a), int(b)), set()).add(int(s))
    events = np.zeros(T, np.int32)
    for steps in pairs.values():
        for s in steps:
            if s - 1 not in steps:
                events[s] += 1
    chk.exact(f"collisions (D3; {len(coll['step'])} rows in the trace)", collisions, events)

    if pv is not None:
        chk.exact("per_vehicle/offset", pv["offset"], tr["steps/offset"])
        chk.exact("per_vehicle/vehicle", pv["vehicle"], tr["records/vehicle"])
        chk.exact("per_vehicle/serving_uav (D8)", pv["serving_uav"], pv_serving.astype(np.int32))
        chk.close("per_vehicle/sinr (D13)", pv["sinr"], pv_sinr)
        chk.close("per_vehicle/rate (D13)", pv["rate"], pv_rate)
        chk.close("per_vehicle/delay (D23)", pv["delay"], pv_delay)
        chk.close("per_vehicle/risky_time (D26)", pv["risky_time"], risky_t)
        chk.close("per_vehicle/blocking_time (D26)", pv["blocking_time"], block_t)

    served_any = out["served"].sum(axis=0).astype(int)
    print(f"steps {T}, UAVs {U}, records {n_rec}, served vehicle-steps per UAV {served_any.tolist()}")
    # What the data exercised: cases that are absent were checked only as zeros.
    served = out["served"] > 0
    print(f"exercised: {int(np.sum(out['uncovered'] > 0))} steps with uncovered vehicles, "
          f"{int(np.sum(out['vehicles_in_range'] > out['served']))} UAV-steps with in-range vehicles served by another, "
          f"{int(np.sum(served & (out['risky'] > 0)))} UAV-steps with risky vehicles, "
          f"{int(np.sum(served & (out['blocking'] > 0)))} with blocking ones, "
          f"{int(out['unstable'].sum())} unstable queues, {int(np.sum(out['miss'][served] > 0))} with deadline misses, "
          f"{int(events.sum())} collision events")
    if args.every_uav_serves:
        idle = [i + 1 for i in range(U) if served_any[i] == 0]
        chk.report("every UAV serves a vehicle at some step", not idle,
                   f"UAVs {idle} serve none" if idle else f"all {U} do")
    if chk.failures:
        print(f"FAIL: {chk.failures} checks disagree with the recomputation", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
