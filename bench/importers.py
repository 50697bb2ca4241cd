"""The importer-side figures of ./scripts/bench: fmpy's simulate_fmu on QuarterCar.fmu beside
the Reference FMUs' VanDerPol.fmu (same number of recorded outputs, runs alternated so that
both see the same machine), the time per design of ./scripts/sweep and the whole sweep's wall
time. Prints medians."""

import pathlib
import statistics
import subprocess
import sys
import time

import fmpy

BENCH = pathlib.Path(__file__).resolve().parent
ROOT = BENCH.parent
sys.path.insert(0, str(BENCH.parent / "scripts"))
import sweep  # noqa: E402

VANDERPOL = BENCH / "reference-fmus" / "VanDerPol.fmu"


def median_ms(samples):
    return 1e3 * statistics.median(samples)


def all_platforms(fmu, all_platform_fmu, runs):
    """simulate_fmu on the linux64-only FMU and on the all-platform one (fmpy unpacks every
    binary of an FMU), alternated; the difference is the cost of the added binaries."""
    sizes = {name: pathlib.Path(name).stat().st_size / 1e6 for name in (fmu, all_platform_fmu)}
    samples = {fmu: [], all_platform_fmu: []}
    for _ in range(max(runs, 21)):
        for name in samples:
            started = time.perf_counter()
            fmpy.simulate_fmu(name, output=["bodyAcceleration"], output_interval=0.005, stop_time=5.0)
            samples[name].append(time.perf_counter() - started)
    linux, every = (median_ms(samples[name]) for name in (fmu, all_platform_fmu))
    label = "fmpy 0-5 s at 5 ms, all-platform FMU"
    print(f"{label:<42} {every:9.1f} ms  linux64-only {linux:.1f} ms  difference {every - linux:+.2f} ms "
          f"(target < 2 ms; {sizes[all_platform_fmu]:.2f} MB against {sizes[fmu]:.2f} MB)")


def model_exchange(fmu, runs):
    """fmpy's Model Exchange run (CVode) of the default experiment beside VanDerPol's (both
    5 s, 2 outputs every 5 ms), and the cost of one fmi2GetDerivatives through ctypes."""
    import ctypes

    from fmpy.fmi2 import FMU2Model

    pairs = [(fmu, ["bodyAcceleration", "tireDynamicLoad"]), (str(VANDERPOL), ["x0", "x1"])]
    samples = {name: [] for name, _ in pairs}
    for _ in range(max(runs, 5)):
        for name, outputs in pairs:
            started = time.perf_counter()
            fmpy.simulate_fmu(name, fmi_type="ModelExchange", output=outputs, output_interval=0.005, stop_time=5.0)
            samples[name].append(time.perf_counter() - started)
    ours, theirs = (median_ms(samples[name]) for name, _ in pairs)
    label = "fmpy ME (CVode) 0-5 s, 2 outputs at 5 ms"
    print(f"{label:<42} {ours:9.1f} ms  VanDerPol {theirs:.1f} ms  ratio {ours / theirs:.2f}x"
          "  (ours: 15 states, events at every 5 ms sample and 0.1 m noise cell)")
    md = fmpy.read_model_description(fmu)
    model = FMU2Model(guid=md.guid, unzipDirectory=fmpy.extract(fmu), modelIdentifier="QuarterCar", instanceName="bench")
    model.instantiate()
    model.setupExperiment(startTime=0.0)
    model.enterInitializationMode()
    model.exitInitializationMode()
    model.newDiscreteStates()
    model.enterContinuousTimeMode()
    n = len(md.derivatives)

    def per_call_ns(name, size):
        function = getattr(model.dll, name)
        function.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_double), ctypes.c_size_t]
        buffer, calls, samples = (ctypes.c_double * size)(), 200_000, []
        for _ in range(max(runs, 5)):
            started = time.perf_counter()
            for _ in range(calls):
                function(model.component, buffer, size)
            samples.append((time.perf_counter() - started) / calls)
        return statistics.median(samples) * 1e9

    derivatives = per_call_ns("fmi2GetDerivatives", n)
    # The same call through ctypes that only copies the states out: its cost is ctypes' and
    # the boundary's, so the difference is the derivatives' own.
    copy = per_call_ns("fmi2GetContinuousStates", n)
    print(f"{'one fmi2GetDerivatives (15 states), ctypes':<42} {derivatives:9.0f} ns  "
          f"(fmi2GetContinuousStates, the same call's floor: {copy:.0f} ns; difference {derivatives - copy:.0f} ns)")
    model.terminate()
    model.freeInstance()


def main(fmu, runs, all_platform_fmu=None):
    fmpy.simulate_fmu(fmu)  # extract once and warm up
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        fmpy.simulate_fmu(fmu, output_interval=0.005)
        times.append(time.perf_counter() - started)
    print(f"{'fmpy simulate_fmu, default experiment (5 s)':<42} {median_ms(times):9.1f} ms  (all {len(fmpy.read_model_description(fmu).modelVariables)} variables' outputs)")

    pairs = [(fmu, ["bodyAcceleration", "tireDynamicLoad"]), (str(VANDERPOL), ["x0", "x1"])]
    for interval in (0.001, 0.005):
        samples = {name: [] for name, _ in pairs}
        for _ in range(max(runs, 11)):
            for name, outputs in pairs:
                started = time.perf_counter()
                fmpy.simulate_fmu(name, output=outputs, output_interval=interval, stop_time=5.0)
                samples[name].append(time.perf_counter() - started)
        ours, theirs = (median_ms(samples[name]) for name, _ in pairs)
        label = f"fmpy 0-5 s at {interval * 1e3:g} ms, 2 outputs"
        target = 1.2 if interval < 0.005 else 1.4
        print(f"{label:<42} {ours:9.1f} ms  VanDerPol {theirs:.1f} ms  ratio {ours / theirs:.2f}x  (target <= {target}x)")

    model_exchange(fmu, runs)

    if all_platform_fmu and pathlib.Path(all_platform_fmu).exists():
        all_platforms(fmu, all_platform_fmu, runs)
    else:
        print(f"{'fmpy, all-platform FMU':<42} not built: ./scripts/build-fmu --all-platforms")

    fmu_path = str(pathlib.Path(fmu).resolve())
    design = (fmu_path, 17155.7, 2165.5, 60.0, None, 1, 20.0)
    sweep.run_point(*design)  # instantiate the worker's FMU once, as a sweep worker does
    one_step, stepped = [], []
    for _ in range(runs):
        started = time.perf_counter()
        sweep.run_point(*design)
        one_step.append(time.perf_counter() - started)
    for _ in range(min(runs, 3)):
        started = time.perf_counter()
        sweep.run_point(*design[:4], 0.005, *design[5:])
        stepped.append(time.perf_counter() - started)
    print(f"{'sweep: one 60 s design, one fmi2DoStep':<42} {median_ms(one_step):9.2f} ms  "
          f"(441 designs: {0.441 * median_ms(one_step):.2f} s of compute)")
    print(f"{'sweep: one 60 s design, 12000 steps':<42} {median_ms(stepped):9.2f} ms  "
          f"(ratio {statistics.median(stepped) / statistics.median(one_step):.0f}x)")
    # The whole default sweep as a user runs it: a new process, dask started, the plot written.
    walls = []
    for _ in range(max(runs, 3)):
        started = time.perf_counter()
        subprocess.run([str(ROOT / "scripts" / "sweep"), "--quiet", "--out", str(ROOT / "target" / "bench" / "sweep")],
                       check=True, stdout=subprocess.DEVNULL)
        walls.append(time.perf_counter() - started)
    print(f"{'./scripts/sweep (441 designs x 60 s), wall':<42} {statistics.median(walls):9.2f} s   (target < 2 s)")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), *sys.argv[3:])
