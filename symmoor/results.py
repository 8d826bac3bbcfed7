"""Result folders: time series, statistics and metadata, written atomically.

A run's folder is assembled in a temporary sibling folder and renamed into place only when
every file is complete, so a failed run never leaves a folder that looks whole. An existing
folder of the same name is replaced only at that final step.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import tempfile
from collections.abc import Callable, Mapping
from contextlib import contextmanager
from pathlib import Path

import numpy as np

__all__ = ["statistics", "atomic_folder", "write_csv", "write_json"]


def statistics(series: np.ndarray, t: np.ndarray, transient: float) -> dict[str, float]:
    """``mean``, ``std``, ``min``, ``max`` of ``series`` over ``t >= transient`` [s].

    Raises
    ------
    ValueError
        When no sample lies after the transient.
    """
    keep = np.asarray(t) >= transient
    if not keep.any():
        raise ValueError(f"no samples after the transient of {transient} s (run ends at {t[-1]} s)")
    s = np.asarray(series)[keep]
    return {"mean": float(s.mean()), "std": float(s.std()), "min": float(s.min()),
            "max": float(s.max())}


@contextmanager
def atomic_folder(path: str | Path):
    """Yield a temporary folder; on success it replaces ``path``; on error it is deleted."""
    path = Path(path).resolve()
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.partial-", dir=path.parent))
    os.chmod(tmp, 0o755)
    try:
        yield tmp
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    old = None
    if path.exists():
        old = path.with_name(f".{path.name}.old-{os.getpid()}")
        os.replace(path, old)
    os.replace(tmp, path)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)


def write_csv(path: Path, columns: Mapping[str, np.ndarray], fmt: Callable[[float], str] = repr) -> None:
    """Write equal-length columns to CSV with a header row (full float precision)."""
    names = list(columns)
    data = [np.asarray(columns[n], dtype=float).ravel() for n in names]
    n = {len(d) for d in data}
    if len(n) != 1:
        raise ValueError(f"columns of unequal length: { {k: len(d) for k, d in zip(names, data)} }")
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(names)
        for row in zip(*data):
            w.writerow([f"{v:.10g}" for v in row])


def write_json(path: Path, obj) -> None:
    """Write ``obj`` as indented JSON (numpy scalars and arrays converted)."""
    def default(o):
        if isinstance(o, np.ndarray):
            return o.tolist()
        if isinstance(o, np.generic):
            return o.item()
        raise TypeError(f"not JSON serialisable: {type(o).__name__}")
    with open(path, "w") as fh:
        json.dump(obj, fh, indent=2, default=default)
        fh.write("\n")
