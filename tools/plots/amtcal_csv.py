"""Readers shared by the plot scripts: amtcal's CSV files (traces, fronts, maps) carry
'# key=value' metadata comments, a header row and numeric or text columns."""
import csv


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
        raise SystemExit(f"{path}: no header row")
    return meta, header, rows


def column(rows, name, path):
    try:
        return [float(r[name]) for r in rows]
    except KeyError:
        raise SystemExit(f"{path}: column '{name}' missing")


def agg_matplotlib():
    """matplotlib with the file-only Agg backend, or a clear exit if it is not installed."""
    try:
        import matplotlib
    except ImportError:
        raise SystemExit("matplotlib is not installed (Debian package python3-matplotlib)")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt
