"""Coupling through signals, as a master couples vehicle FMUs: one QuarterCar generates the
road and exports roadDisplacement (and its time derivatives), another takes it as its input zg
(roadSource = 1). The coupled result converges to the single-FMU result as the communication
step shrinks, at the order the hold predicts once the step is well below a noise cell's
duration (dx/u): a hold of degree k converges at order k + 1 (held: 1, with the first
derivative: 2, with the second too: 3) where the cells end on communication points (20 m/s),
and at most at order 2 where the road's slope jumps inside steps (17 m/s)."""

import numpy as np
import pytest

DURATION = 1.0
COMPARE_EVERY = 0.01


def reference(make_instance, speed):
    fmu = make_instance({"road.seed": 12, "bump.height": 0.0, "speed": speed})
    n = int(round(DURATION / COMPARE_EVERY))
    values = []
    for _ in range(n):
        fmu.step(COMPARE_EVERY)
        values.append(fmu.get("z1", "z2"))
    return np.array(values)


def coupled(make_instance, h, derivative_order, speed):
    road = make_instance({"road.seed": 12, "bump.height": 0.0, "speed": speed}, name=f"road{h}")
    car = make_instance(initialize=False, name=f"car{h}")
    car.initialize({"roadSource": 1, "zg": road.get("roadDisplacement")})
    per_compare = int(round(COMPARE_EVERY / h))
    zg_ref, zg_vr = road.vr("roadDisplacement"), car.vr("zg")
    values = []
    for _ in range(int(round(DURATION / COMPARE_EVERY))):
        for _ in range(per_compare):
            car.set(zg=road.get("roadDisplacement"))
            if derivative_order:
                orders = list(range(1, derivative_order + 1))
                rates = road.slave.getRealOutputDerivatives([zg_ref] * len(orders), orders)
                car.slave.setRealInputDerivatives([zg_vr] * len(orders), orders, rates)
            car.step(h)
            road.step(h)
        values.append(car.get("z1", "z2"))
    return np.array(values)


@pytest.mark.parametrize(
    "speed, derivative_order, expected_order",
    [(20.0, 0, 1.0), (20.0, 1, 2.0), (20.0, 2, 3.0), (17.0, 0, 1.0), (17.0, 1, 2.0), (17.0, 2, 2.0)],
)
def test_coupled_road_converges_at_the_order_of_the_hold(make_instance, speed, derivative_order, expected_order):
    exact = reference(make_instance, speed)
    steps = [0.0005, 0.00025, 0.000125]
    errors = [np.max(np.abs(coupled(make_instance, h, derivative_order, speed) - exact)) for h in steps]
    orders = [np.log2(errors[i] / errors[i + 1]) for i in range(len(errors) - 1)]
    assert all(abs(order - expected_order) < 0.35 for order in orders), (errors, orders)
    # And coupling is close to the single FMU at all: the error is a small part of the signal.
    assert errors[-1] < 1e-2 * np.max(np.abs(exact))
