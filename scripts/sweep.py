"""Maps the design plane the paper sampled at three points: suspension stiffness ks against
damping c, each point a run of QuarterCar.fmu through fmpy on the paper's road (class B,
20 m/s, one seed), scheduled on dask.distributed (by default a LocalCluster of one worker with two threads
in this process: a design is a few calls into the FMU, which release Python's lock, so two
threads run two designs at once without starting processes; or an existing cluster with
--scheduler). Writes a CSV, heat maps of the
weighted RMS acceleration, suspension deflection RMS and tire load RMS (drawn by
sweep_plot.py), and marks the Pareto
set of comfort (ISO 2631 weighted RMS) against tire load RMS among the designs whose
deflection RMS stays under a third of suspension.travelLimit. --serial runs the same grid
without dask (the numbers are identical)."""

import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys
import threading
import time

# numpy, fmpy (through quartercar) and tqdm are imported where they are used, after the plotting
# process has started (see main).

OUTPUTS = [
    "comfort.weightedRms",
    "stats.bodyAcceleration.rms",
    "stats.suspensionDeflection.rms",
    "stats.tireDynamicLoad.rms",
    "analytic.weightedRms",
    "analytic.bodyAccelerationRms",
    "analytic.suspensionDeflectionRms",
    "analytic.tireDynamicLoadRms",
    "suspension.travelLimit",
]

# The FMU instance of each (FMU, thread): a dask worker's threads run designs side by side. (dask
# sends this script's functions by value, so each batch of designs it runs opens its own.)
_RUNNERS = {}


def run_point(fmu_path, ks, c, duration, step, seed, speed):
    """One design point: a fresh run on the thread's FMU instance (reset between runs).

    With step None the whole run is one fmi2DoStep: the FMU is exact for any step and samples
    its statistics on its own stats.interval grid inside the step, so this gives the numbers
    of a step-by-step run (to rounding) at a fraction of the cost of the Python calls."""
    key = (fmu_path, threading.get_ident())
    car = _RUNNERS.get(key)
    if car is None:
        from quartercar import Instance

        car = _RUNNERS[key] = Instance.open(fmu_path, name="sweep")
    car.reset().initialize(
        {"ks": ks, "c": c, "speed": speed, "road.seed": seed, "road.class": 2, "bump.height": 0.0}
    )
    if step is None:
        car.step(duration)
    else:
        for _ in range(int(round(duration / step))):
            car.step(step)
    values = car.get_reals(OUTPUTS)
    return {"ks": ks, "c": c, **dict(zip(OUTPUTS, values))}


def run_row(tasks):
    """A batch of design points in one worker call (a design takes milliseconds, so one task
    per design would spend more on scheduling than on simulation). Returns the results and the
    seconds of compute."""
    started = time.perf_counter()
    results = [run_point(*task) for task in tasks]
    return results, time.perf_counter() - started


def pareto(points):
    """Indices of the points not dominated in (weighted RMS, tire load RMS), both minimized."""
    keep = []
    for i, p in enumerate(points):
        dominated = any(
            q[0] <= p[0] and q[1] <= p[1] and (q[0] < p[0] or q[1] < p[1]) for j, q in enumerate(points) if j != i
        )
        if not dominated:
            keep.append(i)
    return keep


def run_grid(args, rows):
    """Runs the rows of design points serially or on dask; returns the results in grid order
    and the seconds of compute summed over the workers."""
    from tqdm import tqdm

    total = sum(len(row) for row in rows)
    progress = tqdm(total=total, unit="design", desc="sweep", disable=args.quiet)
    if args.serial:
        results, compute = [], 0.0
        for row in rows:
            row_results, seconds = run_row(row)
            results += row_results
            compute += seconds
            progress.update(len(row))
        progress.close()
        return results, compute
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    try:
        if args.scheduler:
            client = Client(args.scheduler)
        else:
            cluster = LocalCluster(n_workers=1, threads_per_worker=2, dashboard_address=None, processes=False)
            client = Client(cluster)
        try:
            futures = [client.submit(run_row, row, pure=False) for row in rows]
            order = {f.key: i for i, f in enumerate(futures)}
            by_row = [None] * len(rows)
            compute = 0.0
            for future in as_completed(futures):
                row_results, seconds = future.result()
                by_row[order[future.key]] = row_results
                compute += seconds
                progress.update(len(row_results))
            progress.close()
            return [r for row in by_row for r in row], compute
        finally:
            client.close()
    finally:
        if cluster is not None:
            cluster.close()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default="target/fmu/QuarterCar.fmu")
    parser.add_argument("--out", default="out/sweep")
    parser.add_argument("--ks", nargs=3, type=float, default=[10000, 30000, 21], metavar=("MIN", "MAX", "POINTS"))
    parser.add_argument("--c", nargs=3, type=float, default=[1000, 4000, 21], metavar=("MIN", "MAX", "POINTS"))
    parser.add_argument("--duration", type=float, default=60.0, help="seconds of driving per design")
    parser.add_argument("--step", type=float, default=None, help="communication step, s (default: the whole run in one step, which gives the same statistics)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--speed", type=float, default=20.0)
    parser.add_argument("--scheduler", help="an existing dask scheduler, tcp://host:port")
    parser.add_argument("--serial", action="store_true", help="run without dask")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    # The heat maps are drawn by a process of its own, started first: matplotlib loads there on
    # the other core while numpy, fmpy and dask load here (scripts/sweep_plot.py).
    plotter = subprocess.Popen([sys.executable, str(pathlib.Path(__file__).with_name("sweep_plot.py"))], stdin=subprocess.PIPE, text=True)
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    import numpy as np

    ks_values = np.linspace(args.ks[0], args.ks[1], int(args.ks[2]))
    c_values = np.linspace(args.c[0], args.c[1], int(args.c[2]))
    fmu = str(pathlib.Path(args.fmu).resolve())
    rows = [[(fmu, float(ks), float(c), args.duration, args.step, args.seed, args.speed) for ks in ks_values] for c in c_values]
    count = len(ks_values) * len(c_values)
    started = time.time()
    stepping = "one step per design" if args.step is None else f"steps of {args.step:g} s"
    print(f"{count} designs of {args.duration:g} s each ({stepping}), {'serially' if args.serial else 'on dask.distributed'}")
    try:
        results, compute = run_grid(args, rows)
    except BaseException:
        plotter.stdin.close()
        plotter.wait()
        raise
    limit = results[0]["suspension.travelLimit"] / 3.0
    feasible = [i for i, r in enumerate(results) if r["stats.suspensionDeflection.rms"] < limit]
    front = [feasible[i] for i in pareto([(results[j]["comfort.weightedRms"], results[j]["stats.tireDynamicLoad.rms"]) for j in feasible])]
    with open(out / "sweep.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["ks", "c"] + OUTPUTS[:-1] + ["feasible", "pareto"])
        for i, r in enumerate(results):
            writer.writerow([repr(r["ks"]), repr(r["c"])] + [repr(r[n]) for n in OUTPUTS[:-1]] + [int(i in feasible), int(i in front)])

    panels = ["comfort.weightedRms", "stats.suspensionDeflection.rms", "stats.tireDynamicLoad.rms"]
    figure = {
        "path": str(out / "sweep.png"),
        "ks": [float(v) for v in ks_values],
        "c": [float(v) for v in c_values],
        "grids": {name: [r[name] for r in results] for name in panels},
        "front_ks": [results[i]["ks"] for i in front],
        "front_c": [results[i]["c"] for i in front],
        "title": f"{args.duration:g} s runs, class B road, {args.speed:g} m/s, seed {args.seed}; Pareto set among designs with deflection RMS < {limit:.4f} m",
    }
    with plotter.stdin:
        json.dump(figure, plotter.stdin)
    if plotter.wait() != 0:
        raise SystemExit(f"sweep: drawing {out / 'sweep.png'} failed (scripts/sweep_plot.py exited with {plotter.returncode})")
    print(f"{len(feasible)} designs keep the deflection RMS under {limit:.4f} m; {len(front)} form the Pareto set")
    for i in front:
        r = results[i]
        print(f"  ks {r['ks']:8.1f} N/m  c {r['c']:7.1f} N.s/m  aw {r['comfort.weightedRms']:.4f} m/s2  F rms {r['stats.tireDynamicLoad.rms']:.1f} N")
    print(f"compute: {compute:.2f} s over the workers, {1e3 * compute / count:.2f} ms per design")
    print(f"wrote {out / 'sweep.csv'} and {out / 'sweep.png'} in {time.time() - started:.1f} s")
    return results


if __name__ == "__main__":
    main(sys.argv[1:])
    # Everything is written and closed: leave without tearing down the modules dask loaded,
    # which takes Python a fifth of a second.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)
