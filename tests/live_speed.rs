//! A speed changed every step on the generated road: the step from the speed-independent
//! plant and its resolvent (src/model/simulation/plant.rs) against the matrix exponential of
//! every speed, over cell crossings and the bump, for uneven steps.

use quartercar::model::{
    BumpParameters, Inputs, Ramp, RoadParameters, SamplingPlan, Simulation, SuspensionParameters,
    Track,
};
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A uniform number in `[lo, hi)`.
fn uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    lo + (hi - lo) * (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

/// The layouts: plain, ported by an actuator force, ported by an external body.
#[derive(Clone, Copy, PartialEq)]
enum Coupled {
    Plain,
    Actuator,
    ExternalBody,
}

fn run(live: bool, seed: u64, steps: &[f64]) -> Vec<[f64; 11]> {
    run_coupled(live, seed, steps, Coupled::Plain)
}

fn run_coupled(live: bool, seed: u64, steps: &[f64], coupled: Coupled) -> Vec<[f64; 11]> {
    let suspension = SuspensionParameters::PAPER;
    let track = Track::Generated {
        road: RoadParameters::PAPER,
        bump: BumpParameters::PAPER,
        external_body: coupled == Coupled::ExternalBody,
    };
    let mut sim = Simulation::new(suspension, track, 0.0, SamplingPlan::paper(&suspension));
    sim.set_live_speed(live);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut rows = Vec::new();
    for _ in 0..2500 {
        let h = steps[(rng.next_u64() % steps.len() as u64) as usize];
        let speed = uniform(&mut rng, 5.0, 35.0);
        let mut inputs = Inputs::held(0.0);
        if coupled != Coupled::Plain {
            inputs.actuator_force_n = Ramp {
                value: uniform(&mut rng, -300.0, 300.0),
                rate: uniform(&mut rng, -1e4, 1e4),
                acceleration: uniform(&mut rng, -1e6, 1e6),
            };
        }
        if coupled == Coupled::ExternalBody {
            inputs.top_velocity_m_per_s = Ramp {
                value: uniform(&mut rng, -0.2, 0.2),
                rate: uniform(&mut rng, -5.0, 5.0),
                acceleration: uniform(&mut rng, -100.0, 100.0),
            };
        }
        sim.step(h, speed, inputs);
        let o = sim.outputs(0.0);
        let stats = sim.statistics();
        // The statistics read the samples that fall inside the steps.
        rows.push([
            stats.body_acceleration.rms(),
            stats.tire_dynamic_load.rms(),
            stats.weighted_rms(),
            stats.suspension_deflection.max_abs(),
            o.z1,
            o.z2,
            o.v1,
            o.v2,
            o.road_displacement,
            o.body_acceleration,
            o.weighted_acceleration,
        ]);
    }
    rows
}

#[test]
fn live_speed_steps_equal_the_exponential_of_every_speed() {
    // Scales: the statistics' units, displacements 1 cm, velocities 0.1 m/s, accelerations 1 m/s².
    let scale = [1.0, 1000.0, 1.0, 0.01, 0.01, 0.01, 0.1, 0.1, 0.01, 1.0, 1.0];
    // One step length (the plant's tables then serve every step), and uneven ones (samples
    // inside steps, new tables).
    for (seed, steps) in [(1, &[0.001][..]), (2, &[0.001, 0.002, 0.0007][..])] {
        let (live, exponential) = (run(true, seed, steps), run(false, seed, steps));
        let mut worst = 0.0f64;
        for (a, b) in live.iter().zip(&exponential) {
            for k in 0..11 {
                worst = worst.max((a[k] - b[k]).abs() / scale[k]);
            }
        }
        println!(
            "seed {seed}: the live speed {worst:e} of scale from the exponential of every speed"
        );
        // Measured up to 2.8e-13.
        assert!(worst <= 3e-12, "seed {seed}: {worst:e} of scale");
        // The run went over the bump (20 m to 30 m) and many cells.
        assert!(live.iter().any(|r| r[8] > 0.004));
    }
}

#[test]
fn live_speed_steps_with_the_ports_equal_the_exponential_of_every_speed() {
    // An actuator force ramped over each step (the ported layout), and an external body whose
    // top mount moves with its ramped velocity.
    let scale = [1.0, 1000.0, 1.0, 0.01, 0.01, 0.01, 0.1, 0.1, 0.01, 1.0, 1.0];
    for coupled in [Coupled::Actuator, Coupled::ExternalBody] {
        let steps = [0.001];
        let (live, exponential) = (
            run_coupled(true, 3, &steps, coupled),
            run_coupled(false, 3, &steps, coupled),
        );
        let mut worst = 0.0f64;
        for (a, b) in live.iter().zip(&exponential) {
            for k in 0..11 {
                worst = worst.max((a[k] - b[k]).abs() / scale[k]);
            }
        }
        println!(
            "with the ports: the live speed {worst:e} of scale from the exponential of every speed"
        );
        // Measured up to 2.9e-13.
        assert!(worst <= 3e-12, "{worst:e} of scale");
    }
}
