"""Reproduces section 3 of Li et al. with QuarterCar.fmu through fmpy, and adds what the paper
missed: the analytic stationary RMS beside every simulated value, the ISO 2631-1 weighted RMS,
the same study at the vehicle's real top speed (30 km/h), how often each 5 s trend flips
with the road realization, and the study on rough roads (ISO 8608 classes C to H), where the
paper's linear corner (a tire that pulls the wheel down, a suspension without stops) meets the
physical one. Writes report.md and PNG plots like the paper's Figures 6 to 16.

Every statistic is the FMU's own (stats.*: mean, std with n - 1, max of |x| over the samples
every 0.005 s from t = 0 to 5 s, as the paper's section 3.1.1 describes)."""

import argparse
import pathlib
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from quartercar import Instance  # noqa: E402
from tqdm import tqdm  # noqa: E402

PAPER_SPEED = 20.0
TOP_SPEED = 30.0 / 3.6
STIFFNESS = [17155.7, 18500.0, 21000.0]
DAMPING = [2000.0, 2165.5, 2300.0]
CONTROL = [("Reference", 17155.7, 2165.5), ("Control Group 1", 16000.0, 1900.0), ("Control Group 2", 15000.0, 2300.0)]
SIGNALS = {
    "a": ("bodyAcceleration", "vehicle vertical acceleration", "m/s2", "{:.3f}"),
    "d": ("suspensionDeflection", "suspension dynamic deflection", "m", "{:.4f}"),
    "F": ("tireDynamicLoad", "tire dynamic load", "N", "{:.1f}"),
}
ANALYTIC = {"a": "analytic.bodyAccelerationRms", "d": "analytic.suspensionDeflectionRms", "F": "analytic.tireDynamicLoadRms"}

# The paper's own figures (mean, std, max of |x|) where it prints them.
PAPER = {
    3: {"mean": [1.344, 1.362, 1.398], "std": [1.015, 1.027, 1.051], "max": [5.489, 5.533, 5.643]},
    4: {"mean": [1.310, 1.344, 1.373], "std": [0.980, 1.015, 1.042], "max": [5.194, 5.490, 5.710]},
    5: {"mean": [0.0117, 0.0119, 0.0122], "std": [0.0096, 0.0097, 0.0098], "max": [0.0412, 0.0436, 0.0457]},
    6: {"mean": [0.0080, 0.0081, 0.0084], "std": [0.0075, 0.0075, 0.0076], "max": [0.0383, 0.0388, 0.0390]},
    7: {"mean": [0.0047, 0.0047, 0.0047], "std": [0.0036, 0.0036, 0.0036], "max": [0.0198, 0.0197, 0.0196]},
    8: {"mean": [0.0122, 0.0117, 0.0114], "std": [0.0100, 0.0096, 0.0093], "max": [0.0439, 0.0420, 0.0410]},
    9: {"mean": [878.320, 880.730, 886.027], "std": [636.117, 637.847, 642.170], "max": [3562.990, 3616.690, 3704.999]},
    10: {"mean": [882.475, 878.294, 876.663], "std": [635.688, 636.099, 637.969], "max": [3566.612, 3562.986, 3561.473]},
    14: {"mean": [0.0099, 0.0105, 0.0096], "std": [0.0096, 0.0100, 0.0092], "max": [0.0383, 0.0404, 0.0360]},
}
# Table 11: the paper's direction of each effect as stiffness or damping increases.
# The paper's linear corner in the FMU's terms (the FMU's defaults are the physical corner: the
# unilateral tire and the stops).
LINEAR = {"tire.contact": 2, "bumpStop.stiffness": 0.0, "reboundStop.stiffness": 0.0}
# Rough roads: (class letter, road.class, speed m/s), each for ROUGH_S seconds without the bump.
ROUGH = [("C", 3, 20.0), ("D", 4, 20.0), ("E", 5, 30.0 / 3.6), ("E", 5, 20.0), ("H", 8, 20.0)]
ROUGH_S = 60.0
COUNTS = ["tire.liftOffCount", "suspension.limitHits", "tire.flightTime", "tire.staticLoad"]
PAPER_TABLE_11 = {("a", "ks"): "increase", ("a", "c"): "increase", ("d", "ks"): "increase", ("d", "c"): "decrease", ("F", "ks"): "increase", ("F", "c"): "decrease"}


class Runner:
    """One FMU instance, reset and re-initialized for each run."""

    def __init__(self, fmu_path):
        self.car = Instance.open(fmu_path, name="study")
        self.runs = 0
        self.progress = None

    def run(self, values, stop=5.0, h=0.005, record=True):
        """One run. With record, steps of h and the outputs after each (for the plots);
        without, the whole run in one fmi2DoStep: the FMU is exact for any step and samples
        its statistics on its own 0.005 s grid inside it, so the statistics are the same."""
        car = self.car.reset().initialize(values, stop_time=stop)
        outputs = [SIGNALS[k][0] for k in SIGNALS]
        series = None
        if record:
            n = int(round(stop / h))
            series = np.zeros((n + 1, 3))
            series[0] = car.get_reals(outputs)
            for k in range(n):
                car.step(h)
                series[k + 1] = car.get_reals(outputs)
        else:
            car.step(stop)
        names = [f"stats.{SIGNALS[k][0]}.{q}" for k in SIGNALS for q in ("mean", "std", "max", "rms")]
        names += list(ANALYTIC.values()) + ["comfort.weightedRms", "analytic.weightedRms"]
        result = dict(zip(names, car.get_reals(names)))
        result.update(zip(COUNTS, car.get_values(COUNTS)))
        result["series"] = series
        self.runs += 1
        if self.progress is not None:
            self.progress.update()
        return result

    def close(self):
        self.car.free()


def bump_for(speed):
    """The paper's pulse lies between 1.0 and 1.5 s: place it there at any speed."""
    return {"bump.start": speed * 1.0, "bump.length": speed * 0.5}


def direction(values, tolerance=1e-12):
    if values[-1] > values[0] * (1 + tolerance):
        return "increase"
    if values[-1] < values[0] * (1 - tolerance):
        return "decrease"
    return "no change"


def table(number, title, signal, header, labels, results, unit_scale=1.0):
    name, _, unit, fmt = SIGNALS[signal]
    lines = [f"### Table {number}-style: {title}", "", f"| {header} | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for q in ("mean", "std", "max"):
        ours = [fmt.format(r[f"stats.{name}.{q}"]) for r in results]
        lines.append(f"| {q} (ours) | " + " | ".join(ours) + " |")
        if number in PAPER:
            paper = [fmt.format(v) for v in PAPER[number][q]]
            lines.append(f"| {q} (paper) | " + " | ".join(paper) + " |")
    lines.append("| RMS (ours, 5 s) | " + " | ".join(fmt.format(r[f"stats.{name}.rms"]) for r in results) + " |")
    lines.append("| stationary RMS (analytic) | " + " | ".join(fmt.format(r[ANALYTIC[signal]]) for r in results) + " |")
    if signal == "a":
        lines.append("| ISO 2631 aw (ours, 5 s) | " + " | ".join(f"{r['comfort.weightedRms']:.3f}" for r in results) + " |")
        lines.append("| ISO 2631 aw (analytic) | " + " | ".join(f"{r['analytic.weightedRms']:.3f}" for r in results) + " |")
    if number in PAPER:
        ratio = np.mean([r[f"stats.{name}.mean"] for r in results]) / np.mean(PAPER[number]["mean"])
        lines.append("")
        lines.append(f"Ours / paper (mean of |x|, averaged over the columns): {ratio:.2f}. Unit: {unit}.")
    lines.append("")
    return lines


def sweep_on(runner, base):
    """The stiffness and damping sweeps over ROUGH_S seconds in one step each."""
    stiff = [runner.run({**base, "ks": ks}, stop=ROUGH_S, record=False) for ks in STIFFNESS]
    damp = [runner.run({**base, "c": c}, stop=ROUGH_S, record=False) for c in DAMPING]
    return stiff, damp


def rough_roads_section(rough, sweeps):
    """The report's section on rough roads: what the linear corner computes that no vehicle
    does, and how the sweeps' trends change on class E."""
    lines = [
        "## On rough roads: the paper's linear corner against the physical one",
        "",
        f"{ROUGH_S:g} s runs without the bump, road seed 1. The linear corner is the paper's: its tire pulls the "
        "wheel down onto the road (a contact force below 0) and its suspension travels without end. The physical "
        "corner (the FMU's defaults) has a unilateral tire, the wheel flying where the road would have to pull it, "
        "and stops of 200 kN/m beyond 0.08 m of travel each way (our assumption). For the linear corner the "
        "lift-offs and limit hits are episodes seen at the 0.005 s samples; for the physical one they are located "
        "events. The load is the road's force change on the tire (its static load in flight).",
        "",
        "| class | speed | corner | lift-offs | time in flight | limit hits | tire load RMS / static load | deflection RMS | max deflection | body acceleration RMS | aw |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for letter, speed, models in rough:
        for model, r in models.items():
            lines.append(
                f"| {letter} | {speed:.2f} m/s | {model} | {r['tire.liftOffCount']} | {r['tire.flightTime']:.3f} s | "
                f"{r['suspension.limitHits']} | {r['stats.tireDynamicLoad.rms'] / r['tire.staticLoad']:.3f} | "
                f"{1e3 * r['stats.suspensionDeflection.rms']:.1f} mm | {1e3 * r['stats.suspensionDeflection.max']:.0f} mm | "
                f"{r['stats.bodyAcceleration.rms']:.3f} m/s2 | {r['comfort.weightedRms']:.3f} m/s2 |")
    lines += ["", "### The sweeps on class E at 20 m/s", "",
              "| design | corner | body acceleration RMS | aw | deflection RMS | tire load RMS | lift-offs | limit hits |",
              "|---|---|---|---|---|---|---|---|"]
    designs = [f"ks {ks:g}" for ks in STIFFNESS] + [f"c {c:g}" for c in DAMPING]
    for model, (stiff, damp) in sweeps.items():
        for label, r in zip(designs, stiff + damp):
            lines.append(
                f"| {label} | {model} | {r['stats.bodyAcceleration.rms']:.3f} m/s2 | {r['comfort.weightedRms']:.3f} m/s2 | "
                f"{1e3 * r['stats.suspensionDeflection.rms']:.1f} mm | {r['stats.tireDynamicLoad.rms']:.0f} N | "
                f"{r['tire.liftOffCount']} | {r['suspension.limitHits']} |")
    lines += ["", "| output | as ks increases: paper | linear, class E | physical, class E | as c increases: paper | linear, class E | physical, class E |",
              "|---|---|---|---|---|---|---|"]
    changed = []
    for signal, (name, label, *_) in SIGNALS.items():
        row = [label]
        for parameter, index in (("ks", 0), ("c", 1)):
            trends = {model: direction([r[f"stats.{name}.rms"] for r in sweeps[model][index]]) for model in sweeps}
            row += [PAPER_TABLE_11[(signal, parameter)], trends["linear"], trends["physical"]]
            if trends["linear"] != trends["physical"]:
                changed.append(f"{label} vs {parameter} ({trends['linear']} in the linear corner, {trends['physical']} in the physical one)")
        lines.append("| " + " | ".join(row) + " |")
    lines += ["", "Trends are of the RMS over the run (not the 5 s mean of |x|). "
              + ("Where the physical corner reverses or loses a trend of the linear one: " + "; ".join(changed) + "."
                 if changed else "On class E at 20 m/s every trend of the linear corner holds in the physical one; "
                 "what changes is the size of the numbers: the linear corner's tire load includes forces the road "
                 "cannot exert, and its deflection travel the strut does not have."), ""]
    return lines


def plot(path, title, signal, labels, results, h=0.005):
    name, label, unit, _ = SIGNALS[signal]
    fig, ax = plt.subplots(figsize=(8, 3.4))
    for lab, r in zip(labels, results):
        series = r["series"][:, list(SIGNALS).index(signal)]
        ax.plot(np.arange(len(series)) * h, series, lw=0.8, label=lab)
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"{name} ({unit})")
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--fmu", default="target/fmu/QuarterCar.fmu")
    parser.add_argument("--out", default="out/paper-study")
    parser.add_argument("--seeds", type=int, default=20, help="road realizations for the flip count")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    started = time.time()
    runner = Runner(args.fmu)
    # 4 stiffness/damping sweeps of 6 runs, 2 of control groups of 3, 2 ends of 2 sweeps per seed.
    # The rough roads: each row and each sweep design in both corners.
    runner.progress = tqdm(total=4 * 6 + 2 * 3 + 4 * args.seeds + 2 * len(ROUGH) + 2 * 6, unit="run",
                           desc="paper study", disable=args.quiet)

    def sweep(speed, seed=1, record=True, **fixed):
        base = {"speed": speed, "road.seed": seed, **bump_for(speed), **fixed}
        stiff = [runner.run({**base, "ks": ks}, record=record) for ks in STIFFNESS]
        damp = [runner.run({**base, "c": c}, record=record) for c in DAMPING]
        return stiff, damp

    # Only the runs that are plotted record their outputs step by step.
    stiff, damp = sweep(PAPER_SPEED)
    second_road, _ = sweep(PAPER_SPEED, seed=2)
    light, _ = sweep(PAPER_SPEED, m2=35.0, record=False)
    control = [runner.run({"speed": PAPER_SPEED, "road.seed": 1, **bump_for(PAPER_SPEED), "ks": ks, "c": c}) for _, ks, c in CONTROL]
    top_stiff, top_damp = sweep(TOP_SPEED, record=False)
    top_control = [runner.run({"speed": TOP_SPEED, "road.seed": 1, **bump_for(TOP_SPEED), "ks": ks, "c": c}, record=False) for _, ks, c in CONTROL]

    # How often does each 5 s trend (mean of |x| from the lowest to the highest value) agree
    # with the stationary (analytic RMS) trend, over road realizations?
    flips = {}
    for seed in range(1, args.seeds + 1):
        base = {"speed": PAPER_SPEED, "road.seed": seed, **bump_for(PAPER_SPEED)}
        for parameter, values in (("ks", STIFFNESS), ("c", DAMPING)):
            ends = [runner.run({**base, parameter: v}, record=False) for v in (values[0], values[-1])]
            for signal, (name, *_) in SIGNALS.items():
                trend = direction([e[f"stats.{name}.mean"] for e in ends])
                stationary = direction([e[ANALYTIC[signal]] for e in ends])
                agree, total = flips.get((signal, parameter), (0, 0))
                flips[(signal, parameter)] = (agree + (trend == stationary), total + 1)

    no_bump = {"bump.height": 0.0, "road.seed": 1}
    rough = [(letter, speed, {model: runner.run({"road.class": road_class, "speed": speed, **no_bump, **corner},
                                                stop=ROUGH_S, record=False)
                              for model, corner in (("linear", LINEAR), ("physical", {}))})
             for letter, road_class, speed in ROUGH]
    rough_sweeps = {model: sweep_on(runner, {"road.class": 5, "speed": PAPER_SPEED, **no_bump, **corner})
                    for model, corner in (("linear", LINEAR), ("physical", {}))}

    stiff_labels = [f"{ks:g} N/m" for ks in STIFFNESS]
    damp_labels = [f"{c:g} N.s/m" for c in DAMPING]
    control_labels = [f"{n} (ks {ks:g}, c {c:g})" for n, ks, c in CONTROL]
    lines = [
        "# QuarterCar.fmu: the paper's section 3, reproduced",
        "",
        "Runs of QuarterCar.fmu through fmpy: class B road (Gq = 64e-6 m3), 5 s, communication step 0.005 s, "
        "statistics of absolute values on the FMU's own 0.005 s grid from t = 0 (1001 samples; std with n - 1), "
        "the pulse as a 0.01 m raised-cosine bump between 1.0 and 1.5 s (our assumption: the paper gives no height). "
        "Road seed 1 is our 'first road', seed 2 the 'second realization' of Table 6. "
        "Beside each simulated value: the stationary RMS of the generated road's response (continuous white noise, "
        "no bump) from the FMU's analytic outputs, the value a long simulation converges to.",
        "",
        "## How our numbers relate to the paper's",
        "",
        "The paper's absolute values are about 3 times ours for all three outputs alike. No pulse height explains "
        "that (the pulse changes a few samples); the class B theory gives RMS a = 0.56 m/s2, d = 5.1 mm, "
        "F = 355 N at 20 m/s, and the paper's mean |x| (about 0.8 of the RMS for a Gaussian signal) is 3 times "
        "those: its road evidently had about 9 times the stated variance, and its realization is unreported. "
        "We reproduce its method, not its digits, and do not tune a seed or the pulse toward them. "
        "What can be compared is the direction of each change (Table 11).",
        "",
        "The paper also contradicts itself: its damping formula gives 2185.4 N.s/m, not the 2165.5 it uses; 20 m/s "
        "exceeds the vehicle's 30 km/h top speed (Table 2); Table 7 sets the sprung mass to 35 kg (we do the same). "
        "We reproduce what it did, and add the study at 30 km/h below.",
        "",
        "## Stiffness sweep at 20 m/s (Figures 6, 8, 12)",
        "",
    ]
    lines += table(3, "vehicle vertical acceleration under different stiffness (m/s2)", "a", "Stiffness", stiff_labels, stiff)
    lines += table(5, "suspension dynamic deflection under different stiffness (m)", "d", "Stiffness", stiff_labels, stiff)
    lines += table(9, "tire dynamic load under different stiffness (N)", "F", "Stiffness", stiff_labels, stiff)
    lines += ["## Damping sweep at 20 m/s (Figures 7, 11, 13)", ""]
    lines += table(4, "vehicle vertical acceleration under different damping (m/s2)", "a", "Damping", damp_labels, damp)
    lines += table(8, "suspension dynamic deflection under different damping (m)", "d", "Damping", damp_labels, damp)
    lines += table(10, "tire dynamic load under different damping (N)", "F", "Damping", damp_labels, damp)
    lines += ["## A second road realization (Table 6, Figures 9 and 10)", ""]
    lines += table(6, "suspension dynamic deflection under different stiffness, road seed 2 (m)", "d", "Stiffness", stiff_labels, second_road)
    lines += ["## The light sprung mass of Table 7 (m2 = 35 kg, as the paper sets it)", ""]
    lines += table(7, "suspension dynamic deflection under different stiffness, m2 = 35 kg (m)", "d", "Stiffness", stiff_labels, light)

    lines += ["## Table 11: the direction of each effect", "", "| output | as ks increases: paper | ours (5 s, seed 1) | stationary | seeds agreeing with stationary | as c increases: paper | ours (5 s, seed 1) | stationary | seeds agreeing with stationary |", "|---|---|---|---|---|---|---|---|---|"]
    for signal, (name, label, *_) in SIGNALS.items():
        row = [label]
        for parameter, results in (("ks", stiff), ("c", damp)):
            ours = direction([r[f"stats.{name}.mean"] for r in results])
            stationary = direction([r[ANALYTIC[signal]] for r in results])
            agree, total = flips[(signal, parameter)]
            row += [PAPER_TABLE_11[(signal, parameter)], ours, stationary, f"{agree}/{total}"]
        lines.append("| " + " | ".join(row) + " |")
    lines += [
        "",
        "'Stationary' is the direction of the analytic stationary RMS: what a long run on any realization shows. "
        "The last column of each half counts the road seeds 1..{} whose 5 s mean of |x| moves the same way: a trend "
        "that holds for only some seeds is a property of the realization, not of the suspension.".format(args.seeds),
        "",
    ]
    agreeing = [k for k, v in PAPER_TABLE_11.items() if v == direction([r[ANALYTIC[k[0]]] for r in (stiff if k[1] == "ks" else damp)])]
    disagreeing = [k for k in PAPER_TABLE_11 if k not in agreeing]
    lines.append("Where the paper's trend agrees with the stationary trend: " + ", ".join(f"{SIGNALS[s][1]} vs {p}" for s, p in agreeing) + ".")
    if disagreeing:
        lines.append("")
        lines.append("Where it does not: " + ", ".join(f"{SIGNALS[s][1]} vs {p}" for s, p in disagreeing) + ". The paper's 5 s runs on one realization cannot separate such small effects from the realization.")
    lines += ["", "## Control groups of Table 12 (Tables 13 to 15, Figures 14 to 16)", ""]
    lines += table(13, "vehicle vertical acceleration (m/s2); the paper prints no numbers", "a", "Group", control_labels, control)
    lines += table(14, "suspension dynamic deflection (m)", "d", "Group", control_labels, control)
    lines += table(15, "tire dynamic load (N); the paper prints no numbers", "F", "Group", control_labels, control)
    lines += rough_roads_section(rough, rough_sweeps)
    lines += ["## What the paper missed: the vehicle's real top speed, 30 km/h (8.33 m/s)", ""]
    lines += table("3 @30km/h", "vehicle vertical acceleration under different stiffness (m/s2)", "a", "Stiffness", stiff_labels, top_stiff)
    lines += table("5 @30km/h", "suspension dynamic deflection under different stiffness (m)", "d", "Stiffness", stiff_labels, top_stiff)
    lines += table("9 @30km/h", "tire dynamic load under different stiffness (N)", "F", "Stiffness", stiff_labels, top_stiff)
    lines += table("4 @30km/h", "vehicle vertical acceleration under different damping (m/s2)", "a", "Damping", damp_labels, top_damp)
    lines += table("8 @30km/h", "suspension dynamic deflection under different damping (m)", "d", "Damping", damp_labels, top_damp)
    lines += table("10 @30km/h", "tire dynamic load under different damping (N)", "F", "Damping", damp_labels, top_damp)
    lines += table("13 @30km/h", "control groups: vehicle vertical acceleration (m/s2)", "a", "Group", control_labels, top_control)
    ref, cg1 = control[0], control[1]
    lines += [
        "## Comfort (ISO 2631-1)",
        "",
        f"At 20 m/s the reference design's weighted RMS acceleration is {ref['comfort.weightedRms']:.3f} m/s2 over the 5 s run "
        f"(stationary {ref['analytic.weightedRms']:.3f} m/s2); Control Group 1 gives {cg1['comfort.weightedRms']:.3f} m/s2. "
        f"At 30 km/h the reference gives {top_control[0]['comfort.weightedRms']:.3f} m/s2 "
        f"(stationary {top_control[0]['analytic.weightedRms']:.3f}). ISO 2631-1 Annex C: below 0.315 not uncomfortable, "
        "0.315 to 0.63 a little uncomfortable, 0.5 to 1 fairly uncomfortable.",
        "",
        "## Plots",
        "",
    ]
    figures = [
        ("figure06_acceleration_stiffness.png", "Figure 6: vehicle vertical acceleration, stiffness", "a", stiff_labels, stiff),
        ("figure07_acceleration_damping.png", "Figure 7: vehicle vertical acceleration, damping", "a", damp_labels, damp),
        ("figure08_deflection_stiffness.png", "Figure 8: suspension deflection, stiffness", "d", stiff_labels, stiff),
        ("figure10_deflection_stiffness_road2.png", "Figure 10: suspension deflection, stiffness, second road", "d", stiff_labels, second_road),
        ("figure11_deflection_damping.png", "Figure 11: suspension deflection, damping", "d", damp_labels, damp),
        ("figure12_load_stiffness.png", "Figure 12: tire dynamic load, stiffness", "F", stiff_labels, stiff),
        ("figure13_load_damping.png", "Figure 13: tire dynamic load, damping", "F", damp_labels, damp),
        ("figure14_control_acceleration.png", "Figure 14: vehicle vertical acceleration, control groups", "a", control_labels, control),
        ("figure15_control_deflection.png", "Figure 15: suspension deflection, control groups", "d", control_labels, control),
        ("figure16_control_load.png", "Figure 16: tire dynamic load, control groups", "F", control_labels, control),
    ]
    for filename, title, signal, labels, results in figures:
        plot(out / filename, title, signal, labels, results)
        lines.append(f"![{title}]({filename})")
        lines.append("")
    runner.progress.close()
    runner.close()
    lines.append(f"{runner.runs} FMU runs in {time.time() - started:.1f} s.")
    (out / "report.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines[lines.index("## Table 11: the direction of each effect"):][:8]))
    print(f"wrote {out / 'report.md'} and {len(figures)} plots ({runner.runs} runs, {time.time() - started:.1f} s)")


if __name__ == "__main__":
    main()
