"""Both DBCs against the C++ codec, with cantools as the independent decoder.

Usage: test_dbc_codec_cantools.py AMTCAL_CODEC_FRAMES TCU_DBC BENCH_IO_DBC

1. The DBCs load without error or warning in cantools (strict) and canmatrix, the baud rate in
   the Baudrate attribute, every message with its E2E header (CRC byte 0, alive counter 0..14),
   E2E data ID, cycle time and send type; every enumeration's range is that of its value table.
2. amtcal_codec_frames packs frames through the real codec (table-driven encoder, the TCU's own
   TCU_Status / TCU_Diag packers, the bench-I/O sender) and prints the physical values it
   packed; cantools decodes the same bytes: every signal within one LSB of it (half a step of
   rounding), with values outside [min, max] clamped as the DBC's range says.
3. The CRC of every frame verifies with autosar-e2e, and each stream's alive counter runs
   0, 1, ..., 14, 0 per message.
"""

import json
import subprocess
import sys

from can_check import COUNTER_MODULO, Failures, counter_of, crc_ok, load_strict

# Signals whose range is wider than their value table, with the reason.
OPEN_VALUE_TABLES = {
    # DTC numbers are calibration values (dem.event[].dtc): any 3-byte DTC may be sent; the
    # value table names the default ones.
    "LatestConfirmedDtc",
}


def check_dbc(db, path, failures):
    failures.check(db.dbc.attributes["Baudrate"].value in (500000, 1000000), f"{path}: Baudrate attribute")
    for m in db.messages:
        where = f"{path} {m.name}"
        sig = {s.name: s for s in m.signals}
        crc, counter = sig.get(m.name + "_CRC"), sig.get(m.name + "_AliveCounter")
        failures.check(crc is not None and crc.start == 0 and crc.length == 8, f"{where}: CRC in byte 0")
        failures.check(counter is not None and counter.start == 8 and counter.length == 4
                       and counter.maximum == COUNTER_MODULO - 1, f"{where}: alive counter 0..14 in byte 1")
        failures.check(m.cycle_time is not None and m.cycle_time > 0, f"{where}: GenMsgCycleTime")
        failures.check(m.send_type == "Cyclic", f"{where}: GenMsgSendType {m.send_type}")
        failures.check(int(m.dbc.attributes["E2E_DataID"].value) > 0, f"{where}: E2E_DataID")
        for s in m.signals:
            failures.check(s.raw_initial is not None, f"{where}.{s.name}: GenSigStartValue")
            if s.choices and s.name not in OPEN_VALUE_TABLES:
                keys = sorted(int(k) for k in s.choices)
                failures.check((s.minimum, s.maximum) == (keys[0], keys[-1]),
                               f"{where}.{s.name}: range [{s.minimum}, {s.maximum}] but values {keys[0]}..{keys[-1]}")
                failures.check(keys == list(range(keys[0], keys[-1] + 1)), f"{where}.{s.name}: gaps in {keys}")


def main():
    exe, tcu_dbc, bench_dbc = sys.argv[1:4]
    failures = Failures()
    dbs = dict(zip(("tcu", "bench_io"), load_strict([tcu_dbc, bench_dbc], failures)))
    for name, path in (("tcu", tcu_dbc), ("bench_io", bench_dbc)):
        check_dbc(dbs[name], path, failures)
    # The enumerations the TCU sends, by name (the C++ enums are checked against VAL_ in
    # test_can_dbc_tables.cpp): spot checks that cantools reads the same tables.
    status = dbs["tcu"].get_message_by_name("TCU_Status")
    failures.check(str(status.get_signal_by_name("ShiftState").choices[8]) == "Failsafe", "ShiftState 8 Failsafe")
    failures.check(str(status.get_signal_by_name("CurrentGear").choices[6]) == "R", "CurrentGear 6 R")

    lines = subprocess.run([exe], check=True, capture_output=True, text=True).stdout.splitlines()
    frames = [json.loads(line) for line in lines]
    counters = {}
    decoded_signals = 0
    for f in frames:
        db = dbs[f["bus"]]
        m = db.get_message_by_frame_id(f["id"])
        data = bytes.fromhex(f["data"])
        where = f"{f['stream']} {m.name} {f['data']}"
        if not failures.check(m.name == f["message"] and len(data) == m.length, f"{where}: name/DLC"):
            continue
        decoded = m.decode(data, decode_choices=False, scaling=True)
        for name, packed in f["values"].items():
            s = m.get_signal_by_name(name)
            expected = min(max(packed, s.minimum), s.maximum)
            lsb = abs(s.scale)
            ok = abs(decoded[name] - expected) <= 0.5 * lsb * (1 + 1e-3) + 1e-9
            failures.check(ok, f"{where}: {name} packed {packed}, cantools decodes {decoded[name]} (LSB {lsb})")
            decoded_signals += 1
        failures.check(crc_ok(m, data), f"{where}: E2E CRC does not verify with autosar-e2e")
        key = (f["bus"], f["stream"], m.name)
        expected_counter = counters.get(key, -1) + 1
        counter = counter_of(data)
        failures.check(counter == expected_counter % COUNTER_MODULO,
                       f"{where}: alive counter {counter}, expected {expected_counter % COUNTER_MODULO}")
        counters[key] = expected_counter
    # Every message of both DBCs was packed and decoded, and some streams wrapped the counter.
    packed = {(f["bus"], f["message"]) for f in frames}
    for name, db in dbs.items():
        for m in db.messages:
            failures.check((name, m.name) in packed, f"{name} {m.name}: never packed")
    failures.check(max(counters.values()) >= COUNTER_MODULO, "no stream wrapped its alive counter")
    return failures.exit_code(f"{len(frames)} frames, {decoded_signals} signal values, {len(counters)} streams")


if __name__ == "__main__":
    sys.exit(main())
