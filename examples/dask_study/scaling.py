"""Wall time of N short ascents: `arcc sweep` (rayon, one process) against arcc_cosim on a
LocalCluster of 1 and of 2 worker processes, and Dask's cost per task (examples/rocket_ascent).

    python examples/dask_study/scaling.py --runs 100 --stop-time 200

Prints one Markdown table. The cluster start-up is timed apart from the study. With
--repeat R the three ways are run in turn R times and each number is the least of its R
(the machine's other load only ever adds time, so the minimum is the least disturbed). The per-task
overhead is what a task costs beyond its `arcc run` subprocess: (study wall time x workers / N)
minus the mean subprocess wall time, measured on one worker.
"""
import argparse
import pathlib
import subprocess
import tempfile
import time

from dask.distributed import Client, LocalCluster

from arcc_cosim import Study

ROOT = pathlib.Path(__file__).resolve().parents[2]
SYSTEM = ROOT / "examples" / "rocket_ascent" / "SystemStructure.ssd"
ARCC = ROOT / "target" / "release" / "arcc"
OUT = "vehicle_dynamics.speed_m_s"
PARAM = "vehicle_dynamics.dry_mass_kg"


def masses(n):
    """n distinct dry masses, so that no two cases share a key."""
    return [30000.0 + 10.0 * i for i in range(n)]


def sweep_wall(n, stop_time):
    """Wall time of `arcc sweep` over the same n cases."""
    with tempfile.TemporaryDirectory() as d:
        cmd = [str(ARCC), "sweep", str(SYSTEM), "--stop-time", repr(stop_time), "--report", OUT,
               "--param", f"{PARAM}=" + ",".join(map(repr, masses(n))),
               "--summary", f"{d}/s.csv"]
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        return time.perf_counter() - t0


def dask_wall(n, stop_time, workers):
    """(cluster start-up s, study wall s, mean arcc-run subprocess s) on a LocalCluster."""
    t0 = time.perf_counter()
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        startup = time.perf_counter() - t0
        study = Study(SYSTEM, {PARAM: masses(n)}, [OUT], stop_time=stop_time)
        t0 = time.perf_counter()
        df = study.run(client, arcc=str(ARCC), progress=False)
        wall = time.perf_counter() - t0
    assert (df["error"] == "").all(), df["error"][df["error"] != ""].tolist()[:3]
    return startup, wall, df["wall_time_s"].mean()


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=100)
    p.add_argument("--stop-time", type=float, nargs="+", default=[0.02, 200.0])
    p.add_argument("--repeat", type=int, default=1)
    a = p.parse_args()
    print("| simulated s | runs | arcc sweep (2 threads) s | Dask 1 worker s | Dask 2 workers s "
          "| mean arcc run s | Dask overhead per task ms | cluster start s |")
    print("|---|---|---|---|---|---|---|---|")
    for stop in a.stop_time:
        trials = [(sweep_wall(a.runs, stop), dask_wall(a.runs, stop, 1),
                   dask_wall(a.runs, stop, 2)) for _ in range(a.repeat)]
        sweep = min(t[0] for t in trials)
        s1, w1, r1 = (min(t[1][i] for t in trials) for i in range(3))
        s2, w2, r2 = (min(t[2][i] for t in trials) for i in range(3))
        # One worker: no parallelism to account for; per trial, then the least.
        overhead_ms = 1e3 * min(t[1][1] / a.runs - t[1][2] for t in trials)
        print(f"| {stop:g} | {a.runs} | {sweep:.2f} | {w1:.2f} | {w2:.2f} | {r1:.3f} "
              f"| {overhead_ms:.1f} | {s1:.1f} / {s2:.1f} |")


if __name__ == "__main__":
    main()
