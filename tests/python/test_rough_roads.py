"""Rough roads to the end in every engine: QuarterCar alone in OMSimulator (fixed step, and Model
Exchange in a strongly coupled system) on classes E and H for 60 s, its events counted as fmpy
counts them; in fmpy's Model Exchange every event logged under logEvents; the full vehicle
(scripts/rough_roads.py) in libcosim, Ecos, OMSimulator both ways and the Model Exchange master.
OMSimulator takes any status but fmi2OK as a failed step: these runs are what it needs."""

import pathlib
import re
import sys

import fmpy
import numpy as np
import pytest

from conftest import FMU_PATH

import omsimulator

ROOT = pathlib.Path(__file__).resolve().parents[2]
COUNTERS = ["tire.liftOffCount", "suspension.limitHits"]
LINEAR_NO_STOPS = {"tire.contact": 2, "bumpStop.stiffness": 0.0, "reboundStop.stiffness": 0.0}


def oms_alone(tmp_path, road_class, stop, strongly_coupled, values=None, step=0.001):
    """QuarterCar alone through OMSimulator's Lua interface at 20 m/s on `road_class`: the
    process, its output, and the counters it printed (None where the run did not get there)."""
    setters = "\n".join(
        f'oms_set{"Boolean" if isinstance(v, bool) else "Integer" if isinstance(v, int) else "Real"}'
        f'("m.root.car.{k}", {str(v).lower() if isinstance(v, bool) else repr(v)})'
        for k, v in {"road.class": road_class, "speed": 20.0, **(values or {})}.items())
    system = "oms_system_sc" if strongly_coupled else "oms_system_wc"
    solver = ('oms_setTolerance("m.root", 1e-8)\noms_setVariableStepSize("m.root", 1e-6, 1e-12, 0.001)'
              if strongly_coupled else f'oms_setFixedStepSize("m.root", {step!r})')
    prints = "\n".join(f'print("{n} " .. oms_getInteger("m.root.car.{n}"))' for n in COUNTERS)
    prints += '\nprint("tire.flightTime " .. oms_getReal("m.root.car.tire.flightTime"))'
    work = tmp_path / f"{road_class}-{'sc' if strongly_coupled else 'wc'}"
    work.mkdir(parents=True, exist_ok=True)
    (work / "run.lua").write_text(f"""oms_setTempDirectory("{work / 'tmp'}")
oms_newModel("m")
oms_addSystem("m.root", {system})
oms_addSubModel("m.root.car", "{FMU_PATH}")
{setters}
{solver}
oms_setStopTime("m", {stop!r})
oms_setResultFile("m", "")
oms_instantiate("m")
oms_initialize("m")
print("simulate " .. oms_simulate("m"))
{prints}
oms_terminate("m")
oms_delete("m")
""")
    result = omsimulator.run(work / "run.lua", work)
    output = result.stdout + result.stderr
    counts = {n: int(m.group(1)) for n in COUNTERS if (m := re.search(rf"^{re.escape(n)} (-?\d+)", output, re.M))}
    if m := re.search(r"^tire.flightTime (\S+)", output, re.M):
        counts["tire.flightTime"] = float(m.group(1))
    return result, output, counts


def fmpy_counts(make_instance, road_class, stop, values=None, step=0.001):
    fmu = make_instance({"road.class": road_class, "speed": 20.0, **(values or {})})
    for _ in range(int(round(stop / step))):
        fmu.step(step)
    return {n: fmu.get(n) for n in [*COUNTERS, "tire.flightTime"]}


@pytest.mark.parametrize("road_class", [5, 8], ids=["class E", "class H"])
def test_quartercar_alone_on_a_rough_road_runs_60_s_in_omsimulator_both_ways(tmp_path, make_instance, road_class):
    """The default physical corner at 20 m/s for 60 s: OMSimulator's fixed-step master and
    CVODE on the Model Exchange FMU in a strongly coupled system run to the end. On class E both
    count the lift-offs and stop hits fmpy counts (the fixed-step master exactly, CVODE within
    one or two of hundreds, locating the events by their indicators) and the same time in
    flight. On class H (a road of about half a metre RMS) the wheel is in the air nine tenths
    of the time and the run is chaotic: fmpy's own steps of 1 ms summed or taken as
    differences of the grid, equal but for their last bits, give 55 and 141 lift-offs. There
    the time in flight, not the count, is what the engines share."""
    expected = fmpy_counts(make_instance, road_class, 60.0)
    assert expected["tire.liftOffCount"] > 10 and expected["suspension.limitHits"] > 10, expected
    for strongly_coupled in (False, True):
        result, output, counts = oms_alone(tmp_path, road_class, 60.0, strongly_coupled)
        assert result.returncode == 0 and "simulate 0" in output, output[-2000:]
        assert not [line for line in output.splitlines() if line.startswith(("error", "warning"))], output[-2000:]
        print(f"class {'ABCDEFGH'[road_class - 1]}, {'ME strongly coupled' if strongly_coupled else 'CS fixed step'}: "
              f"{counts}; fmpy CS {expected}")
        if road_class == 8:
            assert min(counts[name] for name in COUNTERS) > 10, counts
            assert counts["tire.flightTime"] == pytest.approx(expected["tire.flightTime"], rel=0.1), (counts, expected)
        elif strongly_coupled:
            for name in COUNTERS:
                assert abs(counts[name] - expected[name]) <= max(2, 0.01 * expected[name]), (counts, expected)
            assert counts["tire.flightTime"] == pytest.approx(expected["tire.flightTime"], rel=1e-5), (counts, expected)
        else:
            # (Lua prints 14 digits.)
            assert counts == pytest.approx(expected, rel=1e-9), (counts, expected)


def test_results_beyond_the_model_reach_omsimulator_as_warnings_and_stop_it_only_when_asked(tmp_path, make_instance):
    """The paper's linear tire with no stops on class H: each episode of the tire pulling the
    wheel down or of travel past a limit is a warning that OMSimulator prints, one an episode,
    and the run goes on to the end; with returnWarnings = true the step that begins the first
    returns fmi2Warning and OMSimulator's master stops there."""
    expected = fmpy_counts(make_instance, 8, 10.0, LINEAR_NO_STOPS)
    result, output, counts = oms_alone(tmp_path, 8, 10.0, False, LINEAR_NO_STOPS)
    assert result.returncode == 0 and "simulate 0" in output and counts == pytest.approx(expected, rel=1e-9), output[-2000:]
    warnings = [line for line in output.splitlines() if "[fmi2Warning]" in line and "logStatusWarning" in line]
    pulls = sum("would pull the wheel down" in line for line in warnings)
    beyond = sum("travels on unchecked" in line for line in warnings)
    assert (pulls, beyond) == (expected["tire.liftOffCount"], expected["suspension.limitHits"]), (pulls, beyond, expected)
    assert pulls > 0 and beyond > 0
    stopped, output, _ = oms_alone(tmp_path / "asked", 8, 10.0, False, {**LINEAR_NO_STOPS, "returnWarnings": True})
    assert "simulate 0" not in output and "fmi2_doStep failed" in output, output[-2000:]


def test_model_exchange_in_fmpy_logs_every_event_under_log_events(tmp_path):
    """fmpy's CVode on the Model Exchange FMU, class E, 5 s: each lift-off and each stop's
    engagement is logged under logEvents with status fmi2OK at its time, as many as the counters
    say, and nothing is a warning."""
    messages = []

    def logger(environment, instance, status, category, message):
        messages.append((status, category.decode(), message.decode()))

    result = fmpy.simulate_fmu(str(FMU_PATH), fmi_type="ModelExchange", stop_time=5.0, output_interval=0.01,
                               start_values={"road.class": 5, "speed": 20.0}, relative_tolerance=1e-8,
                               debug_logging=True, logger=logger, output=COUNTERS)
    events = [m for s, c, m in messages if c == "logEvents"]
    assert sum("the tire left the road" in m for m in events) == result["tire.liftOffCount"][-1] > 0
    assert sum("stop engaged" in m for m in events) == result["suspension.limitHits"][-1] > 0
    assert all(s == 0 for s, c, _ in messages if c == "logEvents")
    assert not [m for s, _, m in messages if s >= 1], [m for s, _, m in messages if s >= 1][:3]


def test_the_full_vehicle_on_a_rough_road_runs_in_every_engine():
    """scripts/rough_roads.py on class E (2 s; the Model Exchange master 1 s): every engine runs
    to the end; libcosim and Ecos count the same events and agree to rounding; OMSimulator's
    fixed-step master (its own order of exchange) within the coupling error of the 1 ms step;
    its strongly coupled system and the Model Exchange master within the solvers' tolerances of
    each other."""
    sys.path.insert(0, str(ROOT / "scripts"))
    import rough_roads

    results = rough_roads.run(FMU_PATH.parent, 5, 2.0, rough_roads.ENGINES, me_stop=1.0)
    print(rough_roads.table(results, 5))
    counts = {engine: list(counts) for engine, (_, counts, _, _) in results.items()}
    assert counts["libcosim"] == counts["ecos"] and min(counts["libcosim"]) > 0, counts
    off = rough_roads.differences(results)
    # Measured: Ecos 1.9e-14, OMSimulator's fixed step 6.2e-3, its strongly coupled system and
    # the Model Exchange master 2.9e-2 of scale.
    assert np.all(off["ecos"] < 2e-13), off
    assert np.all(off["omsimulator"] < 6e-2), off
    for engine in ("omsimulator-sc", "me-ode"):
        assert np.all(off[engine] < 0.1), (engine, off)
    solvers = rough_roads.differences(results, reference="me-ode")
    assert np.all(solvers["omsimulator-sc"] < 1e-3), solvers
