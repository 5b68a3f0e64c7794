"""What the build-time generators amtcal_mapgen.py (trajectory maps, docs/MAP_FORMAT.md) and
amtcal_calgen.py (actuator calibration, docs/TUNING.md) share about their CSV files: the error
format  file:line:column: field: reason, number parsing, reading lines, splitting fields, the
schema line and the '# key = value' metadata comments, and atomic output. Each mirrors the C++
reader in calib/ (csv_text.cpp, parse_number.cpp) message for message; blanks are spaces and
tabs, as trim_blanks() there.
"""
import math
import os
import re
import tempfile

from amtcal_cli import BadInput

BLANKS = " \t"


class FileError(BadInput):
    def __init__(self, path, line, column, field, reason):
        where = path
        if line:
            where += f":{line}"
            if column:
                where += f":{column}"
        super().__init__(f"{where}: {field + ': ' if field else ''}{reason}")


# The longest prefix std::from_chars (C++, calib/src/formats/parse_number.cpp) accepts as a double.
_NUMBER_PREFIX = re.compile(r"-?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|(?i:nan|inf(?:inity)?))")


def parse_number(text, path, line, column, field, lo, hi):
    """Mirrors calib's parse_finite_double, message for message."""
    t = text.strip()
    if t == "":
        raise FileError(path, line, column, field, "empty field, a number is required")
    digits = t[1:] if t.startswith("+") else t
    m = _NUMBER_PREFIX.match(digits)
    if m is None:
        raise FileError(path, line, column, field, f"'{t}' is not a number")
    if m.end() != len(digits):
        raise FileError(path, line, column, field, f"trailing characters '{digits[m.end():]}' after {digits[:m.end()]}")
    v = float(m.group(0))
    if math.isinf(v) and "n" not in m.group(0).lower():
        raise FileError(path, line, column, field, f"'{t}' is out of the range of a double")
    if not math.isfinite(v):
        raise FileError(path, line, column, field, f"'{t}' is not a finite number")
    if v < lo or v > hi:
        raise FileError(path, line, column, field, f"{t} is out of range (allowed {lo:g} .. {hi:g})")
    return v


def read_lines(path):
    """The lines of a UTF-8 text file; FileError if unreadable ("is a directory", "cannot read:
    reason", as calib/formats/input_file.hpp). Policy: a UTF-8 byte-order mark is skipped; LF and
    CRLF line ends are both accepted."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except IsADirectoryError:
        raise FileError(path, 0, 0, "", "is a directory")
    except OSError as e:
        raise FileError(path, 0, 0, "", f"cannot read: {e.strerror}")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as e:
        raise FileError(path, 0, 0, "", f"not UTF-8 text ({e.reason} at byte {e.start})")
    if text.startswith("\ufeff"):
        text = text[1:]
    return [l[:-1] if l.endswith("\r") else l for l in text.split("\n")]


def split_fields(line):
    """The comma-separated fields of a line, blank-trimmed, each with its 1-based column."""
    out, start = [], 0
    for part in line.split(","):
        out.append((part.strip(BLANKS), start + 1))
        start += len(part) + 1
    return out


class Metadata:
    """The schema line (first non-empty line) and the '# key = value' comments of a file;
    other '#' lines are free comments. take() is given every blank-trimmed non-empty line."""

    def __init__(self, path, schema, known_keys):
        self.path, self.schema, self.known = path, schema, list(known_keys)
        self.schema_seen = False
        self.values, self.line = {}, {}

    def take(self, no, s):
        """True if line `no` (text s) was the schema line or a comment; False for a data row."""
        if not self.schema_seen:
            if s != self.schema:
                raise FileError(self.path, no, 1, "", f"missing schema line '{self.schema}' (first non-empty line)")
            self.schema_seen = True
            return True
        if not s.startswith("#"):
            return False
        body = s[1:].strip(BLANKS)
        if "=" not in body:
            return True  # free comment
        key, value = (p.strip(BLANKS) for p in body.split("=", 1))
        if key not in self.known:
            raise FileError(self.path, no, 0, key, "unknown metadata key (known: " + ", ".join(self.known) + ")")
        if key in self.values:
            raise FileError(self.path, no, 0, key, f"duplicate metadata key (first on line {self.line[key]})")
        self.values[key], self.line[key] = value, no
        return True

    def finish(self, required):
        """After the last line: the schema was there and every required key."""
        if not self.schema_seen:
            raise FileError(self.path, 0, 0, "", f"empty file, expected '{self.schema}'")
        for key in required:
            if key not in self.values:
                raise FileError(self.path, 0, 0, key, "required metadata key missing")


def write_atomically(path, text):
    """Writes text to a temporary file beside path, then renames it over path."""
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".", dir=directory)
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
