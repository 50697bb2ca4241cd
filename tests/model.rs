//! The quarter car against closed-form results: static equilibrium, the free vibration of
//! the undamped system (mode shapes and frequencies in closed form), the characteristic
//! polynomial of the damped system, the undamped step response, and the theory values of
//! docs/DESIGN.md for the stationary covariance.

use quartercar::model::covariance::RoadResponse;
use quartercar::model::{Inputs, RoadParameters, SamplingPlan, Simulation, SuspensionParameters};

fn nondefault() -> SuspensionParameters {
    SuspensionParameters {
        unsprung_mass_kg: 41.0,
        sprung_mass_kg: 380.0,
        tire_stiffness_n_per_m: 210_000.0,
        suspension_stiffness_n_per_m: 23_500.0,
        damping_n_s_per_m: 1_750.0,
        ..SuspensionParameters::PAPER
    }
}

fn undamped(p: SuspensionParameters) -> SuspensionParameters {
    SuspensionParameters {
        damping_n_s_per_m: 0.0,
        ..p
    }
}

/// Natural frequencies (rad/s) of the undamped 2-DOF system, from
/// `m1 m2 ω⁴ - (m2 (ks + kw) + m1 ks) ω² + ks kw = 0`, with mode shapes `z1 / z2`.
fn undamped_modes(p: &SuspensionParameters) -> [(f64, f64); 2] {
    let (m1, m2) = (p.unsprung_mass_kg, p.sprung_mass_kg);
    let (ks, kw) = (p.suspension_stiffness_n_per_m, p.tire_stiffness_n_per_m);
    let a = m1 * m2;
    let b = -(m2 * (ks + kw) + m1 * ks);
    let c = ks * kw;
    let disc = (b * b - 4.0 * a * c).sqrt();
    let w2 = [(-b - disc) / (2.0 * a), (-b + disc) / (2.0 * a)];
    // Body row: (ks - m2 ω²) z2 - ks z1 = 0  →  z1 / z2 = (ks - m2 ω²) / ks.
    w2.map(|w2| (w2.sqrt(), (ks - m2 * w2) / ks))
}

#[test]
fn rests_in_static_equilibrium_under_a_constant_road() {
    for p in [SuspensionParameters::PAPER, nondefault()] {
        let mut sim = Simulation::external(p, 0.0, 0.0, 0.0, SamplingPlan::paper(&p));
        let zg = 0.037;
        for _ in 0..4000 {
            sim.step(0.01, 20.0, Inputs::held(zg));
        }
        let o = sim.outputs(zg);
        assert!(
            (o.z1 - zg).abs() < 1e-12 && (o.z2 - zg).abs() < 1e-12,
            "{o:?}"
        );
        assert!(
            o.body_acceleration.abs() < 1e-9 && o.tire_dynamic_load.abs() < 1e-6,
            "{o:?}"
        );
        // Started on the road: nothing moves beyond rounding.
        let mut at_rest = Simulation::external(p, 0.0, zg, 0.0, SamplingPlan::paper(&p));
        at_rest.step(0.3, 20.0, Inputs::held(zg));
        let o = at_rest.outputs(zg);
        for (value, expected) in [(o.z1, zg), (o.z2, zg), (o.v1, 0.0), (o.v2, 0.0)] {
            assert!((value - expected).abs() < 1e-12 * zg, "{o:?}");
        }
    }
}

#[test]
fn undamped_modes_oscillate_at_their_closed_form_frequencies() {
    for p in [SuspensionParameters::PAPER, nondefault()].map(undamped) {
        for (omega, shape) in undamped_modes(&p) {
            // Start displaced along the mode on a flat road: z(t) = φ cos(ω t).
            let mut sim = Simulation::external(p, 0.0, 0.0, 0.0, SamplingPlan::paper(&p));
            let amplitude = 0.01;
            sim.set_suspension_state([0.0, amplitude, 0.0, amplitude * shape]);
            let h = 1e-3;
            let mut worst: f64 = 0.0;
            for k in 1..=3000 {
                sim.step(h, 0.0, Inputs::held(0.0));
                let t = k as f64 * h;
                let o = sim.outputs(0.0);
                worst = worst
                    .max((o.z2 - amplitude * (omega * t).cos()).abs())
                    .max((o.z1 - amplitude * shape * (omega * t).cos()).abs());
            }
            assert!(
                worst < 1e-10 * amplitude.max(amplitude * shape.abs()),
                "ω {omega}: {worst}"
            );
        }
    }
}

#[test]
fn eigenvalues_of_a_are_the_roots_of_the_characteristic_polynomial() {
    for p in [SuspensionParameters::PAPER, nondefault()] {
        let a = p.state_space().a;
        let eigenvalues = a.complex_eigenvalues();
        let (m1, m2) = (p.unsprung_mass_kg, p.sprung_mass_kg);
        let (ks, kw, c) = (
            p.suspension_stiffness_n_per_m,
            p.tire_stiffness_n_per_m,
            p.damping_n_s_per_m,
        );
        // det(λ² M + λ C + K) = m1 m2 λ⁴ + c (m1 + m2) λ³ + (m2 (ks + kw) + m1 ks) λ² + c kw λ + ks kw
        let coefficients = [
            m1 * m2,
            c * (m1 + m2),
            m2 * (ks + kw) + m1 * ks,
            c * kw,
            ks * kw,
        ];
        for lambda in eigenvalues.iter() {
            let value = coefficients
                .iter()
                .fold(nalgebra::Complex::new(0.0, 0.0), |acc, &k| acc * lambda + k);
            let scale = coefficients
                .iter()
                .enumerate()
                .map(|(i, k)| k.abs() * lambda.norm().powi(4 - i as i32))
                .fold(0.0, f64::max);
            assert!(value.norm() < 1e-10 * scale, "λ {lambda}: {value}");
            assert!(lambda.re < 0.0, "damped system must be stable: {lambda}");
        }
        // The free response decays at the rates and frequencies of the eigenvalues: a mode's
        // damping ratio ζ = -Re λ / |λ| lies in (0, 1) for this underdamped suspension.
        for lambda in eigenvalues.iter() {
            let zeta = -lambda.re / lambda.norm();
            assert!(zeta > 0.0 && zeta < 1.0, "ζ {zeta}");
        }
        // Body mode near the paper's 1 Hz design target (paper, Eq. 1) for its defaults.
        if p == SuspensionParameters::PAPER {
            let slowest = eigenvalues
                .iter()
                .map(|l| l.norm() / std::f64::consts::TAU)
                .fold(f64::INFINITY, f64::min);
            assert!((0.9..1.1).contains(&slowest), "body frequency {slowest} Hz");
        }
    }
}

#[test]
fn undamped_step_in_zg_follows_the_modal_solution() {
    for p in [SuspensionParameters::PAPER, nondefault()].map(undamped) {
        let step = 0.02;
        let [(w1, s1), (w2, s2)] = undamped_modes(&p);
        // z(t) = step + a1 φ1 cos(ω1 t) + a2 φ2 cos(ω2 t) with z(0) = 0: solve for a1, a2.
        // φ = [z2, z1] = [1, s].
        let det = s2 - s1;
        let a1 = (-step * s2 + step) / det;
        let a2 = (step * s1 - step) / det;
        let mut sim = Simulation::external(p, 0.0, 0.0, 0.0, SamplingPlan::paper(&p));
        let h = 7e-4;
        for k in 1..=5000 {
            sim.step(h, 0.0, Inputs::held(step));
            let t = k as f64 * h;
            let z2 = step + a1 * (w1 * t).cos() + a2 * (w2 * t).cos();
            let z1 = step + a1 * s1 * (w1 * t).cos() + a2 * s2 * (w2 * t).cos();
            let o = sim.outputs(step);
            assert!(
                (o.z2 - z2).abs() < 1e-10 * step,
                "t {t}: z2 {} vs {z2}",
                o.z2
            );
            assert!(
                (o.z1 - z1).abs() < 1e-10 * step,
                "t {t}: z1 {} vs {z1}",
                o.z1
            );
        }
    }
}

#[test]
fn stepping_is_exact_for_any_step_size() {
    let p = nondefault();
    let zg = |k: usize| 0.01 * ((k * 7919) % 13) as f64 / 13.0;
    // Reference: ten substeps of 1 ms per 10 ms interval; test: one 10 ms step.
    let mut fine = Simulation::external(p, 0.0, 0.0, 0.0, SamplingPlan::paper(&p));
    let mut coarse = Simulation::external(p, 0.0, 0.0, 0.0, SamplingPlan::paper(&p));
    for k in 0..500 {
        for _ in 0..10 {
            fine.step(1e-3, 20.0, Inputs::held(zg(k)));
        }
        coarse.step(1e-2, 20.0, Inputs::held(zg(k)));
        let (a, b) = (fine.outputs(zg(k)), coarse.outputs(zg(k)));
        assert!((a.tire_dynamic_load - b.tire_dynamic_load).abs() < 1e-9 * 500.0);
        assert!((a.z2 - b.z2).abs() < 1e-9 * 0.01);
    }
}

/// The Lyapunov solve leaves a residual `F P + P Fᵀ + Q` at rounding, for the quarter car's
/// system (suspension, road filter and Wk filter, 13 states) at several designs and speeds and
/// a full symmetric `Q`, and gives a symmetric `P`.
#[test]
fn continuous_lyapunov_residual_is_at_rounding() {
    use nalgebra::SMatrix;
    use quartercar::model::covariance::solve_continuous_lyapunov;
    for (ks, c, speed) in [
        (17155.7, 2165.5, 20.0),
        (10000.0, 4000.0, 5.0),
        (30000.0, 1000.0, 40.0),
    ] {
        let suspension = SuspensionParameters {
            suspension_stiffness_n_per_m: ks,
            damping_n_s_per_m: c,
            ..SuspensionParameters::PAPER
        };
        let f = RoadResponse::new(suspension, RoadParameters::PAPER, speed).system;
        let b = SMatrix::<f64, 13, 13>::from_fn(|i, j| ((3 * i + 7 * j) % 11) as f64 - 5.0);
        let q = b * b.transpose();
        let p = solve_continuous_lyapunov(&f, &q);
        let residual = (f * p + p * f.transpose() + q).norm();
        assert!(
            residual <= 1e-12 * (2.0 * f.norm() * p.norm() + q.norm()),
            "{residual}"
        );
        assert_eq!(p, p.transpose());
    }
}

#[test]
fn stationary_rms_matches_design_values() {
    // docs/DESIGN.md: paper defaults, class B, 20 m/s, continuous white noise.
    let r = RoadResponse::new(SuspensionParameters::PAPER, RoadParameters::PAPER, 20.0);
    let rms = r.rms(&r.continuous_covariance());
    assert!((rms.body_acceleration - 0.5635).abs() < 1e-4, "{rms:?}");
    assert!(
        (rms.suspension_deflection - 5.131e-3).abs() < 1e-6,
        "{rms:?}"
    );
    assert!((rms.tire_dynamic_load - 354.8).abs() < 0.1, "{rms:?}");
    assert!((rms.road_displacement - 10.03e-3).abs() < 1e-5, "{rms:?}");
    // The road's own variance is n0² Gq π / (2 n1).
    let sigma_z = (0.1f64.powi(2) * 64e-6 * std::f64::consts::PI / (2.0 * 0.01)).sqrt();
    assert!((rms.road_displacement - sigma_z).abs() < 1e-12);
    // Held noise lowers the RMS as docs/DESIGN.md tabulates (dx = 0.1 m).
    for (speed, a_drop, f_drop) in [(10.0, 1.9, 7.4), (20.0, 0.5, 3.4), (30.0, 0.2, 2.2)] {
        let r = RoadResponse::new(SuspensionParameters::PAPER, RoadParameters::PAPER, speed);
        let continuous = r.rms(&r.continuous_covariance());
        let phases: Vec<f64> = (0..64)
            .map(|i| (i as f64 + 0.5) / 64.0 * 0.1 / speed)
            .collect();
        let held = r.rms(&r.held_covariance_over_phases(&phases));
        let drop = |h: f64, c: f64| 100.0 * (1.0 - h / c);
        assert!((drop(held.body_acceleration, continuous.body_acceleration) - a_drop).abs() < 0.1);
        assert!((drop(held.tire_dynamic_load, continuous.tire_dynamic_load) - f_drop).abs() < 0.1);
    }
}

#[test]
fn wk_weighting_matches_the_tabulated_iso_2631_values() {
    use quartercar::model::comfort::{comfort_class, WkFilter};
    // ISO 2631-1:1997 Table 3, |Wk| × 1000 (rounded to three digits there).
    let table = [
        (0.5, 418.0),
        (1.0, 482.0),
        (2.0, 531.0),
        (4.0, 967.0),
        (6.3, 1054.0),
        (8.0, 1036.0),
        (12.5, 902.0),
        (20.0, 636.0),
        (31.5, 405.0),
        (80.0, 132.0),
    ];
    let wk = WkFilter::iso_2631();
    for (f, expected) in table {
        let got = 1000.0 * wk.magnitude(f);
        assert!(
            (got - expected).abs() <= 0.01 * expected,
            "{f} Hz: {got} vs {expected}"
        );
    }
    assert!(wk.a.complex_eigenvalues().iter().all(|l| l.re < 0.0));
    assert_eq!(comfort_class(0.0), 1);
    assert_eq!(comfort_class(0.3149), 1);
    assert_eq!(comfort_class(0.315), 2);
    assert_eq!(comfort_class(0.9), 3);
    assert_eq!(comfort_class(1.2), 4);
    assert_eq!(comfort_class(2.0), 5);
    assert_eq!(comfort_class(2.5), 6);
}

#[test]
fn running_statistics_match_a_direct_computation() {
    use quartercar::model::statistics::RunningStatistics;
    let values: Vec<f64> = (0..1000)
        .map(|k| ((k * 37 % 101) as f64 - 50.0) * 0.013)
        .collect();
    let mut running = RunningStatistics::default();
    values.iter().for_each(|&v| running.push(v));
    let n = values.len() as f64;
    let mean = values.iter().map(|v| v.abs()).sum::<f64>() / n;
    let std = (values.iter().map(|v| (v.abs() - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let rms = (values.iter().map(|v| v * v).sum::<f64>() / n).sqrt();
    let max = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!((running.mean_abs() - mean).abs() < 1e-13);
    assert!((running.std_abs() - std).abs() < 1e-13);
    assert!((running.rms() - rms).abs() < 1e-13);
    assert_eq!(running.max_abs(), max);
}

#[test]
fn analytic_rms_is_the_design_value_and_zero_standing() {
    use quartercar::model::covariance::analytic_rms;
    let rms = analytic_rms(&SuspensionParameters::PAPER, &RoadParameters::PAPER, 20.0);
    assert!((rms.body_acceleration - 0.5635).abs() < 1e-4, "{rms:?}");
    assert!((rms.tire_dynamic_load - 354.8).abs() < 0.1, "{rms:?}");
    // Weighting lowers the RMS: most body acceleration sits near the 1 Hz body mode, where
    // |Wk| is about 0.5.
    assert!(rms.weighted_acceleration > 0.2 * rms.body_acceleration);
    assert!(rms.weighted_acceleration < rms.body_acceleration);
    let standing = analytic_rms(&SuspensionParameters::PAPER, &RoadParameters::PAPER, 0.0);
    assert_eq!(standing.body_acceleration, 0.0);
}

/// The step's product (vectorized with AVX where the CPU has it, chosen at run time) gives
/// exactly the numbers of the plain column-by-column sum, so results do not depend on the
/// machine: same operations in the same order, no fused multiply-add.
#[test]
fn block_product_equals_plain_column_sums() {
    use nalgebra::{SMatrix, SVector};
    use quartercar::model::exact::multiply_block_lower;
    const N: usize = 17;
    const A: usize = 4;
    const L: usize = 9;
    let mut seed = 0x9E37_79B9_7F4A_7C15_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        // Magnitudes over many decades, both signs.
        let unit = (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        unit * 10f64.powi((seed % 13) as i32 - 6)
    };
    for case in 0..200 {
        let mut m = SMatrix::<f64, N, N>::zeros();
        for c in 0..N {
            for r in 0..N {
                let reachable = match c {
                    c if c < A => !(A..L).contains(&r),
                    c if c < L => true,
                    _ => r >= L,
                };
                if reachable {
                    m[(r, c)] = next();
                }
            }
        }
        let mut y = SVector::<f64, N>::from_fn(|_, _| next());
        // Zero weights (an inactive bump) are skipped by the product: cover them too.
        y[case % N] = 0.0;
        let mut expected = [0.0f64; N];
        for c in 0..N {
            if y[c] != 0.0 {
                for (r, e) in expected.iter_mut().enumerate() {
                    *e += m[(r, c)] * y[c];
                }
            }
        }
        multiply_block_lower::<N, A, L>(&m, &mut y);
        for r in 0..N {
            assert!(
                y[r] == expected[r],
                "case {case}, row {r}: {} != {}",
                y[r],
                expected[r]
            );
        }
    }
}

/// The tables that carry a state to a time inside a step (samples there, noise jumps) agree
/// with a matrix exponential at that time: binary powers with a Taylor remainder, and the
/// Taylor-tabulated column, on a stiff block-structured system (rates from 1 to 3000 /s)
/// over spans that need from one knot to thousands.
#[test]
fn transition_tables_agree_with_the_matrix_exponential() {
    use nalgebra::{SMatrix, SVector};
    use quartercar::model::exact::{JumpResponse, TransitionTable};
    // Blocks: state 0 (driven), 1..3 (road: driven by nothing else), 3..5 (filter).
    #[rustfmt::skip]
    let m = SMatrix::<f64, 5, 5>::from_row_slice(&[
        -1.0,    2.0,   0.5,     0.0,    0.0,
         0.0,   -3.0,   7.0,     0.0,    0.0,
         0.0,  -40.0,  -0.2,     0.0,    0.0,
       900.0,    0.0,   0.0, -3000.0,  800.0,
       -50.0,    0.0,   0.0,  -800.0, -100.0,
    ]);
    let y = SVector::<f64, 5>::new(1.0, -2.0, 0.5, 3.0, -1.0);
    for span in [1e-4, 1e-3, 0.1, 2.0] {
        let table = TransitionTable::<5, 1, 3>::new(&m, span);
        let jump = JumpResponse::<5, 1, 3>::new(&m, 1, span);
        for fraction in [0.0, 0.123, 0.5, 0.77, 0.999, 1.0] {
            let sigma = fraction * span;
            // The reference, by blocks as the model computes it: the filter's large rates
            // would otherwise cost the leading block its accuracy in the full exponential.
            let mut exact = (m * sigma).exp();
            let lead = (m.fixed_view::<3, 3>(0, 0) * sigma).exp();
            exact.fixed_view_mut::<3, 3>(0, 0).copy_from(&lead);
            exact.fixed_view_mut::<3, 2>(0, 3).fill(0.0);
            let expected = exact * y;
            let got = table.apply(sigma, &y);
            let scale = expected.amax().max(1e-300);
            assert!(
                (got - expected).amax() <= 1e-12 * scale,
                "span {span}, sigma {sigma}: {got} vs {expected}"
            );
            let mut column = SVector::<f64, 5>::zeros();
            jump.add_column(sigma, 2.0, &mut column);
            let expected_column = exact.column(1) * 2.0;
            assert!(
                (column - expected_column).amax() <= 1e-12 * expected_column.amax().max(1e-300),
                "span {span}, sigma {sigma}: {column} vs {expected_column}"
            );
        }
    }
}
