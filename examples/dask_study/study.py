"""A design study and a Monte Carlo dispersion of the ascent (examples/rocket_ascent) on Dask.

    python examples/dask_study/study.py                       # a LocalCluster on this machine
    python examples/dask_study/study.py --scheduler tcp://host:8786

Writes into --out (default out/dask_study): design.csv, monte_carlo.csv, design.svg,
dispersion.svg, and the per-case result files (so running it again only reruns what is new).
"""
import argparse
import pathlib
import time

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402

from arcc_cosim import Study  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
SYSTEM = ROOT / "examples" / "rocket_ascent" / "SystemStructure.ssd"
PERI, APO, PROP = ("vehicle_dynamics.periapsis_altitude_m", "vehicle_dynamics.apoapsis_altitude_m",
                   "vehicle_dynamics.propellant_remaining_kg")
OUTPUTS = [PERI, APO, PROP, "time"]
STOP = ["guidance.mission_complete", "vehicle_dynamics.altitude_m < -1"]
THROAT, DRY = "engine.rocket_throat_area_m2", "vehicle_dynamics.dry_mass_kg"

#: The design grid: rocket throat area per engine (thrust scales with it) x dry mass.
DESIGN = {THROAT: [0.032, 0.035, 0.038], DRY: [33000.0, 35000.0, 37000.0]}
#: Dispersions (1 sigma): ~4 % thrust, 2 % dry mass, 5 % wave drag, 5 % skin-friction form
#: factor, the c.g. anywhere in 42-46 m.
DISPERSIONS = {
    THROAT: ("normal", 0.035, 0.0015),
    DRY: ("normal", 35000.0, 700.0),
    "aerodynamics.wave_drag_factor": ("normal", 1.4, 0.07),
    "aerodynamics.friction_form_factor": ("normal", 1.25, 0.0625),
    "aerodynamics.cg_m": ("uniform", 42.0, 46.0),
}


def plot_design(df, path):
    """Propellant left and insertion periapsis against dry mass, one line per throat area."""
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for throat, g in df.groupby(THROAT):
        ax1.plot(g[DRY] / 1e3, g[PROP] / 1e3, "o-", label=f"throat {throat * 1e4:.0f} cm²")
        ax2.plot(g[DRY] / 1e3, g[PERI] - 100e3, "o-", label=f"throat {throat * 1e4:.0f} cm²")
    ax1.set(xlabel="dry mass (t)", ylabel="propellant left at insertion (t)")
    ax2.set(xlabel="dry mass (t)", ylabel="periapsis at insertion - 100 km (m)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle("Design study: 3 x 3 ascents to a 100 x 400 km orbit")
    fig.tight_layout()
    fig.savefig(path)


def plot_dispersion(df, path):
    """Insertion periapsis x apoapsis, and the histogram of the propellant left."""
    ok = df[df["error"] == ""]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    sc = ax1.scatter(ok[PERI] - 100e3, ok[APO] - 400e3, c=ok[THROAT] * 1e4, s=14, cmap="viridis")
    fig.colorbar(sc, ax=ax1, label="throat area (cm²)")
    ax1.set(xlabel="periapsis - 100 km (m)", ylabel="apoapsis - 400 km (m)",
            title=f"{len(ok)} insertions (guidance tolerance: 2 km, 10 km)")
    ax2.hist(ok[PROP] / 1e3, bins=20, color="tab:blue")
    ax2.set(xlabel="propellant left at insertion (t)", ylabel="runs",
            title=f"min {ok[PROP].min() / 1e3:.2f} t")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scheduler", help="a Dask scheduler address (default: a LocalCluster)")
    p.add_argument("--workers", type=int, default=None, help="LocalCluster worker processes")
    p.add_argument("--runs", type=int, default=100, help="Monte Carlo runs")
    p.add_argument("--seed", type=int, default=2026)
    p.add_argument("--arcc", default=str(ROOT / "target" / "release" / "arcc"),
                   help="the arcc binary on the workers (a path, or a name on their PATH)")
    p.add_argument("--ship", action="store_true",
                   help="send the system (FMUs included) with the tasks instead of a shared path")
    p.add_argument("--out", default=str(ROOT / "out" / "dask_study"))
    a = p.parse_args()
    out = pathlib.Path(a.out)

    client = None
    if a.scheduler:
        from dask.distributed import Client
        client = Client(a.scheduler)
    run = dict(client=client, arcc=a.arcc, ship=a.ship, n_workers=a.workers)

    design = Study(SYSTEM, DESIGN, OUTPUTS, STOP)
    t0 = time.perf_counter()
    df = design.run(out_dir=out / "design", **run)
    print(f"design: {len(df)} cases ({df.attrs['ran']} run, {df.attrs['skipped']} resumed) "
          f"in {time.perf_counter() - t0:.1f} s")
    df.to_csv(out / "design.csv", index=False)
    plot_design(df, out / "design.svg")

    mc = Study.monte_carlo(SYSTEM, a.runs, DISPERSIONS, a.seed, OUTPUTS, STOP)
    t0 = time.perf_counter()
    df = mc.run(out_dir=out / "monte_carlo", **run)
    print(f"monte carlo: {len(df)} cases ({df.attrs['ran']} run, {df.attrs['skipped']} resumed) "
          f"in {time.perf_counter() - t0:.1f} s")
    df.to_csv(out / "monte_carlo.csv", index=False)
    plot_dispersion(df, out / "dispersion.svg")
    print(df["stop_reason"].value_counts().to_string())
    failed = df[df["error"] != ""]
    for _, row in failed.iterrows():
        print("failed:", row["error"])
    print(f"wrote {out}/design.svg and {out}/dispersion.svg")


if __name__ == "__main__":
    main()
