"""The output directory of a study: one result file per case, which is what resuming reads.

    out_dir/cases/<key>.json   the result record of one case (written when it finishes)
    out_dir/runs/<key>.csv     its full results CSV, with keep_csv=True
    out_dir/results.csv        the study's table, rewritten at the end of every run()

Every file is written beside itself and renamed into place, so a study killed mid-write leaves
either the whole file or none. The client writes them as results arrive, so the directory needs
to be visible to the client only, not to the workers.
"""
from __future__ import annotations

import json
import os
import pathlib
import tempfile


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
    """Per-case result files under one directory, keyed by the case key."""

    def __init__(self, out_dir: str | os.PathLike):
        self.root = pathlib.Path(out_dir)
        self.root.mkdir(parents=True, exist_ok=True)

    def case_path(self, key: str) -> pathlib.Path:
        """Where the result record of case `key` lives."""
        return self.root / "cases" / f"{key}.json"

    def csv_path(self, key: str) -> pathlib.Path:
        """Where the results CSV of case `key` lives (with keep_csv)."""
        return self.root / "runs" / f"{key}.csv"

    def load(self, key: str, need_csv: bool = False) -> dict | None:
        """The stored record of case `key`, or None when it has not finished (or its CSV is
        wanted and missing, or the file is not a record of this key)."""
        try:
            record = json.loads(self.case_path(key).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        if record.get("key") != key:
            return None
        if need_csv and not record.get("error") and not self.csv_path(key).is_file():
            return None
        return record

    def save(self, record: dict) -> None:
        """Stores a finished case (its CSV first, so a record never points at a missing CSV)."""
        record = dict(record)
        text = record.pop("csv", None)
        if text is not None:
            write_atomic(self.csv_path(record["key"]), text)
        write_atomic(self.case_path(record["key"]), json.dumps(record, indent=1))
