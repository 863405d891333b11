"""Read sphfsi probe files (OUT/probes/<name>.csv: header line, first column t)."""
import csv

import numpy as np


def read(path):
    """Return a dict column name -> numpy array."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    data = np.array([[float(v) for v in r] for r in body if r], dtype=float)
    if data.size == 0:
        data = np.zeros((0, len(head)))
    return {name: data[:, k] for k, name in enumerate(head)}
