"""A skyhook controller in an fmpy master drives QuarterCar's actuator.force from the body's
absolute velocity, u = -c_sky v2 (the body is held to an imaginary ceiling by a damper), on the
paper's road (ISO 8608 class B at 20 m/s with the pulse). Reports the ISO 2631-1 weighted RMS
acceleration and the tire dynamic load RMS of each c_sky against the passive suspension, writes
out/skyhook/skyhook.md and skyhook.png.

The controller samples v2 at each communication point and holds its force over the step (a
digital controller's zero-order hold); with --ramp it also passes the force's rate, -c_sky times
the body acceleration, as the actuator's input derivative (a first-order hold)."""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from quartercar import Instance  # noqa: E402

GAINS = [0.0, 2000.0, 4000.0, 8000.0]


def run(car, c_sky, duration, h, ramp):
    """One run with gain c_sky (N.s/m): the statistics and the body acceleration series."""
    car.reset().initialize({"speed": 20.0}, stop_time=duration)
    force_ref = car.vr("actuator.force")
    steps = int(round(duration / h))
    series = np.zeros(steps)
    for k in range(steps):
        v2, a2 = car.get_reals(["v2", "bodyAcceleration"])
        force = -c_sky * v2
        car.set_values({"actuator.force": force})
        if ramp:
            car.slave.setRealInputDerivatives([force_ref], [1], [-c_sky * a2])
        car.step(h)
        series[k] = car.get("bodyAcceleration")
    names = ["comfort.weightedRms", "stats.tireDynamicLoad.rms", "stats.bodyAcceleration.rms", "stats.suspensionDeflection.rms"]
    return dict(zip(names, car.get_reals(names))), series


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", default="target/fmu/QuarterCar.fmu")
    parser.add_argument("--out", default="out/skyhook")
    parser.add_argument("--duration", type=float, default=5.0, help="s (the paper's 5 s)")
    parser.add_argument("--step", type=float, default=0.001, help="communication step, s")
    parser.add_argument("--ramp", action="store_true", help="pass the force's rate as its input derivative")
    parser.add_argument("--gains", type=float, nargs="+", default=GAINS)
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    car = Instance.open(args.fmu, name="skyhook")
    results = {}
    fig, ax = plt.subplots(figsize=(9, 4))
    t = args.step * np.arange(1, int(round(args.duration / args.step)) + 1)
    for gain in args.gains:
        stats, series = run(car, gain, args.duration, args.step, args.ramp)
        results[gain] = stats
        ax.plot(t, series, lw=0.7, label="passive" if gain == 0 else f"skyhook c_sky = {gain:.0f} N.s/m")
    car.free()
    ax.set_xlabel("time, s")
    ax.set_ylabel("body acceleration, m/s2")
    ax.set_title("Skyhook on the paper's road (class B, 20 m/s, with the pulse)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "skyhook.png", dpi=120)
    passive = results[args.gains[0]]
    lines = [
        f"Skyhook, u = -c_sky v2, communication step {args.step} s ({'force ramped' if args.ramp else 'force held'}), {args.duration} s on the paper's road",
        "",
        "| c_sky, N.s/m | comfort.weightedRms, m/s2 | vs passive | body acceleration RMS, m/s2 | vs passive | tire load RMS, N | vs passive | deflection RMS, m |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for gain, stats in results.items():
        aw, load = stats["comfort.weightedRms"], stats["stats.tireDynamicLoad.rms"]
        body = stats["stats.bodyAcceleration.rms"]
        lines.append(
            f"| {gain:.0f} | {aw:.4f} | {aw / passive['comfort.weightedRms'] - 1:+.1%} | {body:.4f} | {body / passive['stats.bodyAcceleration.rms'] - 1:+.1%} | {load:.1f} | {load / passive['stats.tireDynamicLoad.rms'] - 1:+.1%} | {stats['stats.suspensionDeflection.rms']:.5f} |"
        )
    text = "\n".join(lines) + "\n"
    (out / "skyhook.md").write_text(text)
    print(text + f"wrote {out / 'skyhook.md'} and {out / 'skyhook.png'}")
    return results


if __name__ == "__main__":
    main()
