"""Reading tsunagi outputs (particle files, CSVs, summary.json) for validation checks."""
import csv
import glob
import json
import math
import os

import h5py
import numpy as np


def particle_files(outdir):
    files = sorted(glob.glob(os.path.join(outdir, "particles_*.h5")))
    out = []
    for f in files:
        with h5py.File(f, "r") as h:
            out.append((float(h.attrs["time"]), f))
    return out


def load_particles(path, fields=("position", "kind")):
    with h5py.File(path, "r") as h:
        return {k: h[k][...] for k in fields}


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for r in rows:
        for k, v in r.items():
            cols.setdefault(k, []).append(v)
    def num(v):
        try:
            return float(v)
        except ValueError:
            return v
    return {k: np.array([num(x) for x in v]) if all(isinstance(num(x), float) for x in v) else v
            for k, v in cols.items()}


def summary(outdir):
    with open(os.path.join(outdir, "summary.json")) as f:
        return json.load(f)


def reference_table(path):
    rows = [l for l in open(path) if l.strip() and not l.startswith("#")]
    header = rows[0].strip().split(",")
    data = np.array([[float(x) for x in r.split(",")] for r in rows[1:]])
    return {h: data[:, i] for i, h in enumerate(header)}


def check(ok, message):
    print(("PASS " if ok else "FAIL ") + message)
    return bool(ok)
