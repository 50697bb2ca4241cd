"""The generated road through fmpy: a pure function of (seed, position). Same seed, same run
bit for bit; another seed, another road; outputs independent of the step sizes; a wheel
placed a wheelbase behind sees the same road later; the profile is the same at any speed and
when the speed changes; speed 0 stands; bad values are refused."""

import numpy as np
import pytest

SCALE = {"bodyAcceleration": 1.0, "suspensionDeflection": 0.01, "tireDynamicLoad": 500.0, "roadDisplacement": 0.01}
NAMES = list(SCALE)


def trace(fmu, steps):
    """Outputs after each step (time, position and the four signals)."""
    rows = []
    for h in steps:
        if isinstance(h, tuple):
            h, speed = h
            fmu.set(speed=speed)
        fmu.step(h)
        rows.append([fmu.time, fmu.get("roadPosition")] + list(fmu.get(*NAMES)))
    return np.array(rows)


def test_the_generated_road_is_the_default_and_starts_in_equilibrium(make_instance):
    fmu = make_instance()
    assert fmu.get("roadSource") == 2
    zg, z1, z2 = fmu.get("roadDisplacement", "z1", "z2")
    assert zg != 0.0 and z1 == zg and z2 == zg
    assert fmu.get("bodyAcceleration") == 0.0 and fmu.get("tireDynamicLoad") == 0.0
    assert fmu.get("road.Gq") == 64e-6


def test_same_seed_is_bit_identical_and_another_seed_differs(make_instance):
    steps = [0.005] * 600
    a = trace(make_instance({"road.seed": 5}), steps)
    b = trace(make_instance({"road.seed": 5}), steps)
    c = trace(make_instance({"road.seed": 6}), steps)
    assert a.tobytes() == b.tobytes()
    assert np.mean(np.abs(a[:, 5] - c[:, 5])) > 1e-3


def test_outputs_do_not_depend_on_the_step_sizes(make_instance):
    rng = np.random.default_rng(3)
    # Random steps (crossing cells and the bump's edges anywhere), landing on a 0.1 s grid.
    steps = []
    for _ in range(60):
        cuts = np.sort(rng.uniform(0, 0.1, rng.integers(1, 9)))
        steps += list(np.diff(np.concatenate([[0.0], cuts, [0.1]])))
    steps = [h for h in steps if h > 0]
    varied = trace(make_instance({"speed": 17.0}), steps)
    fixed = trace(make_instance({"speed": 17.0}), [0.1] * 60)
    fine = trace(make_instance({"speed": 17.0}), [0.001] * 6000)
    on_grid = [i for i, t in enumerate(varied[:, 0]) if abs(t / 0.1 - round(t / 0.1)) < 1e-9]
    assert len(on_grid) == 60
    scale = np.array(list(SCALE.values()))
    assert np.max(np.abs(varied[on_grid, 2:] - fixed[:, 2:]) / scale) < 1e-9
    assert np.max(np.abs(fine[99::100, 2:] - fixed[:, 2:]) / scale) < 1e-9


def test_a_rear_wheel_sees_the_front_wheels_road_a_wheelbase_later(make_instance):
    wheelbase, speed, h = 2.25, 20.0, 0.0025
    delay = round(wheelbase / speed / h)  # 45 steps
    front = trace(make_instance({"road.seed": 9}), [h] * 12000)
    rear = trace(make_instance({"road.seed": 9, "road.offset": -wheelbase}), [h] * 12000)
    assert abs(rear[0, 1] - (front[0, 1] - wheelbase)) < 1e-12
    # Same positions...
    assert np.max(np.abs(rear[delay:, 1] - front[:-delay, 1])) < 1e-9
    # ...the same road, to rounding...
    assert np.max(np.abs(rear[delay:, 5] - front[:-delay, 5])) < 1e-9 * 0.01
    # ...and, once the rear's different start has died away, the same response.
    settled = int(20.0 / h)
    scale = np.array(list(SCALE.values()))
    assert np.max(np.abs(rear[settled + delay:, 2:] - front[settled:-delay, 2:]) / scale) < 1e-9


def road_at(make_instance, positions, **start):
    """The pure road function, read from a standing FMU placed at each position."""
    fmu = make_instance(initialize=False)
    values = []
    for x in positions:
        fmu.slave.reset()
        fmu.initialize({"speed": 0.0, "road.offset": float(x), **start})
        values.append(fmu.get("roadDisplacement"))
    return np.array(values)


def test_the_profile_is_the_same_at_any_speed_and_when_the_speed_changes(make_instance):
    slow = trace(make_instance({"speed": 10.0}), [0.01] * 3000)
    fast = trace(make_instance({"speed": 25.0}), [0.004] * 3000)
    assert np.max(np.abs(slow[:, 1] - fast[:, 1])) < 1e-8
    assert np.max(np.abs(slow[:, 5] - fast[:, 5])) < 1e-9 * 0.01
    # Speed changing between steps (and standing still): the road under the wheel is still
    # the road at that position.
    rng = np.random.default_rng(11)
    plan = [(float(h), float(u)) for h, u in zip(rng.uniform(0.001, 0.02, 400), rng.choice([0.0, 5.0, 12.0, 27.0], 400))]
    varied = trace(make_instance(), plan)
    sample = varied[::20]
    expected = road_at(make_instance, sample[:, 1])
    assert np.max(np.abs(sample[:, 5] - expected)) < 1e-9 * 0.01
    distance = sum(h * u for h, u in plan)
    assert abs(varied[-1, 1] - distance) < 1e-9


def test_the_bump_is_a_raised_cosine_along_the_road(make_instance):
    # A custom class with Gq = 0 leaves only the bump.
    start = {"road.class": 9, "road.GqCustom": 0.0, "bump.height": 0.02, "bump.start": 5.0, "bump.length": 4.0}
    run = trace(make_instance(start), [0.003] * 600)
    position, zg = run[:, 1], run[:, 5]
    inside = (position > 5.0) & (position < 9.0)
    expected = np.where(inside, 0.01 * (1 - np.cos(2 * np.pi * (position - 5.0) / 4.0)), 0.0)
    assert np.max(np.abs(zg - expected)) < 1e-12
    assert inside.sum() > 50


def test_a_standing_vehicle_stays_put(make_instance):
    fmu = make_instance({"speed": 0.0})
    before = fmu.get("roadPosition", "roadDisplacement", "z1", "z2")
    for _ in range(100):
        fmu.step(0.01)
    after = fmu.get("roadPosition", "roadDisplacement", "z1", "z2")
    assert np.allclose(before, after, rtol=0, atol=1e-14)
    assert abs(fmu.get("bodyAcceleration")) < 1e-10


def test_bad_road_values_are_refused_and_the_previous_kept(make_instance):
    fmu = make_instance()
    fmu.step(0.01)
    with pytest.raises(Exception):
        fmu.set(speed=-1.0)
    assert any("speed = -1" in m for m in fmu.errors())
    assert fmu.get("speed") == 20.0
    fmu.step(0.01)  # still usable
    fresh = make_instance(initialize=False)
    fresh.slave.enterInitializationMode()
    with pytest.raises(Exception):
        fresh.set(road__n1=0.0005)
    assert any("road.n1 = 0.0005" in m and "0.001" in m for m in fresh.errors())
    assert fresh.get("road.n1") == 0.01
    with pytest.raises(Exception):
        fresh.set(road__class=10)
    assert any("road.class = 10" in m for m in fresh.errors())
    fresh.set(road__class=4)
    assert fresh.get("road.Gq") == 1024e-6
    fresh.slave.exitInitializationMode()
    with pytest.raises(Exception):
        fresh.set(road__seed=3)  # fixed after initialization
    assert any("road.seed" in m and "fixed" in m for m in fresh.errors())
