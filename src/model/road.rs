//! The ISO 8608 road as filtered white noise along the road (docs/DESIGN.md, "The road generator"):
//!
//! ```text
//! dz/dx = -2π n1 z + 2π n0 sqrt(Gq(n0)) w(x),   w = ξ_k / sqrt(2 dx) on cell k
//! ```
//!
//! The noise `ξ_k` is held over cells of length `dx` and comes from a counter-based stream
//! indexed by the cell number, so the road is a pure function of `(seed, position)`. The
//! filter state at the start of each cell is rebuilt from canonical anchors: cell `j S`
//! (block `j`) starts from the value obtained by running the filter from zero over block
//! `j - 1`, where `S` cells span the filter's memory `37 / (2π n1)` (e^-37 is below rounding).
//! Every wheel, whatever its offset, start or step sizes, computes the same numbers.

use super::parameters::RoadParameters;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha12Rng;
use std::f64::consts::TAU;

/// Standard normal numbers `ξ_k` indexed by cell number `k`: four ChaCha12 words at word
/// position `4 k` (two 53-bit uniforms) turned into one normal by Box–Muller.
#[derive(Debug, Clone)]
pub struct NoiseStream {
    rng: ChaCha12Rng,
}

impl NoiseStream {
    /// The stream of realization `seed`.
    pub fn new(seed: i32) -> Self {
        let mut key = [0u8; 32];
        key[..8].copy_from_slice(&i64::from(seed).to_le_bytes());
        key[8..24].copy_from_slice(b"QuarterCar road\0");
        Self {
            rng: ChaCha12Rng::from_seed(key),
        }
    }

    /// `ξ_k`, standard normal.
    pub fn normal(&mut self, cell: i64) -> f64 {
        let position = u128::from(cell as u64) * 4;
        if self.rng.get_word_pos() != position {
            self.rng.set_word_pos(position);
        }
        // Uniforms in (0, 1] and [0, 1) with 53 bits.
        let scale = 1.0 / (1u64 << 53) as f64;
        let u1 = ((self.rng.next_u64() >> 11) + 1) as f64 * scale;
        let u2 = (self.rng.next_u64() >> 11) as f64 * scale;
        (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
    }
}

/// The constants of the road filter for one parameter set.
#[derive(Debug, Clone, PartialEq)]
pub struct RoadProfile {
    /// The road parameters.
    pub parameters: RoadParameters,
    /// Spatial decay rate `2π n1`, 1/m.
    pub decay_per_m: f64,
    /// Gain from `ξ` to `dz/dx`: `2π n0 sqrt(Gq) / sqrt(2 dx)`, m/m.
    pub noise_gain: f64,
    /// Decay over one cell, `e^{-2π n1 dx}`.
    pub cell_decay: f64,
    /// Response at the end of a cell to `ξ = 1` over it, m.
    pub cell_gain_m: f64,
    /// Cells per anchor block, spanning the filter's memory.
    pub block_cells: i64,
}

impl RoadProfile {
    /// The filter of a (validated) parameter set.
    pub fn new(parameters: RoadParameters) -> Self {
        let decay_per_m = TAU * parameters.cutoff_frequency_per_m;
        let dx = parameters.cell_length_m;
        let noise_gain = TAU * parameters.reference_frequency_per_m * parameters.gq_m3().sqrt()
            / (2.0 * dx).sqrt();
        let cell_decay = (-decay_per_m * dx).exp();
        let cell_gain_m = -(-decay_per_m * dx).exp_m1() * noise_gain / decay_per_m;
        let block_cells = ((37.0 / (decay_per_m * dx)).ceil() as i64).max(1);
        Self {
            parameters,
            decay_per_m,
            noise_gain,
            cell_decay,
            cell_gain_m,
            block_cells,
        }
    }

    /// Road displacement `s` metres into a cell that starts at `z_start` with noise `xi`, m.
    pub fn value_in_cell(&self, z_start_m: f64, xi: f64, s_m: f64) -> f64 {
        let rise = -(-self.decay_per_m * s_m).exp_m1();
        (1.0 - rise) * z_start_m + rise * self.noise_gain / self.decay_per_m * xi
    }

    /// The cell that holds `position_m` and how far into it the position is.
    pub fn locate(&self, position_m: f64) -> (i64, f64) {
        let dx = self.parameters.cell_length_m;
        let cell = (position_m / dx).floor();
        let s = (position_m - cell * dx).clamp(0.0, dx);
        (cell as i64, s)
    }

    /// The generated road displacement (without the bump) at a position, m: a pure function
    /// of the seed and the position.
    pub fn displacement_at(&self, position_m: f64) -> f64 {
        let (cell, s) = self.locate(position_m);
        let walker = RoadWalker::at_cell(self, cell);
        self.value_in_cell(walker.z_start_m, walker.xi, s)
    }
}

/// Walks the road cell by cell: the filter state at the start of the current cell, its noise,
/// and the shadow filter that becomes the next block's canonical anchor.
#[derive(Debug, Clone)]
pub struct RoadWalker {
    /// The current cell number `k` (cell `k` spans `[k dx, (k + 1) dx)`).
    pub cell: i64,
    /// Road displacement at the start of the cell, m.
    pub z_start_m: f64,
    /// `ξ_k`, the noise held over the cell.
    pub xi: f64,
    /// The filter run from zero since the start of the current block.
    shadow_m: f64,
    noise: NoiseStream,
}

impl RoadWalker {
    /// The walker at cell `cell`, rebuilt from its block's canonical anchor (at most two
    /// blocks of noise).
    pub fn at_cell(profile: &RoadProfile, cell: i64) -> Self {
        let mut noise = NoiseStream::new(profile.parameters.seed);
        let block_start = cell.div_euclid(profile.block_cells) * profile.block_cells;
        let (decay, gain) = (profile.cell_decay, profile.cell_gain_m);
        let mut z = 0.0;
        for k in block_start - profile.block_cells..block_start {
            z = decay * z + gain * noise.normal(k);
        }
        let mut shadow = 0.0;
        for k in block_start..cell {
            let xi = noise.normal(k);
            z = decay * z + gain * xi;
            shadow = decay * shadow + gain * xi;
        }
        let xi = noise.normal(cell);
        Self {
            cell,
            z_start_m: z,
            xi,
            shadow_m: shadow,
            noise,
        }
    }

    /// The filter run from zero since the start of the current block (saved with a state).
    pub fn shadow_m(&self) -> f64 {
        self.shadow_m
    }

    /// A walker restored from saved values at `cell` (the noise stream seeks to it).
    pub fn restore(
        profile: &RoadProfile,
        cell: i64,
        z_start_m: f64,
        xi: f64,
        shadow_m: f64,
    ) -> Self {
        Self {
            cell,
            z_start_m,
            xi,
            shadow_m,
            noise: NoiseStream::new(profile.parameters.seed),
        }
    }

    /// Moves to the next cell.
    pub fn advance(&mut self, profile: &RoadProfile) {
        let (decay, gain) = (profile.cell_decay, profile.cell_gain_m);
        let z_end = decay * self.z_start_m + gain * self.xi;
        let shadow_end = decay * self.shadow_m + gain * self.xi;
        self.cell += 1;
        if self.cell.rem_euclid(profile.block_cells) == 0 {
            // The canonical anchor: the same operations as the rebuild in `at_cell`.
            self.z_start_m = shadow_end;
            self.shadow_m = 0.0;
        } else {
            self.z_start_m = z_end;
            self.shadow_m = shadow_end;
        }
        self.xi = self.noise.normal(self.cell);
    }
}
