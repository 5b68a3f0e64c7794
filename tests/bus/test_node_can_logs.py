"""CAN logs of a short two-node run, read back by independent tools.

Usage: test_node_can_logs.py AMTCAL_PLANT_NODE AMTCAL_TCU_NODE TCU_DBC BENCH_IO_DBC

Runs amtcal-plant-node over a socketpair with its TCU node thread (0.2 s of plant time) and
amtcal-tcu-node with its simulated ECUs (0.12 s), each with --can-log. Each log is read with
python-can's LogReader and cantools' log parser (both must read every line alike); every frame
decodes with cantools (strict) against the DBCs with its DBC length; every E2E CRC verifies with
autosar-e2e; the alive counter of each message and direction never repeats, and advances by
exactly one per frame on the frames the logging node sent unless it reported send failures; as
many frames are logged as the node reports sent (and, for the TCU node, received). A --can-log
file that cannot be created is one line on stderr naming it, exit 2.
"""

import os
import re
import subprocess
import sys
import tempfile
import time

from can_check import Failures, check_log_frames, load_strict, message_by_id, read_log


def run(cmd, failures, what):
    start = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    failures.check(r.returncode == 0, f"{what}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout, start, time.time()


def number(pattern, text, failures, what):
    m = re.search(pattern, text)
    failures.check(m is not None, f"{what}: report has no match for {pattern!r}")
    return [int(g) for g in m.groups()] if m else [0] * re.compile(pattern).groups


def main():
    plant_exe, tcu_exe, tcu_dbc, bench_dbc = sys.argv[1:5]
    failures = Failures()
    dbs = load_strict([tcu_dbc, bench_dbc], failures)
    with tempfile.TemporaryDirectory(prefix="amtcal-can-log-") as tmp:
        # The two-node run: plant node + its TCU node thread over one socketpair.
        plant_log = os.path.join(tmp, "plant.log")
        out, t0, t1 = run([plant_exe, "--channel", "socketpair", "--duration-s", "0.2", "--can-log", plant_log],
                          failures, "amtcal-plant-node")
        sent, sent_failed = number(r"CAN: (\d+) frames out \((\d+) failed\)", out, failures, "plant node")
        logged, = number(r"CAN log .*: (\d+) frames \(0 write failures\)", out, failures, "plant node")
        frames = read_log(plant_log, failures)
        failures.check(logged == len(frames), f"plant log: {len(frames)} frames, the node logged {logged}")
        failures.check(sum(1 for f in frames if not f[4]) == sent,
                       f"plant log: {sum(1 for f in frames if not f[4])} sent frames, the node sent {sent}")
        received = [f for f in frames if f[4]]
        failures.check(any(message_by_id(dbs, f[2]).name == "BIO_Valves" for f in received if message_by_id(dbs, f[2])),
                       "plant log: no actuator frame received from the TCU")
        streams, gaps_sent, _ = check_log_frames(plant_log, frames, dbs, "socketpair", (t0 - 1.0, t1 + 1.0), failures)
        failures.check(gaps_sent <= sent_failed, f"plant log: {gaps_sent} counter gaps, {sent_failed} send failures")
        # Both buses' messages, both directions: 4 sensor + 4 ECU frames sent, 2 actuator + 2 TCU received.
        failures.check(streams == 12, f"plant log: {streams} message streams, expected 12")

        tcu_log = os.path.join(tmp, "tcu.log")
        out, t0, t1 = run([tcu_exe, "--channel", "socketpair", "--duration-s", "0.12", "--can-log", tcu_log],
                          failures, "amtcal-tcu-node")
        frames_in, frames_out, tx_failed = number(r"CAN: (\d+) frames in, (\d+) out, (\d+) tx failures", out,
                                                  failures, "tcu node")
        frames = read_log(tcu_log, failures)
        failures.check(sum(1 for f in frames if not f[4]) == frames_out, "tcu log: sent frames != the node's count")
        failures.check(sum(1 for f in frames if f[4]) == frames_in, "tcu log: received frames != the node's count")
        streams, gaps_sent, _ = check_log_frames(tcu_log, frames, dbs, "socketpair", (t0 - 1.0, t1 + 1.0), failures)
        failures.check(gaps_sent <= tx_failed, f"tcu log: {gaps_sent} counter gaps, {tx_failed} send failures")
        failures.check(streams == 6, f"tcu log: {streams} message streams, expected 6")

        # A log that cannot be created: one line naming option and file, exit 2.
        bad = os.path.join(tmp, "missing-dir", "x.log")
        r = subprocess.run([tcu_exe, "--duration-s", "0.01", "--can-log", bad], capture_output=True, text=True)
        failures.check(r.returncode == 2 and r.stderr.count("\n") == 1 and "--can-log" in r.stderr and bad in r.stderr,
                       f"bad --can-log: exit {r.returncode}, stderr {r.stderr!r}")
    return failures.exit_code("plant and TCU node CAN logs read by python-can and cantools, decoded and E2E-checked")


if __name__ == "__main__":
    sys.exit(main())
