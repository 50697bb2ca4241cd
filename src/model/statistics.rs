//! Running statistics in constant memory, sampled on the FMU's own time grid: the paper's
//! mean, standard deviation and maximum of absolute values, the RMS, the ISO 2631-1 weighted
//! RMS and vibration dose value, and counts of tire lift-off and travel-limit hits.

use super::codec::{Reader, Writer};
use super::comfort::comfort_class;

/// Mean, standard deviation (n - 1) and maximum of `|x|`, and the RMS of `x` (Welford).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RunningStatistics {
    count: u64,
    mean_abs: f64,
    sum_squared_deviation_abs: f64,
    max_abs: f64,
    mean_square: f64,
}

impl RunningStatistics {
    /// Takes one sample.
    pub fn push(&mut self, x: f64) {
        self.push_counted(x, 1.0 / (self.count + 1) as f64);
    }

    /// Takes one sample, given `1 / n` for the count `n` it makes (one division shared by
    /// statistics that count together).
    fn push_counted(&mut self, x: f64, reciprocal_count: f64) {
        self.count += 1;
        let magnitude = x.abs();
        let delta = magnitude - self.mean_abs;
        self.mean_abs += delta * reciprocal_count;
        self.sum_squared_deviation_abs += delta * (magnitude - self.mean_abs);
        self.max_abs = self.max_abs.max(magnitude);
        self.mean_square += (x * x - self.mean_square) * reciprocal_count;
    }

    fn is_finite(&self) -> bool {
        [
            self.mean_abs,
            self.sum_squared_deviation_abs,
            self.max_abs,
            self.mean_square,
        ]
        .iter()
        .all(|v| v.is_finite())
    }

    fn encode(&self, w: &mut Writer) {
        w.u64(self.count);
        w.f64s(&[
            self.mean_abs,
            self.sum_squared_deviation_abs,
            self.max_abs,
            self.mean_square,
        ]);
    }

    fn decode(r: &mut Reader) -> Result<Self, String> {
        let decoded = Self {
            count: r.u64("a sample count")?,
            mean_abs: r.finite("a mean")?,
            sum_squared_deviation_abs: r.finite("a sum of squares")?,
            max_abs: r.finite("a maximum")?,
            mean_square: r.finite("a mean square")?,
        };
        decoded.consistent()?;
        Ok(decoded)
    }

    /// What running statistics of absolute values always satisfy (up to rounding): nothing
    /// negative, nothing before the first sample, a mean and a mean square within the
    /// maximum. A saved state that breaks this is corrupt, checksum or not.
    fn consistent(&self) -> Result<(), String> {
        let slack = 1.0 + 1e-9;
        let fields = [
            self.mean_abs,
            self.sum_squared_deviation_abs,
            self.max_abs,
            self.mean_square,
        ];
        let problem = if fields.iter().any(|&x| x < 0.0) {
            Some("a negative mean, sum of squares, maximum or mean square")
        } else if self.count == 0 && fields.iter().any(|&x| x != 0.0) {
            Some("values before the first sample")
        } else if self.mean_abs > self.max_abs * slack {
            Some("a mean above the maximum")
        } else if self.mean_square > self.max_abs * self.max_abs * slack {
            Some("a mean square above the square of the maximum")
        } else {
            None
        };
        match problem {
            Some(problem) => Err(format!(
                "the state's statistics are inconsistent ({problem}: count {}, mean {}, sum of squares {}, max {}, mean square {})",
                self.count, self.mean_abs, self.sum_squared_deviation_abs, self.max_abs, self.mean_square
            )),
            None => Ok(()),
        }
    }

    /// Number of samples.
    pub fn count(&self) -> u64 {
        self.count
    }

    /// Mean of `|x|` (0 before any sample).
    pub fn mean_abs(&self) -> f64 {
        self.mean_abs
    }

    /// Sample standard deviation of `|x|` with n - 1 (MATLAB's `std`; 0 below two samples).
    pub fn std_abs(&self) -> f64 {
        if self.count < 2 {
            0.0
        } else {
            (self.sum_squared_deviation_abs / (self.count - 1) as f64)
                .max(0.0)
                .sqrt()
        }
    }

    /// Maximum of `|x|`.
    pub fn max_abs(&self) -> f64 {
        self.max_abs
    }

    /// RMS of `x`.
    pub fn rms(&self) -> f64 {
        self.mean_square.max(0.0).sqrt()
    }
}

/// Where the statistics are sampled and what counts as a limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SamplingPlan {
    /// Time of sample 0, s.
    pub start_s: f64,
    /// Time between samples, s (> 0).
    pub interval_s: f64,
    /// Static tire load, N: lift-off when the dynamic load exceeds it.
    pub static_load_n: f64,
    /// Suspension travel limit in compression (`z1 - z2`), m.
    pub travel_limit_m: f64,
    /// Suspension travel limit in rebound (`z2 - z1`), m.
    pub rebound_limit_m: f64,
    /// Whether a bump stop and a rebound stop act at those limits: their engagements are then
    /// located events, counted where they happen, not at samples.
    pub stops: [bool; 2],
    /// Whether the sprung mass is this FMU's (false with an external body: the body's
    /// statistics then read 0).
    pub body_outputs: bool,
    /// Whether the tire is unilateral: its lift-offs are then located events, counted where
    /// they happen, not at samples.
    pub unilateral_tire: bool,
}

impl SamplingPlan {
    /// The time of sample `index`, s.
    #[inline]
    pub fn sample_time_s(&self, index: u64) -> f64 {
        self.start_s + index as f64 * self.interval_s
    }

    /// The paper's sampling (every 0.005 s from 0) with the suspension's travel limits.
    pub fn paper(suspension: &super::parameters::SuspensionParameters) -> Self {
        Self {
            start_s: 0.0,
            interval_s: 0.005,
            static_load_n: suspension.static_tire_load_n(),
            travel_limit_m: suspension.stops.compression_clearance_m,
            rebound_limit_m: suspension.stops.rebound_clearance_m,
            stops: [suspension.has_bump_stop(), suspension.has_rebound_stop()],
            body_outputs: true,
            unilateral_tire: suspension.unilateral_tire,
        }
    }
}

/// What one sample saw.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    /// Body acceleration, m/s².
    pub body_acceleration: f64,
    /// Suspension deflection, m.
    pub suspension_deflection: f64,
    /// Tire dynamic load, N.
    pub tire_dynamic_load: f64,
    /// Wk-weighted body acceleration, m/s².
    pub weighted_acceleration: f64,
}

/// What one call saw beyond what the model promises (the events the model handles are not
/// here: they are the journal's), the first of each kind with its time.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Events {
    /// When the linear tire (`tire.contact` = 2) first pulled the wheel down in the call: its
    /// dynamic load above the static load at a sample, s.
    pub first_tire_pull_s: Option<f64>,
    /// When the suspension first travelled past a limit on a side without a stop in the
    /// call, at a sample, s.
    pub first_overtravel_s: Option<f64>,
}

impl Events {
    /// Both calls' events, the earlier of each kind.
    pub fn or(self, later: Events) -> Events {
        Events {
            first_tire_pull_s: self.first_tire_pull_s.or(later.first_tire_pull_s),
            first_overtravel_s: self.first_overtravel_s.or(later.first_overtravel_s),
        }
    }
}

/// The warnings a sample began (each an episode's first sample).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
#[must_use]
pub struct SampleWarnings {
    /// The linear tire's dynamic load passed the static load.
    pub tire_pulls: bool,
    /// The deflection passed a limit on a side without a stop.
    pub beyond_travel: bool,
}

/// Everything the statistics outputs report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Statistics {
    /// The plan.
    pub plan: SamplingPlan,
    next_index: u64,
    /// `plan.start_s + next_index · plan.interval_s`, kept with the index.
    next_time_s: f64,
    /// Body acceleration statistics.
    pub body_acceleration: RunningStatistics,
    /// Suspension deflection statistics.
    pub suspension_deflection: RunningStatistics,
    /// Tire dynamic load statistics.
    pub tire_dynamic_load: RunningStatistics,
    /// Weighted acceleration statistics (its RMS is aw).
    pub weighted_acceleration: RunningStatistics,
    /// `Σ aw⁴ Δt`, m⁴/s⁷.
    pub fourth_power_dose: f64,
    /// Lift-off episodes: flights of a unilateral tire, or with the linear tire episodes of a
    /// negative contact force begun at a sample.
    pub lift_off_count: i32,
    /// Time the unilateral tire spent in flight, s.
    pub flight_time_s: f64,
    /// Travel-limit hits: engagements of a stop, and on a side without one episodes beyond
    /// its limit begun at a sample.
    pub limit_hits: i32,
    lifted: bool,
    beyond_limit: bool,
}

impl Statistics {
    /// No samples yet; sample 0 is due at `plan.start_s`.
    pub fn new(plan: SamplingPlan) -> Self {
        Self {
            plan,
            next_index: 0,
            next_time_s: plan.start_s,
            body_acceleration: RunningStatistics::default(),
            suspension_deflection: RunningStatistics::default(),
            tire_dynamic_load: RunningStatistics::default(),
            weighted_acceleration: RunningStatistics::default(),
            fourth_power_dose: 0.0,
            lift_off_count: 0,
            flight_time_s: 0.0,
            limit_hits: 0,
            lifted: false,
            beyond_limit: false,
        }
    }

    /// Skips the samples due before `time_s` (a run that starts after `stats.start`).
    pub fn skip_before(&mut self, time_s: f64) {
        let tolerance = self.tolerance_s();
        if self.next_time_s() < time_s - tolerance {
            let behind = ((time_s - tolerance - self.plan.start_s) / self.plan.interval_s).ceil();
            self.set_next_index(behind.max(0.0) as u64);
        }
    }

    /// When the next sample is due, s.
    #[inline]
    pub fn next_time_s(&self) -> f64 {
        self.next_time_s
    }

    /// The index of the next sample on the grid (0 before the first).
    pub fn next_index(&self) -> u64 {
        self.next_index
    }

    fn set_next_index(&mut self, index: u64) {
        self.next_index = index;
        self.next_time_s = self.plan.sample_time_s(index);
    }

    /// Times closer than this count as equal.
    pub fn tolerance_s(&self) -> f64 {
        1e-9 * self.plan.interval_s
    }

    /// Takes the sample due now; returns the warnings it began (also noted in `events`).
    pub fn take(&mut self, sample: Sample, events: &mut Events) -> SampleWarnings {
        let time = self.next_time_s();
        self.set_next_index(self.next_index + 1);
        // The four statistics always hold the same number of samples.
        let reciprocal_count = 1.0 / (self.body_acceleration.count + 1) as f64;
        self.body_acceleration
            .push_counted(sample.body_acceleration, reciprocal_count);
        self.suspension_deflection
            .push_counted(sample.suspension_deflection, reciprocal_count);
        self.tire_dynamic_load
            .push_counted(sample.tire_dynamic_load, reciprocal_count);
        self.weighted_acceleration
            .push_counted(sample.weighted_acceleration, reciprocal_count);
        self.fourth_power_dose += sample.weighted_acceleration.powi(4) * self.plan.interval_s;
        let lifted =
            !self.plan.unilateral_tire && sample.tire_dynamic_load > self.plan.static_load_n;
        let mut warnings = SampleWarnings::default();
        if lifted && !self.lifted {
            events.first_tire_pull_s.get_or_insert(time);
            warnings.tire_pulls = true;
            self.lift_off_count = self.lift_off_count.saturating_add(1);
        }
        self.lifted = lifted;
        let deflection = sample.suspension_deflection;
        let [bump_stop, rebound_stop] = self.plan.stops;
        let beyond = (!bump_stop && deflection < -self.plan.travel_limit_m)
            || (!rebound_stop && deflection > self.plan.rebound_limit_m);
        if beyond && !self.beyond_limit {
            events.first_overtravel_s.get_or_insert(time);
            warnings.beyond_travel = true;
            self.limit_hits = self.limit_hits.saturating_add(1);
        }
        self.beyond_limit = beyond;
        warnings
    }

    /// Counts `lift_offs` flights of the unilateral tire and `flight_s` seconds in flight
    /// (events the model handles: no warning).
    pub fn record_flights(&mut self, lift_offs: u32, flight_s: f64) {
        if lift_offs > 0 {
            let added = i32::try_from(lift_offs).unwrap_or(i32::MAX);
            self.lift_off_count = self.lift_off_count.saturating_add(added);
        }
        self.flight_time_s += flight_s;
    }

    /// Counts `hits` engagements of a stop (events the model handles: no warning).
    pub fn record_stop_hits(&mut self, hits: u32) {
        if hits > 0 {
            let added = i32::try_from(hits).unwrap_or(i32::MAX);
            self.limit_hits = self.limit_hits.saturating_add(added);
        }
    }

    /// Writes everything but the plan (which follows from the parameters).
    pub fn encode(&self, w: &mut Writer) {
        w.u64(self.next_index);
        for s in [
            &self.body_acceleration,
            &self.suspension_deflection,
            &self.tire_dynamic_load,
            &self.weighted_acceleration,
        ] {
            s.encode(w);
        }
        w.f64(self.fourth_power_dose);
        w.i32(self.lift_off_count);
        w.f64(self.flight_time_s);
        w.i32(self.limit_hits);
        w.u8(u8::from(self.lifted));
        w.u8(u8::from(self.beyond_limit));
    }

    /// Reads what [`Self::encode`] wrote, for `plan`.
    pub fn decode(plan: SamplingPlan, r: &mut Reader) -> Result<Self, String> {
        let next_index = r.u64("the next sample index")?;
        Ok(Self {
            plan,
            next_index,
            next_time_s: plan.sample_time_s(next_index),
            body_acceleration: RunningStatistics::decode(r)?,
            suspension_deflection: RunningStatistics::decode(r)?,
            tire_dynamic_load: RunningStatistics::decode(r)?,
            weighted_acceleration: RunningStatistics::decode(r)?,
            fourth_power_dose: r.non_negative("the dose")?,
            lift_off_count: r.count_i32("the lift-off count")?,
            flight_time_s: r.non_negative("the time in flight")?,
            limit_hits: r.count_i32("the limit hits")?,
            lifted: r.bool("the lift-off flag")?,
            beyond_limit: r.bool("the limit flag")?,
        })
    }

    /// Whether every running value is finite (a saved state holds only finite ones).
    pub fn is_finite(&self) -> bool {
        let all = [
            &self.body_acceleration,
            &self.suspension_deflection,
            &self.tire_dynamic_load,
            &self.weighted_acceleration,
        ];
        self.fourth_power_dose.is_finite()
            && self.flight_time_s.is_finite()
            && all.iter().all(|s| s.is_finite())
    }

    /// Number of samples taken.
    pub fn sample_count(&self) -> u64 {
        self.body_acceleration.count()
    }

    /// ISO 2631-1 weighted RMS acceleration, m/s².
    pub fn weighted_rms(&self) -> f64 {
        self.weighted_acceleration.rms()
    }

    /// Vibration dose value `(Σ aw⁴ Δt)^(1/4)`, m/s^1.75.
    pub fn vibration_dose_value(&self) -> f64 {
        self.fourth_power_dose.powf(0.25)
    }

    /// ISO 2631-1 Annex C band of the weighted RMS (1..6).
    pub fn comfort_class(&self) -> i32 {
        comfort_class(self.weighted_rms())
    }
}
