"""The calibration schema (tcu/calibration/schema.toml): loading, checking, and the views the
generators and readers need. Used by amtcal_schemagen.py (C++ struct declarations and headers, docs
table) and amtcal_calgen.py (the calibration file's field list), so both take the same list from one
file.
"""
import os
import re
import struct
import tomllib

FORMAT = "amtcal-calibration-schema 1"
DEFAULT_SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tcu", "calibration",
                              "schema.toml")
TYPES = {"float32", "bool", "uint8", "uint16", "uint32", "int16", "enum"}
INT_LIMITS = {"uint8": (0, 0xFF), "uint16": (0, 0xFFFF), "uint32": (0, 0xFFFFFFFF), "int16": (-0x8000, 0x7FFF)}
RELATIONS = {"above", "below", "not_above"}
KINDS = {"value", "apply", "constants"}
CPP_TYPES = {"float32": "float", "bool": "bool", "uint8": "uint8_t", "uint16": "uint16_t", "uint32": "uint32_t",
             "int16": "int16_t"}
IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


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
    dims = v.get("dims")
    if dims is not None:
        indexed = re.search(r"\[\d+\]$", v["name"]) is not None
        want = 1 if indexed else len(shape)
        if "[]" in v.get("member", v["name"]) or not isinstance(dims, list) or len(dims) != want or not all(
                isinstance(d, str) and IDENTIFIER.fullmatch(d) for d in dims):
            raise SchemaError(f"{where}: dims must name one C++ constant per array dimension ({want}); the length "
                              "of an array of structs ('[]') is the block's index_count")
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
        block.setdefault("nested", [])
        block.setdefault("prefix", "")
        if block["kind"] != "constants":
            for c in block["coded"]:
                if not all(isinstance(c.get(k), str) for k in ("name", "type", "default", "description")):
                    raise SchemaError(f"block {block['id']}: a coded member needs name, type, default and description")
            for n in block["nested"]:
                if not isinstance(n.get("struct"), str) or not isinstance(n.get("at"), list) or not n["at"]:
                    raise SchemaError(f"block {block['id']}: a [[block.nested]] needs struct and at (member paths)")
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


# ----------------------------------------------------------------------------------------------
# The C++ structs of the calibration, derived from the values: every member path of a block is a
# member of the block's struct or of a nested struct ([[block.nested]] names the type at a path).
# A struct's members come in the order their first value is listed (the block's coded members
# after its values); `order` (block: its own struct, [[block.nested]]: that type) names members that
# come first, where today's layout differs from the calibration-file order. The block whose in_tcu
# is "" (TcuCalibration) also holds the struct of every other block at its in_tcu path, in schema
# order. A struct used at several paths must get the same members everywhere.

def _split_path(path, where):
    """[(name, index)] of a member path; index None, "[]" (array of structs) or k (element k of a
    file row, last segment only)."""
    out = []
    segs = path.split(".")
    for i, seg in enumerate(segs):
        m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*)(?:\[(\d*)\])?", seg)
        if m is None:
            raise SchemaError(f"{where}: '{path}' is not a member path")
        index = None if m.group(2) is None else ("[]" if m.group(2) == "" else int(m.group(2)))
        last = i == len(segs) - 1
        if index == "[]" and last:
            raise SchemaError(f"{where}: '[]' marks an array of structs, a member of it must follow")
        if isinstance(index, int) and not last:
            raise SchemaError(f"{where}: an element index [k] is allowed on the last segment only")
        out.append((m.group(1), index))
    return out


def _join(path, name):
    return f"{path}.{name}" if path else name


class _Node:
    def __init__(self, struct_name, path, where):
        self.struct = struct_name
        self.path = path        # inside TcuCalibration ("" for TcuCalibration itself)
        self.where = where      # for messages
        self.members = {}       # name -> member dict, in the order of the first value
        self.order = []


def _member(name, kind, cpp, shape, dims):
    return {"name": name, "kind": kind, "cpp": cpp, "shape": list(shape), "dims": list(dims), "texts": [],
            "units": [], "rows": {}, "node": None}


def _value_cpp(v):
    return v["enum"] if v["type"] == "enum" else CPP_TYPES[v["type"]]


def _descend(node, segs, shape, where, block, nested_at, nodes):
    """The node of the struct that holds the last segment (creating the nested structs on the way)."""
    rel = ""
    for name, index in segs[:-1]:
        rel = _join(rel, name + ("[]" if index == "[]" else ""))
        m = node.members.get(name)
        if m is None:
            n = nested_at.get(rel)
            if n is None:
                raise SchemaError(f"{where}: no [[block.nested]] of block {block['id']} gives the struct at '{rel}'")
            if index == "[]":
                if not shape:
                    raise SchemaError(f"{where}: a value of the array of structs '{rel}' needs a shape (its length)")
                m = _member(name, "struct", n["struct"], shape[:1], [block.get("index_count")])
            else:
                m = _member(name, "struct", n["struct"], [], [])
            m["node"] = _Node(n["struct"], _join(node.path, name + ("[]" if index == "[]" else "")), where)
            m["node"].order = n.get("order", [])
            nodes.append(m["node"])
            node.members[name] = m
        elif m["kind"] != "struct" or (index == "[]") != bool(m["shape"]):
            raise SchemaError(f"{where}: '{rel}' is used both as a struct and as a value (or array of structs)")
        elif index == "[]" and m["shape"] != shape[:1]:
            raise SchemaError(f"{where}: the array of structs '{rel}' has {m['shape'][0]} elements elsewhere")
        node = m["node"]
    return node


def structs(schema):
    """The C++ structs the schema describes, nested ones before the structs that hold them; each
    {"name", "description", "at": [paths in TcuCalibration], "members": [...], "slots"}; a member is
    {"name", "kind" (value / struct / coded), "cpp", "shape", "dims" (C++ constant or None per
    dimension), "text", "units"}; slots = aggregate-initializer slots (one per member, one per
    element of an array member)."""
    blocks = [b for b in schema["block"] if b["kind"] != "constants"]
    roots = [b for b in blocks if b.get("in_tcu") == ""]
    if len(roots) > 1:
        raise SchemaError("only one block can have in_tcu = \"\" (TcuCalibration)")
    tree = {}   # block id -> root node
    nodes = []  # every node, in creation order
    descriptions = {}
    for b in blocks:
        if not isinstance(b.get("struct"), str) or "in_tcu" not in b:
            raise SchemaError(f"block {b['id']}: needs struct and in_tcu")
        nested_at = {}
        for n in b["nested"]:
            for at in n["at"]:
                if at in nested_at:
                    raise SchemaError(f"block {b['id']}: two [[block.nested]] give the struct at '{at}'")
                nested_at[at] = n
            if "description" in n:
                descriptions.setdefault(n["struct"], n["description"])
        b["_nested_at"] = nested_at
        tree[b["id"]] = _Node(b["struct"], b["in_tcu"], f"block {b['id']}")
        tree[b["id"]].order = b.get("order", [])
        nodes.append(tree[b["id"]])

    def add_value(b, v):
        root = tree[b["id"]]
        where = f"block {b['id']}: {v['name']}"
        segs = _split_path(v["member"], where)
        node = _descend(root, segs, v["shape"], where, b, b["_nested_at"], nodes)
        name, index = segs[-1]
        m = node.members.get(name)
        cpp = _value_cpp(v)
        if isinstance(index, int):
            if m is None:
                m = _member(name, "value", cpp, [], [])
                node.members[name] = m
            elif m["kind"] != "value" or m["cpp"] != cpp or not m["rows"]:
                raise SchemaError(f"{where}: the element rows of '{name}' must all be {cpp} values and nothing else")
            if index in m["rows"]:
                raise SchemaError(f"{where}: element {index} of '{name}' is listed twice")
            m["rows"][index] = v
            if "dims" in v:
                if m["dims"] and m["dims"] != v["dims"]:
                    raise SchemaError(f"{where}: dims differ between the element rows of '{name}'")
                m["dims"] = list(v["dims"])
        else:
            if m is not None:
                raise SchemaError(f"{where}: member '{name}' is described twice")
            shape = [] if "[]" in v["member"] else v["shape"]
            m = _member(name, "value", cpp, shape, v.get("dims", [None] * len(shape)))
            node.members[name] = m
        m["texts"].append(v["description"])
        m["units"].append(v["unit"])

    def add_coded(b, c):
        where = f"block {b['id']}: coded {c['name']}"
        segs = _split_path(c["name"], where)
        if any(i is not None for _, i in segs):
            raise SchemaError(f"{where}: a coded member is a plain member path")
        node = _descend(tree[b["id"]], segs, [], where, b, b["_nested_at"], nodes)
        name = segs[-1][0]
        if name in node.members:
            raise SchemaError(f"{where}: member '{name}' is described twice")
        m = _member(name, "coded", c["type"], [], [])
        m["texts"].append(c["description"])
        node.members[name] = m

    def attach(root_block, b):
        where = f"block {b['id']}: in_tcu {b['in_tcu']}"
        segs = _split_path(b["in_tcu"], where)
        if any(i is not None for _, i in segs):
            raise SchemaError(f"{where}: in_tcu is a plain member path")
        node = _descend(tree[root_block["id"]], segs, [], where, root_block, root_block["_nested_at"], nodes)
        name = segs[-1][0]
        if name in node.members:
            raise SchemaError(f"{where}: member '{name}' of {node.struct} is described twice")
        m = _member(name, "struct", b["struct"], [], [])
        m["node"] = tree[b["id"]]
        node.members[name] = m

    root_block = roots[0] if roots else None
    for b in blocks:
        if b is root_block:
            for v in b["value"]:
                add_value(b, v)
        else:
            for v in b["value"]:
                add_value(b, v)
            if root_block is not None:
                attach(root_block, b)
    for b in blocks:
        for c in b["coded"]:
            add_coded(b, c)

    by_name = {}
    for node in nodes:
        members = []
        for name in node.order:
            if name not in node.members:
                raise SchemaError(f"{node.where}: order of {node.struct} names '{name}', which is no member")
        names = list(node.order) + [n for n in node.members if n not in node.order]
        for name in names:
            m = node.members[name]
            if m["rows"]:
                if sorted(m["rows"]) != list(range(len(m["rows"]))):
                    raise SchemaError(f"{node.where}: the element rows of '{name}' must be [0] .. [n-1]")
                m["shape"] = [len(m["rows"])]
                if not m["dims"]:
                    m["dims"] = [None]
            members.append(m)
        signature = [(m["name"], m["kind"], m["cpp"], m["shape"], m["dims"]) for m in members]
        entry = by_name.get(node.struct)
        if entry is None:
            entry = {"name": node.struct, "description": descriptions.get(node.struct), "at": [], "members": members,
                     "signature": signature, "nodes": []}
            by_name[node.struct] = entry
        elif entry["signature"] != signature:
            here, there = [x[0] for x in signature], [x[0] for x in entry["signature"]]
            lacks = [n for n in there if n not in here]
            extra = [n for n in here if n not in there]
            diff = (f"lacks {', '.join(lacks)}" if lacks else f"has {', '.join(extra)} too" if extra else
                    "differs in member order, type or array size")
            raise SchemaError(f"{node.struct} at '{node.path}' {diff} (compared with '{entry['at'][0]}'): every "
                              "place a struct is used needs the same members (one [[block.value]] per place)")
        entry["at"].append(node.path)
        entry["nodes"].append((node, members))

    # Comments: the text all places share (after "<place>: " where the places differ only there).
    for entry in by_name.values():
        for k, m in enumerate(entry["members"]):
            texts, units = [], []
            for _, members in entry["nodes"]:
                texts += members[k]["texts"]
                units += members[k]["units"]
            m["text"] = _shared_text(texts)
            m["units"] = [u for i, u in enumerate(units) if u not in units[:i] and u not in ("-", "bool")]

    # Nested before the structs that hold them.
    out, done = [], set()

    def emit(name):
        if name in done or name not in by_name:
            return
        done.add(name)
        for m in by_name[name]["members"]:
            if m["kind"] == "struct":
                emit(m["cpp"])
        e = by_name[name]
        slots = 0
        for m in e["members"]:
            n = 1
            for d in m["shape"]:
                n *= d
            slots += n
        out.append({"name": name, "description": e["description"], "at": e["at"], "members": e["members"],
                    "slots": slots})

    for node in nodes:
        emit(node.struct)
    return out


def _shared_text(texts):
    if not texts:
        return ""
    if all(t == texts[0] for t in texts):
        return texts[0]
    tails = [t.split(": ", 1)[1] if ": " in t else None for t in texts]
    if tails[0] is not None and all(t == tails[0] for t in tails):
        return tails[0]
    words = [t.split(" ") for t in texts]
    n = 0
    while all(len(w) > n + 1 and w[n] == words[0][n] for w in words):
        n += 1
    if n > 0:
        rest = [" ".join(w[n:]) for w in words]
        return " ".join(words[0][:n]) + " " + ", ".join(r for i, r in enumerate(rest) if r not in rest[:i])
    return "; ".join(t for i, t in enumerate(texts) if t not in texts[:i])
