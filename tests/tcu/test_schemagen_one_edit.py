#!/usr/bin/env python3
"""One edit to the calibration schema is all a new value needs. Into a copy of
tcu/calibration/schema.toml this adds
  * launch.creep_ramp_ms (one [[block.value]]): it must appear in struct LaunchParams (type, unit),
    in default_launch_params(), in the host-test view and in the docs table;
  * law.dead_band at the four places of SuperTwistingParams (one entry per place, rows of the
    calibration file): the struct gets the member once, kActuatorFields the four rows;
  * law.dead_band at one place only: refused with exit code 2 and a message naming the struct.

  test_schemagen_one_edit.py <amtcal_schemagen.py> <schema.toml>
"""
import os
import re
import subprocess
import sys
import tempfile

CREEP_RAMP = '''
[[block.value]]
name = "creep_ramp_ms"
type = "uint16"
unit = "ms"
min = 0
max = 2000
resolution = 1
default = 200
description = "creep slip target ramps in over this time after the brake is released"
'''

DEAD_BAND = '''
[[block.value]]
name = "{place}.law.dead_band"
type = "float32"
unit = "-"
min = 0.0
max = 2.0
resolution = 0.25
default = 0.0
description = "{place}: |s| below this counts as zero"
'''

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print(f"FAIL: {what}")


def before_block(schema, block_id, text):
    """schema with text inserted at the end of the block before block_id."""
    at = schema.index(f'[[block]]\nid = "{block_id}"')
    return schema[:at] + text.lstrip("\n") + "\n" + schema[at:]


def generate(generator, schema_text, work):
    os.makedirs(work)
    schema = os.path.join(work, "schema.toml")
    with open(schema, "w", encoding="utf-8") as f:
        f.write(schema_text)
    out = os.path.join(work, "out")
    docs = os.path.join(work, "CALIBRATION_PARAMETERS.md")
    run = subprocess.run([sys.executable, generator, "--schema", schema, "--out-dir", out, "--docs", docs],
                         capture_output=True, text=True)
    files = {}
    if run.returncode == 0:
        for name in os.listdir(out):
            with open(os.path.join(out, name), encoding="utf-8") as f:
                files[name] = f.read()
        with open(docs, encoding="utf-8") as f:
            files["docs"] = f.read()
    return run, files


def element_count(files):
    return int(re.search(r"kValueElementCount = (\d+)U", files["tcu_calibration_values.hpp"]).group(1))


def main(generator, schema_path):
    with open(schema_path, encoding="utf-8") as f:
        schema = f.read()
    with tempfile.TemporaryDirectory() as work:
        run, base = generate(generator, schema, os.path.join(work, "base"))
        check(run.returncode == 0, f"the schema as it is generates (stderr: {run.stderr})")

        run, new = generate(generator, before_block(schema, "tcu", CREEP_RAMP), os.path.join(work, "launch"))
        check(run.returncode == 0, f"launch.creep_ramp_ms generates (stderr: {run.stderr})")
        if run.returncode == 0:
            struct = new["launch_params_struct.hpp"]
            check(re.search(r"float min_engine_speed_rpm;\n"
                            r"  /// creep slip target ramps in over this time after the brake is released \[ms\]\n"
                            r"  uint16_t creep_ramp_ms;\n};", struct) is not None,
                  "LaunchParams ends with the new member, its description and unit")
            check("c.creep_ramp_ms = static_cast<uint16_t>(200U);  // ms" in new["launch_defaults.hpp"],
                  "default_launch_params() sets the new member")
            check('"launch.creep_ramp_ms", "launch.creep_ramp_ms", "uint16", "ms", 0.0, 2000.0, 1.0' in
                  new["tcu_calibration_values.hpp"], "the host-test view has the new value with its limits")
            check(element_count(new) == element_count(base) + 1, "one more value element")
            check("StructSlots<LaunchParams, 17U>" in new["tcu_calibration_values.hpp"],
                  "LaunchParams has one more member to check")
            check("| `launch.creep_ramp_ms` | `creep_ramp_ms` | uint16 | ms | 200 | 0 | 2000 | 1 |" in new["docs"],
                  "the docs table has the new row")

        places = ["asmc.fsmpc", "asmc.smpc", "asmc.smsc", "clutch.smc"]
        text = "".join(DEAD_BAND.format(place=p) for p in places)
        run, new = generate(generator, before_block(schema, "gear_shift", text), os.path.join(work, "shared"))
        check(run.returncode == 0, f"law.dead_band at every place generates (stderr: {run.stderr})")
        if run.returncode == 0:
            struct = new["super_twisting_params_struct.hpp"]
            check(struct.count("float dead_band;") == 1 and re.search(r"bool bounded;\n.*\n  float dead_band;\n};",
                                                                          struct) is not None,
                  "SuperTwistingParams gets the member once, after the last one")
            table = new["actuator_calibration_table.hpp"]
            for p in places:
                check(f'{{"{p}.law.dead_band", "-", 0.0F, 2.0F, 0.25F, CalibrationValueType::Float32' in table,
                      f"kActuatorFields has the row {p}.law.dead_band")
            check(all(f"c.{p}.law.dead_band = 0.0F;" in new["actuator_defaults.hpp"] for p in places),
                  "hand_tuned_actuator_calibration() sets every place")

        run, _ = generate(generator, before_block(schema, "gear_shift", DEAD_BAND.format(place="asmc.fsmpc")),
                          os.path.join(work, "one_place"))
        check(run.returncode == 2, "law.dead_band at one place only is refused with exit code 2")
        check("SuperTwistingParams at 'actuator.asmc.smpc.law' lacks dead_band" in run.stderr,
              f"the message names the struct, the place and the member (stderr: {run.stderr})")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("one edit: struct member, default, host-test view, docs row and calibration-file rows follow")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
