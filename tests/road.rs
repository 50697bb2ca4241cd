//! The generated road against theory (run in release mode): its construction is canonical
//! (bit-identical however a wheel reaches a cell), its spatial PSD is ISO 8608's times the
//! hold's sinc², and long simulations have the exact held-noise stationary covariance.

use quartercar::model::covariance::RoadResponse;
use quartercar::model::{
    BumpParameters, Inputs, RoadClass, RoadParameters, RoadProfile, RoadWalker, SamplingPlan,
    Simulation, SuspensionParameters,
};
use std::f64::consts::PI;

fn road(class: u8, seed: i32) -> RoadParameters {
    RoadParameters {
        class: RoadClass::Iso(class),
        seed,
        ..RoadParameters::PAPER
    }
}

#[test]
fn every_way_to_reach_a_cell_gives_the_same_bits() {
    for lateral_m in [0.0, 0.66, -0.66] {
        every_way_to_reach_a_cell_of_this_track_gives_the_same_bits(lateral_m);
    }
}

fn every_way_to_reach_a_cell_of_this_track_gives_the_same_bits(lateral_m: f64) {
    let profile = RoadProfile::new(RoadParameters {
        lateral_m,
        ..road(2, 7)
    });
    let s = profile.block_cells;
    for target in [0, 1, s - 1, s, s + 1, 3 * s + 17, -1, -s, -s - 5, -22] {
        let direct = RoadWalker::at_cell(&profile, target);
        for start in [target - 1, target - s / 2, target - s, target - 2 * s - 3] {
            let mut walked = RoadWalker::at_cell(&profile, start);
            while walked.cell < target {
                walked.advance(&profile);
            }
            assert_eq!(
                (walked.z_start_m.to_bits(), walked.xi.to_bits()),
                (direct.z_start_m.to_bits(), direct.xi.to_bits()),
                "cell {target} reached from {start} at v = {lateral_m} m"
            );
        }
    }
}

#[test]
fn another_seed_is_another_road_and_the_same_seed_the_same() {
    let a = RoadProfile::new(road(2, 1));
    let b = RoadProfile::new(road(2, 2));
    let positions: Vec<f64> = (0..50).map(|i| -30.0 + 7.3 * i as f64).collect();
    let za: Vec<f64> = positions.iter().map(|&x| a.displacement_at(x)).collect();
    let zb: Vec<f64> = positions.iter().map(|&x| b.displacement_at(x)).collect();
    let again: Vec<f64> = positions.iter().map(|&x| a.displacement_at(x)).collect();
    assert_eq!(za, again);
    let correlation: f64 = za.iter().zip(&zb).map(|(x, y)| x * y).sum::<f64>()
        / (za.iter().map(|x| x * x).sum::<f64>() * zb.iter().map(|y| y * y).sum::<f64>()).sqrt();
    assert!(
        correlation.abs() < 0.6,
        "seeds 1 and 2 correlate {correlation}"
    );
    assert!(za.iter().zip(&zb).all(|(x, y)| x != y));
}

/// One-sided Welch estimate (Hann window, 50 % overlap, mean removed) at chosen DFT bins.
fn welch_at_bins(
    samples: &[f64],
    spacing_m: f64,
    segment: usize,
    bins: &[usize],
) -> Vec<(f64, Vec<f64>)> {
    let window: Vec<f64> = (0..segment)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / segment as f64).cos())
        .collect();
    let window_power: f64 = window.iter().map(|w| w * w).sum();
    let twiddles: Vec<Vec<(f64, f64)>> = bins
        .iter()
        .map(|&k| {
            (0..segment)
                .map(|i| {
                    let angle = -2.0 * PI * (k * i % segment) as f64 / segment as f64;
                    (window[i] * angle.cos(), window[i] * angle.sin())
                })
                .collect()
        })
        .collect();
    let mut per_bin = vec![Vec::new(); bins.len()];
    let mut start = 0;
    while start + segment <= samples.len() {
        let chunk = &samples[start..start + segment];
        let mean = chunk.iter().sum::<f64>() / segment as f64;
        for (b, table) in twiddles.iter().enumerate() {
            let (mut re, mut im) = (0.0, 0.0);
            for (x, (c, s)) in chunk.iter().zip(table) {
                re += (x - mean) * c;
                im += (x - mean) * s;
            }
            per_bin[b].push(2.0 * (re * re + im * im) * spacing_m / window_power);
        }
        start += segment / 2;
    }
    bins.iter()
        .zip(per_bin)
        .map(|(&k, values)| (k as f64 / (segment as f64 * spacing_m), values))
        .collect()
}

#[test]
fn spatial_psd_is_iso_8608_times_the_hold() {
    let parameters = road(2, 11);
    let profile = RoadProfile::new(parameters);
    let dx = parameters.cell_length_m;
    let per_cell = 4;
    let spacing = dx / per_cell as f64;
    let cells = 600_000; // 60 km
    let mut samples = Vec::with_capacity(cells * per_cell);
    let mut walker = RoadWalker::at_cell(&profile, 0);
    for _ in 0..cells {
        for j in 0..per_cell {
            samples.push(profile.value_in_cell(walker.z_start_m, walker.xi, j as f64 * spacing));
        }
        walker.advance(&profile);
    }
    let segment = 16_384; // 409.6 m: bins every 0.00244 cycles/m
    let resolution = 1.0 / (segment as f64 * spacing);
    let n0 = parameters.reference_frequency_per_m;
    let n1 = parameters.cutoff_frequency_per_m;
    let gq = parameters.gq_m3();
    for (centre, half_width) in [
        (0.03, 4),
        (0.05, 6),
        (0.1, 10),
        (0.2, 20),
        (0.5, 40),
        (1.0, 40),
    ] {
        let centre_bin = (centre / resolution).round() as usize;
        let bins: Vec<usize> = (centre_bin - half_width..=centre_bin + half_width).collect();
        let estimates = welch_at_bins(&samples, spacing, segment, &bins);
        // Ratio to theory per segment (averaged over the band), then its mean and error.
        let segments = estimates[0].1.len();
        let ratios: Vec<f64> = (0..segments)
            .map(|s| {
                estimates
                    .iter()
                    .map(|(n, values)| {
                        let hold = (PI * n * dx).sin() / (PI * n * dx);
                        let theory = gq * n0 * n0 / (n * n + n1 * n1) * hold * hold;
                        values[s] / theory
                    })
                    .sum::<f64>()
                    / estimates.len() as f64
            })
            .collect();
        let mean = ratios.iter().sum::<f64>() / segments as f64;
        let spread =
            (ratios.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (segments - 1) as f64).sqrt();
        // Half-overlapping segments are correlated: count them as half as many.
        let standard_error = spread / (segments as f64 / 2.0).sqrt();
        assert!(
            standard_error < 0.05,
            "n = {centre}: standard error {standard_error}"
        );
        assert!(
            (mean - 1.0).abs() < 4.0 * standard_error + 0.01,
            "n = {centre} cycles/m: PSD / theory = {mean:.4} ± {standard_error:.4}"
        );
    }
}

/// Mean square of each signal with its batch-means standard error.
struct MeanSquare {
    value: f64,
    standard_error: f64,
}

fn batch_mean_square(samples: &[f64], batches: usize) -> MeanSquare {
    let per_batch = samples.len() / batches;
    let means: Vec<f64> = samples
        .chunks_exact(per_batch)
        .take(batches)
        .map(|chunk| chunk.iter().map(|x| x * x).sum::<f64>() / per_batch as f64)
        .collect();
    let value = means.iter().sum::<f64>() / batches as f64;
    let variance = means.iter().map(|m| (m - value).powi(2)).sum::<f64>() / (batches - 1) as f64;
    MeanSquare {
        value,
        standard_error: (variance / batches as f64).sqrt(),
    }
}

#[test]
fn long_runs_have_the_held_noise_stationary_covariance() {
    let suspension = SuspensionParameters::PAPER;
    let distance_m = 150_000.0;
    let settle_s = 20.0;
    for class in 1..=4u8 {
        for speed in [10.0, 20.0, 30.0] {
            let parameters = road(class, 100 + i32::from(class) * 10 + speed as i32);
            // Two samples per noise cell, at phases 0 and half a cell: the held-noise theory
            // must average over both. (Steps aligned with cells keep this long run fast.)
            let sample_s = parameters.cell_length_m / speed / 2.0;
            let steps = (distance_m / speed / sample_s) as usize;
            let settle = (settle_s / sample_s) as usize;
            // The FMU's own statistics sample the same instants as this test.
            let plan = SamplingPlan {
                interval_s: sample_s,
                start_s: settle as f64 * sample_s,
                ..SamplingPlan::paper(&suspension)
            };
            let mut sim =
                Simulation::generated(suspension, parameters, BumpParameters::NONE, 0.0, plan);
            let mut series: [Vec<f64>; 5] = Default::default();
            let mut phases = Vec::new();
            for k in 0..steps + settle {
                sim.step(sample_s, speed, Inputs::held(0.0));
                if k + 1 >= settle {
                    let o = sim.outputs(0.0);
                    for (s, v) in series.iter_mut().zip([
                        o.body_acceleration,
                        o.suspension_deflection,
                        o.tire_dynamic_load,
                        o.road_displacement,
                        sim.weighted_acceleration(),
                    ]) {
                        s.push(v);
                    }
                    if phases.len() < 600 {
                        let dx = parameters.cell_length_m;
                        let into_cell = o.road_position.rem_euclid(dx);
                        // A sample a rounding error short of a boundary is on it.
                        let into_cell = if dx - into_cell < 1e-9 * dx {
                            0.0
                        } else {
                            into_cell
                        };
                        phases.push(into_cell / speed);
                    }
                }
            }
            let stats = sim.statistics();
            assert_eq!(stats.sample_count() as usize, series[0].len());
            let direct_rms =
                |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
            for (reported, samples) in [
                (stats.body_acceleration.rms(), &series[0]),
                (stats.suspension_deflection.rms(), &series[1]),
                (stats.tire_dynamic_load.rms(), &series[2]),
                (stats.weighted_rms(), &series[4]),
            ] {
                let direct = direct_rms(samples);
                assert!(
                    (reported - direct).abs() < 1e-9 * direct,
                    "{reported} vs {direct}"
                );
            }
            let response = RoadResponse::new(suspension, parameters, speed);
            let held = response.held_covariance_over_phases(&phases);
            let [a, d, f, z, w] = response.output_rows();
            let theory = |row: &nalgebra::SVector<f64, 13>| (row.transpose() * held * row)[(0, 0)];
            for (name, samples, row) in [
                ("bodyAcceleration", &series[0], a),
                ("suspensionDeflection", &series[1], d),
                ("tireDynamicLoad", &series[2], f),
                ("roadDisplacement", &series[3], z),
                ("comfort.weightedAcceleration", &series[4], w),
            ] {
                let measured = batch_mean_square(samples, 50);
                let expected = theory(&row);
                let relative_error = measured.standard_error / expected;
                assert!(
                    relative_error < 0.05,
                    "{name}: too little data ({relative_error})"
                );
                assert!(
                    (measured.value - expected).abs() < 4.5 * measured.standard_error,
                    "class {class}, {speed} m/s, {name}: mean square {:.5e} vs held-noise theory {expected:.5e} (± {:.2e})",
                    measured.value,
                    measured.standard_error
                );
                // The test can tell held from continuous noise where they differ most.
                if class == 2 && speed == 10.0 && name == "tireDynamicLoad" {
                    let continuous = response.continuous_covariance();
                    let expected_continuous = (row.transpose() * continuous * row)[(0, 0)];
                    assert!(
                        (measured.value - expected_continuous).abs()
                            > 4.5 * measured.standard_error,
                        "the statistics cannot distinguish held from continuous noise"
                    );
                }
            }
        }
    }
}

/// Tracks beside the reference track (`road.v` ≠ 0): the noise of each is white with unit
/// variance (so its PSD is the class's, the filter being the reference track's), shares the long
/// waves with the reference's and with the track on the other side, and differs from both.
#[test]
fn lateral_tracks_take_a_white_noise_of_their_own_that_shares_the_long_waves() {
    use quartercar::model::NoiseStream;
    let cells = 400_000;
    let noise = |lateral_m: f64| -> Vec<f64> {
        let mut stream = NoiseStream::for_road(&RoadParameters {
            lateral_m,
            ..road(2, 3)
        });
        (0..cells).map(|k| stream.normal(k)).collect()
    };
    let (left, reference, right) = (noise(0.66), noise(0.0), noise(-0.66));
    let mean = |x: &[f64]| x.iter().sum::<f64>() / x.len() as f64;
    let covariance = |x: &[f64], y: &[f64], lag: usize| {
        x[lag..].iter().zip(y).map(|(a, b)| a * b).sum::<f64>() / (x.len() - lag) as f64
    };
    // (Standard errors 1/sqrt(cells) = 0.0016, and sqrt(2/cells) = 0.0022 for the variance.)
    for track in [&left, &right] {
        assert!(mean(track).abs() < 0.008);
        assert!((covariance(track, track, 0) - 1.0).abs() < 0.011);
        for lag in [1, 2, 5, 20] {
            assert!(covariance(track, track, lag).abs() < 0.008, "lag {lag}");
        }
    }
    // The noises of the two sides, filtered to waves longer than 40 m (block means of 400 cells):
    // nearly one, while cell by cell they differ.
    let long = |x: &[f64]| -> Vec<f64> { x.chunks(400).map(mean).collect() };
    let correlation = |x: &[f64], y: &[f64]| {
        covariance(x, y, 0) / (covariance(x, x, 0) * covariance(y, y, 0)).sqrt()
    };
    assert!(correlation(&long(&left), &long(&right)) > 0.95);
    assert!(correlation(&long(&left), &long(&reference)) > 0.95);
    assert!(correlation(&left, &right) < 0.5);
    // A wheel 2.5 cm further out (a rear track a little wider) sees nearly the same road: the
    // noise cell by cell, not only its long waves.
    let wider = noise(0.685);
    assert!(
        correlation(&left, &wider) > 0.99,
        "{}",
        correlation(&left, &wider)
    );
    // The reference track's noise is the road it always was: the stream of the seed alone.
    let mut plain = NoiseStream::new(3);
    assert!((0..1000).all(|k| plain.normal(k).to_bits() == reference[k as usize].to_bits()));
}
