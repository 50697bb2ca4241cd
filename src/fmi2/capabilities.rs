//! The optional FMI 2.0 Co-Simulation capabilities of an instance: FMU state (get, set,
//! serialize with a checked byte format), directional derivatives of the outputs with respect
//! to the inputs, exact output derivatives, and interpolated inputs. Safe Rust; the pointer
//! handling is in `exports.rs`.

use super::instance::{CallResult, Failure, Instance};
use super::settings::Settings;
use super::state::FmiState;
use super::types::fmi2Status;
use crate::contract::{self, vr, Causality, Quantity, ValueType};
use crate::model::codec::{Reader, Writer};
use crate::model::comfort::{WkFilter, WK_STATES};
use crate::model::covariance::analytic_rms_speed_derivative;
use crate::model::{RoadSource, Simulation, View};

/// Marks a live saved state.
pub const STATE_MAGIC: u64 = 0x5143_4152_5354_4154;
/// First bytes of a serialized state.
const SERIAL_MAGIC: &[u8; 8] = b"QCARSTAT";
/// Version of the serialized layout; bumped whenever the payload changes.
pub const SERIAL_FORMAT_VERSION: u32 = 2;

/// Everything that determines an instance's future. `repr(C)` keeps the mark first.
#[derive(Debug, Clone)]
#[repr(C)]
pub struct SavedState {
    pub(crate) magic: u64,
    state: FmiState,
    settings: Settings,
    simulation: Option<Simulation>,
    simulation_is_stale: bool,
    time_s: f64,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    input_derivatives: [f64; 2],
}

fn state_code(state: FmiState) -> u8 {
    match state {
        FmiState::Instantiated => 0,
        FmiState::InitializationMode => 1,
        FmiState::StepComplete => 2,
        FmiState::StepFailed => 3,
        FmiState::Terminated => 4,
        FmiState::Fatal => 5,
    }
}

fn state_from_code(code: u8) -> Result<FmiState, String> {
    Ok(match code {
        0 => FmiState::Instantiated,
        1 => FmiState::InitializationMode,
        2 => FmiState::StepComplete,
        3 => FmiState::StepFailed,
        4 => FmiState::Terminated,
        other => return Err(format!("instance state {other} cannot be restored")),
    })
}

/// The parameters and inputs, in the order of the contract: what a saved state holds of the
/// settings. Walking the contract, a new parameter cannot be left out of a saved state.
fn saved_settings() -> impl Iterator<Item = &'static contract::Variable> {
    contract::VARIABLES
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
}

fn encode_settings(w: &mut Writer, s: &Settings) {
    for v in saved_settings() {
        // Every parameter and input has a slot (tested); a missing one would be written as a
        // value that decoding refuses, never as a silently wrong number.
        match v.value_type {
            ValueType::Integer => w.i32(s.integer(v.value_reference).unwrap_or(i32::MIN)),
            _ => w.f64(s.real(v.value_reference).unwrap_or(f64::NAN)),
        }
    }
}

fn decode_settings(r: &mut Reader) -> Result<Settings, String> {
    let mut s = Settings::default();
    for v in saved_settings() {
        let stored = match v.value_type {
            ValueType::Integer => s.set_integer(v.value_reference, r.i32(v.name)?),
            _ => s.set_real(v.value_reference, r.finite(v.name)?),
        };
        if !stored {
            return Err(format!("{} has no place in this build's settings", v.name));
        }
    }
    s.validate_values().map_err(|e| e.to_string())?;
    Ok(s)
}

impl SavedState {
    /// The serialized bytes: magic, format version, the GUID, the payload length, the
    /// payload, and a CRC-32 of everything before it.
    pub fn serialize(&self) -> Vec<u8> {
        let mut payload = Writer::default();
        payload.u8(state_code(self.state));
        payload.f64s(&[self.time_s, self.start_time_s]);
        payload.u8(u8::from(self.stop_time_s.is_some()));
        payload.f64(self.stop_time_s.unwrap_or(0.0));
        encode_settings(&mut payload, &self.settings);
        payload.f64s(&self.input_derivatives);
        payload.u8(u8::from(self.simulation_is_stale));
        // A stale simulation (parameters changed since it was built, before initialization
        // ended) is rebuilt before anything reads it, so it is not saved: its settings may not
        // even pass the checks across values yet.
        match (&self.simulation, self.simulation_is_stale) {
            (Some(simulation), false) => {
                payload.u8(1);
                simulation.encode(&mut payload);
            }
            _ => payload.u8(0),
        }
        let mut bytes = Vec::with_capacity(payload.bytes.len() + 80);
        bytes.extend_from_slice(SERIAL_MAGIC);
        bytes.extend_from_slice(&SERIAL_FORMAT_VERSION.to_le_bytes());
        let guid = contract::GUID.as_bytes();
        bytes.extend_from_slice(&(guid.len() as u16).to_le_bytes());
        bytes.extend_from_slice(guid);
        bytes.extend_from_slice(&(payload.bytes.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&payload.bytes);
        let checksum = crc32fast::hash(&bytes);
        bytes.extend_from_slice(&checksum.to_le_bytes());
        bytes
    }

    /// Reads and checks serialized bytes; any mismatch is refused with the reason.
    pub fn deserialize(bytes: &[u8]) -> Result<SavedState, String> {
        let header = SERIAL_MAGIC.len() + 4 + 2;
        if bytes.len() < header + 4 || &bytes[..8] != SERIAL_MAGIC {
            return Err(format!(
                "these {} bytes are not a serialized QuarterCar state (wrong magic or too short)",
                bytes.len()
            ));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != SERIAL_FORMAT_VERSION {
            return Err(format!(
                "the state has format version {version}; this FMU reads version {SERIAL_FORMAT_VERSION}"
            ));
        }
        let guid_length = usize::from(u16::from_le_bytes(
            bytes[12..14].try_into().expect("2 bytes"),
        ));
        let after_guid = header + guid_length;
        if bytes.len() < after_guid + 8 + 4 {
            return Err(format!("the state is truncated ({} bytes)", bytes.len()));
        }
        let guid = String::from_utf8_lossy(&bytes[header..after_guid]);
        if guid != contract::GUID {
            return Err(format!(
                "the state comes from another FMU or build (GUID {guid}, this one is {})",
                contract::GUID
            ));
        }
        let payload_length = u64::from_le_bytes(
            bytes[after_guid..after_guid + 8]
                .try_into()
                .expect("8 bytes"),
        );
        let payload_start = after_guid + 8;
        let expected_total = (payload_start as u64)
            .checked_add(payload_length)
            .and_then(|n| n.checked_add(4));
        if expected_total != Some(bytes.len() as u64) {
            return Err(format!(
                "the state is {} bytes but its header announces {} (truncated or padded)",
                bytes.len(),
                expected_total.map_or("too many".to_string(), |n| n.to_string())
            ));
        }
        let checksum_at = bytes.len() - 4;
        let stored = u32::from_le_bytes(bytes[checksum_at..].try_into().expect("4 bytes"));
        let computed = crc32fast::hash(&bytes[..checksum_at]);
        if stored != computed {
            return Err(format!(
                "the state is corrupted: checksum {stored:08x} does not match its contents ({computed:08x})"
            ));
        }
        let mut r = Reader::new(&bytes[payload_start..checksum_at]);
        let state = state_from_code(r.u8("the instance state")?)?;
        let time_s = r.finite("the time")?;
        let start_time_s = r.finite("the start time")?;
        let has_stop = r.bool("the stop-time flag")?;
        let stop = r.finite("the stop time")?;
        // Canonical: without a stop time the field is written as 0 (one state, one encoding).
        if !has_stop && stop.to_bits() != 0 {
            return Err(format!(
                "the state has no stop time but a stop-time field of {stop} (corrupt)"
            ));
        }
        let settings = decode_settings(&mut r)?;
        let mut input_derivatives = [0.0; 2];
        r.finite_into(&mut input_derivatives, "an input derivative")?;
        let simulation_is_stale = r.bool("the stale flag")?;
        let simulation = if r.bool("the simulation flag")? {
            if simulation_is_stale {
                return Err(
                    "the state saves a stale simulation, which is never saved (corrupt)".into(),
                );
            }
            settings.validate_all().map_err(|e| e.to_string())?;
            let mut simulation = settings.build_simulation(start_time_s);
            simulation.decode(&mut r)?;
            Some(simulation)
        } else {
            None
        };
        if r.remaining() != 0 {
            return Err(format!(
                "{} unexpected bytes at the end of the state",
                r.remaining()
            ));
        }
        Ok(SavedState {
            magic: STATE_MAGIC,
            state,
            settings,
            simulation,
            simulation_is_stale,
            time_s,
            start_time_s,
            stop_time_s: has_stop.then_some(stop),
            input_derivatives,
        })
    }
}

impl Instance {
    /// `fmi2GetFMUstate`: a copy of everything that determines the future.
    pub fn save(&self) -> SavedState {
        SavedState {
            magic: STATE_MAGIC,
            state: self.state,
            settings: self.settings,
            simulation: self.simulation.clone(),
            simulation_is_stale: self.simulation_is_stale,
            time_s: self.time_s,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
            input_derivatives: self.input_derivatives,
        }
    }

    /// `fmi2SetFMUstate`: back to a saved state, bit for bit.
    pub fn restore(&mut self, saved: &SavedState) -> CallResult {
        self.state = saved.state;
        self.settings = saved.settings;
        self.simulation = saved.simulation.clone();
        self.simulation_is_stale = saved.simulation_is_stale;
        self.time_s = saved.time_s;
        self.start_time_s = saved.start_time_s;
        self.stop_time_s = saved.stop_time_s;
        self.input_derivatives = saved.input_derivatives;
        self.info(&format!(
            "fmi2SetFMUstate: restored the state at t = {} s",
            self.time_s
        ));
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2SetRealInputDerivatives`: `zg'` (order 1) and `zg''` (order 2) for the next step.
    pub fn set_input_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        let mut derivatives = self.input_derivatives;
        for ((&value_reference, &order), &value) in value_references.iter().zip(orders).zip(values)
        {
            let variable = self.variable(value_reference, ValueType::Real)?;
            if value_reference == vr::SPEED {
                return Err(Failure::error(
                    "a derivative of speed is refused: the speed is held over each step (a ramp in speed has no closed-form exact step)",
                ));
            }
            if value_reference != vr::ZG {
                return Err(Failure::error(format!(
                    "{} is not an input that can be interpolated (only zg is)",
                    variable.name
                )));
            }
            if !(1..=2).contains(&order) {
                return Err(Failure::error(format!(
                    "order {order} of the derivative of zg is refused: orders 1 and 2 are supported"
                )));
            }
            if !value.is_finite() {
                return Err(Failure::error(format!(
                    "derivative of order {order} of zg = {value} refused: must be finite"
                )));
            }
            derivatives[(order - 1) as usize] = value;
        }
        self.input_derivatives = derivatives;
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetRealOutputDerivatives`: exact, right-sided (for the interval ahead).
    pub fn output_derivatives(
        &mut self,
        value_references: &[u32],
        orders: &[i32],
        values: &mut [f64],
    ) -> CallResult {
        let speed = self.settings.speed_m_per_s;
        let input = self.road_input();
        let simulation = self
            .simulation
            .as_ref()
            .ok_or_else(|| Failure::error("no outputs before initialization"))?;
        let (first, second) = simulation.derivative_views(speed, input);
        for ((&value_reference, &order), value) in
            value_references.iter().zip(orders).zip(values.iter_mut())
        {
            let variable = self.variable(value_reference, ValueType::Real)?;
            if variable.causality != Causality::Output {
                return Err(Failure::error(format!(
                    "{} is not an output",
                    variable.name
                )));
            }
            if !(1..=2).contains(&order) {
                return Err(Failure::error(format!(
                    "order {order} of the derivative of {} is refused: maxOutputDerivativeOrder is 2",
                    variable.name
                )));
            }
            let derivatives = if order == 1 { &first } else { &second };
            // Statistics change only at samples and the analytic values only with the
            // parameters and the speed: zero between them.
            *value = match contract::quantity(value_reference) {
                Some(Quantity::State(signal)) => signal.of(derivatives),
                _ => 0.0,
            };
        }
        Ok(fmi2Status::fmi2OK)
    }

    /// `fmi2GetDirectionalDerivative`: `dv_unknown = J dv_known` with `J` the exact partial
    /// derivatives of the outputs (in initialization mode: the initial unknowns) with respect
    /// to the inputs `zg` and `speed`.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> CallResult {
        let mut zg_seed = 0.0;
        let mut speed_seed = 0.0;
        for (&known, &direction) in knowns.iter().zip(seed) {
            match known {
                vr::ZG => zg_seed += direction,
                vr::SPEED => speed_seed += direction,
                other => {
                    let name = contract::VARIABLES
                        .iter()
                        .find(|v| v.value_reference == other)
                        .map_or(format!("value reference {other}"), |v| v.name.to_string());
                    return Err(Failure::error(format!(
                        "{name} is not a known here: directional derivatives are with respect to the inputs zg and speed"
                    )));
                }
            }
        }
        let initializing = self.state == FmiState::InitializationMode;
        let external = self.settings.road_source() == RoadSource::External;
        let wk = WkFilter::iso_2631();
        let speed_derivative = if speed_seed != 0.0 {
            analytic_rms_speed_derivative(
                &self.settings.suspension,
                &self.settings.road(),
                self.settings.speed_m_per_s,
            )
        } else {
            None
        };
        for (&unknown, out) in unknowns.iter().zip(sensitivity.iter_mut()) {
            let variable = self.variable(unknown, ValueType::Real)?;
            let allowed = variable.causality == Causality::Output
                || (initializing && variable.causality == Causality::CalculatedParameter);
            if !allowed {
                return Err(Failure::error(format!(
                    "{} is not an unknown here (an output, or in initialization mode a calculatedParameter)",
                    variable.name
                )));
            }
            let quantity = contract::quantity(unknown);
            // d/d zg: the external road's feedthrough, a state output evaluated on a unit
            // road; in initialization mode the equilibrium start (z1 = z2 = zg) follows it too.
            let d_zg = match quantity {
                Some(Quantity::State(signal)) if external => {
                    let start = if initializing { 1.0 } else { 0.0 };
                    signal.of(&View {
                        suspension: &self.settings.suspension,
                        wk: &wk,
                        x: [0.0, start, 0.0, start],
                        w: [0.0; WK_STATES],
                        road_m: 1.0,
                        road_position_m: 0.0,
                    })
                }
                _ => 0.0,
            };
            let d_speed = match quantity {
                Some(Quantity::Analytic(analytic)) if speed_seed != 0.0 => {
                    let d = speed_derivative.ok_or_else(|| {
                        Failure::error(format!(
                            "d {}/d speed does not exist at speed 0 (the RMS grows like the square root of the speed)",
                            variable.name
                        ))
                    })?;
                    analytic.of(&d)
                }
                _ => 0.0,
            };
            *out = d_zg * zg_seed + d_speed * speed_seed;
        }
        Ok(fmi2Status::fmi2OK)
    }
}
