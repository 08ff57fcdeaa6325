"""One case, run on a worker: one `arcc run` subprocess, its summary and the last CSV row.

`run_case` is the function every Dask task calls. A run that `arcc` itself refuses or that
fails (a bad parameter, an FMU error, a timeout) is a result with its error text: it belongs
to the case and is stored like a success. What is wrong with the worker rather than the case
(no `arcc` binary, no system file there) raises `WorkerEnvironmentError`, so Dask retries the
task, possibly on another worker, and the study records the error only once the retries are
spent.
"""
from __future__ import annotations

import csv
import dataclasses
import json
import math
import os
import shutil
import socket
import subprocess
import tempfile
import time
from typing import Mapping

from .cases import describe, format_value
from .shipping import materialize

#: Lines of arcc's stderr kept in an error text when it printed no `error:` line.
STDERR_TAIL_LINES = 20
#: `--output-interval` when only the values at the stop are wanted (no keep_csv): arcc then
#: writes the first row and the last, which it always writes (`Thinned` in
#: src/master/results.rs); 1e12 s of simulated time is longer than any run. Without it, a
#: whole ascent writes 145 000 rows that nobody reads.
ONLY_LAST_ROW_INTERVAL_S = 1e12
#: Bytes read from the end of a CSV to find its last row (doubled until a whole row is in).
TAIL_BLOCK_BYTES = 65536


class WorkerEnvironmentError(RuntimeError):
    """The worker cannot run any case (binary or system missing there): Dask retries."""


@dataclasses.dataclass(frozen=True)
class RunSettings:
    """How every case of a study is run: the `arcc run` options besides `--set`."""

    system: str
    outputs: tuple = ()
    stop_when: tuple = ()
    stop_time: float | None = None
    step: float | None = None
    extra_args: tuple = ()
    timeout_s: float | None = None
    #: `shipping.fingerprint` of the system (its contents, FMUs included), or None.
    system_sha256: str | None = None

    def key_fields(self) -> dict:
        """What of the settings enters the case key: everything that changes a result."""
        return {"system_sha256": self.system_sha256,
                "outputs": list(self.outputs), "stop_when": list(self.stop_when),
                "stop_time": self.stop_time, "step": self.step,
                "extra_args": list(self.extra_args)}

    def command(self, arcc: str, system: str, case: Mapping, csv_path: str,
                every_row: bool = False) -> list[str]:
        """The `arcc run` command line of one case; without `every_row` arcc writes only the
        first and the last row (unless extra_args set an output interval themselves)."""
        cmd = [arcc, "run", system, "--json", "--out", csv_path]
        if not every_row and "--output-interval" not in self.extra_args:
            cmd += ["--output-interval", repr(ONLY_LAST_ROW_INTERVAL_S)]
        recorded = [o for o in self.outputs if o != "time"]
        if recorded:
            cmd += ["--record", ",".join(recorded)]
        if self.stop_time is not None:
            cmd += ["--stop-time", repr(float(self.stop_time))]
        if self.step is not None:
            cmd += ["--step", repr(float(self.step))]
        for cond in self.stop_when:
            cmd += ["--stop-when", cond]
        for name, value in case.items():
            cmd += ["--set", f"{name}={format_value(value)}"]
        return cmd + list(self.extra_args)


def resolve_arcc(arcc: str | None) -> str:
    """The `arcc` binary on this worker: a given path, or a name looked up on PATH."""
    arcc = arcc or "arcc"
    found = arcc if os.sep in arcc else shutil.which(arcc)
    if not found or not os.access(found, os.X_OK):
        raise WorkerEnvironmentError(
            f"worker {socket.gethostname()}: no executable `{arcc}` (give Study.run(arcc=PATH) "
            "or put arcc on the workers' PATH)")
    return found


def error_text(stderr: str, csv_path: str) -> str:
    """arcc's own error: from its first `error:` line on, else the tail of stderr (lines
    about the task's private CSV file left out: it is removed with the task's temp dir)."""
    lines = [ln for ln in stderr.splitlines() if ln.strip() and csv_path not in ln]
    for i, ln in enumerate(lines):
        if ln.startswith("error:"):
            return "\n".join(lines[i:])
    return "\n".join(lines[-STDERR_TAIL_LINES:]) or "(arcc printed nothing on stderr)"


def last_row(path: str) -> dict:
    """The last data row of an arcc results CSV, as {column: float}: the header line, and the
    last line from a block read at the end of the file (the rows before are never parsed)."""
    with open(path, "rb") as f:
        header = f.readline()
        start = f.tell()
        size = f.seek(0, os.SEEK_END)
        block = TAIL_BLOCK_BYTES
        while True:
            f.seek(max(start, size - block))
            lines = f.read().splitlines()
            if len(lines) >= 2 or size - block <= start:
                break
            block *= 2
    if not lines:
        return {}
    names = next(csv.reader([header.decode()]))
    values = next(csv.reader([lines[-1].decode()]))
    return {name: float(v) for name, v in zip(names, values)}


def run_case(settings: RunSettings, case: Mapping, key: str, arcc: str | None = None,
             shipped: bytes | None = None, keep_csv: bool = False) -> dict:
    """Runs one case with `arcc run` and returns its result record.

    The record holds `key`, `parameters`, `outputs` ({name: value at the stop}),
    `stop_reason`, `end_time_s`, `steps`, `wall_time_s`, `error` ("" on success), `worker`,
    and with `keep_csv` the run's CSV text in `csv`. `shipped` is the system as `.ssp` or
    `.fmu` bytes sent with the task; otherwise `settings.system` must exist on the worker.
    """
    exe = resolve_arcc(arcc)
    if shipped is not None:
        system = materialize(shipped, settings.system)
    else:
        system = settings.system
        if not os.path.exists(system):
            raise WorkerEnvironmentError(
                f"worker {socket.gethostname()}: system {system} does not exist there (put it "
                "on a path every worker sees, or run with ship=True)")
    record = {"key": key, "parameters": dict(case), "outputs": {}, "stop_reason": "",
              "end_time_s": math.nan, "steps": None, "wall_time_s": math.nan, "error": "",
              "worker": f"{socket.gethostname()}:{os.getpid()}"}
    with tempfile.TemporaryDirectory(prefix="arcc-cosim-") as tmp:
        csv_path = os.path.join(tmp, "run.csv")
        cmd = settings.command(exe, system, case, csv_path, every_row=keep_csv)
        start = time.perf_counter()
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True,
                                  timeout=settings.timeout_s, stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            record["wall_time_s"] = time.perf_counter() - start
            record["error"] = (f"case {key} ({describe(case)}): arcc run did not finish "
                               f"within {settings.timeout_s} s and was killed")
            return record
        record["wall_time_s"] = time.perf_counter() - start
        if proc.returncode != 0:
            record["error"] = (f"case {key} ({describe(case)}): arcc run exited with status "
                               f"{proc.returncode}: {error_text(proc.stderr, csv_path)}")
            return record
        try:
            summary = json.loads(proc.stdout.strip().splitlines()[-1])
            row = last_row(csv_path)
            if keep_csv:
                with open(csv_path, encoding="utf-8") as f:
                    record["csv"] = f.read()
        except (ValueError, IndexError, OSError) as e:
            record["error"] = (f"case {key} ({describe(case)}): arcc run succeeded but its "
                               f"summary or CSV could not be read: {e}")
            return record
    missing = [o for o in settings.outputs if o not in row]
    if missing:
        record["error"] = (f"case {key} ({describe(case)}): the results have no "
                           f"{', '.join(missing)} (columns: {', '.join(row)})")
        return record
    names = settings.outputs or [c for c in row if c != "time"]
    record["outputs"] = {o: row[o] for o in names}
    record["stop_reason"] = summary.get("stop_reason", "")
    record["end_time_s"] = summary.get("end_time_s", math.nan)
    record["steps"] = summary.get("steps")
    return record
