"""amtcal-sil --can-log: the in-process vehicle shift's bus, read back by independent tools.

Usage: test_sil_can_log.py AMTCAL_SIL TCU_DBC BENCH_IO_DBC SYNC_SCENARIO

A 400 ms vehicle run (driving in 1st, tip up at 100 ms) with --can-log. The log is read with
python-can and cantools' log parser; every frame decodes with cantools (strict) with its DBC
length and E2E CRC (autosar-e2e); nothing is lost in process, so every message's alive counter
steps by exactly one and its frames are exactly its GenMsgCycleTime apart, stamped with the
simulated time from 0; the TCU's messages are sent (T), the others received (R); TCU_Status
leaves Idle after the tip. A scenario without a CAN bus (the synchronizer bench) refuses
--can-log with one line, exit 2.
"""

import os
import subprocess
import sys
import tempfile

from can_check import Failures, check_log_frames, load_strict, message_by_id, read_log

SCENARIO = """
[scenario]
name = "can-log-tip-up"
kind = "vehicle-shift"

[vehicle]
shifts = ["1-2"]
lever = "M"
tip_at_ms = 100
max_ms = 400

[expect]
completes = false
"""


def main():
    sil, tcu_dbc, bench_dbc, sync_scenario = sys.argv[1:5]
    failures = Failures()
    dbs = load_strict([tcu_dbc, bench_dbc], failures)
    with tempfile.TemporaryDirectory(prefix="amtcal-sil-can-log-") as tmp:
        scenario = os.path.join(tmp, "tip.toml")
        with open(scenario, "w", encoding="ascii") as f:
            f.write(SCENARIO)
        log = os.path.join(tmp, "sil.log")
        r = subprocess.run([sil, "--scenario", scenario, "--out", os.path.join(tmp, "t.csv"), "--can-log", log],
                           capture_output=True, text=True, timeout=120)
        failures.check(r.returncode == 0, f"amtcal-sil: exit {r.returncode}: {r.stderr.strip()}")
        frames = read_log(log, failures)
        streams, gaps_sent, gaps_received = check_log_frames(log, frames, dbs, "sil", (0.0, 0.4), failures)
        failures.check(streams == 6, f"{streams} message streams, expected the 6 of the TCU's DBC")
        failures.check(gaps_sent == 0 and gaps_received == 0,
                       f"counter gaps: {gaps_sent} sent, {gaps_received} received")
        last_ts = {}
        shift_states = []
        for ts, _, can_id, data, is_rx in frames:
            m = message_by_id(dbs, can_id)
            if m is None:
                continue
            where = f"({ts:.6f}) {m.name}"
            failures.check(is_rx == (m.senders != ["TCU"]), f"{where}: direction {'R' if is_rx else 'T'}")
            ms = ts * 1000.0
            failures.check(abs(ms - round(ms)) < 1e-6, f"{where}: not on the 1 ms step")
            if can_id in last_ts:
                failures.check(abs((ts - last_ts[can_id]) * 1000.0 - m.cycle_time) < 1e-6,
                               f"{where}: {1000 * (ts - last_ts[can_id]):.3f} ms after the last, cycle {m.cycle_time}")
            else:
                failures.check(ts < m.cycle_time / 1000.0, f"{where}: first frame later than one cycle")
            last_ts[can_id] = ts
            if m.name == "TCU_Status":
                shift_states.append((ts, m.decode(data, decode_choices=False)["ShiftState"]))
        failures.check(all(s == 0 for t, s in shift_states if t < 0.1), "TCU_Status not Idle before the tip")
        failures.check(any(s != 0 for t, s in shift_states if t > 0.1), "TCU_Status never left Idle after the tip")

        r = subprocess.run([sil, "--scenario", sync_scenario, "--out", os.path.join(tmp, "s.csv"), "--can-log", log],
                           capture_output=True, text=True, timeout=120)
        failures.check(r.returncode == 2 and r.stderr.count("\n") == 1 and "--can-log" in r.stderr,
                       f"bench scenario with --can-log: exit {r.returncode}, stderr {r.stderr!r}")
    return failures.exit_code(f"amtcal-sil CAN log: {len(frames)} frames")


if __name__ == "__main__":
    sys.exit(main())
