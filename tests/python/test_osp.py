"""QuarterCar with the Open Simulation Platform: its OSP model description, and OSP's own
quarter-truck ground FMU (20-sim, built here from its C sources) driving it through the road
port in libcosim, against the exact solution for the velocities it received and against the
continuous road; beside OSP's chassis + wheel + ground."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import osp
from conftest import FMU_PATH

NS = {"osp": "https://open-simulation-platform.com/OspModelDescription/1.0.1"}


@pytest.fixture(scope="session")
def osp_fmus(tmp_path_factory):
    return osp.build_fmus(tmp_path_factory.mktemp("osp"))


def test_the_osp_model_description_declares_the_two_ports(model_description):
    path = FMU_PATH.with_name("QuarterCar_OspModelDescription.xml")
    root = ET.parse(path).getroot()
    units = {v.name: v.unit for v in model_description.modelVariables}
    ports = {}
    for port in root.findall("osp:VariableGroups/osp:LinearMechanicalPort", NS):
        force = port.find("osp:Force/osp:Variable", NS)
        velocity = port.find("osp:LinearVelocity/osp:Variable", NS)
        ports[port.get("name")] = (force.get("ref"), velocity.get("ref"))
        for variable in (force, velocity):
            assert units[variable.get("ref")] == variable.get("unit")
    assert ports == {"strut": ("strut.force", "strut.topVelocity"), "road": ("tireDynamicLoad", "road.velocity")}


def test_osp_ground_drives_quartercar_exactly_and_the_error_to_the_continuous_road_is_first_order(osp_fmus):
    duration = 3.0
    errors = {}
    for h in (0.002, 0.001):
        steps = int(round(duration / h))
        run = osp.ground_and_car(osp_fmus, FMU_PATH, h, steps)
        # libcosim passes the ground's output after step k to the car for step k + 1.
        received = np.concatenate([[0.0], run[("ground", "p.f")][:-1]])
        body, road = osp.held_velocity_response(osp.TRUCK, received, h)
        # Exact for the road velocity it receives (the road a 0.1 m step): 5.2e-14 m measured.
        assert np.max(np.abs(run[("car", "z2")] - body)) <= 1e-12
        assert np.max(np.abs(run[("car", "roadDisplacement")] - road)) <= 1e-12  # measured 5.2e-14 m
        times = h * np.arange(1, steps + 1)
        errors[h] = np.max(np.abs(run[("car", "z2")] - osp.continuous_response(osp.TRUCK, times)))
    # First order: the road is the ground's velocity held over each step. The ground's 10 Hz
    # lag makes w h = 0.13 at 2 ms, so the second-order term still shows (2.53 measured).
    ratio = errors[0.002] / errors[0.001]
    assert 1.6 < ratio < 3.0, (errors, ratio)


def test_osp_split_quarter_truck_is_not_exact_for_the_same_velocities(osp_fmus):
    """docs/coupling.md's comparison: at h = 0.01 s OSP's chassis + wheel (two FMUs exchanging force
    and velocity) miss the exact response to the ground velocities they received by
    millimetres; QuarterCar, one FMU stepped exactly, does not."""
    h, steps = 0.01, 300
    run = osp.ground_and_car(osp_fmus, FMU_PATH, h, steps)
    received = np.concatenate([[0.0], run[("ground", "p.f")][:-1]])
    body, _ = osp.held_velocity_response(osp.TRUCK, received, h)
    truck = osp.quarter_truck(osp_fmus, h, steps) - osp.quarter_truck(osp_fmus, h, steps, step_height=0.0)
    assert np.max(np.abs(truck - body)) > 1e-3
    assert np.max(np.abs(run[("car", "z2")] - body)) < 1e-13  # measured 5.9e-15 m
