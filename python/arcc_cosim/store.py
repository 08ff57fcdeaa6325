"""The output directory of a study: one result file per case, which is what resuming reads.

    out_dir/cases/<key>.json   the result record of one case (written when it finishes)
    out_dir/runs/<key>.csv     its full results CSV, with keep_csv=True
    out_dir/results.csv        the study's table, rewritten at the end of every run()

`out_dir` is a local path or an fsspec URL (`s3://bucket/study`, `gs://...`, `memory://...`;
the protocol's fsspec package, such as s3fs, must be installed on the client). On a local
disk every file is written beside itself and renamed into place, so a study killed mid-write
leaves either the whole file or none; on an object store an object appears only once its
upload is complete, which gives the same. The client writes them as results arrive, so the
directory needs to be reachable from the client only, not from the workers.
"""
from __future__ import annotations

import json
import os
import pathlib
import tempfile

import fsspec
from fsspec.implementations.local import LocalFileSystem


def write_atomic(path: pathlib.Path, text: str) -> None:
    """Writes `text` to a sibling temp file, then renames it to `path`."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, partial = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".partial")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(partial, path)
    except BaseException:
        pathlib.Path(partial).unlink(missing_ok=True)
        raise


class ResultStore:
    """Per-case result files under one directory or object-store prefix, keyed by case key."""

    def __init__(self, out_dir: str | os.PathLike):
        self.fs, root = fsspec.core.url_to_fs(os.fspath(out_dir))
        self.root = root.rstrip("/")
        self.local = isinstance(self.fs, LocalFileSystem)
        if self.local:
            pathlib.Path(self.root).mkdir(parents=True, exist_ok=True)

    def path(self, *parts: str) -> str:
        """A path under the store's root."""
        return "/".join([self.root, *parts])

    def case_path(self, key: str) -> str:
        """Where the result record of case `key` lives."""
        return self.path("cases", f"{key}.json")

    def csv_path(self, key: str) -> str:
        """Where the results CSV of case `key` lives (with keep_csv)."""
        return self.path("runs", f"{key}.csv")

    def write(self, path: str, text: str) -> None:
        """Writes one whole file (atomically on a local disk)."""
        if self.local:
            write_atomic(pathlib.Path(path), text)
            return
        with self.fs.open(path, "w", encoding="utf-8") as f:
            f.write(text)

    def load(self, key: str, need_csv: bool = False) -> dict | None:
        """The stored record of case `key`, or None when it has not finished (or its CSV is
        wanted and missing, or the file is not a record of this key)."""
        try:
            with self.fs.open(self.case_path(key), "r", encoding="utf-8") as f:
                record = json.loads(f.read())
        except (OSError, ValueError):  # FileNotFoundError is an OSError
            return None
        if record.get("key") != key:
            return None
        if need_csv and not record.get("error") and not self.fs.exists(self.csv_path(key)):
            return None
        return record

    def save(self, record: dict) -> None:
        """Stores a finished case (its CSV first, so a record never points at a missing CSV)."""
        record = dict(record)
        text = record.pop("csv", None)
        if text is not None:
            self.write(self.csv_path(record["key"]), text)
        self.write(self.case_path(record["key"]), json.dumps(record, indent=1))
