"""`python -m arcc_cosim STUDY.toml`: run a study file on Dask and write its table as CSV."""
from __future__ import annotations

import argparse
import sys
import time

from .cases import StudyError
from .studyfile import load_study


def main(argv=None) -> int:
    """The command line; returns the exit status (1 when any case failed, 2 on a bad study)."""
    p = argparse.ArgumentParser(prog="python -m arcc_cosim", description=__doc__)
    p.add_argument("study", help="the study file (.toml or .json; see arcc_cosim.studyfile)")
    p.add_argument("--scheduler", help="a Dask scheduler address (default: a LocalCluster)")
    p.add_argument("--workers", type=int, help="LocalCluster worker processes (default: cores)")
    p.add_argument("--arcc", help="the arcc binary on the workers (default: arcc on their PATH)")
    p.add_argument("--ship", action="store_true", help="send the system with the tasks")
    p.add_argument("--out-dir", help="per-case results; cases found there are skipped")
    p.add_argument("--keep-csv", action="store_true", help="keep every run's CSV in --out-dir")
    p.add_argument("--summary", default="study.csv", help="the table (CSV) [study.csv]")
    p.add_argument("--no-progress", action="store_true")
    a = p.parse_args(argv)
    try:
        study = load_study(a.study)
        client = None
        if a.scheduler:
            from dask.distributed import Client
            client = Client(a.scheduler)
        t0 = time.perf_counter()
        df = study.run(client, a.out_dir, a.arcc, ship=a.ship, keep_csv=a.keep_csv,
                       progress=not a.no_progress, n_workers=a.workers)
    except StudyError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    df.to_csv(a.summary, index=False)
    failed = int((df["error"] != "").sum())
    print(f"{len(df)} cases ({df.attrs['ran']} run, {df.attrs['skipped']} resumed, "
          f"{failed} failed) "
          f"in {time.perf_counter() - t0:.1f} s; table in {a.summary}", file=sys.stderr)
    for err in df.loc[df["error"] != "", "error"]:
        print(f"failed: {err}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
