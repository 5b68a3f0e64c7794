"""The calibration schema (tcu/calibration/schema.toml): loading, checking, and the views the
generators and readers need. Used by amtcal_schemagen.py (C++ headers, docs table) and
amtcal_calgen.py (the calibration file's field list), so both take the same list from one file.
"""
import os
import struct
import tomllib

FORMAT = "amtcal-calibration-schema 1"
DEFAULT_SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tcu", "calibration",
                              "schema.toml")
TYPES = {"float32", "bool", "uint8", "uint16", "uint32", "int16", "enum"}
INT_LIMITS = {"uint8": (0, 0xFF), "uint16": (0, 0xFFFF), "uint32": (0, 0xFFFFFFFF), "int16": (-0x8000, 0x7FFF)}
RELATIONS = {"above", "below", "not_above"}
KINDS = {"value", "apply", "constants"}


class SchemaError(Exception):
    pass


def f32(v):
    """The float nearest to the double v (what static_cast<float> does; beyond the float range: inf)."""
    try:
        return struct.unpack("f", struct.pack("f", v))[0]
    except OverflowError:
        return float("inf") if v > 0 else float("-inf")


def _flatten(default, shape, where):
    """Row-major element list of a (nested) default of the given shape."""
    if not shape:
        if isinstance(default, list):
            raise SchemaError(f"{where}: scalar value has a list default")
        return [default]
    if not isinstance(default, list) or len(default) != shape[0]:
        raise SchemaError(f"{where}: default must be a list of {shape[0]} for shape {shape}")
    out = []
    for d in default:
        out += _flatten(d, shape[1:], where)
    return out


def _check_value(block, v):
    where = f"block {block['id']}: {v.get('name', '?')}"
    for key in ("name", "type", "unit", "default", "description"):
        if key not in v:
            raise SchemaError(f"{where}: missing '{key}'")
    t = v["type"]
    if t not in TYPES:
        raise SchemaError(f"{where}: unknown type '{t}'")
    shape = v.get("shape", [])
    elements = _flatten(v["default"], shape, where)
    if t == "bool":
        v.setdefault("min", 0)
        v.setdefault("max", 1)
        v.setdefault("resolution", 1)
        if not all(isinstance(e, bool) for e in elements):
            raise SchemaError(f"{where}: bool default must be true / false")
    elif t == "enum":
        names = v.get("enumerators")
        if not v.get("enum") or not names:
            raise SchemaError(f"{where}: enum needs 'enum' and 'enumerators'")
        v.setdefault("min", 0)
        v.setdefault("max", len(names) - 1)
        v.setdefault("resolution", 1)
        for e in elements:
            if e not in names:
                raise SchemaError(f"{where}: default '{e}' is not one of {names}")
    else:
        for key in ("min", "max", "resolution"):
            if key not in v:
                raise SchemaError(f"{where}: missing '{key}'")
        if not v["min"] < v["max"] or not v["resolution"] > 0:
            raise SchemaError(f"{where}: needs min < max and resolution > 0")
        if t in INT_LIMITS:
            lo, hi = INT_LIMITS[t]
            if not all(isinstance(x, int) for x in (v["min"], v["max"])) or v["min"] < lo or v["max"] > hi:
                raise SchemaError(f"{where}: integer limits outside {t}")
        for e in elements:
            x = f32(float(e)) if t == "float32" else e
            lo = f32(float(v["min"])) if t == "float32" else v["min"]
            hi = f32(float(v["max"])) if t == "float32" else v["max"]
            if not lo <= x <= hi:
                raise SchemaError(f"{where}: default {e} outside [{v['min']}, {v['max']}]")
    if block.get("csv") and (shape or t not in ("float32", "bool")):
        raise SchemaError(f"{where}: the calibration file holds scalar float32 / bool values only")
    if block["kind"] == "constants" and "constant" not in v:
        raise SchemaError(f"{where}: a flash constant needs 'constant'")
    c = v.get("constraint")
    if c is not None and c.get("relation") not in RELATIONS:
        raise SchemaError(f"{where}: constraint relation must be one of {sorted(RELATIONS)}")
    v["elements"] = elements
    v["shape"] = shape
    v.setdefault("member", v["name"])


def _resolve_limits(schema):
    """min_from / max_from: a limit that is another (flash constant) value's default, so a range shared
    by several values is written once."""
    by_name = {}
    for block in schema["block"]:
        for v in block.get("value", []):
            by_name[block.get("prefix", "") + v["name"]] = v
    for block in schema["block"]:
        for v in block.get("value", []):
            for key in ("min", "max"):
                ref = v.get(key + "_from")
                if ref is None:
                    continue
                if key in v:
                    raise SchemaError(f"block {block['id']}: {v['name']}: both {key} and {key}_from")
                other = by_name.get(ref)
                if other is None or isinstance(other["default"], list):
                    raise SchemaError(f"block {block['id']}: {v['name']}: {key}_from names no scalar value '{ref}'")
                v[key] = other["default"]


def load(path=DEFAULT_SCHEMA):
    with open(path, "rb") as f:
        schema = tomllib.load(f)
    if schema.get("format") != FORMAT:
        raise SchemaError(f"{path}: format must be '{FORMAT}'")
    _resolve_limits(schema)
    names = set()
    for block in schema["block"]:
        if block.get("kind") not in KINDS:
            raise SchemaError(f"block {block.get('id')}: kind must be one of {sorted(KINDS)}")
        block.setdefault("value", [])
        block.setdefault("coded", [])
        block.setdefault("prefix", "")
        for v in block["value"]:
            _check_value(block, v)
            full = block["prefix"] + v["name"]
            if full in names:
                raise SchemaError(f"block {block['id']}: duplicate value name '{full}'")
            names.add(full)
            v["full_name"] = full
        in_block = {v["name"] for v in block["value"]}
        for v in block["value"]:
            c = v.get("constraint")
            if c is not None and c.get("other") not in in_block:
                raise SchemaError(f"block {block['id']}: {v['name']}: constraint on unknown value '{c.get('other')}'")
    ids = [v["id"] for v in csv_block(schema)["value"] if "id" in v]
    if len(ids) != len(set(ids)):
        raise SchemaError("duplicate ActuatorParamId")
    return schema


def constant(schema, name):
    """The default of a flash constant, by its C++ name (e.g. kTrajectoryMaxDuration_ms)."""
    for block in schema["block"]:
        if block["kind"] != "constants":
            continue
        for v in block["value"]:
            if v.get("constant") == name:
                return v["elements"][0]
    raise SchemaError(f"no flash constant '{name}'")


def csv_block(schema):
    blocks = [b for b in schema["block"] if b.get("csv")]
    if len(blocks) != 1:
        raise SchemaError("exactly one block must have csv = true")
    return blocks[0]


def csv_fields(schema):
    """(name, unit, min, max, is_bool) of every row of the calibration file, in file order; floats as
    float32 (what the C++ table holds)."""
    out = []
    for v in csv_block(schema)["value"]:
        is_bool = v["type"] == "bool"
        lo = float(v["min"]) if is_bool else f32(float(v["min"]))
        hi = float(v["max"]) if is_bool else f32(float(v["max"]))
        out.append((v["name"], v["unit"], lo, hi, is_bool))
    return out


def csv_constraints(schema):
    """(name, relation, other, message) of the file's cross-value rules, in file order."""
    return [(v["name"], v["constraint"]["relation"], v["constraint"]["other"], v["constraint"]["message"])
            for v in csv_block(schema)["value"] if "constraint" in v]
