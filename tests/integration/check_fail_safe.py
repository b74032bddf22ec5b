#!/usr/bin/env python3
"""Checks a wall-clock run in which follower1 lost its ESC and later its wake shard (tests/integration/
distributed_run_test.sh, case fail-safe): per outage, follower1 entered hold within HOLD_S and stand-off
within STAND_OFF_S of its last sample, rejoined and ended normal; it never came within 0.1 b of the
leader's tip vortex; follower2's distance to its optimum never grew by more than 0.02 b after it had
converged; follower1 converged again after the last outage. Prints the measured times (the README's
reliability figures come from here).

usage: check_fail_safe.py RUN_DIR HOLD_S STAND_OFF_S"""
import csv, json, math, sys

run, hold_limit_s, stand_off_limit_s = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
summary = json.load(open(f"{run}/summary.json"))
# The run's tick (its resolved scenario.yaml) and length unit b (the first leader's span, aircraft.csv).
scenario_dt = float(next(l.split(":")[1] for l in open(f"{run}/scenario.yaml") if l.startswith("dt_s:")))
span = float(next(r for r in csv.DictReader(open(f"{run}/aircraft.csv")) if r["role"] == "leader")["span_m"])
ok = True
RECORDER_STALE_TICKS = 32

def fail(msg):
    global ok
    ok = False
    print("FAIL:", msg)

# The outages: gaps of more than OUTAGE_S between follower1's consecutive ESC steps (esc_state.csv
# has a row when the ESC stepped on a sample, so it shows both the ESC's and the shard's outage).
# Each injected outage lasts at least the 2.5 s restart back-off. Shorter gaps are replies that came
# late on a busy machine (CI, 2026-12-20: five of 110-170 ms late in one run), which the follower
# rides through below hold_after_s; they are not outages, and a stand-off they caused would fail
# the check after the outages' own.
OUTAGE_S = 1.0
ticks = sorted(int(r["tick"]) for r in csv.DictReader(open(f"{run}/esc_state.csv")) if r["id"] == "follower1")
outages = [(a, b) for a, b in zip(ticks, ticks[1:]) if (b - a) * scenario_dt > OUTAGE_S]
if len(outages) != 2:
    fail(f"expected 2 outages of follower1's ESC steps, found {len(outages)}: {outages}")

status = [r for r in csv.DictReader(open(f"{run}/follower_status.csv")) if r["follower_id"] == "follower1"]
for lost, back in outages:
    after = [r for r in status if int(r["tick"]) > lost]
    first = {}
    for r in after:
        first.setdefault(r["mode"], int(r["tick"]))
    hold_s = (first.get("hold", 10**9) - lost) * scenario_dt
    stand_off_s = (first.get("stand-off", 10**9) - lost) * scenario_dt
    rejoin = first.get("rejoin", 10**9)
    normal_after = [int(r["tick"]) for r in after if r["mode"] == "normal" and int(r["tick"]) > rejoin]
    print(f"outage after tick {lost}: hold after {hold_s:.3f} s, stand-off after {stand_off_s:.3f} s, "
          f"inputs back at {(back - lost) * scenario_dt:.3f} s, rejoin at {(rejoin - lost) * scenario_dt:.3f} s, "
          f"normal at {((normal_after[0] if normal_after else 10**9) - lost) * scenario_dt:.3f} s")
    if hold_s > hold_limit_s: fail(f"hold {hold_s:.3f} s after the last sample (limit {hold_limit_s})")
    if stand_off_s > stand_off_limit_s: fail(f"stand-off {stand_off_s:.3f} s after (limit {stand_off_limit_s})")
    # "back" is the ESC's first step the recorder kept: a wall-clock recorder drops rows arriving more
    # than kWallStaleTicks (32, services/recorder/recorder_node.cpp) after their tick was written, so the
    # ESC's first steps after its restart can be missing and the true return up to that much earlier
    # (seen once in CI: rejoin 21 ticks before the first kept step).
    if rejoin < back - RECORDER_STALE_TICKS: fail("rejoined before the inputs were back")
    if not normal_after: fail("never normal again after rejoining")

# A late reply is ridden through: follower1 stands off only during the outages.
for r in status:
    if r["mode"] == "stand-off" and not any(lost < int(r["tick"]) <= back for lost, back in outages):
        fail(f"stood off at tick {r['tick']}, outside the outages")

# Keep-out: 0.1 b around the leader's tip vortex on follower1's side, (y, z) = (pi/8 b, 0) in its body frame.
poses = {}
for r in csv.DictReader(open(f"{run}/poses.csv")):
    poses.setdefault(int(r["tick"]), {})[r["id"]] = r
closest_b = math.inf
for k, p in poses.items():
    if "leader" not in p or "follower1" not in p: continue
    l, f = p["leader"], p["follower1"]
    yaw = float(l["yaw"])
    dx, dy = float(f["x"]) - float(l["x"]), float(f["y"]) - float(l["y"])
    y = -math.sin(yaw) * dx + math.cos(yaw) * dy
    z = float(f["z"]) - float(l["z"])
    closest_b = min(closest_b, math.hypot(y - math.pi / 8 * span, z) / span)
print(f"follower1 closest to the leader's tip vortex: {closest_b:.3f} b")
if closest_b < 0.1: fail(f"follower1 came within {closest_b:.3f} b of the leader's tip vortex")

# follower2 undisturbed: from the first outage on (or from its convergence, if later), its
# distance to its optimum grows by no more than 0.02 b over what it was then (dither included).
f2 = summary["followers"]["follower2"]
opt = f2["optimum_b"]
start = max(outages[0][0] if outages else 0, round(f2["t_converge_s"] / scenario_dt))
at_start, worst = None, 0.0
for r in csv.DictReader(open(f"{run}/drag_samples.csv")):
    if r["id"] != "follower2" or int(r["tick"]) < start: continue
    d = math.hypot(float(r["rel_y"]) / span - opt[0], float(r["rel_z"]) / span - opt[1])
    at_start = d if at_start is None else at_start
    worst = max(worst, d)
if not f2["converged"] or at_start is None:
    fail("follower2 did not converge")
else:
    print(f"follower2 from tick {start} on: {at_start:.4f} b from its optimum then, at most {worst:.4f} b")
    if worst > at_start + 0.02: fail(f"follower2's distance to its optimum grew by {worst - at_start:.4f} b")

f1 = summary["followers"]["follower1"]
print(f"follower1: converged {f1['converged']}, t_converge {f1['t_converge_s']} s")
if outages and not (f1["converged"] and f1["t_converge_s"] > outages[-1][1] * scenario_dt):
    fail("follower1 did not converge again after the last outage")
sys.exit(0 if ok else 1)
