"""The two tracks of one generated road (road.v): a left and a right wheel on the same seed at
plus and minus half the track width see tracks whose coherence is that of a homogeneous
isotropic road surface with the ISO 8608 PSD (Dodds and Robson 1973: (X K1(X))², X = 2π b
sqrt(n² + n1²) for tracks b apart), each track of the class; scipy's estimates over many seeds."""

import sys

import numpy as np
import pytest
from scipy.signal import csd, welch
from scipy.special import k1

from conftest import FMU_PATH, ROOT

sys.path.insert(0, str(ROOT / "scripts"))
import road_class  # noqa: E402

N1 = 0.01  # road.n1's default
TRACK = 1.32  # m: VehicleBody's track (its mounts at +-0.66 m)
SEEDS = range(1, 41)
LENGTH = 1000.0


def isotropic_coherence(n, distance_m):
    x = 2 * np.pi * distance_m * np.sqrt(n**2 + N1**2)
    return (x * k1(x)) ** 2


@pytest.fixture(scope="module")
def track_pairs():
    pairs = []
    for seed in SEEDS:
        spacing, left = road_class.from_fmu(str(FMU_PATH), 2, seed, LENGTH, speed=20.0, lateral_m=TRACK / 2)
        _, right = road_class.from_fmu(str(FMU_PATH), 2, seed, LENGTH, speed=20.0, lateral_m=-TRACK / 2)
        _, reference = road_class.from_fmu(str(FMU_PATH), 2, seed, LENGTH, speed=20.0)
        pairs.append((left, right, reference))
    return spacing, pairs


def averaged_coherence(spacing, pairs, first, second):
    """|sum Pxy|² / (sum Pxx sum Pyy) over the seeds: the magnitude-squared coherence."""
    cross = auto_x = auto_y = 0.0
    for tracks in pairs:
        x, y = tracks[first], tracks[second]
        n, pxy = csd(x, y, fs=1 / spacing, nperseg=1024)
        _, pxx = welch(x, fs=1 / spacing, nperseg=1024)
        _, pyy = welch(y, fs=1 / spacing, nperseg=1024)
        cross, auto_x, auto_y = cross + pxy, auto_x + pxx, auto_y + pyy
    return n, np.abs(cross) ** 2 / (auto_x * auto_y)


def test_the_two_wheels_of_an_axle_see_the_isotropic_surfaces_coherence(track_pairs):
    spacing, pairs = track_pairs
    n, coherence = averaged_coherence(spacing, pairs, 0, 1)
    band = (n >= 0.011) & (n <= 2.83)
    error = np.abs(coherence[band] - isotropic_coherence(n[band], TRACK))
    worst = n[band][np.argmax(error)]
    print(f"left and right tracks {TRACK} m apart, {len(pairs)} seeds of {LENGTH:g} m: coherence within "
          f"{error.max():.4f} of the isotropic surface's over the ISO band (at n = {worst:.3f}/m; mean {error.mean():.4f})")
    for f in (0.02, 0.1, 0.3, 1.0):
        k = np.argmin(np.abs(n - f))
        print(f"  n = {n[k]:.3f}/m: {coherence[k]:.3f} (isotropic {isotropic_coherence(n[k], TRACK):.3f})")
    assert error.max() < 0.05
    # The long waves shared, the short ones not.
    assert coherence[band][0] > 0.9 and coherence[band][-1] < 0.05


def test_each_track_keeps_the_class_and_the_reference_track_is_the_road_of_its_seed(track_pairs):
    spacing, pairs = track_pairs
    for left, right, reference in pairs[:4]:
        for heights in (left, right):
            result = road_class.classify(spacing, heights)
            assert result["class"] == "B", result["gd_n0"]
        # The same class's PSD as the reference track's, over the same band.
        _, p_left = welch(left, fs=1 / spacing, nperseg=1024)
        _, p_reference = welch(reference, fs=1 / spacing, nperseg=1024)
        assert 0.6 < np.sum(p_left) / np.sum(p_reference) < 1.6
    # Averaged over the seeds, each side's PSD is the reference track's within a few percent.
    n, p_sides = welch(np.concatenate([p[0] for p in pairs] + [p[1] for p in pairs]), fs=1 / spacing, nperseg=1024)
    _, p_reference = welch(np.concatenate([p[2] for p in pairs]), fs=1 / spacing, nperseg=1024)
    band = (n >= 0.05) & (n <= 2.83)
    ratio = p_sides[band] / p_reference[band]
    print(f"the sides' PSD over the reference track's: {ratio.mean():.3f} on average, {ratio.min():.3f} to {ratio.max():.3f}")
    assert abs(ratio.mean() - 1) < 0.05


def test_a_track_far_aside_is_refused_by_name_where_its_filters_would_not_fit(make_instance):
    from conftest import refusal_in_initialization

    errors = refusal_in_initialization(make_instance, "road.v", 900.0)
    assert "road.v = 900 refused" in errors and "cells of noise" in errors, errors
    # A wide vehicle's, or a lane away: accepted, and its road differs from the reference.
    far = make_instance({"road.v": 40.0, "speed": 20.0})
    near = make_instance({"road.v": 0.0, "speed": 20.0}, name="near")
    for _ in range(100):
        far.step(0.01)
        near.step(0.01)
    assert far.get("roadDisplacement") != near.get("roadDisplacement")


def test_a_wheel_a_little_further_out_sees_nearly_the_same_road():
    """A rear track 5 cm wider than the front one: the rear left wheel 2.5 cm further out than
    the front left sees its road, at every wave of the band (scipy's coherence over 8 seeds)."""
    cross = auto_x = auto_y = 0.0
    for seed in range(1, 9):
        spacing, front = road_class.from_fmu(str(FMU_PATH), 2, seed, LENGTH, speed=20.0, lateral_m=0.66)
        _, rear = road_class.from_fmu(str(FMU_PATH), 2, seed, LENGTH, speed=20.0, lateral_m=0.685)
        n, pxy = csd(front, rear, fs=1 / spacing, nperseg=1024)
        _, pxx = welch(front, fs=1 / spacing, nperseg=1024)
        _, pyy = welch(rear, fs=1 / spacing, nperseg=1024)
        cross, auto_x, auto_y = cross + pxy, auto_x + pxx, auto_y + pyy
    band = (n >= 0.011) & (n <= 2.83)
    coherence = (np.abs(cross) ** 2 / (auto_x * auto_y))[band]
    print(f"tracks 2.5 cm apart: coherence {coherence.min():.3f} to {coherence.max():.3f} over the ISO band")
    assert coherence.min() > 0.95
