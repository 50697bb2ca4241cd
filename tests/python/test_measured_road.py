"""roadSource = 4, a measured road from an ASAM OpenCRG file, through fmpy: the road under the
tire equals what two other readers of the file say (pycrg, the Python bindings to ASAM's own C
library, and pyopencrg, a reader of its own in pure Python), the wheel is found in the FMU's
resources, bad files are refused by name at initialization, and a saved state comes back."""

import shutil
import warnings
import zipfile

import fmpy
import numpy as np
import pycrg
import pyopencrg
import pytest

from conftest import FMU_PATH, ROOT, assert_restored_run_repeats

SAMPLES = ROOT / "vendor" / "opencrg" / "samples"
# testOptionBorderMode.crg is an include file: it names its data by a path inside ASAM's
# repository (../../../crg-txt/handmade_sloped_opt.crg), which no reader finds here.
FILES = sorted(p for p in SAMPLES.glob("*.crg") if p.name != "testOptionBorderMode.crg")
BELGIAN_BLOCK = SAMPLES / "belgian_block.crg"


def drive(path, v, speed, u0, stop_time, step, extra=None):
    """roadDisplacement and roadPosition of a CS run on `path` at `v`, from `u0` at `speed`."""
    start = {"roadSource": 4, "road.file": str(path), "road.v": float(v), "speed": speed, "road.offset": u0}
    start.update(extra or {})
    result = fmpy.simulate_fmu(
        str(FMU_PATH), stop_time=stop_time, step_size=step, output_interval=step, start_values=start,
        output=["roadDisplacement", "roadPosition", "z1", "z2"],
    )
    return result


@pytest.mark.parametrize("path", FILES, ids=lambda p: p.name)
def test_the_road_under_the_tire_is_the_c_librarys_and_pyopencrgs(path):
    surface = pycrg.RoadSurface.open(str(path))
    (u_first, u_last), (v_right, v_left) = surface.u_range(), surface.v_range()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # pyopencrg's notes on how a sample is written
        independent = pyopencrg.read(str(path), apply_mods=True)
    # pyopencrg centres a grid whose file gives no lateral positions (LONG_SECTION_V_RIGHT),
    # where the C library starts it at v = 0: the same surface, shifted in v.
    v_shift = float(independent.v[0]) - v_right
    worst_c = worst_independent = scale = 0.0
    for v in np.linspace(v_right, v_left, 5):
        # Across the rows in 1 s, at an uneven step: the wheel's u is between rows mostly.
        result = drive(path, v, 0.999 * (u_last - u_first), u_first, 1.0, 0.00073)
        u = result["roadPosition"]
        z = result["roadDisplacement"]
        by_c = np.array(surface.uv_to_z_many(u, np.full(len(u), v)))
        by_independent = np.asarray(independent.uv_to_z(u, np.full(len(u), v + v_shift)))
        worst_c = max(worst_c, np.max(np.abs(z - by_c)))
        worst_independent = max(worst_independent, np.max(np.abs(z - by_independent)))
        scale = max(scale, np.max(np.abs(by_c)))
    print(f"{path.name}: against pycrg {worst_c:.2e} m, against pyopencrg {worst_independent:.2e} m "
          f"(heights to {scale:.3g} m)")
    assert worst_c < 1e-12
    # The C library keeps the data as float32 (its text formats too); pyopencrg as float64.
    assert worst_independent < 1e-7 * max(scale, 1.0)


@pytest.mark.parametrize("data_format", ["KDBI", "KRBI", "LDFI"])
def test_each_data_format_written_by_pyopencrg_reads_as_the_c_library_reads_it(data_format, tmp_path):
    """The samples hold no KDBI file: pyopencrg writes the banked, sloped and curved road in
    each format, and the FMU's road equals the C library's on it."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        written = tmp_path / f"banked_{data_format}.crg"
        pyopencrg.read(str(SAMPLES / "handmade_banked.crg")).save(str(written), fmt=data_format)
    assert f"#:{data_format}".encode() in written.read_bytes()
    surface = pycrg.RoadSurface.open(str(written))
    (u_first, u_last), (v_right, v_left) = surface.u_range(), surface.v_range()
    for v in (v_right, 0.37, v_left):
        result = drive(written, v, 0.999 * (u_last - u_first), u_first, 1.0, 0.00073)
        u = result["roadPosition"]
        by_c = np.array(surface.uv_to_z_many(u, np.full(len(u), v)))
        assert np.max(np.abs(result["roadDisplacement"] - by_c)) < 1e-12, v


def test_the_belgian_block_repeated_is_driven_for_a_minute_as_its_period_says():
    surface = pycrg.RoadSurface.open(str(BELGIAN_BLOCK))
    u_first, u_last = surface.u_range()
    period = u_last - u_first
    result = drive(BELGIAN_BLOCK, 0.7, 30 / 3.6, u_first, 60.0, 0.001, {"road.border": 3})
    u, z = result["roadPosition"], result["roadDisplacement"]
    assert u[-1] == pytest.approx(u_first + 500.0, rel=1e-12)
    folded = u_first + np.mod(u - u_first, period)
    inside = (folded > u_first + 1e-9) & (folded < u_last - 1e-9)
    by_c = np.array(surface.uv_to_z_many(folded[inside], np.full(inside.sum(), 0.7)))
    assert np.max(np.abs(z[inside] - by_c)) < 1e-12
    assert np.all(np.isfinite(result["z1"])) and np.std(result["z2"]) > 1e-3


def test_border_modes_keep_zero_and_reflect_the_road_beyond_its_rows():
    surface = pycrg.RoadSurface.open(str(SAMPLES / "handmade_sloped.crg"))
    u_first, u_last = surface.u_range()
    heights = {}
    for mode in (1, 2, 4):
        result = drive(SAMPLES / "handmade_sloped.crg", 0.0, 10.0, u_first, 3.0, 0.01, {"road.border": mode})
        heights[mode] = (result["roadPosition"], result["roadDisplacement"])
    u, z = heights[2]
    last = surface.uv_to_z(u_last, 0.0)
    beyond = u > u_last + 1e-9
    assert np.allclose(z[beyond], last, atol=1e-12)  # kept
    assert np.allclose(heights[1][1][beyond], 0.0, atol=1e-12)  # zero
    mirrored = heights[4]
    back = 2 * u_last - mirrored[0][beyond]
    ok = back > u_first
    expected = np.array(surface.uv_to_z_many(back[ok], np.zeros(ok.sum())))
    assert np.max(np.abs(mirrored[1][beyond][ok] - expected)) < 1e-12  # reflected


@pytest.mark.parametrize("packed_as, road_file", [("roads/curved.crg", "roads/curved.crg"), ("road.crg", None)])
def test_a_road_packed_in_the_fmus_resources_is_found_by_a_relative_path(packed_as, road_file, tmp_path):
    """By the path set, or, with road.file's start value, as resources/road.crg."""
    packed = tmp_path / "QuarterCar.fmu"
    shutil.copy(FMU_PATH, packed)
    with zipfile.ZipFile(packed, "a") as archive:
        archive.write(SAMPLES / "handmade_curved.crg", f"resources/{packed_as}")
    start = {"roadSource": 4, "road.v": 0.5, "speed": 10.0}
    if road_file:
        start["road.file"] = road_file
    result = fmpy.simulate_fmu(str(packed), stop_time=1.0, step_size=0.01, start_values=start,
                               output=["roadDisplacement", "roadPosition"])
    surface = pycrg.RoadSurface.open(str(SAMPLES / "handmade_curved.crg"))
    u = result["roadPosition"]
    expected = np.array(surface.uv_to_z_many(u, np.full(len(u), 0.5)))
    assert np.max(np.abs(result["roadDisplacement"] - expected)) < 1e-12


def test_road_file_is_read_back_as_set(make_instance):
    fmu = make_instance({"roadSource": 4, "road.file": str(BELGIAN_BLOCK), "road.v": 0.7})
    assert fmu.get("road.file") == str(BELGIAN_BLOCK)
    assert fmu.get("roadSource") == 4


def refused(make_instance, values):
    """The errors logged when initialization with `values` is refused; the instance stays in
    initialization mode and initializes once the road is fixed."""
    fmu = make_instance(initialize=False, logging_on=True)
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    fmu.set_values(values)
    with pytest.raises(Exception):
        fmu.slave.exitInitializationMode()
    errors = " ".join(fmu.errors())
    fmu.set_values({"road.file": str(SAMPLES / "handmade_straight.crg"), "road.v": 0.0})
    fmu.slave.exitInitializationMode()
    fmu.step(0.01)
    return errors


def test_bad_road_files_are_refused_at_initialization_by_name_and_why(make_instance, tmp_path):
    missing = tmp_path / "nowhere.crg"
    errors = refused(make_instance, {"roadSource": 4, "road.file": str(missing)})
    assert "nowhere.crg" in errors and "cannot read" in errors, errors
    damaged = SAMPLES / "damaged" / "belgian_block.crg"
    errors = refused(make_instance, {"roadSource": 4, "road.file": str(damaged), "road.v": 0.7})
    assert str(damaged) in errors and "refused" in errors, errors
    unknown = tmp_path / "unknown.crg"
    unknown.write_bytes(BELGIAN_BLOCK.read_bytes().replace(b"#:KRBI", b"#:XYZW", 1))
    errors = refused(make_instance, {"roadSource": 4, "road.file": str(unknown), "road.v": 0.7})
    assert "unknown.crg" in errors and "XYZW" in errors, errors
    errors = refused(make_instance, {"roadSource": 4, "road.file": str(BELGIAN_BLOCK), "road.v": 2.5})
    assert "road.v = 2.5 m" in errors and "width" in errors and "belgian_block.crg" in errors, errors
    errors = refused(make_instance, {"roadSource": 4, "road.file": ""})
    assert "road.file" in errors and "roadSource = 4" in errors, errors
    # road.file's start value: a road packed in the FMU, which this one has not.
    errors = refused(make_instance, {"roadSource": 4})
    assert 'road.file = "road.crg" (in the FMU\'s resources folder)' in errors and "resources/road.crg" in errors, errors


def test_a_saved_state_on_a_measured_road_comes_back_and_continues_bit_for_bit(make_instance):
    values = {"roadSource": 4, "road.file": str(BELGIAN_BLOCK), "road.v": -0.4, "road.border": 3,
              "speed": 12.0, "road.offset": 731.0}
    fmu = make_instance(values)
    for _ in range(200):
        fmu.step(0.002)
    assert_restored_run_repeats(make_instance, fmu, values, 300, 0.002,
                                ["z1", "z2", "roadDisplacement", "tireDynamicLoad"])


def test_a_state_saved_on_one_road_is_refused_on_another(make_instance, tmp_path):
    other = tmp_path / "other.crg"
    other.write_bytes((SAMPLES / "handmade_straight.crg").read_bytes().replace(b"0.0111111", b"0.0222222"))
    values = {"roadSource": 4, "road.file": str(other), "speed": 5.0}
    fmu = make_instance(values, logging_on=True)
    fmu.step(0.1)
    saved = fmu.slave.serializeFMUstate(fmu.slave.getFMUstate())
    shutil.copy(SAMPLES / "handmade_straight.crg", other)
    again = make_instance(values, name="again", logging_on=True)
    with pytest.raises(Exception):
        again.slave.deSerializeFMUstate(saved)
    assert "another measured road" in " ".join(again.errors())


def test_model_exchange_drives_the_measured_road_as_co_simulation_within_the_solvers_tolerance():
    values = {"roadSource": 4, "road.file": str(BELGIAN_BLOCK), "road.v": 0.7, "speed": 8.0,
              "road.border": 3, "road.offset": 730.0}
    names = ["z1", "z2", "roadDisplacement", "roadPosition"]
    exact = fmpy.simulate_fmu(str(FMU_PATH), stop_time=1.0, step_size=0.001, output_interval=0.001,
                              start_values=values, output=names)
    integrated = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="ModelExchange", stop_time=1.0,
                                   output_interval=0.001, relative_tolerance=1e-8, start_values=values,
                                   output=names)
    for name in ("z1", "z2"):
        followed = np.interp(exact["time"], integrated["time"], integrated[name])
        error = np.max(np.abs(followed - exact[name]))
        print(f"{name}: ME against CS {error:.2e} m (scale {np.max(np.abs(exact[name])):.3g} m)")
        assert error < 1e-6 * np.max(np.abs(exact[name]))
    surface = pycrg.RoadSurface.open(str(BELGIAN_BLOCK))
    u_first, u_last = surface.u_range()
    u = u_first + np.mod(integrated["roadPosition"] - u_first, u_last - u_first)
    by_c = np.array(surface.uv_to_z_many(u, np.full(len(u), 0.7)))
    assert np.max(np.abs(integrated["roadDisplacement"] - by_c)) < 1e-9


def test_model_exchange_at_a_live_speed_finds_every_row_by_its_event_indicator():
    """The speed changes continuously (an input), so the rows predicted as time events come
    early or late; the indicator finds each row, and the road under the tire stays the file's."""
    values = {"roadSource": 4, "road.file": str(SAMPLES / "handmade_sloped.crg"), "road.v": 0.3}
    t = np.linspace(0.0, 2.0, 201)
    signals = np.array(list(zip(t, 6.0 + 4.0 * np.sin(3.0 * t))), dtype=[("time", float), ("speed", float)])
    result = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="ModelExchange", stop_time=2.0, output_interval=0.002,
                               start_values=values, input=signals, output=["roadDisplacement", "roadPosition"])
    surface = pycrg.RoadSurface.open(str(SAMPLES / "handmade_sloped.crg"))
    u = result["roadPosition"]
    assert u[-1] == pytest.approx(12.0 + 4.0 / 3.0 * (1.0 - np.cos(6.0)), rel=1e-3)  # the speed followed
    by_c = np.array(surface.uv_to_z_many(u, np.full(len(u), 0.3)))
    assert np.max(np.abs(result["roadDisplacement"] - by_c)) < 1e-9


def test_the_seven_dof_vehicle_drives_the_belgian_block_for_a_minute_in_libcosim_and_omsimulator():
    """scripts/vehicle.py --road: VehicleBody on four corners, the block packed in their FMU
    (resources/road.crg), repeated, at 30 km/h for 60 s, each wheel on its own track; in libcosim
    (OspSystemStructure.xml) and OMSimulator (the .ssp). Each wheel's road is the C library's at
    its (u, v); the engines agree on the body's motion as closely as their exchange orders do on
    generated roads."""
    import vehicle

    surface = pycrg.RoadSurface.open(str(BELGIAN_BLOCK))
    u_first, u_last = surface.u_range()
    speed, step, steps = 30 / 3.6, 0.0025, 24000
    road = vehicle.MeasuredRoad(BELGIAN_BLOCK, speed, u_first, border=3)
    runs = {engine: vehicle.FULL_VEHICLE_ENGINES[engine](FMU_PATH.parent, step, steps, road)
            for engine in ("libcosim", "omsimulator")}
    for engine, rows in runs.items():
        t = rows[:, 0]
        for corner in vehicle.CORNERS:
            v, behind = vehicle.MeasuredRoad.PLACES[corner]
            u = u_first - behind + speed * t
            folded = u_first + np.mod(u - u_first, u_last - u_first)
            # (Off the period's end, where the repeated block jumps and rounding picks a side.)
            away = np.minimum(folded - u_first, u_last - folded) > 1e-6
            by_c = np.array(surface.uv_to_z_many(folded[away], np.full(away.sum(), v)))
            road_here = vehicle.full_column(rows, "roadDisplacement", corner)[away]
            assert np.max(np.abs(road_here - by_c)) < 1e-9, (engine, corner)
        rms = {name: np.sqrt(np.mean(vehicle.full_column(rows, name) ** 2)) for name in ("heave", "pitch", "roll")}
        print(f"{engine}: 60 s on the Belgian block at 30 km/h: RMS heave {rms['heave'] * 1e3:.2f} mm, "
              f"pitch {rms['pitch'] * 1e3:.2f} mrad, roll {rms['roll'] * 1e3:.2f} mrad")
        assert np.all(np.isfinite(rows)) and rms["heave"] > 1e-3 and rms["roll"] > 1e-3
    for name in ("heave", "pitch", "roll"):
        a, b = (vehicle.full_column(rows, name) for rows in runs.values())
        difference = np.max(np.abs(a - b)) / np.max(np.abs(a))
        print(f"{name}: OMSimulator against libcosim {difference * 100:.2f} % of scale")
        assert difference < 0.05


def test_the_readme_s_measured_road_command_runs_as_pasted():
    """README's "Measured roads" command, pasted into a shell at the repository's root."""
    import os
    import re
    import subprocess

    section = (ROOT / "README.md").read_text().split("## Measured roads", 1)[1]
    command = re.search(r"```sh\n(.*?)```", section, re.DOTALL).group(1)
    done = subprocess.run(["bash", "-c", command], cwd=ROOT, capture_output=True, text=True, timeout=300,
                          env=os.environ)
    assert done.returncode == 0, done.stderr
    rms, lift_offs = re.fullmatch(r"(\S+) m/s2; (\d+) lift-offs\n", done.stdout).groups()
    assert 1.0 < float(rms) < 10.0 and int(lift_offs) > 0
