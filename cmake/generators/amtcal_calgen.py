#!/usr/bin/env python3
"""Compiles an actuator calibration file (docs/TUNING.md, "Calibration file") into a C++ header
for the tcu library: constexpr amtcal::tcu::compiled_actuator_calibration(), which
tcu::default_actuator_calibration() returns. Constant data only; the TCU does no file I/O.

  amtcal_calgen.py --out compiled_actuator_calibration.hpp actuator_default.csv
  amtcal_calgen.py --check actuator_default.csv

  amtcal_calgen.py --list-fields        (the field list, one "name,unit,min,max,kind" line each)

Sibling of amtcal_mapgen.py; both use amtcal_csv_file.py (number parsing, error format, schema and
metadata lines, atomic writes). The parameter names, units, ranges and cross-value rules come from
the calibration schema (tcu/calibration/schema.toml, through amtcal_schema.py), the same schema the
C++ reader's table (calib/src/formats/actuator_calibration_csv.cpp, tcu::kActuatorFields) is generated
from; the ctest CalibrationFile.GeneratorAgreesWithTheReaderOnEveryBadFile feeds both the same bad
files, CalibrationFile.GeneratorListsTheFieldsOfTheCppTable compares the two lists.
On any error the message reads  file:line:column: field: reason  and the exit code is 2.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import amtcal_cli  # noqa: E402
from amtcal_csv_file import BLANKS, FileError, Metadata, parse_number, read_lines, split_fields, write_atomically  # noqa: E402,E501
from amtcal_schema import DEFAULT_SCHEMA, SchemaError, csv_constraints, csv_fields, f32, load  # noqa: E402

SCHEMA = "# amtcal-calibration 1"
META = ["name", "source", "created", "tool_version"]
HEADER = ["parameter", "value", "unit"]
INPUT_SETS = ["NB", "NM", "NS", "ZO", "PS", "PM", "PB"]
OUTPUT_SETS = ["NB", "NM", "NS", "NZ", "PZ", "PS", "PM", "PB"]
RULE_BLOCKS = ["asmc.fuzzy.rules.dw_code", "asmc.fuzzy.rules.dlambda_code"]
def float_text(v):
    """std::to_chars(float) shortest form: fewest significant digits that read back to the same
    float, fixed or scientific notation, whichever is shorter (fixed on a tie)."""
    v = f32(v)
    if v == 0.0:
        return "-0" if str(v).startswith("-") else "0"
    for digits in range(1, 10):
        sci = f"{v:.{digits - 1}e}"
        if f32(float(sci)) == v:
            break
    mantissa, exponent = sci.split("e")
    exp = int(exponent)
    neg = mantissa.startswith("-")
    ds = mantissa.lstrip("-").replace(".", "")
    ds = ds.rstrip("0") or "0"
    sci_text = ds[0] + ("." + ds[1:] if len(ds) > 1 else "") + "e" + ("-" if exp < 0 else "+") + f"{abs(exp):02d}"
    if exp >= len(ds) - 1:
        fixed = ds + "0" * (exp - len(ds) + 1)
    elif exp >= 0:
        fixed = ds[:exp + 1] + "." + ds[exp + 1:]
    else:
        fixed = "0." + "0" * (-exp - 1) + ds
    text = fixed if len(fixed) <= len(sci_text) else sci_text
    return ("-" if neg else "") + text


def read_calibration(path, fields, constraints):
    lines = read_lines(path)
    index = {f[0]: i for i, f in enumerate(fields)}
    values = [None] * len(fields)
    seen = [0] * len(fields)
    metadata = Metadata(path, SCHEMA, META)
    rules = {}
    block_line = {}
    header_seen = False
    li = 0
    while li < len(lines):
        no, line = li + 1, lines[li]
        li += 1
        s = line.strip(BLANKS)
        if s == "":
            continue
        if metadata.take(no, s):
            continue
        f = split_fields(line)
        if not header_seen:
            for i, want in enumerate(HEADER):
                got = f[i][0] if i < len(f) else "end of line"
                if got != want:
                    raise FileError(path, no, f[i][1] if i < len(f) else 0, want,
                                   f"header column {i + 1} must be '{want}', found '{got}'")
            if len(f) != len(HEADER):
                raise FileError(path, no, f[len(HEADER)][1], "", "the header has exactly 3 columns")
            header_seen = True
            continue
        key = f[0][0]
        if key in RULE_BLOCKS:
            if key in block_line:
                raise FileError(path, no, 1, key, f"duplicate rule table (first on line {block_line[key]})")
            block_line[key] = no
            if len(f) != len(INPUT_SETS) + 1:
                raise FileError(path, no, 0, key, "rule table header needs 8 fields: name, then s_dot sets " +
                               " ".join(INPUT_SETS))
            for j, want in enumerate(INPUT_SETS):
                if f[j + 1][0] != want:
                    raise FileError(path, no, f[j + 1][1], key, f"column {j + 2} must be '{want}', found '{f[j + 1][0]}'")
            table = []
            for i, row_set in enumerate(INPUT_SETS):
                if li >= len(lines) or lines[li].strip(BLANKS) == "" or lines[li].strip(BLANKS).startswith("#"):
                    at = li + 1 if li < len(lines) else len(lines)
                    raise FileError(path, at, 0, key, f"rule table row {row_set} missing (7 rows s = " +
                                   " ".join(INPUT_SETS) + ")")
                rno, rf = li + 1, split_fields(lines[li])
                li += 1
                if rf[0][0] != row_set:
                    raise FileError(path, rno, rf[0][1], key, f"row {i + 1} must start with '{row_set}', found '{rf[0][0]}'")
                if len(rf) != len(INPUT_SETS) + 1:
                    raise FileError(path, rno, 0, key, f"row {row_set} has {len(rf)} fields, needs 8 (s set, then 7 "
                                   "output sets)")
                codes = []
                for j in range(len(INPUT_SETS)):
                    if rf[j + 1][0] not in OUTPUT_SETS:
                        raise FileError(path, rno, rf[j + 1][1], key, f"'{rf[j + 1][0]}' is not an output set (" +
                                       " ".join(OUTPUT_SETS) + ")")
                    codes.append(OUTPUT_SETS.index(rf[j + 1][0]))
                table.append(codes)
            rules[key] = table
            continue
        if key not in index:
            raise FileError(path, no, f[0][1], key, "unknown parameter")
        i = index[key]
        name, unit, lo, hi, is_bool = fields[i]
        if seen[i]:
            raise FileError(path, no, f[0][1], key, f"duplicate parameter (first on line {seen[i]})")
        seen[i] = no
        if len(f) != 3:
            raise FileError(path, no, 0, key, f"row has {len(f)} fields, needs 3 (parameter, value, unit)")
        if f[2][0] != unit:
            raise FileError(path, no, f[2][1], key, f"unit must be '{unit}', found '{f[2][0]}'")
        if is_bool:
            if f[1][0] not in ("true", "false"):
                raise FileError(path, no, f[1][1], key, f"'{f[1][0]}' is not true or false")
            values[i] = f[1][0] == "true"
            continue
        v = f32(parse_number(f[1][0], path, no, f[1][1], key, float("-inf"), float("inf")))
        if not (lo <= v <= hi):
            raise FileError(path, no, f[1][1], key,
                           f"{f[1][0]} is out of range (allowed {float_text(lo)} .. {float_text(hi)})")
        values[i] = v
    metadata.finish(META)
    if not header_seen:
        raise FileError(path, 0, 0, "", "no header row")
    for i, fd in enumerate(fields):
        if not seen[i]:
            raise FileError(path, 0, 0, fd[0], "required parameter missing")
    for b in RULE_BLOCKS:
        if b not in rules:
            raise FileError(path, 0, 0, b, "rule table missing")
    relation = {"above": lambda v, w: v > w, "below": lambda v, w: v < w, "not_above": lambda v, w: v <= w}
    for name, rel, other, message in constraints:
        if not relation[rel](values[index[name]], values[index[other]]):
            raise FileError(path, seen[index[name]], 0, name, message)
    return {"meta": metadata.values, "values": values, "rules": rules}


def cpp_float(v):
    # The exact value of the float as a decimal literal: the compiler's rounding is then exact.
    r = repr(f32(v))
    if "e" not in r and "." not in r:
        r += ".0"
    return r + "F"


def generate(cal, fields, source):
    out = ["// Generated by cmake/generators/amtcal_calgen.py. Do not edit: change the calibration CSV file.",
           f"// Source: {os.path.basename(source)} (name={cal['meta']['name']}, source={cal['meta']['source']},",
           f"//         created={cal['meta']['created']})",
           "// Included by amtcal/tcu/actuator_calibration.hpp after ActuatorCalibration is complete.",
           "#ifndef AMTCAL_TCU_COMPILED_ACTUATOR_CALIBRATION_HPP", "#define AMTCAL_TCU_COMPILED_ACTUATOR_CALIBRATION_HPP",
           "", "namespace amtcal {", "namespace tcu {", "",
           "constexpr ActuatorCalibration compiled_actuator_calibration() {", "  ActuatorCalibration c{};"]
    for (name, unit, _, _, is_bool), v in zip(fields, cal["values"]):
        value = ("true" if v else "false") if is_bool else cpp_float(v)
        shown = "" if is_bool else float_text(v) + " "
        out.append(f"  c.{name} = {value};  // {shown}{unit}")
    for block in RULE_BLOCKS:
        member = block[len("asmc.fuzzy.rules."):]
        for i, row in enumerate(cal["rules"][block]):
            for j, code in enumerate(row):
                out.append(f"  c.asmc.fuzzy.rules.{member}[{i}][{j}] = {code}U;  // s {INPUT_SETS[i]}, s' {INPUT_SETS[j]}: "
                           f"{OUTPUT_SETS[code]}")
    out += ["  return c;", "}", "", "}  // namespace tcu", "}  // namespace amtcal", "",
            "#endif  // AMTCAL_TCU_COMPILED_ACTUATOR_CALIBRATION_HPP", ""]
    return "\n".join(out)


def main(argv):
    ap = amtcal_cli.ArgumentParser(prog="amtcal_calgen", description=__doc__)
    ap.add_argument("--out", type=amtcal_cli.output_file, help="generated C++ header (omit with --check)")
    ap.add_argument("--check", action="store_true", help="only validate the file")
    ap.add_argument("--schema", default=DEFAULT_SCHEMA, help="calibration schema (tcu/calibration/schema.toml)")
    ap.add_argument("--list-fields", action="store_true", help="print the field list and exit")
    ap.add_argument("calibration", nargs="?", help="calibration CSV file")
    args = ap.parse_args(argv)
    try:
        schema = load(args.schema)
    except (OSError, SchemaError) as e:
        print(f"amtcal_calgen: {args.schema}: {e}", file=sys.stderr)
        return 2
    fields = csv_fields(schema)
    if args.list_fields:
        for name, unit, lo, hi, is_bool in fields:
            print(f"{name},{unit},{float_text(lo)},{float_text(hi)},{'bool' if is_bool else 'float32'}")
        return 0
    if not args.calibration:
        ap.error("a calibration file is required unless --list-fields is given")
    if not args.check and not args.out:
        ap.error("--out is required unless --check is given")
    try:
        cal = read_calibration(args.calibration, fields, csv_constraints(schema))
    except FileError as e:
        print(f"amtcal_calgen: {e}", file=sys.stderr)
        return 2
    if not args.check:
        write_atomically(args.out, generate(cal, fields, args.calibration))
    return 0


if __name__ == "__main__":
    amtcal_cli.run(main, "amtcal_calgen")
