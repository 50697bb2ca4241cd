"""Shared helpers: the packaged FMU, and instances of it through scripts/quartercar.py (the
driver the scripts use too), which captures the log and sets and gets variables by name."""

import ctypes
import os
import pathlib
import sys

import fmpy
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "scripts"))
from quartercar import Instance  # noqa: E402
from reference import quarter_car_matrix  # noqa: E402
FMU_PATH = pathlib.Path(os.environ.get("QUARTERCAR_FMU", ROOT / "target" / "fmu" / "QuarterCar.fmu"))


@pytest.fixture(scope="session")
def fmu_path():
    assert FMU_PATH.exists(), f"{FMU_PATH} is missing: run ./scripts/build-fmu"
    return str(FMU_PATH)


@pytest.fixture(scope="session")
def model_description(fmu_path):
    return fmpy.read_model_description(fmu_path)


@pytest.fixture(scope="session")
def unzipdir(fmu_path, tmp_path_factory):
    return fmpy.extract(fmu_path, unzipdir=str(tmp_path_factory.mktemp("QuarterCar")))


@pytest.fixture
def make_instance(model_description, unzipdir):
    made = []

    def make(start_values=None, name="car", initialize=True, logging_on=False):
        instance = Instance(model_description, unzipdir, name=name, logging_on=logging_on)
        made.append(instance)
        if initialize:
            instance.initialize(start_values)
        return instance

    yield make
    for instance in made:
        try:
            instance.slave.fmi2FreeInstance(instance.slave.component)
        except Exception:
            pass


def refusal_in_initialization(make_instance, name, value):
    """Sets `name` to `value` in initialization mode of a new instance, which must refuse it
    (at the set or at fmi2ExitInitializationMode); the importer's logged errors, joined."""
    fmu = make_instance(initialize=False)
    fmu.slave.setupExperiment(startTime=0.0)
    fmu.slave.enterInitializationMode()
    with pytest.raises(Exception):
        fmu.set_values({name: value})
        fmu.slave.exitInitializationMode()
    return " ".join(fmu.errors())


def assert_restored_run_repeats(make_instance, fmu, values, steps, h, names):
    """Serializes `fmu`'s state, steps it `steps` times by `h`, restores the state into a new
    instance made with `values` and steps that as far: `names` read after each step must be
    the same bits. Returns the restored instance (stepped)."""
    saved = fmu.slave.serializeFMUstate(fmu.slave.getFMUstate())
    after = []
    for _ in range(steps):
        fmu.step(h)
        after.append(fmu.get_values(names))
    other = make_instance(values, name="restored")
    other.slave.setFMUstate(other.slave.deSerializeFMUstate(saved))
    other.time = fmu.time - steps * h
    again = []
    for _ in range(steps):
        other.step(h)
        again.append(other.get_values(names))
    assert np.array(after).tobytes() == np.array(again).tobytes()
    return other


def exact_solution(params, zg_values, steps, initial_zg=None):
    """Independent exact solution of the quarter car with zg held over each step: scipy's
    matrix exponential of the augmented system [[A, B], [0, 0]], from static equilibrium on
    initial_zg (default zg_values[0]). Returns (a, d, F) after each step, with zg the value of the next step
    (what the FMU reports once the importer has set the next input)."""
    from scipy.linalg import expm

    m1, m2, kw, ks, c = (params[k] for k in ("m1", "m2", "kw", "ks", "c"))
    A = quarter_car_matrix(params)
    B = np.array([0, 0, kw / m1, 0])
    M = np.zeros((5, 5))
    M[:4, :4] = A
    M[:4, 4] = B
    z0 = zg_values[0] if initial_zg is None else initial_zg
    x = np.array([0.0, z0, 0.0, z0])
    rows = []
    for zg, h in zip(zg_values, steps):
        E = expm(M * h)
        x = E[:4, :4] @ x + E[:4, 4] * zg
        rows.append(x.copy())
    return np.array(rows), A


PAPER = {"m1": 32.5, "m2": 435.0, "kw": 192000.0, "ks": 17155.7, "c": 2165.5}
NONDEFAULT = {"m1": 41.0, "m2": 380.0, "kw": 210000.0, "ks": 23500.0, "c": 1750.0}


def pytest_sessionfinish(session, exitstatus):
    """With QUARTERCAR_NO_SKIPS=1 (CI: every engine must run there) a skipped test fails the
    run: a machine where an engine cannot load must not pass in silence."""
    if os.environ.get("QUARTERCAR_NO_SKIPS") != "1" or session.exitstatus != 0:
        return
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter is not None else []
    if skipped:
        reporter.write_line(f"QUARTERCAR_NO_SKIPS=1: {len(skipped)} test(s) skipped, which fails this run", red=True)
        session.exitstatus = pytest.ExitCode.TESTS_FAILED
