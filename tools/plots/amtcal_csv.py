"""Readers shared by the plot scripts: amtcal's CSV files (traces, fronts, maps) carry
'# key=value' metadata comments, a header row and numeric or text columns. A file they cannot
use raises amtcal_cli.BadInput (exit code 2 through amtcal_cli.run)."""
import csv
import os
import sys

# The command-line conventions every amtcal script shares live with the generators.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "cmake", "generators"))
import amtcal_cli  # noqa: E402
from amtcal_cli import BadInput  # noqa: E402


def read_commented_csv(path):
    """Returns (metadata dict, list of column names, list of row dicts with raw strings)."""
    meta = {}
    rows = []
    header = None
    with open(path, newline="", encoding="utf-8-sig") as f:
        for line in f:
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                body = s[1:].strip()
                if "=" in body:
                    k, v = body.split("=", 1)
                    meta[k.strip()] = v.strip()
                continue
            fields = next(csv.reader([s]))
            if header is None:
                header = [h.strip() for h in fields]
            else:
                rows.append(dict(zip(header, (x.strip() for x in fields))))
    if header is None:
        raise BadInput(f"{path}: no header row")
    return meta, header, rows


def column(rows, name, path):
    try:
        return [float(r[name]) for r in rows]
    except KeyError:
        raise BadInput(f"{path}: column '{name}' missing")
    except ValueError as e:
        raise BadInput(f"{path}: column '{name}': {e}")


def metadata(meta, key, path):
    """The value of metadata line '# key=value', or BadInput naming the file and key."""
    if key not in meta:
        raise BadInput(f"{path}: {key}: metadata line missing")
    return meta[key]


def agg_matplotlib():
    """matplotlib with the file-only Agg backend, or a clear exit if it is not installed."""
    try:
        import matplotlib
    except ImportError:
        raise SystemExit("matplotlib is not installed (Debian package python3-matplotlib)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
