"""`Study`: a set of cases of one system, run as one Dask task per case."""
from __future__ import annotations

import contextlib
import math
import os
import threading
from typing import Any, Iterable, Mapping, Sequence

import pandas as pd

from . import cases as _cases
from .cases import StudyError, case_key, describe
from .runner import RunSettings, run_case
from .sampling import monte_carlo_cases
from .shipping import bundle, fingerprint
from .store import ResultStore

#: Columns every result table has after the parameters and outputs.
STATUS_COLUMNS = ["stop_reason", "wall_time_s", "error", "end_time_s", "case_id"]


class Study:
    """The cases of one system and how each is run.

    `parameters` is a dict of lists, whose full grid is the cases (the last parameter varies
    fastest); `Study.monte_carlo` and `Study.from_table` make the other kinds. `outputs` are
    the variables (`component.variable`, or `time`) whose values at the stop become columns;
    `stop_when` the `arcc run --stop-when` conditions (any one ends a run); `stop_time` and
    `step` override the system's; `extra_args` are passed to every `arcc run` as they are;
    a run longer than `timeout_s` of wall time is killed and recorded as failed.
    """

    def __init__(self, system: str | os.PathLike, parameters: Mapping[str, Iterable] | None = None,
                 outputs: Sequence[str] = (), stop_when: Sequence[str] = (), *,
                 stop_time: float | None = None, step: float | None = None,
                 extra_args: Sequence[str] = (), timeout_s: float | None = None):
        parameters = dict(parameters or {})
        outputs = tuple(_cases.check_name(o) if o != "time" else o for o in outputs)
        if isinstance(stop_when, str):
            stop_when = (stop_when,)
        system = os.path.abspath(os.fspath(system))
        self.settings = RunSettings(system=system, outputs=outputs,
                                    stop_when=tuple(stop_when), stop_time=stop_time, step=step,
                                    extra_args=tuple(map(str, extra_args)), timeout_s=timeout_s,
                                    system_sha256=fingerprint(system))
        self._set_cases(_cases.grid(parameters), list(parameters))

    def _set_cases(self, cases: list[dict], names: list[str]) -> None:
        clash = sorted(set(names) & set(self.settings.outputs))
        if clash:
            raise StudyError(f"{', '.join(clash)}: both a parameter and an output (a column "
                             "each would collide); record the variable under another output")
        #: The cases, each {parameter: value}, in the order of the result rows.
        self.cases = cases
        #: The parameter columns, in order.
        self.parameter_names = names

    @classmethod
    def monte_carlo(cls, system, n: int, distributions: Mapping[str, Any], seed: int,
                    outputs: Sequence[str] = (), stop_when: Sequence[str] = (),
                    **options) -> "Study":
        """`n` cases drawn up front from `numpy.random.default_rng(seed)`, each parameter's
        values in turn in the dict's order (see `arcc_cosim.sampling` for the distributions).
        The same seed gives the same cases on any cluster size."""
        study = cls(system, None, outputs, stop_when, **options)
        study._set_cases(monte_carlo_cases(n, distributions, seed), list(distributions))
        return study

    @classmethod
    def from_table(cls, system, rows, outputs: Sequence[str] = (),
                   stop_when: Sequence[str] = (), **options) -> "Study":
        """One case per row: a list of {parameter: value} dicts or a pandas DataFrame."""
        study = cls(system, None, outputs, stop_when, **options)
        cases = _cases.table(rows)
        study._set_cases(cases, list(cases[0]) if cases else [])
        return study

    def keys(self) -> list[str]:
        """The stable key of every case (the result file name in `out_dir/cases/`)."""
        fields = self.settings.key_fields()
        return [case_key(c, fields) for c in self.cases]

    def run(self, client=None, out_dir: str | os.PathLike | None = None, arcc: str | None = None,
            *, ship: bool = False, retries: int = 2, keep_csv: bool = False,
            retry_failed: bool = False, progress: bool = True,
            n_workers: int | None = None) -> pd.DataFrame:
        """Runs every case not already done and returns the table, one row per case.

        `client`: a `dask.distributed.Client`; None starts a LocalCluster of `n_workers`
        single-threaded worker processes for this call. `arcc`: the binary (a path, or a name
        looked up on each worker's PATH; default `arcc`). `ship`: send the system (packed into
        one `.ssp`) with the tasks instead of reading it from a path every worker sees.
        `retries`: Dask retries of a task that raised (a worker without the binary); a task
        whose worker died is rescheduled by Dask itself. `out_dir`: the per-case result files
        (`arcc_cosim.store`: a local path or an fsspec URL such as `s3://bucket/study`); the
        cases found there are skipped (failed ones too, unless `retry_failed`), and
        `keep_csv` also keeps each run's CSV there.

        The table has a column per parameter and per output, then `stop_reason`,
        `wall_time_s`, `error`, `end_time_s` and `case_id`; `attrs` counts `ran` and
        `skipped`. A failed case is a row with its `error`, never an exception.
        """
        if keep_csv and out_dir is None:
            raise StudyError("keep_csv=True needs an out_dir to keep the CSVs in")
        store = ResultStore(out_dir) if out_dir is not None else None
        keys = self.keys()
        records: dict[str, dict] = {}
        if store is not None:
            for key in dict.fromkeys(keys):
                record = store.load(key, need_csv=keep_csv)
                if record is not None and not (retry_failed and record["error"]):
                    records[key] = record
        todo = {k: c for k, c in zip(keys, self.cases) if k not in records}
        if todo:
            with _client_for(client, n_workers) as c:
                records.update(self._submit(c, todo, arcc, ship, retries, keep_csv, store,
                                            progress))
        table = self._table(keys, records)
        table.attrs["ran"] = len(todo)
        table.attrs["skipped"] = len(set(keys)) - len(todo)
        if store is not None:
            store.write(store.path("results.csv"), table.to_csv(index=False))
        return table

    def _submit(self, client, todo: dict, arcc, ship, retries, keep_csv, store, progress) -> dict:
        """One task per case; the results as {key: record}, stored as they arrive."""
        from dask.distributed import progress as dask_progress, wait

        shipped = client.scatter(bundle(self.settings.system), broadcast=True) if ship else None
        saver = _Saver(store)
        futures = {}
        for key, case in todo.items():
            future = client.submit(run_case, self.settings, case, key, arcc, shipped, keep_csv,
                                   key=f"arcc-run-{key}", retries=retries, pure=False)
            future.add_done_callback(saver)
            futures[key] = future
        if progress:
            dask_progress(list(futures.values()))
        wait(list(futures.values()))
        saver.wait(len(futures))
        out = {}
        for key, future in futures.items():
            if future.status == "finished":
                record = dict(future.result())
                record.pop("csv", None)
                out[key] = record
            else:
                if future.status == "error":
                    exc = future.exception()
                    why = f"failed (after up to {retries} retries): {type(exc).__name__}: {exc}"
                else:
                    why = f"ended as {future.status}"
                out[key] = _failed(key, todo[key],
                                   f"case {key} ({describe(todo[key])}): the Dask task {why}")
            future.release()
        return out

    def _table(self, keys: list[str], records: dict) -> pd.DataFrame:
        """The result rows in case order."""
        outputs = list(self.settings.outputs)
        if not outputs:  # every recorded output: the union, in order of appearance
            outputs = list(dict.fromkeys(o for k in keys for o in records[k]["outputs"]))
        rows = []
        for key, case in zip(keys, self.cases):
            r = records[key]
            row = dict(case)
            row.update({o: r["outputs"].get(o, math.nan) for o in outputs})
            row.update(stop_reason=r["stop_reason"], wall_time_s=r["wall_time_s"],
                       error=r["error"], end_time_s=r["end_time_s"], case_id=key)
            rows.append(row)
        return pd.DataFrame(rows, columns=self.parameter_names + outputs + STATUS_COLUMNS)


def _failed(key: str, case: Mapping, error: str) -> dict:
    """The record of a case whose task never returned one."""
    return {"key": key, "parameters": dict(case), "outputs": {}, "stop_reason": "",
            "end_time_s": math.nan, "steps": None, "wall_time_s": math.nan, "error": error,
            "worker": ""}


class _Saver:
    """A future's done-callback that stores its record in the result store as it arrives
    (so a study killed midway keeps what finished), and lets run() wait for all of them."""

    def __init__(self, store: ResultStore | None):
        self.store = store
        self.calls = 0
        self.errors: list[str] = []
        self.cond = threading.Condition()

    def __call__(self, future) -> None:
        try:
            if self.store is not None and future.status == "finished":
                self.store.save(future.result())
        except Exception as e:  # noqa: BLE001 - reported by wait(), never lost in a thread
            self.errors.append(f"{future.key}: {e}")
        finally:
            with self.cond:
                self.calls += 1
                self.cond.notify_all()

    def wait(self, n: int) -> None:
        """Blocks until `n` futures were handled; raises if a result could not be stored."""
        with self.cond:
            self.cond.wait_for(lambda: self.calls >= n)
        if self.errors:
            raise OSError("could not store results: " + "; ".join(self.errors))


@contextlib.contextmanager
def _client_for(client, n_workers: int | None):
    """The given client, or one on a LocalCluster started (and closed) for this run."""
    if client is not None:
        yield client
        return
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as c:
        yield c
