"""The ISO 8608 class of a road profile: its displacement PSD Gd(n) estimated by Welch's method
(scipy), averaged in third-octave bands, the fit Gd(n) = Gd(n0) (n / n0)^-w over the part of
ISO 8608's band (0.011 to 2.83 cycles/m) the profile resolves, and the class whose range holds
Gd(n0). Prints the fit and the
class, and draws the PSD over the class bands.

The profile is a measured road (an OpenCRG file, read by ASAM's library through pycrg, at a
lateral position v), a CSV of position and height (m, m), or QuarterCar's own generated road
(run through fmpy with the bump off, its roadDisplacement every road.dx)."""

import argparse
import csv
import pathlib
import sys

import numpy as np

# ISO 8608's reference spatial frequency, cycles/m, and the band it classifies over.
N0 = 0.1
ISO_BAND = (0.011, 2.83)
# The classes' lower limits of Gd(n0), m³ (A from 0; each class spans a factor 4; H has no upper
# limit); their geometric means are the FMU's road.class values.
CLASSES = "ABCDEFGH"
LOWER_LIMITS = [0.0] + [32e-6 * 4**k for k in range(7)]


def class_of(gd_n0):
    """The ISO 8608 class letter whose range holds Gd(n0) (m³)."""
    letter = CLASSES[0]
    for candidate, lower in zip(CLASSES, LOWER_LIMITS):
        if gd_n0 >= lower:
            letter = candidate
    return letter


def uniform(positions, heights):
    """The profile resampled at its median spacing (a CSV may be uneven)."""
    order = np.argsort(positions)
    positions, heights = np.asarray(positions, float)[order], np.asarray(heights, float)[order]
    spacing = float(np.median(np.diff(positions)))
    if not spacing > 0:
        raise SystemExit("road-class: the profile's positions must increase")
    grid = np.arange(positions[0], positions[-1] + 0.5 * spacing, spacing)
    return spacing, np.interp(grid, positions, heights)


def from_crg(path, v):
    """(spacing, heights) of an OpenCRG file along its reference line at lateral position v."""
    import pycrg

    road = pycrg.RoadSurface.open(str(path))
    u_min, u_max = road.u_range()
    v_min, v_max = road.v_range()
    if not v_min <= v <= v_max:
        raise SystemExit(f"road-class: v = {v} m is outside the road's width, {v_min} to {v_max} m")
    spacing = road.increments()[0]
    u = np.arange(u_min, u_max + 0.5 * spacing, spacing)
    return spacing, np.asarray(road.uv_to_z_many(u, np.full_like(u, v)))


def from_csv(path):
    """(spacing, heights) of a CSV of position and height (a header line allowed)."""
    rows = []
    with open(path, newline="") as handle:
        for row in csv.reader(handle):
            try:
                rows.append((float(row[0]), float(row[1])))
            except (ValueError, IndexError):
                continue
    if len(rows) < 16:
        raise SystemExit(f"road-class: {path} has {len(rows)} rows of position and height; 16 at least are needed")
    positions, heights = zip(*rows)
    return uniform(positions, heights)


def from_fmu(fmu, road_class, seed, length_m, speed=20.0, lateral_m=0.0):
    """(spacing, heights) of QuarterCar's generated road of class `road_class` (1 A ... 8 H), on
    the track at `lateral_m` (road.v; 0 the reference track)."""
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    from quartercar import Instance

    import ctypes

    car = Instance.open(fmu, name="road-class")
    car.initialize({"road.class": road_class, "road.seed": seed, "road.v": lateral_m, "bump.height": 0.0, "speed": speed})
    spacing = car.get_reals(["road.dx"])[0]
    step = spacing / speed
    # The C functions themselves, with arrays made once: a sample a step, as many as a
    # kilometre holds.
    slave = car.slave
    reference = (ctypes.c_uint * 1)(car.vr("roadDisplacement"))
    value = (ctypes.c_double * 1)()
    heights = np.empty(int(round(length_m / spacing)))
    time_s = 0.0
    for k in range(len(heights)):
        if slave.fmi2DoStep(slave.component, time_s, step, 1) > 1 or slave.fmi2GetReal(slave.component, reference, 1, value) > 1:
            raise SystemExit(f"road-class: the FMU refused the step at {time_s} s: {car.errors()}")
        time_s += step
        heights[k] = value[0]
    car.free()
    return spacing, heights


def classify(spacing, heights):
    """The Welch PSD of a profile and its ISO 8608 fit: a dict with n, psd (one-sided, m³), the
    band fitted, Gd(n0), the waviness w and the class."""
    from scipy.signal import welch

    heights = np.asarray(heights, float)
    if not np.all(np.isfinite(heights)):
        raise SystemExit("road-class: the profile holds heights that are not finite")
    # Segments of a quarter of the profile (a power of two), halved overlap, Hann windows, a grade
    # removed from each; longer segments (to the whole profile) where a quarter would resolve
    # fewer than 16 frequencies of the band. The band: ISO's, above the lowest frequencies a
    # segment resolves (three bins) and below a quarter of the sampling frequency (a grid's
    # interpolation and a cell's hold fade above).
    segment = min(2 ** int(np.floor(np.log2(max(len(heights) / 4, 64)))), len(heights))
    while True:
        n, psd = welch(heights, fs=1.0 / spacing, nperseg=segment, detrend="linear")
        low = max(ISO_BAND[0], 3.0 * n[1])
        high = min(ISO_BAND[1], 0.25 / spacing)
        band = (n >= low) & (n <= high) & (psd > 0)
        if band.sum() >= 16 or segment == len(heights):
            break
        segment = min(2 * segment, len(heights))
    if band.sum() < 4:
        raise SystemExit(f"road-class: the profile ({len(heights)} heights every {spacing} m) resolves too little of ISO 8608's band")
    centres, means = third_octaves(n, psd, low, high)
    slope, intercept = np.polyfit(np.log(centres / N0), np.log(means), 1)
    gd_n0 = float(np.exp(intercept))
    return {"n": n, "psd": psd, "band": (low, high), "gd_n0": gd_n0, "waviness": float(-slope), "class": class_of(gd_n0)}


def third_octaves(n, psd, low, high):
    """The PSD averaged in third-octave bands from `low` to `high` (their geometric centres and
    means): the fit then weighs each part of the band alike, as ISO 8608's octave bands do, not
    the many bins of the short waves most."""
    edges = low * 2.0 ** (np.arange(0, 64) / 3.0)
    edges = edges[edges <= high * (1 + 1e-9)]
    centres, means = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        inside = (n >= a) & (n < b) & (psd > 0)
        if inside.any():
            centres.append(np.sqrt(a * b))
            means.append(psd[inside].mean())
    if len(centres) < 3:
        centres, means = list(n[(n >= low) & (n <= high)]), list(psd[(n >= low) & (n <= high)])
    return np.array(centres), np.array(means)


def draw(result, title, path):
    """The PSD, the fit and the classes' lower limits (w = 2) over the band."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(7.5, 5))
    ax = fig.subplots()
    n, psd = result["n"][1:], result["psd"][1:]
    ax.loglog(n, psd, lw=0.8, color="0.3", label="Welch estimate")
    low, high = result["band"]
    fitted = np.geomspace(low, high, 50)
    ax.loglog(fitted, result["gd_n0"] * (fitted / N0) ** -result["waviness"], "r", lw=2,
              label=f"fit: Gd(n0) = {result['gd_n0'] * 1e6:.1f}e-6 m³, w = {result['waviness']:.2f}")
    band = np.geomspace(*ISO_BAND, 50)
    for letter, lower in zip(CLASSES[1:], LOWER_LIMITS[1:]):
        ax.loglog(band, lower * (band / N0) ** -2.0, ":", color="tab:blue", lw=0.8)
        ax.text(ISO_BAND[1], lower * (ISO_BAND[1] / N0) ** -2.0, f" {CLASSES[CLASSES.index(letter) - 1]}|{letter}", fontsize=7, va="center")
    ax.set_xlabel("spatial frequency n (cycles/m)")
    ax.set_ylabel("displacement PSD Gd(n) (m³)")
    ax.set_title(f"{title}: ISO 8608 class {result['class']}")
    ax.legend(fontsize=8, loc="lower left")
    fig.savefig(path, dpi=110)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("file", nargs="?", help="an OpenCRG file (.crg) or a CSV of position and height")
    parser.add_argument("--v", type=float, default=0.0, help="lateral position on the road (an OpenCRG file's, or the generated road's track), m (default 0)")
    parser.add_argument("--generated", type=int, metavar="CLASS", help="QuarterCar's generated road of this road.class (1 A ... 8 H) instead of a file")
    parser.add_argument("--seed", type=int, default=1, help="the generated road's road.seed")
    parser.add_argument("--length", type=float, default=2000.0, help="the generated road's length, m")
    parser.add_argument("--fmu", default="target/fmu/QuarterCar.fmu")
    parser.add_argument("--out", default="out/road-class")
    args = parser.parse_args(argv)
    if args.generated is not None:
        spacing, heights = from_fmu(args.fmu, args.generated, args.seed, args.length, lateral_m=args.v)
        title = f"QuarterCar's road, road.class {args.generated}, seed {args.seed}, {args.length:g} m"
        stem = f"generated-{args.generated}-{args.seed}"
    elif args.file:
        path = pathlib.Path(args.file)
        if path.suffix.lower() == ".crg":
            spacing, heights = from_crg(path, args.v)
            title = f"{path.name} at v = {args.v:g} m"
        else:
            spacing, heights = from_csv(path)
            title = path.name
        stem = path.stem
    else:
        parser.error("give a file or --generated CLASS")
    result = classify(spacing, heights)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    picture = out / f"{stem}.png"
    draw(result, title, picture)
    low, high = result["band"]
    print(f"{title}: {len(heights)} heights every {spacing:g} m")
    print(f"Gd(n0) = {result['gd_n0'] * 1e6:.2f}e-6 m³ at n0 = {N0} cycles/m, waviness w = {result['waviness']:.2f} "
          f"(fitted over {low:.3g} to {high:.3g} cycles/m)")
    if low > N0:
        print(f"(the profile is shorter than n0's 10 m wave: Gd(n0) is the fit extrapolated from {low:.3g} cycles/m)")
    print(f"ISO 8608 class {result['class']}; wrote {picture}")
    return result


if __name__ == "__main__":
    main(sys.argv[1:])
