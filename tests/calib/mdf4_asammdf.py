"""amtcal's MDF4 files against asammdf, the reference implementation (docs/TRACE_FORMAT.md).

(a) amtcal-sil --out x.mf4 opens in asammdf with the values (bit for bit) and units of
    amtcal-sil --out x.csv, and the CSV metadata in the header's common_properties;
(b) asammdf writes an MDF 4.10 file from the CSV trace (uncompressed, and with compression=2,
    transposed deflate): amtcal-calib evaluate --json on it gives the criteria of the CSV;
(c) CSV -> MDF4 -> CSV through amtcal-calib convert gives the CSV's values and units back;
(d) integer (LE and BE, signed and unsigned) and float32 channels, a linear conversion and a
    second channel group at another rate, as asammdf stores them, read as asammdf reads them.
Units are the ones docs/TRACE_FORMAT.md lists per column.
"""
import argparse
import json
import re
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from asammdf import MDF, Signal


def fail(msg):
    print(f"mdf4_asammdf: {msg}", file=sys.stderr)
    sys.exit(1)


def doc_units(doc):
    """Column -> unit from the "## Columns" table of docs/TRACE_FORMAT.md."""
    units = {}
    section = doc.split("## Columns", 1)[1].split("\n## ", 1)[0]
    for m in re.finditer(r"^\| `(\w+)` \| ([^|]+) \|", section, re.M):
        units[m.group(1)] = m.group(2).strip()
    if "gear_position_mm" not in units:
        fail("no column table in docs/TRACE_FORMAT.md")
    return units


def read_csv(path):
    meta, header, rows = {}, None, []
    for line in Path(path).read_text().splitlines():
        if line.startswith("#"):
            if "=" in line:
                k, v = line[1:].split("=", 1)
                meta[k.strip()] = v.strip()
        elif header is None:
            header = line.split(",")
        else:
            rows.append([float(x) for x in line.split(",")])
    data = np.array(rows)
    return meta, {name: data[:, k] for k, name in enumerate(header)}


def same_bits(a, b):
    return len(a) == len(b) and np.asarray(a, dtype="<f8").tobytes() == np.asarray(b, dtype="<f8").tobytes()


def run(*cmd):
    r = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if r.returncode not in (0, 1):
        fail(f"{' '.join(map(str, cmd))}: exit {r.returncode}: {r.stderr.strip()}")
    return r.stdout


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--amtcal-sil", required=True)
    p.add_argument("--amtcal-calib", required=True)
    p.add_argument("--docs", required=True)
    a = p.parse_args()
    units = doc_units(Path(a.docs).read_text(encoding="utf-8"))
    with tempfile.TemporaryDirectory(prefix="mdf4_asammdf_") as d:
        check(a, units, Path(d))


def check(a, units, tmp):
    csv_path, mf4_path = tmp / "x.csv", tmp / "x.mf4"
    run(a.amtcal_sil, "--out", csv_path)
    run(a.amtcal_sil, "--out", mf4_path)
    meta, cols = read_csv(csv_path)

    # (a) amtcal-sil's MDF4 in asammdf.
    mdf = MDF(mf4_path)
    if mdf.version != "4.10":
        fail(f"version {mdf.version}")
    for name, values in cols.items():
        if name == "time_s":
            continue
        s = mdf.get(name)
        if not same_bits(s.samples, values) or not same_bits(s.timestamps, cols["time_s"]):
            fail(f"(a) {name}: values differ from the CSV trace")
        if s.unit != units[name]:
            fail(f"(a) {name}: unit {s.unit!r}, docs/TRACE_FORMAT.md says {units[name]!r}")
    props = {k: str(v) for k, v in mdf.header._common_properties.items()}
    if props != meta:
        fail(f"(a) header properties {props} differ from the CSV metadata {meta}")
    mdf.close()
    print(f"(a) {len(cols) - 1} channels bit-identical, units as documented, metadata in the header")

    # (b) asammdf writes the CSV trace; evaluate gives the CSV's criteria.
    want = json.loads(run(a.amtcal_calib, "evaluate", csv_path, "--json"))
    for compression in (0, 2):
        out = MDF(version="4.10")
        out.append([Signal(values, cols["time_s"], name=name, unit=units[name])
                    for name, values in cols.items() if name != "time_s"])
        entries = "".join(f'<e name="{k}">{v}</e>' for k, v in meta.items())
        out.header.comment = f"<HDcomment><TX>from asammdf</TX><common_properties>{entries}</common_properties></HDcomment>"
        path = tmp / f"asammdf_{compression}.mf4"
        out.save(path, overwrite=True, compression=compression)
        out.close()
        if compression and b"##DZ" not in path.read_bytes():
            fail("(b) asammdf wrote no DZ block with compression=2")
        got = json.loads(run(a.amtcal_calib, "evaluate", path, "--json"))
        if got != want:
            fail(f"(b) compression={compression}: criteria {got} differ from the CSV's {want}")
        print(f"(b) asammdf MDF 4.10, compression={compression}: criteria identical to the CSV's")

    # (c) CSV -> MDF4 -> CSV.
    run(a.amtcal_calib, "convert", csv_path, tmp / "c.mf4")
    run(a.amtcal_calib, "convert", tmp / "c.mf4", tmp / "c.csv")
    meta_c, cols_c = read_csv(tmp / "c.csv")
    if meta_c != meta or list(cols_c) != list(cols) or not all(same_bits(cols_c[n], cols[n]) for n in cols):
        fail("(c) CSV -> MDF4 -> CSV changed the trace")
    c_mdf = MDF(tmp / "c.mf4")
    for name in cols:
        if name != "time_s" and c_mdf.get(name).unit != units[name]:
            fail(f"(c) {name}: unit {c_mdf.get(name).unit!r} in the MDF4, expected {units[name]!r}")
    c_mdf.close()
    print("(c) CSV -> MDF4 -> CSV: values bit-identical, units as documented")

    # (d) data types, a conversion and two rates: convert's CSV against asammdf's values.
    t = np.arange(40) * 1e-3
    t_slow = np.arange(11) * 4e-3 + 2e-3  # a slower group, 2 ... 42 ms: the common span is 2 ... 39 ms
    mixed = MDF(version="4.10")
    mixed.append([
        Signal(np.arange(40, dtype="<i2") - 7, t, name="rod", unit="mm"),
        Signal((np.arange(40) * 0.25).astype(">f4"), t, name="dw", unit="rad/s"),
    ])
    mixed.append([Signal(np.arange(11, dtype=">u4") * 3, t_slow, name="acc_raw", unit="m/s^2",
                         conversion={"a": 0.5, "b": -1.0})])
    entries = "".join(f'<e name="{k}">{v}</e>' for k, v in meta.items())
    mixed.header.comment = f"<HDcomment><TX>mixed</TX><common_properties>{entries}</common_properties></HDcomment>"
    mixed.save(tmp / "mixed.mf4", overwrite=True)
    mixed.close()
    (tmp / "map.toml").write_text(
        '[columns]\n'
        'gear_position_mm = { channel = "rod", unit = "mm" }\n'
        'sync_speed_difference_rad_s = { channel = "dw", unit = "rad/s" }\n'
        'seat_accel_m_s2 = { channel = "acc_raw", unit = "m/s^2" }\n')
    run(a.amtcal_calib, "convert", tmp / "mixed.mf4", tmp / "mixed.csv", "--mapping", tmp / "map.toml")
    _, got = read_csv(tmp / "mixed.csv")
    ref = MDF(tmp / "mixed.mf4")
    grid = got["time_s"]
    if len(grid) != 38 or abs(grid[0] - 2e-3) > 1e-15 or abs(grid[-1] - 39e-3) > 1e-15:
        fail(f"(d) grid {grid[0]} .. {grid[-1]} ({len(grid)} samples), expected 2 .. 39 ms (38)")
    for column, name in (("gear_position_mm", "rod"), ("sync_speed_difference_rad_s", "dw"),
                         ("seat_accel_m_s2", "acc_raw")):
        s = ref.get(name)
        want_on_grid = np.interp(grid, s.timestamps, s.samples.astype(float))
        if np.max(np.abs(got[column] - want_on_grid)) > 1e-12:
            fail(f"(d) {name}: differs from asammdf's values interpolated onto the 1 ms grid")
    ref.close()
    print("(d) int16 LE, float32 BE, uint32 BE + linear conversion at 4 ms: asammdf's values on the 1 ms grid")


if __name__ == "__main__":
    main()
