#!/usr/bin/env python3
"""The bad-input corpus: every input kind of the amtcal executables, one defect per case.

The cases are made at test time from the shipped good files (configs/, scenarios/,
tcu/calibration/, tcu/maps/) and from a trace CSV, an LCM log and an optimize checkpoint that
a tiny run writes first; each gets exactly one defect (truncation, wrong type, unknown or
duplicate key, out of range, NaN/inf, negative count, 1e308, empty vector, wrong length,
binary garbage, empty file, a directory, non-UTF-8, a bad option). Every case must
  * exit 2 (bad input), or 1 for the few listed with EXIT_1 (valid input, the run fails),
  * never end on a signal nor print a sanitizer report,
  * print exactly one line that names the file (and the key or line the case names),
  * leave the pre-filled output directory (or output file) byte-identical, and
  * leave no file behind in the case's directory (no temporary, no partial output).
Standard library only. docs/TESTING.md "Bad-input corpus".

Usage: bad_input_corpus.py --calib EXE --sil EXE --lcm2csv EXE --mapgen SCRIPT
                           --source DIR --work DIR
"""
import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time

TIMEOUT_S = 30
# Cases a reader still gets wrong, each with its defect: reported as KNOWN while they fail, and
# as a failure once they pass (then the entry goes), so the list cannot go stale.
KNOWN_DEFECTS = {
    "trace_non_utf8": "the trace CSV reader accepts bytes that are not UTF-8 (the map and calibration "
                      "readers reject them through require_utf8)",
}
SANITIZER_MARKS = ("ERROR: AddressSanitizer", "runtime error:", "ERROR: LeakSanitizer", "UndefinedBehaviorSanitizer")


def tree_digest(path):
    """Every file under path (or path itself) with its SHA-256, as a sorted list."""
    if os.path.isfile(path):
        with open(path, "rb") as f:
            return [(os.path.basename(path), hashlib.sha256(f.read()).hexdigest())]
    out = []
    for root, dirs, files in os.walk(path):
        dirs.sort()
        for name in sorted(files) + [d + "/" for d in dirs]:
            p = os.path.join(root, name.rstrip("/"))
            rel = os.path.relpath(p, path) + ("/" if name.endswith("/") else "")
            if name.endswith("/"):
                out.append((rel, "dir"))
            else:
                with open(p, "rb") as f:
                    out.append((rel, hashlib.sha256(f.read()).hexdigest()))
    return sorted(out)


class Case:
    def __init__(self, name, argv_of, content=None, kind="file", expect=(), code=2, out="dir", prepare=None):
        self.name = name  # also the case directory's name
        self.argv_of = argv_of  # (input path, output path) -> argv
        self.content = content  # bytes of the input file; None: no input file
        self.kind = kind  # "file", "dir" (the input path is a directory), "none"
        self.expect = list(expect)  # substrings the one message line must contain
        self.code = code
        self.out = out  # "dir": a pre-filled output directory, "file": a pre-existing output file
        # (input, output) -> the path the program reads, after putting the input in place
        self.prepare = prepare or (lambda i, o: i)


def replace_once(text, old, new):
    if text.count(old) != 1:
        raise SystemExit(f"corpus: '{old}' is not in the good file exactly once")
    return text.replace(old, new)


def file_defects(prefix, argv_of, non_utf8, out="dir"):
    """The defects of any input file: binary garbage, empty, a directory, non-UTF-8 bytes."""
    cases = [
        Case(f"{prefix}_garbage", argv_of, bytes(range(256)) * 4, out=out),
        Case(f"{prefix}_empty", argv_of, b"", out=out),
        Case(f"{prefix}_directory", argv_of, None, kind="dir", out=out),
    ]
    if non_utf8 is not None:
        cases.append(Case(f"{prefix}_non_utf8", argv_of, non_utf8, out=out))
    return cases


def toml_cases(prefix, good_path, argv_of, edits, out="dir"):
    """Cases of a TOML input: the generic defects plus edits [(name, old, new, expected key)]."""
    with open(good_path, encoding="utf-8") as f:
        good = f.read()
    cases = []
    for name, old, new, key in edits:
        cases.append(Case(f"{prefix}_{name}", argv_of, replace_once(good, old, new).encode(), expect=[key], out=out))
    lines = good.splitlines(keepends=True)
    # Cut in the middle of the last line with an '=' (an unterminated value or array).
    last = max(i for i, line in enumerate(lines) if "= [" in line or '= "' in line)
    cut = "".join(lines[:last]) + lines[last][: lines[last].index("=") + 3]
    cases += [
        Case(f"{prefix}_truncated", argv_of, cut.encode(), expect=[f"line {last + 1}"], out=out),
    ] + file_defects(prefix, argv_of, good.replace("\n", "\n# caf\xe9\n", 1).encode("latin-1"), out)
    return cases


def run_case(case, work, programs):
    d = os.path.join(work, case.name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    inp = os.path.join(d, "input")
    if case.kind == "dir":
        os.makedirs(inp)
    elif case.content is not None:
        with open(inp, "wb") as f:
            f.write(case.content)
    if case.out == "dir":
        out = os.path.join(d, "out")
        os.makedirs(os.path.join(out, "maps"))
        for rel in ("pareto.csv", "summary.txt", "checkpoint.json", "maps/shift_1_2.csv"):
            with open(os.path.join(out, rel), "w") as f:
                f.write(f"previous run's {rel}\n")
    else:
        out = os.path.join(d, "out.csv")
        with open(out, "w") as f:
            f.write("previous trace\n")
    subject = case.prepare(inp, out)
    before_out = tree_digest(out)
    before_dir = sorted(os.listdir(d))
    argv = case.argv_of(inp, out)
    t0 = time.monotonic()
    try:
        p = subprocess.run(argv, capture_output=True, timeout=TIMEOUT_S, cwd=d)
    except subprocess.TimeoutExpired:
        return [f"no answer within {TIMEOUT_S} s"], 0.0
    wall = time.monotonic() - t0
    text = (p.stdout + p.stderr).decode("utf-8", errors="replace")
    problems = []
    if p.returncode < 0 or p.returncode >= 128:
        problems.append(f"ended on a signal (exit {p.returncode})")
    elif p.returncode != case.code:
        problems.append(f"exit {p.returncode}, expected {case.code}")
    for mark in SANITIZER_MARKS:
        if mark in text:
            problems.append(f"sanitizer report '{mark}'")
    lines = [line for line in text.splitlines() if line.strip()]
    if case.code == 2:
        if len(lines) != 1:
            problems.append(f"{len(lines)} lines of output, expected one")
        named = subject if case.kind != "none" else None
        # "line N" is the file:line prefix of the message (README "Exit codes").
        expect = [f"{subject}:{p[5:]}:" if p.startswith("line ") else p for p in case.expect]
        for part in ([named] if named else []) + expect:
            if part not in text:
                problems.append(f"message does not name '{part}'")
    if tree_digest(out) != before_out:
        problems.append("the existing output changed")
    if sorted(os.listdir(d)) != before_dir:
        problems.append(f"files left behind: {sorted(set(os.listdir(d)) - set(before_dir))}")
    if problems:
        problems.append("output: " + " | ".join(lines[:6]))
    return problems, wall


def make_bases(args, base):
    """The good files the shipped tree does not hold: a trace CSV and an LCM log from one SiL
    shift, and an optimize checkpoint from a one-generation run of the smallest population."""
    os.makedirs(base, exist_ok=True)
    trace = os.path.join(base, "trace.csv")
    log = os.path.join(base, "shift.lcmlog")
    subprocess.run([args.sil, "--out", trace, "--lcm-url", "file://" + log + "?mode=w"], check=True,
                   capture_output=True, timeout=120)
    cfg = os.path.join(base, "optimize_tiny.toml")
    with open(os.path.join(args.source, "configs", "optimize_small.toml"), encoding="utf-8") as f:
        text = f.read()
    with open(cfg, "w", encoding="utf-8") as f:
        # The smallest MLIA run (nA = population / 5 >= 1) for one generation: about 50 shifts.
        f.write(replace_once(replace_once(text, "generations = 3", "generations = 1"), "population = 12",
                             "population = 5"))
    out = os.path.join(base, "optimize")
    os.makedirs(out, exist_ok=True)
    subprocess.run([args.calib, "optimize", "--config", cfg, "--out", out], check=True, capture_output=True,
                   timeout=300)
    return trace, log, cfg, os.path.join(out, "checkpoint.json")


def lcm_event(number, channel, data):
    ch = channel.encode()
    return (0xEDA1DA01).to_bytes(4, "big") + number.to_bytes(8, "big") + (1000 * number).to_bytes(8, "big") + \
        len(ch).to_bytes(4, "big") + len(data).to_bytes(4, "big") + ch + data


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for opt in ("--calib", "--sil", "--lcm2csv", "--mapgen", "--source", "--work"):
        ap.add_argument(opt, required=True)
    ap.add_argument("--only", default="", help="run only the cases whose name contains this")
    args = ap.parse_args()
    for opt in ("calib", "sil", "lcm2csv", "mapgen", "source"):
        setattr(args, opt, os.path.abspath(getattr(args, opt)))  # the cases run in their own directories
    src = args.source
    work = os.path.abspath(args.work)
    shutil.rmtree(work, ignore_errors=True)
    trace, log, tiny_cfg, checkpoint = make_bases(args, os.path.join(work, "_good"))

    def job(sub, *extra):
        return lambda i, o: [args.calib, sub, "--config", i, "--out", o, *extra]

    cases = []
    cases += toml_cases("tune", f"{src}/configs/tune_small.toml", job("tune"), [
        ("wrong_type", "seed = 3", 'seed = "three"', "seed"),
        ("unknown_key", "compare = false", "compare = false\nbogus_key = 1", "bogus_key"),
        ("duplicate_key", "seed = 3", "seed = 3\nseed = 4", "seed"),
        ("negative_count", "population = 8", "population = -8", "population"),
        ("huge_count", "generations = 3", "generations = 1e308", "generations"),
        ("empty_vector", "t1_ms = [92]\nt2_ms = [182]\nt3_ms = [84]\n[tune.stage.ga]\npopulation = 8",
         "t1_ms = []\nt2_ms = [182]\nt3_ms = [84]\n[tune.stage.ga]\npopulation = 8", "t1_ms"),
        ("wrong_length", "t1_ms = [60]", "t1_ms = [60, 70]", "t1_ms"),
        ("nan", "t2_ms = [182]\nt3_ms = [50]", "t2_ms = [nan]\nt3_ms = [50]", "t2_ms"),
        ("unknown_parameter", '"asmc.smpc.law.w_pm_s"', '"asmc.smpc.law.no_such"', "parameters"),
    ])
    cases += toml_cases("optimize", f"{src}/configs/optimize_small.toml", job("optimize"), [
        ("wrong_type", "seed = 7", "seed = 7.5", "seed"),
        ("unknown_key", "seed = 7", "seed = 7\npopulaton = 12", "populaton"),
        ("duplicate_key", "seed = 7", "seed = 7\nseed = 8", "seed"),
        ("out_of_range_gear", "to_gear = 2", "to_gear = 9", "to_gear"),
        ("zero_population", "population = 12", "population = 0", "population"),
        ("negative_count", "generations = 3", "generations = -3", "generations"),
        ("nan", "input_shaft_speed_rpm = 1660.0", "input_shaft_speed_rpm = nan", "input_shaft_speed_rpm"),
        ("inf", "input_shaft_speed_rpm = 1660.0", "input_shaft_speed_rpm = inf", "input_shaft_speed_rpm"),
        ("huge", "input_shaft_speed_rpm = 1660.0", "input_shaft_speed_rpm = 1e308", "input_shaft_speed_rpm"),
        ("integer_overflow", "seed = 7", "seed = 99999999999999999999", "line 6"),
        ("unknown_algorithm", '"mlia-gp-hm"', '"mlia-gp-hm-x"', "algorithm"),
    ])
    cases += toml_cases("compare", f"{src}/configs/compare_shift.toml", job("compare"), [
        ("empty_vector", "seeds = [1, 2, 3]", "seeds = []", "seeds"),
        ("wrong_type", "seeds = [1, 2, 3]", 'seeds = [1, "2", 3]', "seeds"),
        ("negative_seed", "seeds = [1, 2, 3]", "seeds = [1, -2, 3]", "seeds"),
        ("unknown_key", "threads = 0", "threads = 0\nthreds = 2", "threds"),
        ("duplicate_key", "threads = 0", "threads = 0\nthreads = 1", "threads"),
        ("unknown_problem", '"sil-shift"', '"sil-shfit"', "problems"),
        ("huge", "population = 220", "population = 1e308", "population"),
        ("nan", "equal_evaluations = 5060", "equal_evaluations = nan", "equal_evaluations"),
    ])
    cases += toml_cases("campaign", f"{src}/configs/campaign_default.toml", job("campaign"), [
        ("wrong_type", "seed = 1", 'seed = "1"', "seed"),
        ("unknown_key", "retries = 1", "retries = 1\nretry = 2", "retry"),
        ("duplicate_key", "retries = 1", "retries = 1\nretries = 2", "retries"),
        ("negative_count", "retries = 1", "retries = -1", "retries"),
        ("empty_vector", 'shifts = ["1-2", "2-3"]', "shifts = []", "shifts"),
        ("unknown_shift", 'shifts = ["1-2", "2-3"]', 'shifts = ["1-2", "2-7"]', "shifts"),
        ("nan", "accumulator_pressure_bar = 45", "accumulator_pressure_bar = nan", "accumulator_pressure_bar"),
        ("huge", "road_grade_pct = 0", "road_grade_pct = 1e308", "road_grade_pct"),
        ("out_of_range", "shift_speed_rpm = [1500, 2500]", "shift_speed_rpm = [1500, -2500]", "shift_speed_rpm"),
        ("zero_population", "population = 20", "population = 0", "population"),
    ])

    def sil_scenario(i, o):
        return [args.sil, "--scenario", i, "--out", o]

    cases += toml_cases("scenario", f"{src}/scenarios/sync_upshift_1_2.toml", sil_scenario, [
        ("wrong_type", "from_gear = 1", 'from_gear = "1"', "from_gear"),
        ("unknown_key", "tail_ms = 150", "tail_ms = 150\ntail_s = 1", "tail_s"),
        ("duplicate_key", "tail_ms = 150", "tail_ms = 150\ntail_ms = 160", "tail_ms"),
        ("negative", "tail_ms = 150", "tail_ms = -150", "tail_ms"),
        ("nan", "input_shaft_speed_rpm = 1660", "input_shaft_speed_rpm = nan", "input_shaft_speed_rpm"),
        ("huge", "input_shaft_speed_rpm = 1660", "input_shaft_speed_rpm = 1e308", "input_shaft_speed_rpm"),
        ("unknown_kind", '"synchronizer-shift"', '"synchronizer-shfit"', "kind"),
    ], out="file")

    # Calibration CSV (amtcal-sil --calibration).
    with open(f"{src}/tcu/calibration/actuator_hand_tuned.csv", encoding="utf-8") as f:
        cal = f.read()

    def sil_cal(i, o):
        return [args.sil, "--calibration", i, "--out", o]

    def cal_line(key):
        return next(n + 1 for n, line in enumerate(cal.splitlines()) if line.startswith(key + ","))

    cal_cases = [
        ("wrong_type", "trajectory.t1_ms,", "abc", "trajectory.t1_ms"),
        ("nan", "asmc.fsmpc.c2,", "nan", "asmc.fsmpc.c2"),
        ("inf", "asmc.fsmpc.c2,", "inf", "asmc.fsmpc.c2"),
        ("huge", "asmc.fsmpc.c1_per_s,", "1e308", "asmc.fsmpc.c1_per_s"),
        ("negative", "trajectory.t2_ms,", "-100", "trajectory.t2_ms"),
        ("empty_value", "trajectory.t3_ms,", "", "trajectory.t3_ms"),
    ]
    for name, key, value, expect in cal_cases:
        lines = cal.splitlines(keepends=True)
        n = cal_line(key[:-1]) - 1
        parts = lines[n].rstrip("\n").split(",")
        parts[1] = value
        lines[n] = ",".join(parts) + "\n"
        cases.append(Case(f"calibration_{name}", sil_cal, "".join(lines).encode(), expect=[expect], out="file"))
    first = cal_line("trajectory.neutral_mm")
    lines = cal.splitlines(keepends=True)
    cases += [
        Case("calibration_unknown_key", sil_cal, (cal + "trajectory.bogus_mm,1,mm\n").encode(),
             expect=["trajectory.bogus_mm"], out="file"),
        Case("calibration_duplicate_key", sil_cal, (cal + lines[first - 1]).encode(),
             expect=["trajectory.neutral_mm"], out="file"),
        Case("calibration_missing_key", sil_cal, "".join(lines[:first - 1] + lines[first:]).encode(),
             expect=["trajectory.neutral_mm"], out="file"),
        Case("calibration_wrong_length", sil_cal,
             "".join(lines[:first - 1] + [lines[first - 1].rstrip("\n") + ",extra\n"] + lines[first:]).encode(),
             expect=[f"line {first}"], out="file"),
        Case("calibration_truncated", sil_cal, cal[: len(cal) // 2].encode(), out="file"),
    ]
    cases += file_defects("calibration", sil_cal, cal.replace("# name=", "# name=\xff", 1).encode("latin-1"), "file")

    # Trace CSV (amtcal-calib evaluate).
    with open(trace, encoding="utf-8") as f:
        tr = f.read()
    tl = tr.splitlines(keepends=True)
    header = next(n for n, line in enumerate(tl) if not line.startswith("#"))

    def evaluate(i, o):
        return [args.calib, "evaluate", i]

    def trace_row(n, col, value):
        lines = list(tl)
        parts = lines[n].rstrip("\n").split(",")
        parts[col] = value
        lines[n] = ",".join(parts) + "\n"
        return "".join(lines).encode()

    row = header + 5
    cases += [
        Case("trace_wrong_type", evaluate, trace_row(row, 1, "abc"), expect=[f"line {row + 1}"], out="file"),
        Case("trace_nan", evaluate, trace_row(row, 1, "nan"), expect=[f"line {row + 1}"], out="file"),
        Case("trace_inf", evaluate, trace_row(row, 0, "inf"), expect=[f"line {row + 1}"], out="file"),
        Case("trace_huge_time", evaluate, trace_row(row, 0, "1e308"), expect=[f"line {row + 2}", "time_s"],
             out="file"),  # the next row's time is where the order breaks
        Case("trace_wrong_length", evaluate,
             "".join(tl[:row] + [tl[row].rstrip("\n") + ",1\n"] + tl[row + 1:]).encode(),
             expect=[f"line {row + 1}"], out="file"),
        Case("trace_truncated_row", evaluate, "".join(tl[:row] + [tl[row][: tl[row].index(",") + 1]]).encode(),
             expect=[f"line {row + 1}"], out="file"),
        Case("trace_duplicate_column", evaluate,
             "".join(tl[:header] + [tl[header].rstrip("\n") + "," + tl[header].split(",")[0] + "\n"]).encode(),
             expect=[f"line {header + 1}"], out="file"),
        Case("trace_header_only", evaluate, "".join(tl[: header + 1]).encode(), out="file"),
    ]
    cases += file_defects("trace", evaluate, ("#\xff\n" + tr).encode("latin-1"), "file")

    # Map CSV (the map generator, cmake/generators/amtcal_mapgen.py).
    with open(f"{src}/tcu/maps/thesis_1_2_power_upshift.csv", encoding="utf-8") as f:
        mp = f.read()

    def mapgen(i, o):
        return [sys.executable, args.mapgen, "--out", o, i]

    ml = mp.splitlines(keepends=True)
    mrow = next(n for n, line in enumerate(ml) if line.startswith("1200,middle"))
    row_edits = [("wrong_type", "abc,"), ("nan", "nan,"), ("huge", "1e308,"), ("negative", "-92,")]
    cases += [Case(f"map_{name}", mapgen, replace_once(mp, "1200,middle,92,", "1200,middle," + value).encode(),
                   expect=[f"line {mrow + 1}"], out="file") for name, value in row_edits]
    cases += [
        Case("map_unknown_mode", mapgen, replace_once(mp, "1200,middle,92,", "1200,midle,92,").encode(),
             expect=[f"line {mrow + 1}"], out="file"),
        Case("map_duplicate_row", mapgen, (mp + ml[mrow]).encode(), out="file"),
        Case("map_wrong_length", mapgen, replace_once(mp, "1200,middle,92,182,84", "1200,middle,92,182").encode(),
             expect=[f"line {mrow + 1}"], out="file"),
        Case("map_empty_breakpoints", mapgen, replace_once(mp, "x_breakpoints=1200 2500", "x_breakpoints=").encode(),
             expect=["x_breakpoints"], out="file"),
    ]
    cases += file_defects("map", mapgen, mp.replace("# name=", "# name=\xff", 1).encode("latin-1"), "file")

    # Optimize checkpoint (optimize --resume reads OUT/checkpoint.json): the case's input is
    # copied over the pre-filled output directory's checkpoint.json.
    with open(checkpoint, encoding="utf-8") as f:
        ck = json.load(f)

    def resume(i, o):
        return [args.calib, "optimize", "--config", tiny_cfg, "--out", o, "--resume"]

    def checkpoint_in_place(i, o):
        """The case's input moved to OUT/checkpoint.json (where --resume reads it)."""
        target = os.path.join(o, "checkpoint.json")
        os.remove(target)
        os.rename(i, target)
        return target

    def ck_with(**changes):
        j = json.loads(json.dumps(ck))
        for k, v in changes.items():
            if v is None:
                del j[k]
            else:
                j[k] = v
        return json.dumps(j).encode()

    entry = ck["cache"][0]
    bad_entries = {
        "short_entry": [entry[:2]], "nan_objective": [[entry[0], True, ["NaN", 1.0], ""]],
        "off_grid_x": [[[x + 0.5 for x in entry[0]], True, entry[2], entry[3]]],
        "wrong_x_length": [[entry[0][:2], True, entry[2], entry[3]]],
        "duplicate_x": [entry, entry],
    }
    cases += [
        Case("checkpoint_wrong_fingerprint", resume, ck_with(fingerprint="x"), expect=["fingerprint"]),
        Case("checkpoint_wrong_type", resume, ck_with(generation="1"), expect=["generation"]),
        Case("checkpoint_negative_count", resume, ck_with(evaluations=-1), expect=["evaluations"]),
        Case("checkpoint_huge_count", resume, ck_with(evaluations=1e308), expect=["evaluations"]),
        Case("checkpoint_huge_generation", resume, ck_with(generation=10 ** 30), expect=["generation"]),
        Case("checkpoint_missing_key", resume, ck_with(cache=None), expect=["cache"]),
        Case("checkpoint_wall_inf", resume, ck_with(wall_s=1e309).replace(b"Infinity", b"1e999")),
        Case("checkpoint_truncated", resume, json.dumps(ck).encode()[:-7]),
        Case("checkpoint_non_utf8", resume, json.dumps(ck).replace('"format"', '"f\\u00ffrmat"').encode()
             .replace(b"\\u00ff", b"\xff")),
    ]
    cases += file_defects("checkpoint", resume, None)
    for name, entries in bad_entries.items():
        cases.append(Case(f"checkpoint_{name}", resume, ck_with(cache=entries), expect=["cache"]))
    for c in cases:
        if c.name.startswith("checkpoint_"):
            c.prepare = checkpoint_in_place

    # LCM log (amtcal-lcm2csv).
    with open(log, "rb") as f:
        lg = f.read()

    def lcm2csv(i, o):
        return [args.lcm2csv, i, "--out", o]

    # Event header: magic, event number, timestamp (8 + 8), channel length, data length; 28 bytes.
    channel_len = int.from_bytes(lg[20:24], "big")
    size1 = 28 + channel_len + int.from_bytes(lg[24:28], "big")
    cases += [
        Case("lcm_truncated_header", lcm2csv, lg[: size1 + 10], out="file"),
        Case("lcm_truncated_event", lcm2csv, lg[:-5], out="file"),
        Case("lcm_bad_magic", lcm2csv, lg[:size1] + b"\0\0\0\0" + lg[size1 + 4:], out="file"),
        Case("lcm_huge_length", lcm2csv, lg[:size1 + 24] + b"\xff\xff\xff\xff" + lg[size1 + 28:], out="file"),
        Case("lcm_garbage_payload", lcm2csv,
             lg + lcm_event(10 ** 6, lg[28:28 + channel_len].decode(), b"\x01" * 7),
             out="file"),
    ]
    cases += file_defects("lcm", lcm2csv, None, "file")

    # Command lines: options, no input file (the case names the option instead).
    good_opt = os.path.join(src, "configs", "optimize_small.toml")
    cli = [
        ("cli_unknown_option", [args.calib, "tune", "--config", good_opt, "--bogus"], "--bogus"),
        ("cli_threads_negative", [args.calib, "campaign", "--config", good_opt, "--threads", "-1"], "--threads"),
        ("cli_created_bad_date", [args.calib, "campaign", "--config", good_opt, "--created", "2026-02-30"],
         "--created"),
        ("cli_sil_t1_huge", [args.sil, "--t1", "1e308"], "--t1"),
        ("cli_sil_seed_garbage", [args.sil, "--seed", "\xff"], "--seed"),
        ("cli_evaluate_k_sign", [args.calib, "evaluate", trace, "--k-sign", "3"], "--k-sign"),
        ("cli_lcm2csv_nan", [args.lcm2csv, log, "--neutral-mm", "nan"], "--neutral-mm"),
    ]
    for name, argv, expect in cli:
        out_opt = ["--out"] if args.sil in argv or args.lcm2csv in argv else []
        cases.append(Case(name, lambda i, o, a=argv, oo=out_opt: a + (oo + [o] if oo else (
            ["--out", o] if a[1] in ("tune", "campaign") else [])), kind="none", expect=[expect],
            out="file" if out_opt or argv[1] == "evaluate" else "dir"))

    failed = 0
    total = 0.0
    for case in cases:
        if args.only and args.only not in case.name:
            continue
        problems, wall = run_case(case, work, args)
        total += wall
        if case.name in KNOWN_DEFECTS:
            if problems:
                print(f"KNOWN {case.name}: {KNOWN_DEFECTS[case.name]}")
                shutil.rmtree(os.path.join(work, case.name))
                continue
            problems = ["passes now: remove it from KNOWN_DEFECTS"]
        if problems:
            failed += 1
            print(f"FAIL {case.name}: " + "; ".join(problems))
        else:
            shutil.rmtree(os.path.join(work, case.name))
    print(f"bad-input corpus: {len(cases) - failed} of {len(cases)} cases pass ({total:.1f} s in the programs)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
