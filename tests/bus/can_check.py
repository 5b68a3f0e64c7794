"""Shared checks of amtcal CAN frames against the two DBCs with independent tools: cantools
(strict) decodes, autosar-e2e verifies the E2E profile 1 CRC. Used by the DBC/codec test and the
CAN-log test."""

import io
import logging
import warnings

import can
import cantools
import canmatrix.formats
from e2e import p01

COUNTER_MODULO = 15  # E2E profile 1 alive counter: 0..14, 15 never sent


class Failures:
    def __init__(self):
        self.messages = []

    def check(self, ok, what):
        if not ok:
            self.messages.append(what)
        return ok

    def exit_code(self, summary):
        for m in self.messages[:40]:
            print("FAIL:", m)
        if len(self.messages) > 40:
            print(f"... {len(self.messages) - 40} more")
        print(("FAILED: " if self.messages else "ok: ") + summary)
        return 1 if self.messages else 0


def load_strict(paths, failures):
    """cantools strict and canmatrix: both must load every file without an error or warning."""
    dbs = []
    for path in paths:
        log = io.StringIO()
        handler = logging.StreamHandler(log)
        handler.setLevel(logging.WARNING)
        root = logging.getLogger()
        root.addHandler(handler)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                db = cantools.database.load_file(path, strict=True)
                matrix = canmatrix.formats.loadp_flat(path)
        finally:
            root.removeHandler(handler)
        failures.check(not log.getvalue(), f"{path}: warnings while loading: {log.getvalue().strip()}")
        failures.check(len(matrix.frames) == len(db.messages),
                       f"{path}: canmatrix reads {len(matrix.frames)} frames, cantools {len(db.messages)}")
        dbs.append(db)
    return dbs


def message_by_id(dbs, can_id):
    for db in dbs:
        try:
            return db.get_message_by_frame_id(can_id)
        except KeyError:
            pass
    return None


def e2e_data_id(message):
    return int(message.dbc.attributes["E2E_DataID"].value)


def crc_ok(message, data):
    """The frame's CRC byte by autosar-e2e (E2E_P01, data-ID mode both, CRC at offset 0)."""
    return p01.e2e_p01_check(bytearray(data), e2e_data_id(message), data_id_mode=p01.E2E_P01_DATAID_BOTH,
                             length=len(data))


def counter_of(data):
    return data[1] & 0x0F


def read_log(path, failures):
    """python-can and cantools, frame for frame: (timestamp, channel, id, data, is_rx) tuples."""
    with open(path, encoding="ascii") as f:
        lines = f.read().splitlines()
    frames = [(m.timestamp, m.channel, m.arbitration_id, bytes(m.data), m.is_rx) for m in can.LogReader(path)]
    failures.check(len(frames) == len(lines), f"{path}: python-can read {len(frames)} of {len(lines)} lines")
    entries = list(cantools.logreader.Parser(io.StringIO("\n".join(lines) + "\n")).iterlines(keep_unknowns=True))
    unparsed = [line for line, entry in entries if entry is None]
    failures.check(not unparsed, f"{path}: cantools' log parser cannot read {unparsed[:3]}")
    parsed = [(entry.frame_id, bytes(entry.data)) for _, entry in entries if entry]
    failures.check(parsed == [(f[2], f[3]) for f in frames], f"{path}: cantools' log parser reads other frames")
    return frames


def check_log_frames(path, frames, dbs, interface, window_s, failures):
    """Every frame of a log: interface, timestamps in window_s and not decreasing, an identifier of
    one of the DBCs with its length, decodable by cantools, CRC verified by autosar-e2e, alive
    counter never 15 and never repeated per message and direction. Returns the number of
    (direction, id) streams and the alive-counter gaps (a step other than +1) of the sent and of
    the received frames."""
    start_s, end_s = window_s
    last_counter = {}
    gaps = {False: 0, True: 0}  # by is_rx
    previous_ts = 0.0
    for ts, channel, can_id, data, is_rx in frames:
        where = f"{path}: ({ts:.6f}) {can_id:03X}#{data.hex().upper()}"
        failures.check(channel == interface, f"{where}: interface {channel}")
        failures.check(start_s <= ts <= end_s and ts >= previous_ts, f"{where}: timestamp")
        previous_ts = ts
        m = message_by_id(dbs, can_id)
        if not failures.check(m is not None, f"{where}: identifier in neither DBC"):
            continue
        if not failures.check(len(data) == m.length, f"{where}: {len(data)} bytes, {m.name} has {m.length}"):
            continue
        try:
            m.decode(data)
        except Exception as e:  # noqa: BLE001 - any decode failure is the finding
            failures.check(False, f"{where}: cantools cannot decode {m.name}: {e}")
        failures.check(crc_ok(m, data), f"{where}: E2E CRC of {m.name} does not verify with autosar-e2e")
        counter = counter_of(data)
        failures.check(counter < COUNTER_MODULO, f"{where}: alive counter 15")
        key = (is_rx, can_id)
        if key in last_counter:
            delta = (counter - last_counter[key]) % COUNTER_MODULO
            failures.check(delta != 0, f"{where}: {m.name} alive counter repeated")
            if delta != 1:
                gaps[is_rx] += 1
        last_counter[key] = counter
    return len(last_counter), gaps[False], gaps[True]
