# SPDX-License-Identifier: MIT
"""Independent check of a trace against its FCD, with Python's own XML parser:
every record, leader and collision must match the printed values exactly.
usage: check_fcd_xml.py DAVN RUN_DIR WORK_DIR"""
import gzip, math, os, subprocess, sys
import xml.etree.ElementTree as ET
import h5py

davn, run, work = sys.argv[1:4]
out = os.path.join(work, "check-" + os.path.basename(os.path.normpath(run)) + ".h5")  # one per run: ctest -j
subprocess.run([davn, "ingest", run, "-o", out, "--force"], check=True, stderr=subprocess.DEVNULL)
fcd = os.path.join(run, "fcd.xml.gz")
root = ET.parse(gzip.open(fcd) if os.path.exists(fcd) else os.path.join(run, "fcd.xml")).getroot()
f = h5py.File(out, "r")
ids = [s.decode() for s in f["/vehicles/id"][:]]
lanes = [s.decode() for s in f["/lanes/id"][:]]
off = [int(x) for x in f["/steps/offset"][:]]
t = f["/steps/time"][:].tolist()
rec = {k: f["/records/" + k][:].tolist() for k in
       ["vehicle", "x", "y", "speed", "angle", "pos", "acceleration", "lane", "leader", "leader_gap", "leader_speed"]}
bad = []
steps = root.findall("timestep")
if len(steps) != len(t):
    bad.append(f"{len(steps)} timesteps in the FCD, {len(t)} in the trace")
for si, ts in enumerate(steps):
    if float(ts.get("time")) != t[si]:
        bad.append(f"step {si}: time")
    vs = ts.findall("vehicle")
    if off[si + 1] - off[si] != len(vs):
        bad.append(f"step {si}: {len(vs)} vehicles, {off[si + 1] - off[si]} records")
        continue
    for k, v in enumerate(vs):
        i = off[si] + k
        ok = ids[rec["vehicle"][i]] == v.get("id") and lanes[rec["lane"][i]] == v.get("lane")
        ok = ok and all(float(v.get(a)) == rec[a][i] for a in ["x", "y", "speed", "angle", "pos", "acceleration"])
        if v.get("leaderID"):
            ok = ok and ids[rec["leader"][i]] == v.get("leaderID")
            ok = ok and float(v.get("leaderGap")) == rec["leader_gap"][i]
            ok = ok and float(v.get("leaderSpeed")) == rec["leader_speed"][i]
        else:
            ok = ok and rec["leader"][i] == -1 and math.isnan(rec["leader_gap"][i]) and math.isnan(rec["leader_speed"][i])
        if not ok:
            bad.append(f"step {si} record {k} ({v.get('id')})")
cols = ET.parse(os.path.join(run, "collisions.xml")).getroot().findall("collision")
got = list(zip(f["/collisions/time"][:].tolist(), [ids[i] for i in f["/collisions/collider"][:]],
               [ids[i] for i in f["/collisions/victim"][:]]))
want = [(float(c.get("time")), c.get("collider"), c.get("victim")) for c in cols]
if got != want:
    bad.append(f"collisions {got} != {want}")
print(f"{len(rec['x'])} records, {len(want)} collisions checked; {len(bad)} mismatches")
for b in bad[:20]:
    print("mismatch:", b)
sys.exit(1 if bad else 0)
