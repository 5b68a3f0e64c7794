"""Shared checks of amtcal CAN frames against the two DBCs with independent tools: cantools
(strict) decodes, autosar-e2e verifies the E2E profile 1 CRC. Used by the DBC/codec test and the
CAN-log test."""

import io
import logging
import warnings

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
