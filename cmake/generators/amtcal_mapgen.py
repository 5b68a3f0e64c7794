#!/usr/bin/env python3
"""Compiles trajectory map CSV files (docs/MAP_FORMAT.md) into a C++ source of constant
tables for the tcu library (amtcal::tcu::compiled_trajectory_maps()).

  amtcal_mapgen.py --out tables.cpp map1.csv [map2.csv ...]

Every file is validated first; on any error the message reads
  file:line:column: field: reason
the exit code is 2 and the output file is left untouched (written atomically otherwise).
The run-time loader for SiL (calib/formats/map_csv) implements the same format; a ctest checks both
accept and reject the same files.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import amtcal_cli  # noqa: E402
import amtcal_schema  # noqa: E402
from amtcal_csv_file import BLANKS, FileError, Metadata, parse_number, read_lines, split_fields, write_atomically  # noqa: E402,E501

SCHEMA = "# amtcal-map 1"
MODES = ["comfort", "middle", "sport"]
KINDS = {
    "power_upshift": ("PowerUpshift", +1),
    "overrun_upshift": ("OverrunUpshift", +1),
    "power_downshift": ("PowerDownshift", -1),
    "overrun_downshift": ("OverrunDownshift", -1),
}
GEARS = {"1": "First", "2": "Second", "3": "Third", "4": "Fourth", "5": "Fifth"}
AXES = {"shift_speed_rpm": (0.0, 8000.0), "input_torque_Nm": (-500.0, 500.0)}
X_AXIS = "shift_speed_rpm"
Y_AXIS = "input_torque_Nm"
_SCHEMA = amtcal_schema.load()
# The TCU's trajectory duration range (schema: trajectory.duration_min_ms / duration_max_ms).
DURATION_RANGE_MS = (float(amtcal_schema.constant(_SCHEMA, "kTrajectoryMinDuration_ms")),
                     float(amtcal_schema.constant(_SCHEMA, "kTrajectoryMaxDuration_ms")))
CRITERIA = {
    "tsyn_ms": (0.0, 15000.0),
    "D_m_s3": (0.0, 1e4),
    "jpos_m_s3": (-1e5, 1e5),
    "apos_m_s2": (-100.0, 100.0),
    "jneg_m_s3": (-1e5, 1e5),
    "wear_J": (0.0, 1e5),
}
REQUIRED_META = ["name", "gear_from", "gear_to", "shift_kind", "x_axis", "x_breakpoints", "source", "created",
                 "tool_version"]
OPTIONAL_META = ["y_axis", "y_breakpoints"]
MAX_BREAKPOINTS = 16


def read_map(path):
    lines = read_lines(path)
    metadata = Metadata(path, SCHEMA, REQUIRED_META + OPTIONAL_META)
    header = None
    rows = []
    for no, line in enumerate(lines, start=1):
        s = line.strip(BLANKS)
        if s == "" or metadata.take(no, s):
            continue
        fields = split_fields(line)
        if header is None:
            header = (no, fields)
        else:
            rows.append((no, fields))
    metadata.finish(REQUIRED_META)
    meta, meta_line = metadata.values, metadata.line
    if ("y_axis" in meta) != ("y_breakpoints" in meta):
        raise FileError(path, 0, 0, "y_breakpoints" if "y_axis" in meta else "y_axis",
                       "y_axis and y_breakpoints come together")
    if header is None:
        raise FileError(path, 0, 0, "", "no header row")

    def meta_choice(key, choices):
        if meta[key] not in choices:
            raise FileError(path, meta_line[key], 0, key, f"'{meta[key]}' is not one of: " + ", ".join(choices))
        return meta[key]

    gear_from = meta_choice("gear_from", list(GEARS))
    gear_to = meta_choice("gear_to", list(GEARS))
    kind = meta_choice("shift_kind", list(KINDS))
    direction = KINDS[kind][1]
    if (int(gear_to) - int(gear_from)) * direction <= 0:
        raise FileError(path, meta_line["shift_kind"], 0, "shift_kind",
                       f"{kind} does not fit gear_from {gear_from} -> gear_to {gear_to}")
    if meta_choice("x_axis", [X_AXIS]) and "y_axis" in meta:
        meta_choice("y_axis", [Y_AXIS])

    def breakpoints(key, axis):
        lo, hi = AXES[axis]
        parts = meta[key].split()
        if len(parts) < 2:
            raise FileError(path, meta_line[key], 0, key, f"needs at least two breakpoints, has {len(parts)}")
        if len(parts) > MAX_BREAKPOINTS:
            raise FileError(path, meta_line[key], 0, key, f"at most {MAX_BREAKPOINTS} breakpoints")
        values = [parse_number(p, path, meta_line[key], 0, key, lo, hi) for p in parts]
        for a, b in zip(values, values[1:]):
            if not b > a:
                raise FileError(path, meta_line[key], 0, key, f"breakpoints must increase strictly ({a:g} then {b:g})")
        return values

    xs = breakpoints("x_breakpoints", X_AXIS)
    ys = breakpoints("y_breakpoints", Y_AXIS) if "y_axis" in meta else [0.0]
    has_y = "y_axis" in meta

    hno, hfields = header
    names = [n for n, _ in hfields]
    expected_lead = [X_AXIS] + ([Y_AXIS] if has_y else []) + ["mode", "t1_ms", "t2_ms", "t3_ms"]
    for i, want in enumerate(expected_lead):
        if i >= len(names) or names[i] != want:
            col = hfields[i][1] if i < len(hfields) else 0
            got = names[i] if i < len(names) else "end of line"
            raise FileError(path, hno, col, want, f"header column {i + 1} must be '{want}', found '{got}'")
    criteria = names[len(expected_lead):]
    for (n, col) in hfields[len(expected_lead):]:
        if n not in CRITERIA:
            raise FileError(path, hno, col, n, "unknown column (criteria columns: " + ", ".join(CRITERIA) + ")")
    if len(set(criteria)) != len(criteria):
        raise FileError(path, hno, 0, "", "duplicate column in the header")

    values = {}
    for no, fields in rows:
        if len(fields) != len(names):
            raise FileError(path, no, 0, "", f"row has {len(fields)} fields, the header has {len(names)}")
        k = 0
        x = parse_number(fields[k][0], path, no, fields[k][1], X_AXIS, *AXES[X_AXIS])
        if x not in xs:
            raise FileError(path, no, fields[k][1], X_AXIS, f"{fields[k][0]} is not one of the x_breakpoints")
        k += 1
        y = 0.0
        if has_y:
            y = parse_number(fields[k][0], path, no, fields[k][1], Y_AXIS, *AXES[Y_AXIS])
            if y not in ys:
                raise FileError(path, no, fields[k][1], Y_AXIS, f"{fields[k][0]} is not one of the y_breakpoints")
            k += 1
        mode = fields[k][0]
        if mode not in MODES:
            raise FileError(path, no, fields[k][1], "mode", f"'{mode}' is not one of: " + ", ".join(MODES))
        k += 1
        key = (x, y, mode)
        if key in values:
            raise FileError(path, no, 1, "", f"duplicate entry for {X_AXIS} {x:g}" +
                           (f", {Y_AXIS} {y:g}" if has_y else "") + f", mode {mode}")
        durations = []
        for name in ("t1_ms", "t2_ms", "t3_ms"):
            durations.append(parse_number(fields[k][0], path, no, fields[k][1], name, *DURATION_RANGE_MS))
            k += 1
        for name in criteria:
            parse_number(fields[k][0], path, no, fields[k][1], name, *CRITERIA[name])
            k += 1
        values[key] = durations
    expected = len(xs) * len(ys) * len(MODES)
    if len(values) != expected:
        missing = [(x, y, m) for m in MODES for y in ys for x in xs if (x, y, m) not in values]
        x, y, m = missing[0]
        raise FileError(path, 0, 0, "", f"table has {len(values)} entries, the axes need {expected} "
                       f"(first missing: {X_AXIS} {x:g}" + (f", {Y_AXIS} {y:g}" if has_y else "") + f", mode {m})")
    return {"path": path, "name": meta["name"], "gear_from": gear_from, "gear_to": gear_to, "kind": kind,
            "xs": xs, "ys": ys, "values": values}


def cpp_float(v):
    r = repr(float(v))
    if "e" not in r and "." not in r:
        r += ".0"
    return r + "F"


def generate(maps, sources):
    out = ["// Generated by cmake/generators/amtcal_mapgen.py. Do not edit: change the map CSV files.",
           "// Sources: " + ", ".join(os.path.basename(s) for s in sources),
           '#include "amtcal/tcu/trajectory_map.hpp"', "", "namespace amtcal {", "namespace tcu {", "namespace {", ""]
    entries = []
    for i, m in enumerate(maps):
        xs, ys = m["xs"], m["ys"]
        out.append(f"// {m['name']} ({os.path.basename(m['path'])})")
        out.append(f"constexpr float kMap{i}X[{len(xs)}] = {{{', '.join(cpp_float(x) for x in xs)}}};")
        out.append(f"constexpr float kMap{i}Y[{len(ys)}] = {{{', '.join(cpp_float(y) for y in ys)}}};")
        cells = []
        for mode in MODES:
            for y in ys:
                for x in xs:
                    t = m["values"][(x, y, mode)]
                    cells.append("{" + ", ".join(cpp_float(v) for v in t) + "}")
        out.append(f"constexpr TrajectoryDurations kMap{i}Values[{len(cells)}] = {{")
        for c in range(0, len(cells), 3):
            out.append("    " + ", ".join(cells[c:c + 3]) + ",")
        out.append("};")
        entries.append(f"    {{Gear::{GEARS[m['gear_from']]}, Gear::{GEARS[m['gear_to']]}, "
                       f"ShiftKind::{KINDS[m['kind']][0]}, {len(xs)}U, &kMap{i}X[0], {len(ys)}U, &kMap{i}Y[0], "
                       f"&kMap{i}Values[0]}},")
        out.append("")
    if maps:
        out.append(f"constexpr TrajectoryMap kMaps[{len(maps)}] = {{")
        out.extend(entries)
        out.append("};")
    out += ["", "}  // namespace", ""]
    if maps:
        out.append(f"const TrajectoryMapSet kCompiledTrajectoryMaps{{&kMaps[0], {len(maps)}U}};")
    else:
        out.append("const TrajectoryMapSet kCompiledTrajectoryMaps{nullptr, 0U};")
    out += ["", "const TrajectoryMapSet& compiled_trajectory_maps() { return kCompiledTrajectoryMaps; }", "",
            "}  // namespace tcu", "}  // namespace amtcal", ""]
    return "\n".join(out)


def main(argv):
    ap = amtcal_cli.ArgumentParser(prog="amtcal_mapgen", description=__doc__)
    ap.add_argument("--out", type=amtcal_cli.output_file, help="generated C++ source (omit with --check)")
    ap.add_argument("--check", action="store_true", help="only validate the maps")
    ap.add_argument("maps", nargs="*", help="trajectory map CSV files")
    args = ap.parse_args(argv)
    if not args.check and not args.out:
        ap.error("--out is required unless --check is given")
    try:
        maps = [read_map(p) for p in args.maps]
        seen = {}
        for m in maps:
            key = (m["gear_from"], m["gear_to"], m["kind"])
            if key in seen:
                raise FileError(m["path"], 0, 0, "", f"second map for {key[0]}->{key[1]} {key[2]} "
                               f"(also in {seen[key]})")
            seen[key] = m["path"]
    except FileError as e:
        print(f"amtcal_mapgen: {e}", file=sys.stderr)
        return 2
    if not args.check:
        write_atomically(args.out, generate(maps, args.maps))
    return 0


if __name__ == "__main__":
    amtcal_cli.run(main, "amtcal_mapgen")
