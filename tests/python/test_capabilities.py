"""The optional Co-Simulation capabilities through fmpy's FMU2Slave: FMU state and rollback,
serialization (and refusal of corrupt or foreign bytes), directional derivatives against
finite differences and the model structure, output derivatives against finite differences of
a fine run, and interpolated inputs against scipy's exact first-order-hold solution."""

import struct
import zlib

import numpy as np
import pytest
from fmpy.validation import validate_fmu
from scipy.linalg import expm

from reference import quarter_car_matrix, right_sided_derivatives
from conftest import NONDEFAULT

OUTPUTS = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadDisplacement", "z1", "z2", "v1", "v2", "roadPosition", "comfort.weightedAcceleration"]
STATS = ["stats.bodyAcceleration.rms", "stats.tireDynamicLoad.max", "comfort.weightedRms", "comfort.vdv"]


def test_capabilities_are_declared_and_valid(fmu_path, model_description):
    cs = model_description.coSimulation
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate and cs.providesDirectionalDerivative
    assert cs.canInterpolateInputs and cs.maxOutputDerivativeOrder == 2
    assert validate_fmu(fmu_path) == []


def record(fmu, steps, h, names=OUTPUTS + STATS):
    rows = []
    for _ in range(steps):
        fmu.step(h)
        rows.append([fmu.get(n) for n in names])
    return np.array(rows)


@pytest.mark.parametrize("speed", [20.0, 17.0])
def test_rollback_continues_bit_identically(make_instance, speed):
    fmu = make_instance({"speed": speed, "road.seed": 4})
    record(fmu, 2000, 0.005)  # 10 s
    state = fmu.slave.getFMUstate()
    t0 = fmu.time
    first = record(fmu, 6000, 0.005)  # 30 s on
    fmu.slave.setFMUstate(state)
    fmu.time = t0
    again = record(fmu, 6000, 0.005)
    assert first.tobytes() == again.tobytes()
    fmu.slave.freeFMUstate(state)


def test_a_serialized_state_restores_in_a_new_instance(make_instance):
    a = make_instance({"speed": 17.0, "road.class": 3, "ks": 19000.0})
    record(a, 1500, 0.004)
    blob = a.slave.serializeFMUstate(a.slave.getFMUstate())
    expected = record(a, 3000, 0.004)
    b = make_instance({"speed": 17.0, "road.class": 3, "ks": 19000.0}, name="b")
    state = b.slave.deSerializeFMUstate(blob)
    b.slave.setFMUstate(state)
    b.time = a.time - 3000 * 0.004
    assert b.get("ks") == 19000.0 and b.get("road.class") == 3
    assert record(b, 3000, 0.004).tobytes() == expected.tobytes()
    # A different instance (other parameters) takes the saved parameters too.
    c = make_instance({"ks": 15000.0}, name="c")
    c.slave.setFMUstate(c.slave.deSerializeFMUstate(blob))
    c.time = b.time - 3000 * 0.004
    assert c.get("ks") == 19000.0
    assert record(c, 3000, 0.004).tobytes() == expected.tobytes()


def reseal(blob):
    """Recomputes the trailing CRC-32 so that only the field under test is wrong."""
    body = blob[:-4]
    return body + struct.pack("<I", zlib.crc32(body) & 0xFFFFFFFF)


def test_corrupt_truncated_and_foreign_states_are_refused(make_instance):
    fmu = make_instance()
    record(fmu, 100, 0.01)
    blob = bytes(fmu.slave.serializeFMUstate(fmu.slave.getFMUstate()))
    before = [fmu.get(n) for n in OUTPUTS]
    guid_at = 14
    corrupt = bytearray(blob)
    corrupt[len(blob) // 2] ^= 0x40
    other_guid = bytearray(blob)
    other_guid[guid_at + 5] = ord("0") if other_guid[guid_at + 5] != ord("0") else ord("1")
    newer = bytearray(blob)
    newer[8] += 1
    cases = {
        "corrupted": bytes(corrupt),
        "truncated": blob[:-10],
        "another FMU or build": reseal(bytes(other_guid)),
        "format version": reseal(bytes(newer)),
        "not a serialized": b"\x00" * len(blob),
        "announces": blob + b"\x00",
    }
    for needle, bad in cases.items():
        count = len(fmu.errors())
        with pytest.raises(Exception):
            fmu.slave.deSerializeFMUstate(bad)
        new_errors = fmu.errors()[count:]
        assert new_errors and any(needle in m or "truncated" in m for m in new_errors), (needle, new_errors)
    # A value out of its domain inside a well-formed state is refused too: m1 is the first
    # payload field after the interface, the instance state and the times (the time, the last
    # event's, the start time, the stop-time flag and field).
    payload_at = guid_at + len(fmu.md.guid) + 8
    negative_mass = bytearray(blob)
    m1_at = payload_at + 2 + 8 + 8 + 8 + 1 + 8
    assert struct.unpack("<d", negative_mass[m1_at:m1_at + 8])[0] == 32.5
    negative_mass[m1_at:m1_at + 8] = struct.pack("<d", -32.5)
    with pytest.raises(Exception):
        fmu.slave.deSerializeFMUstate(reseal(bytes(negative_mass)))
    assert any("m1 = -32.5" in m for m in fmu.errors())
    # Nothing changed, and the instance goes on.
    assert [fmu.get(n) for n in OUTPUTS] == before
    fmu.step(0.01)


INPUT_DELTAS = [("zg", 1e-4), ("speed", 1e-3), ("road.velocity", 1e-3), ("strut.topVelocity", 1e-3), ("actuator.force", 1.0)]


@pytest.mark.parametrize("body_source", [1, 2])
def test_directional_derivatives_are_exact_and_agree_with_the_model_structure(make_instance, model_description, body_source):
    fmu = make_instance({"roadSource": 1, "zg": 0.003, "body.source": body_source, "strut.topVelocity": 0.02, "actuator.force": 50.0, **NONDEFAULT})
    record(fmu, 50, 0.01)
    vr = fmu.vr
    outputs = [v for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    inputs = [vr(name) for name, _ in INPUT_DELTAS]
    declared = {u.variable.name: {d.name for d in u.dependencies} for u in model_description.outputs}
    unit = np.eye(len(inputs))
    jacobian = np.array([[fmu.slave.getDirectionalDerivative([o.valueReference], inputs, list(unit[k]))[0] for k in range(len(inputs))] for o in outputs])
    row = {o.name: i for i, o in enumerate(outputs)}
    assert jacobian[row["tireDynamicLoad"], 0] == -NONDEFAULT["kw"]
    assert jacobian[row["roadDisplacement"], 0] == 1.0
    assert jacobian[row["strut.force"], 4] == 1.0
    assert jacobian[row["strut.force"], 3] == (-NONDEFAULT["c"] if body_source == 2 else 0.0)
    # Finite differences in each input (outputs are linear in the inputs but the speed;
    # analytic values smooth in speed).
    base = np.array([fmu.get(o.name) for o in outputs])
    for column, (name, delta) in enumerate(INPUT_DELTAS):
        value = fmu.get(name)
        fmu.set_by_name(name, value + delta)
        plus = np.array([fmu.get(o.name) for o in outputs])
        fmu.set_by_name(name, value - delta)
        minus = np.array([fmu.get(o.name) for o in outputs])
        fmu.set_by_name(name, value)
        numeric = (plus - minus) / (2 * delta)
        scale = np.maximum(np.abs(numeric), np.abs(base) * 1e-6) + 1e-12
        assert np.all(np.abs(jacobian[:, column] - numeric) <= 1e-5 * scale + 1e-9), name
        for r, output in enumerate(outputs):
            if jacobian[r, column] != 0.0:
                assert name in declared[output.name], f"{output.name} depends on {name} but ModelStructure does not say so"
    # A seed vector combines the columns.
    combined = fmu.slave.getDirectionalDerivative([vr("tireDynamicLoad"), vr("analytic.tireDynamicLoadRms")], inputs[:2], [2.0, 0.5])
    assert combined[0] == pytest.approx(2.0 * jacobian[row["tireDynamicLoad"], 0])
    # The generated road ignores the input zg.
    generated = make_instance()
    assert generated.slave.getDirectionalDerivative([vr("tireDynamicLoad")], [vr("zg")], [1.0]) == [0.0]


@pytest.mark.parametrize("road_source", [2, 1])
def test_output_derivatives_equal_finite_differences_of_a_fine_run(make_instance, road_source):
    names = ["bodyAcceleration", "suspensionDeflection", "tireDynamicLoad", "roadDisplacement", "z1", "v2", "roadPosition", "comfort.weightedAcceleration"]
    fmu = make_instance({"speed": 17.0, "roadSource": road_source})
    if road_source == 1:
        # Off equilibrium on the external road: a step in zg, held.
        fmu.set_by_name("zg", 0.02)
    record(fmu, 333, 0.003)
    refs = [fmu.vr(n) for n in names]
    first = np.array(fmu.slave.getRealOutputDerivatives(refs, [1] * len(refs)))
    second = np.array(fmu.slave.getRealOutputDerivatives(refs, [2] * len(refs)))
    state = fmu.slave.getFMUstate()
    t0 = fmu.time
    y0 = np.array([fmu.get(n) for n in names])

    def ahead(h):
        fmu.slave.setFMUstate(state)
        fmu.time = t0
        fmu.step(h)
        return np.array([fmu.get(n) for n in names])

    # Right-sided differences within the current noise cell (a cell lasts dx/u = 5.9 ms).
    h = 2e-6
    d1, d2 = right_sided_derivatives(ahead, y0, h)
    scale1 = np.abs(first) + 1e-9
    assert np.all(np.abs(first - d1) <= 1e-4 * scale1 + 1e-9 * np.abs(second) + 1e-12), (first, d1)
    assert np.all(np.abs(second - d2) <= 2e-2 * (np.abs(second) + 1e-6)), (second, d2)
    assert first[names.index("roadPosition")] == 17.0


def test_a_ramp_input_with_its_derivative_matches_the_exact_first_order_hold(make_instance):
    params = NONDEFAULT
    m1, m2, kw, ks, c = (params[k] for k in ("m1", "m2", "kw", "ks", "c"))
    A = quarter_car_matrix(params)
    M = np.zeros((6, 6))
    M[:4, :4] = A
    M[2, 4] = kw / m1
    M[4, 5] = 1.0  # zg' = slope, held over the step
    rng = np.random.default_rng(5)
    steps = rng.uniform(0.001, 0.02, 300)
    knots = np.concatenate([[0.0], np.cumsum(rng.normal(0, 0.003, 300))])
    fmu = make_instance({"roadSource": 1, "zg": 0.0, **params})
    x = np.zeros(6)
    worst = 0.0
    for k, h in enumerate(steps):
        slope = (knots[k + 1] - knots[k]) / h
        fmu.set(zg=knots[k])
        fmu.slave.setRealInputDerivatives([fmu.vr("zg")], [1], [slope])
        fmu.step(h)
        x[4], x[5] = knots[k], slope
        x = expm(M * h) @ x
        fmu.set(zg=knots[k + 1])
        F_exact = kw * (x[3] - knots[k + 1])
        worst = max(worst, abs(fmu.get("z1") - x[3]) / 0.01, abs(fmu.get("tireDynamicLoad") - F_exact) / 1000.0)
    assert worst < 1e-9, worst
    # Without a derivative the next step holds zg again (the derivative lasts one step).
    fmu.set(zg=0.0)
    held = make_instance({"roadSource": 1, "zg": 0.0, **params}, name="held")
    for _ in range(20):
        fmu.step(0.01)
        held.step(0.01)
    assert abs(fmu.get("z1") - held.get("z1")) < 0.02


def test_status_functions(make_instance):
    from fmpy.fmi2 import fmi2Terminated, fmi2LastSuccessfulTime

    fmu = make_instance()
    record(fmu, 10, 0.01)
    assert fmu.slave.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.1)
    assert fmu.slave.getBooleanStatus(fmi2Terminated) == 0
