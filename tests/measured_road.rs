//! A quarter car on a measured track (`Track::Measured`) against the exact
//! solution of the paper's linear quarter car to the piecewise-linear road, integrated here on
//! its own: the state `[x, zg, zg']` of the suspension with the road's ramp, the matrix
//! exponential over each stretch between rows (nalgebra), a jump where a repeated track's period
//! ends.

use nalgebra::{SMatrix, SVector};
use quartercar::model::track::{Beyond, TrackProfile};
use quartercar::model::{Inputs, SamplingPlan, Simulation, SuspensionParameters, Track};
use std::sync::Arc;

/// A quarter car at rest on `track` at `u0_m`.
fn on_track(p: &SuspensionParameters, track: &TrackProfile, u0_m: f64) -> Simulation {
    let track = Track::Measured {
        profile: Arc::new(track.clone()),
        offset_m: u0_m,
        external_body: false,
    };
    Simulation::new(*p, track, 0.0, SamplingPlan::paper(p))
}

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

/// The exact state after driving `duration_s` at `speed` from `x` at `u_m`, stretch by
/// stretch between the rows, and where the wheel is then.
fn exact_step(
    p: &SuspensionParameters,
    track: &TrackProfile,
    (mut x, mut u): (SVector<f64, 4>, f64),
    speed: f64,
    duration_s: f64,
) -> (SVector<f64, 4>, f64) {
    let end_u = u + speed * duration_s;
    if speed == 0.0 {
        let piece = track.piece_from(u);
        return (exact_piece(p, x, piece.start_height_m, 0.0, duration_s), u);
    }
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
    (x, end_u)
}

/// At rest at the road's height at `u0_m`.
fn rest(track: &TrackProfile, u0_m: f64) -> (SVector<f64, 4>, f64) {
    let z0 = track.height_m(u0_m);
    (SVector::<f64, 4>::new(0.0, z0, 0.0, z0), u0_m)
}

#[test]
fn a_step_on_a_measured_track_is_the_exact_response_to_its_piecewise_linear_road() {
    let p = SuspensionParameters::PAPER;
    for beyond in [Beyond::Keep, Beyond::Repeat, Beyond::Reflect, Beyond::Zero] {
        // 40 rows: 1.95 m of data, driven for 6 m at 10 m/s from u = 1.5 m (before the rows).
        let track = track(beyond, 40);
        let (u0, speed) = (1.5, 10.0);
        let mut sim = on_track(&p, &track, u0);
        let mut reference = rest(&track, u0);
        let mut t = 0.0;
        let mut k = 0;
        let mut worst: f64 = 0.0;
        while t < 0.6 - 1e-12 {
            // Uneven steps: 0.3 to 7.3 ms, a row every 5 ms.
            let h = (1e-3 * (0.3 + ((k * 37) % 71) as f64 / 10.0)).min(0.6 - t);
            sim.checked_step(h, speed, Inputs::held(0.0)).unwrap();
            reference = exact_step(&p, &track, reference, speed, h);
            t += h;
            k += 1;
            if k % 10 == 0 {
                let x = reference.0;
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
fn at_a_speed_changed_every_step_each_step_is_exact_at_its_speed() {
    let p = SuspensionParameters::PAPER;
    let track = track(Beyond::Repeat, 40);
    let mut sim = on_track(&p, &track, 2.3);
    let mut reference = rest(&track, 2.3);
    let mut worst: f64 = 0.0;
    for k in 0..400 {
        // 2 to 25 m/s, a new speed every step (the live plant's path), 1 to 3 ms steps.
        let speed = 2.0 + 23.0 * (((k * 53) % 97) as f64 / 96.0);
        let h = 1e-3 * (1.0 + ((k * 29) % 21) as f64 / 10.0);
        sim.checked_step(h, speed, Inputs::held(0.0)).unwrap();
        reference = exact_step(&p, &track, reference, speed, h);
        let out = sim.outputs(0.0);
        worst = worst
            .max((out.z2 - reference.0[1]).abs())
            .max((out.z1 - reference.0[3]).abs());
        assert!((out.road_position - reference.1).abs() < 1e-12);
        assert!((out.road_displacement - track.height_m(reference.1)).abs() < 1e-12);
    }
    println!("changing speed: worst |z1|, |z2| error: {worst:.2e} m");
    assert!(worst < 1e-11, "{worst}");
}

#[test]
fn a_standing_wheel_stays_on_its_piece() {
    let p = SuspensionParameters::PAPER;
    let track = track(Beyond::Keep, 10);
    let mut sim = on_track(&p, &track, 2.12);
    for _ in 0..100 {
        sim.checked_step(1e-3, 0.0, Inputs::held(0.0)).unwrap();
    }
    let out = sim.outputs(0.0);
    // At rest on the height under it.
    assert!(
        (out.z1 - track.height_m(2.12)).abs() < 1e-15
            && (out.z2 - track.height_m(2.12)).abs() < 1e-15
    );
}

/// Model Exchange's quarter car on a measured track, moved by hand as a solver would: the wheel
/// set to `u_m` (the suspension at rest where it starts), an event, the indicator of the rows.
mod model_exchange {
    use super::*;
    use quartercar::model::codec::{Reader, Writer};
    use quartercar::model::simulation::continuous::{
        ContinuousInputs, ContinuousQuarterCar, ContinuousRoad, CONTINUOUS_STATES,
        EVENT_INDICATORS, ROAD_POSITION,
    };
    use quartercar::model::Coupling;

    fn integrated(track: &TrackProfile, u0_m: f64) -> ContinuousQuarterCar {
        let p = SuspensionParameters::PAPER;
        ContinuousQuarterCar::new(
            p,
            ContinuousRoad::Measured(Arc::new(track.clone())),
            u0_m,
            Coupling::default(),
            0.0,
            SamplingPlan::paper(&p),
        )
    }

    fn moved_to(model: &mut ContinuousQuarterCar, u_m: f64) {
        let mut x: [f64; CONTINUOUS_STATES] = *model.states();
        x[ROAD_POSITION] = u_m;
        model.set_states(&x);
    }

    #[test]
    fn each_row_is_an_event_and_the_road_between_rows_is_the_tracks() {
        let track = track(Beyond::Repeat, 40);
        let mut model = integrated(&track, 2.01);
        let inputs = ContinuousInputs {
            speed_m_per_s: 10.0,
            ..ContinuousInputs::default()
        };
        let mut indicators = [0.0; EVENT_INDICATORS];
        let mut rows = 0;
        // Across 3 periods of the track, 7 mm at a time (rows 5 cm apart): an event wherever
        // the rows' indicator crossed zero, as a solver would locate it.
        for k in 1..1200 {
            let u = 2.01 + 0.007 * k as f64;
            moved_to(&mut model, u);
            model.event_indicators(&inputs, &mut indicators);
            if indicators[0] >= 0.0 {
                rows += model.event(&inputs).rows_passed;
            }
            let zg = model.road_displacement(&inputs);
            assert!((zg - track.height_m(u)).abs() < 1e-12, "at u = {u}: {zg}");
        }
        // The rows 5 cm apart from u = 2 m, passed between 2.01 m and the last place.
        let last_u: f64 = 2.01 + 0.007 * 1199.0;
        assert_eq!(rows, ((last_u - 2.0) / 0.05).floor() as u32);
    }

    #[test]
    fn a_saved_state_reads_back_and_is_refused_on_another_track() {
        let track_a = track(Beyond::Keep, 40);
        let mut model = integrated(&track_a, 2.3);
        let inputs = ContinuousInputs::default();
        moved_to(&mut model, 2.43);
        model.event(&inputs);
        let mut w = Writer::default();
        model.encode(&mut w);
        let mut again = integrated(&track_a, 2.3);
        again.decode(&mut Reader::new(&w.bytes)).unwrap();
        assert_eq!(again.states(), model.states());
        assert_eq!(
            again.road_displacement(&inputs),
            model.road_displacement(&inputs)
        );
        let other = TrackProfile::new(2.0, 0.05, vec![0.01; 40], Beyond::Keep, 0.0).unwrap();
        let e = integrated(&other, 2.3)
            .decode(&mut Reader::new(&w.bytes))
            .unwrap_err();
        assert!(e.contains("another measured road"), "{e}");
    }
}
