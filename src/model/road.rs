//! The ISO 8608 road as filtered white noise along the road (docs/DESIGN.md, "The road generator"):
//!
//! ```text
//! dz/dx = -2π n1 z + 2π n0 sqrt(Gq(n0)) w(x),   w = ξ_k / sqrt(2 dx) on cell k
//! ```
//!
//! The noise `ξ_k` is held over cells of length `dx` and comes from a counter-based stream
//! indexed by the cell number, so the road is a pure function of `(seed, position)`; a track at
//! a lateral position `v` beside it takes a noise of its own that shares the long waves with
//! the reference track's ([`LateralNoise`]), a pure function of `(seed, v, position)`. The
//! filter state at the start of each cell is rebuilt from canonical anchors: cell `j S`
//! (block `j`) starts from the value obtained by running the filter from zero over block
//! `j - 1`, where `S` cells span the filter's memory `37 / (2π n1)` (e^-37 is below rounding).
//! Every wheel, whatever its offset, start or step sizes, computes the same numbers.

use super::parameters::RoadParameters;
use rand_chacha::rand_core::{RngCore, SeedableRng};
use rand_chacha::ChaCha12Rng;
use std::f64::consts::TAU;

/// Standard normal numbers `ξ_k` indexed by cell number `k`: four ChaCha12 words at word
/// position `4 k` (two 53-bit uniforms) turned into one normal by Box–Muller. The noise of the
/// reference track (`road.v = 0`), or of a track beside it ([`LateralNoise`]).
#[derive(Debug, Clone)]
pub struct NoiseStream {
    source: NoiseSource,
}

/// (The reference track's stream stays inline: it is every default road's, and read at every
/// cell.)
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone)]
enum NoiseSource {
    Reference(CounterStream),
    Lateral(Box<LateralNoise>),
}

impl NoiseStream {
    /// The reference track's stream of realization `seed`.
    pub fn new(seed: i32) -> Self {
        Self {
            source: NoiseSource::Reference(CounterStream::reference(seed)),
        }
    }

    /// The stream of the track the road's parameters name: the reference track's at
    /// `road.v = 0`, bit for bit; a lateral track's elsewhere.
    pub fn for_road(road: &RoadParameters) -> Self {
        if road.lateral_m == 0.0 {
            return Self::new(road.seed);
        }
        Self {
            source: NoiseSource::Lateral(Box::new(LateralNoise::new(road))),
        }
    }

    /// `ξ_k`, standard normal.
    #[inline]
    pub fn normal(&mut self, cell: i64) -> f64 {
        match &mut self.source {
            NoiseSource::Reference(stream) => stream.normal(cell),
            NoiseSource::Lateral(lateral) => lateral.normal(cell),
        }
    }
}

/// The counter-based normals of one key.
#[derive(Debug, Clone)]
struct CounterStream {
    rng: ChaCha12Rng,
}

impl CounterStream {
    /// The reference track's stream of `seed`, keyed as it always was.
    fn reference(seed: i32) -> Self {
        Self::keyed(seed, b"QuarterCar road\0", 0)
    }

    /// The stream of `seed`, `tag` and `word`.
    fn keyed(seed: i32, tag: &[u8; 16], word: u64) -> Self {
        let mut key = [0u8; 32];
        key[..8].copy_from_slice(&i64::from(seed).to_le_bytes());
        key[8..24].copy_from_slice(tag);
        key[24..].copy_from_slice(&word.to_le_bytes());
        Self {
            rng: ChaCha12Rng::from_seed(key),
        }
    }

    fn normal(&mut self, cell: i64) -> f64 {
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

/// The shape of the lateral tracks' coherence: `|C|² = (1 + a W) / (1 + b W + c W²)` with
/// `W = (n / n_c)²` and `n_c = X_C / (2π · 2 |v|)`, fitted so that `|C|⁴`, the coherence of
/// the tracks at `+v` and `-v`, follows that of a homogeneous isotropic surface whose tracks
/// have the ISO 8608 PSD `∝ 1/(n² + n1²)`: `(X K1(X))²` with `X = 2π n b`, `b` the tracks'
/// distance (Dodds and Robson 1973; the largest difference 0.0082 for `X` from 0.03 to 40).
const COHERENCE_SHAPE: CoherenceShape = CoherenceShape {
    x_c: 0.931_432_18,
    a: 21.921_870_58,
    b: 23.626_125_48,
    c: 11.811_698_15,
};

/// The spacing of the lines across the road whose noises the lateral tracks' own noises are
/// drawn from, m: each track's own noise is `cos θ η_j + sin θ η_{j+1}` between lines `j` and
/// `j + 1` (`θ` a quarter turn across the spacing), so a wheel a few centimetres aside (a rear
/// track a little wider than the front) sees nearly the same road, and the wheels of an axle,
/// on either side of the reference track, none of each other's.
const LANE_LINES_M: f64 = 0.5;

#[derive(Debug, Clone, Copy)]
struct CoherenceShape {
    x_c: f64,
    a: f64,
    b: f64,
    c: f64,
}

/// A second-order recursive filter over cells.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Biquad {
    /// Numerator `b0 + b1 z⁻¹ + b2 z⁻²`.
    numerator: [f64; 3],
    /// Denominator `1 + a1 z⁻¹ + a2 z⁻²`: `[a1, a2]`.
    denominator: [f64; 2],
}

impl Biquad {
    /// The bilinear transform `s = k (1 - z⁻¹) / (1 + z⁻¹)` of the analog filter
    /// `(n0 + n1 s + n2 s²) / (d0 + d1 s + d2 s²)`.
    fn bilinear(analog_numerator: [f64; 3], analog_denominator: [f64; 3], k: f64) -> Self {
        let digital = |[c0, c1, c2]: [f64; 3]| {
            [
                c0 + c1 * k + c2 * k * k,
                2.0 * c0 - 2.0 * c2 * k * k,
                c0 - c1 * k + c2 * k * k,
            ]
        };
        let numerator = digital(analog_numerator);
        let denominator = digital(analog_denominator);
        let scale = denominator[0];
        Self {
            numerator: numerator.map(|c| c / scale),
            denominator: [denominator[1] / scale, denominator[2] / scale],
        }
    }

    /// The largest magnitude of its poles.
    fn pole_radius(&self) -> f64 {
        let [a1, a2] = self.denominator;
        let discriminant = a1 * a1 - 4.0 * a2;
        if discriminant >= 0.0 {
            let root = discriminant.sqrt();
            (0.5 * (-a1 + root)).abs().max((0.5 * (-a1 - root)).abs())
        } else {
            a2.sqrt()
        }
    }
}

/// The noise of a track at a lateral position `v ≠ 0`: `ξ_v = C[ξ_0] + S[η_v]`, recursive filters
/// over cells of the reference track's noise `ξ_0` and of a noise `η_v` of its own (drawn from
/// the seed's lines across the road, [`LANE_LINES_M`]), with `|C|² + |S|² = 1` at every frequency (a power-complementary pair, kept so
/// by the bilinear transform): `ξ_v` is white with unit variance, so the track's PSD is the
/// class's, exactly as the reference track's; the tracks at `0` and `v` share the long waves
/// (coherence `|C|²`), the tracks at `+v` and `-v` share `|C|⁴` (isotropic, see
/// [`COHERENCE_SHAPE`]). The road filter is the reference track's, so a step on it is exact
/// the same way. The filters' values on a block of cells are computed from zero one block
/// before it (the block spans their memory), so `ξ_v` is a pure function of
/// `(seed, v, cell)`.
#[derive(Debug, Clone)]
pub struct LateralNoise {
    reference: CounterStream,
    /// The own noises of the two lines of [`LANE_LINES_M`]'s grid on either side of the track,
    /// and the track's weights on them (`cos θ`, `sin θ`: a unit variance).
    own: [CounterStream; 2],
    own_weights: [f64; 2],
    shared: Biquad,
    own_part: Biquad,
    block_cells: i64,
    /// The block whose values are held, and the values (shared by clones).
    block: Option<(i64, std::sync::Arc<[f64]>)>,
}

impl LateralNoise {
    /// The noise of the track at `road.lateral_m` (not 0) of `road`.
    pub fn new(road: &RoadParameters) -> Self {
        let shape = COHERENCE_SHAPE;
        let dx = road.cell_length_m;
        let distance_m = 2.0 * road.lateral_m.abs();
        // The corner, below the cells' Nyquist frequency (a track a few centimetres aside
        // keeps nearly all of the reference's waves either way).
        let corner_per_m = (shape.x_c / (TAU * distance_m)).min(0.45 / dx);
        let k = 1.0 / (std::f64::consts::PI * corner_per_m * dx).tan();
        let denominator = [1.0, (shape.b + 2.0 * shape.c.sqrt()).sqrt(), shape.c.sqrt()];
        let shared = Biquad::bilinear([1.0, shape.a.sqrt(), 0.0], denominator, k);
        let own_part = Biquad::bilinear(
            [0.0, (shape.b - shape.a).sqrt(), shape.c.sqrt()],
            denominator,
            k,
        );
        let radius = shared.pole_radius().max(own_part.pole_radius());
        // The track's place between two lines of the grid: tracks a few centimetres apart
        // share nearly all of their own noise, tracks a line or more apart none of it.
        let position = road.lateral_m / LANE_LINES_M;
        let lane = position.floor();
        let angle = std::f64::consts::FRAC_PI_2 * (position - lane);
        let line = |index: f64| {
            CounterStream::keyed(road.seed, b"QuarterCar lane\0", (index as i64) as u64)
        };
        // (Saturated, so that the bound in `MAX_BLOCK_CELLS` can be checked before use.)
        let block_cells = ((37.0 / -radius.ln()).ceil().min(1e15) as i64).max(1);
        Self {
            reference: CounterStream::reference(road.seed),
            own: [line(lane), line(lane + 1.0)],
            own_weights: [angle.cos(), angle.sin()],
            shared,
            own_part,
            block_cells,
            block: None,
        }
    }

    /// The most cells a block may hold (its values are kept, 8 bytes a cell, and computed
    /// from two blocks of noise): a track up to about 260 m aside at `road.dx` = 0.1 m.
    pub const MAX_BLOCK_CELLS: i64 = 1_000_000;

    /// The cells of one block: the filters' memory (`e^-37`), in cells.
    pub fn block_cells(&self) -> i64 {
        self.block_cells
    }

    /// `ξ_v` of cell `cell`.
    pub fn normal(&mut self, cell: i64) -> f64 {
        let block = cell.div_euclid(self.block_cells);
        let at = (cell - block * self.block_cells) as usize;
        match &self.block {
            Some((held, values)) if *held == block => values[at],
            _ => {
                let values = self.block_values(block);
                let value = values[at];
                self.block = Some((block, values));
                value
            }
        }
    }

    /// The values of block `block`, the filters run from zero over the block before it.
    fn block_values(&mut self, block: i64) -> std::sync::Arc<[f64]> {
        let start = block * self.block_cells;
        let (mut shared, mut own) = ([0.0; 4], [0.0; 4]);
        let mut values = Vec::with_capacity(self.block_cells as usize);
        for k in start - self.block_cells..start + self.block_cells {
            let value = filtered(&self.shared, &mut shared, self.reference.normal(k))
                + filtered(
                    &self.own_part,
                    &mut own,
                    self.own_weights[0] * self.own[0].normal(k)
                        + self.own_weights[1] * self.own[1].normal(k),
                );
            if k >= start {
                values.push(value);
            }
        }
        values.into()
    }
}

/// One step of `filter` on `input`, its past inputs and outputs in `memory`
/// (`[x₋₁, x₋₂, y₋₁, y₋₂]`).
#[inline]
fn filtered(filter: &Biquad, memory: &mut [f64; 4], input: f64) -> f64 {
    let [b0, b1, b2] = filter.numerator;
    let [a1, a2] = filter.denominator;
    let output = b0 * input + b1 * memory[0] + b2 * memory[1] - a1 * memory[2] - a2 * memory[3];
    *memory = [input, memory[0], output, memory[2]];
    output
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
        let mut noise = NoiseStream::for_road(&profile.parameters);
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

    /// Back to saved values at `cell`, keeping this walker's noise stream (a lateral track's
    /// holds the filtered block it last read, which a stream made anew would compute again).
    pub fn move_to(&mut self, cell: i64, z_start_m: f64, xi: f64, shadow_m: f64) {
        self.cell = cell;
        self.z_start_m = z_start_m;
        self.xi = xi;
        self.shadow_m = shadow_m;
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

#[cfg(test)]
mod tests {
    use super::*;

    /// `filter`'s response at `theta` rad per cell: `(re, im)`.
    fn response(filter: &Biquad, theta: f64) -> (f64, f64) {
        let z = |k: f64| ((k * theta).cos(), -(k * theta).sin());
        let sum = |c: [f64; 3]| {
            (0..3).fold((0.0, 0.0), |(re, im), k| {
                let (zr, zi) = z(k as f64);
                (re + c[k] * zr, im + c[k] * zi)
            })
        };
        let (nr, ni) = sum(filter.numerator);
        let (dr, di) = sum([1.0, filter.denominator[0], filter.denominator[1]]);
        let d2 = dr * dr + di * di;
        ((nr * dr + ni * di) / d2, (ni * dr - nr * di) / d2)
    }

    #[test]
    fn the_lateral_filters_are_power_complementary_and_follow_their_shape() {
        let road = RoadParameters {
            lateral_m: 0.66,
            ..RoadParameters::PAPER
        };
        let noise = LateralNoise::new(&road);
        let shape = COHERENCE_SHAPE;
        let dx = road.cell_length_m;
        let corner = shape.x_c / (TAU * 1.32);
        for n in [0.011, 0.05, 0.1, 0.2, 0.5, 1.0, 2.83] {
            let theta = TAU * n * dx;
            let (cr, ci) = response(&noise.shared, theta);
            let (sr, si) = response(&noise.own_part, theta);
            let shared = cr * cr + ci * ci;
            let own = sr * sr + si * si;
            assert!(
                (shared + own - 1.0).abs() < 1e-12,
                "n = {n}: {}",
                shared + own
            );
            // The analog shape at the prewarped frequency.
            let w = ((std::f64::consts::PI * n * dx).tan()
                / (std::f64::consts::PI * corner * dx).tan())
            .powi(2);
            let expected = (1.0 + shape.a * w) / (1.0 + shape.b * w + shape.c * w * w);
            assert!(
                (shared - expected).abs() < 1e-12,
                "n = {n}: {shared} against {expected}"
            );
        }
        assert!(noise.block_cells > 100 && noise.block_cells < 100_000);
    }
}
