//! A quarter car on a measured track (`Simulation::checked_step_on_track`) against the exact
//! solution of the paper's linear quarter car to the piecewise-linear road, integrated here on
//! its own: the state `[x, zg, zg']` of the suspension with the road's ramp, the matrix
//! exponential over each stretch between rows (nalgebra), a jump where a repeated track's period
//! ends.

use nalgebra::{SMatrix, SVector};
use quartercar::model::track::{Beyond, TrackProfile};
use quartercar::model::{Inputs, SamplingPlan, Simulation, SuspensionParameters};

/// A track of `rows` pseudo-random heights (a few centimetres) 5 cm apart from u = 2 m.
fn track(beyond: Beyond, rows: usize) -> TrackProfile {
    let mut seed = 0x2545_F491_4F6C_DD1D_u64;
    let heights = (0..rows)
        .map(|_| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            0.03 * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
        })
        .collect();
    TrackProfile::new(2.0, 0.05, heights, beyond, 0.0).unwrap()
}

/// The exact state `[z2', z2, z1', z1]` after `duration_s` from `x` on the road's piece
/// `zg(t) = start + slope speed t`.
fn exact_piece(
    p: &SuspensionParameters,
    x: SVector<f64, 4>,
    start_m: f64,
    rate_m_per_s: f64,
    duration_s: f64,
) -> SVector<f64, 4> {
    let space = p.state_space();
    let mut m = SMatrix::<f64, 6, 6>::zeros();
    for r in 0..4 {
        for c in 0..4 {
            m[(r, c)] = space.a[(r, c)];
        }
        m[(r, 4)] = space.b[r];
    }
    m[(4, 5)] = 1.0;
    let mut w = SVector::<f64, 6>::zeros();
    w.fixed_rows_mut::<4>(0).copy_from(&x);
    w[4] = start_m;
    w[5] = rate_m_per_s;
    let next = (m * duration_s).exp() * w;
    next.fixed_rows::<4>(0).into_owned()
}

/// The exact state after driving from `u0_m` for `time_s` at `speed`, from rest at the road's
/// height there, stretch by stretch between the rows.
fn exact(
    p: &SuspensionParameters,
    track: &TrackProfile,
    u0_m: f64,
    speed: f64,
    time_s: f64,
) -> SVector<f64, 4> {
    let z0 = track.height_m(u0_m);
    let mut x = SVector::<f64, 4>::new(0.0, z0, 0.0, z0);
    let (mut u, end_u) = (u0_m, u0_m + speed * time_s);
    while u < end_u - 1e-12 {
        let piece = track.piece_from(u);
        let to = piece.end_u_m.min(end_u);
        x = exact_piece(
            p,
            x,
            piece.start_height_m,
            piece.slope * speed,
            (to - u) / speed,
        );
        u = to;
    }
    x
}

#[test]
fn a_step_on_a_measured_track_is_the_exact_response_to_its_piecewise_linear_road() {
    let p = SuspensionParameters::PAPER;
    for beyond in [Beyond::Keep, Beyond::Repeat, Beyond::Reflect, Beyond::Zero] {
        // 40 rows: 1.95 m of data, driven for 6 m at 10 m/s from u = 1.5 m (before the rows).
        let track = track(beyond, 40);
        let (u0, speed) = (1.5, 10.0);
        let mut sim = Simulation::external(p, u0, track.height_m(u0), 0.0, SamplingPlan::paper(&p));
        let mut t = 0.0;
        let mut k = 0;
        let mut worst: f64 = 0.0;
        while t < 0.6 - 1e-12 {
            // Uneven steps: 0.3 to 7.3 ms, a row every 5 ms.
            let h = (1e-3 * (0.3 + ((k * 37) % 71) as f64 / 10.0)).min(0.6 - t);
            sim.checked_step_on_track(&track, h, speed, Inputs::held(0.0))
                .unwrap();
            t += h;
            k += 1;
            if k % 10 == 0 {
                let x = exact(&p, &track, u0, speed, t);
                let out = sim.outputs(0.0);
                worst = worst.max((out.z2 - x[1]).abs()).max((out.z1 - x[3]).abs());
            }
        }
        // Scale: the road's few centimetres.
        println!("{beyond:?}: worst |z1|, |z2| error over 6 m: {worst:.2e} m");
        assert!(worst < 1e-11, "{beyond:?}: {worst}");
    }
}

#[test]
fn a_standing_wheel_stays_on_its_piece() {
    let p = SuspensionParameters::PAPER;
    let track = track(Beyond::Keep, 10);
    let mut sim = Simulation::external(p, 2.12, track.height_m(2.12), 0.0, SamplingPlan::paper(&p));
    for _ in 0..100 {
        sim.checked_step_on_track(&track, 1e-3, 0.0, Inputs::held(0.0))
            .unwrap();
    }
    let out = sim.outputs(0.0);
    // At rest on the height under it.
    assert!(
        (out.z1 - track.height_m(2.12)).abs() < 1e-15
            && (out.z2 - track.height_m(2.12)).abs() < 1e-15
    );
}
