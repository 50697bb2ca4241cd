//! FMU state: get, set, and serialize with a checked byte format (magic, version, GUID,
//! length, payload, CRC-32). Safe Rust; the pointer handling is in `fmu_state.rs`.

use super::failure::CallResult;
use super::instance::{Core, Instance};
use super::model::{Environment, InputDerivatives, Model, ModelSettings, Text};
use super::state::{FmiState, Interface};
use super::types::fmi2Status;
use crate::contract::{self, Causality, ValueType};
use crate::model::codec::{Reader, Writer};
use std::ffi::CString;

/// Everything that determines an instance's future. `repr(C)` keeps the mark (the model's
/// [`Model::STATE_MAGIC`]) first.
#[derive(Debug, Clone)]
#[repr(C)]
pub struct SavedState<M: Model> {
    pub(crate) magic: u64,
    core: Core<M>,
}

fn state_code(state: FmiState) -> u8 {
    match state {
        FmiState::Instantiated => 0,
        FmiState::InitializationMode => 1,
        FmiState::StepComplete => 2,
        FmiState::StepFailed => 3,
        FmiState::Terminated => 4,
        FmiState::Fatal => 5,
        FmiState::EventMode => 6,
        FmiState::ContinuousTimeMode => 7,
    }
}

fn state_from_code(code: u8) -> Result<FmiState, String> {
    Ok(match code {
        0 => FmiState::Instantiated,
        1 => FmiState::InitializationMode,
        2 => FmiState::StepComplete,
        3 => FmiState::StepFailed,
        4 => FmiState::Terminated,
        6 => FmiState::EventMode,
        7 => FmiState::ContinuousTimeMode,
        other => return Err(format!("instance state {other} cannot be restored")),
    })
}

fn interface_code(interface: Interface) -> u8 {
    match interface {
        Interface::ModelExchange => 0,
        Interface::CoSimulation => 1,
    }
}

fn interface_from_code(code: u8) -> Result<Interface, String> {
    match code {
        0 => Ok(Interface::ModelExchange),
        1 => Ok(Interface::CoSimulation),
        other => Err(format!(
            "interface {other} is neither Model Exchange (0) nor Co-Simulation (1) (corrupt)"
        )),
    }
}

/// Whether an instance of `interface` can be in `state`.
fn state_of_interface(state: FmiState, interface: Interface) -> bool {
    match state {
        FmiState::EventMode | FmiState::ContinuousTimeMode => interface == Interface::ModelExchange,
        FmiState::StepComplete | FmiState::StepFailed => interface == Interface::CoSimulation,
        _ => true,
    }
}

/// The parameters and inputs, in the order of the contract: what a saved state holds of the
/// settings. Walking the contract, a new parameter cannot be left out of a saved state.
fn saved_settings<M: Model>() -> impl Iterator<Item = &'static contract::Variable> {
    M::CONTRACT
        .variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
}

fn encode_settings<M: Model>(w: &mut Writer, s: &M::Settings) {
    for v in saved_settings::<M>() {
        // Every parameter and input has a slot (tested); a missing one would be written as a
        // value that decoding refuses, never as a silently wrong number.
        match v.value_type {
            ValueType::Integer => w.i32(s.integer(v.value_reference).unwrap_or(i32::MIN)),
            // A missing Boolean is written as 2, which decoding refuses.
            ValueType::Boolean => w.u8(s.boolean(v.value_reference).map_or(2, u8::from)),
            ValueType::String => w.byte_string(
                s.string(v.value_reference)
                    .map_or(&[][..], |text| text.to_bytes()),
            ),
            ValueType::Real => w.f64(s.real(v.value_reference).unwrap_or(f64::NAN)),
        }
    }
}

fn decode_settings<M: Model>(r: &mut Reader) -> Result<M::Settings, String> {
    let mut s = M::Settings::default();
    for v in saved_settings::<M>() {
        let stored = match v.value_type {
            ValueType::Integer => s.set_integer(v.value_reference, r.i32(v.name)?),
            ValueType::Boolean => s.set_boolean(v.value_reference, r.bool(v.name)?),
            ValueType::String => {
                let text = CString::new(r.byte_string(v.name)?)
                    .map_err(|_| format!("{} holds a NUL character (corrupt)", v.name))?;
                s.set_string(v.value_reference, Text::from(text))
            }
            ValueType::Real => s.set_real(v.value_reference, r.finite(v.name)?),
        };
        if !stored {
            return Err(format!("{} has no place in this build's settings", v.name));
        }
    }
    s.validate_values().map_err(|e| e.to_string())?;
    Ok(s)
}

impl<M: Model> SavedState<M> {
    /// The input derivatives a state holds: those of the model's interpolated inputs.
    fn derivative_values() -> usize {
        2 * M::INTERPOLATED_INPUTS.len()
    }

    /// The serialized bytes: magic, format version, the GUID, the payload length, the
    /// payload, and a CRC-32 of everything before it.
    pub fn serialize(&self) -> Vec<u8> {
        let mut payload = Writer::default();
        payload.u8(interface_code(self.core.interface));
        payload.u8(state_code(self.core.state));
        payload.f64s(&[
            self.core.time_s,
            self.core.event_time_s,
            self.core.start_time_s,
        ]);
        payload.u8(u8::from(self.core.stop_time_s.is_some()));
        payload.f64(self.core.stop_time_s.unwrap_or(0.0));
        encode_settings::<M>(&mut payload, &self.core.settings);
        payload.f64s(&self.core.input_derivatives.as_flattened()[..Self::derivative_values()]);
        payload.u8(u8::from(self.core.simulation_is_stale));
        // A stale simulation (parameters changed since it was built, before initialization
        // ended) is rebuilt before anything reads it, so it is not saved: its settings may not
        // even pass the checks across values yet.
        match (&self.core.simulation, self.core.simulation_is_stale) {
            (Some(simulation), false) => {
                payload.u8(1);
                M::encode(simulation, &mut payload);
            }
            _ => payload.u8(0),
        }
        let mut bytes = Vec::with_capacity(payload.bytes.len() + 80);
        bytes.extend_from_slice(M::SERIAL_MAGIC);
        bytes.extend_from_slice(&M::SERIAL_FORMAT_VERSION.to_le_bytes());
        let guid = M::CONTRACT.guid.as_bytes();
        bytes.extend_from_slice(&(guid.len() as u16).to_le_bytes());
        bytes.extend_from_slice(guid);
        bytes.extend_from_slice(&(payload.bytes.len() as u64).to_le_bytes());
        bytes.extend_from_slice(&payload.bytes);
        let checksum = crc32fast::hash(&bytes);
        bytes.extend_from_slice(&checksum.to_le_bytes());
        bytes
    }

    /// Reads and checks serialized bytes for an instance of `interface`; any mismatch is
    /// refused with the reason.
    pub fn deserialize(
        bytes: &[u8],
        interface: Interface,
        environment: &Environment,
    ) -> Result<SavedState<M>, String> {
        let header = M::SERIAL_MAGIC.len() + 4 + 2;
        if bytes.len() < header + 4 || &bytes[..8] != M::SERIAL_MAGIC {
            return Err(format!(
                "these {} bytes are not a serialized {} state (wrong magic or too short)",
                bytes.len(),
                M::CONTRACT.model_identifier
            ));
        }
        let version = u32::from_le_bytes(bytes[8..12].try_into().expect("4 bytes"));
        if version != M::SERIAL_FORMAT_VERSION {
            return Err(format!(
                "the state has format version {version}; this FMU reads version {}",
                M::SERIAL_FORMAT_VERSION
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
        if guid != M::CONTRACT.guid {
            return Err(format!(
                "the state comes from another FMU or build (GUID {guid}, this one is {})",
                M::CONTRACT.guid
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
        let saved_interface = interface_from_code(r.u8("the interface")?)?;
        if saved_interface != interface {
            return Err(format!(
                "the state was saved by a {} instance; this one is for {}",
                saved_interface.name(),
                interface.name()
            ));
        }
        let state = state_from_code(r.u8("the instance state")?)?;
        if !state_of_interface(state, interface) {
            return Err(format!(
                "the state is in {} for {} (corrupt)",
                state.name(),
                interface.name()
            ));
        }
        let time_s = r.finite("the time")?;
        let event_time_s = r.finite("the last event's time")?;
        if event_time_s > time_s {
            return Err(format!(
                "the state's last event at {event_time_s} s is after its time {time_s} s (corrupt)"
            ));
        }
        let start_time_s = r.finite("the start time")?;
        let has_stop = r.bool("the stop-time flag")?;
        let stop = r.finite("the stop time")?;
        // Canonical: without a stop time the field is written as 0 (one state, one encoding).
        if !has_stop && stop.to_bits() != 0 {
            return Err(format!(
                "the state has no stop time but a stop-time field of {stop} (corrupt)"
            ));
        }
        let settings = decode_settings::<M>(&mut r)?;
        let mut input_derivatives = InputDerivatives::default();
        r.finite_into(
            &mut input_derivatives.as_flattened_mut()[..Self::derivative_values()],
            "an input derivative",
        )?;
        let simulation_is_stale = r.bool("the stale flag")?;
        let simulation = if r.bool("the simulation flag")? {
            if simulation_is_stale {
                return Err(
                    "the state saves a stale simulation, which is never saved (corrupt)".into(),
                );
            }
            settings.validate_all().map_err(|e| e.to_string())?;
            let mut simulation = M::build(&settings, start_time_s, interface, environment)?;
            M::decode(&mut simulation, &mut r)?;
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
            magic: M::STATE_MAGIC,
            core: Core {
                interface,
                state,
                settings,
                simulation,
                simulation_is_stale,
                time_s,
                event_time_s,
                start_time_s,
                stop_time_s: has_stop.then_some(stop),
                input_derivatives,
            },
        })
    }
}

impl<M: Model> Instance<M> {
    /// `fmi2GetFMUstate`: a copy of everything that determines the future.
    pub fn save(&self) -> SavedState<M> {
        SavedState {
            magic: M::STATE_MAGIC,
            core: self.core.clone(),
        }
    }

    /// `fmi2SetFMUstate`: back to a saved state, bit for bit.
    pub fn restore(&mut self, saved: &SavedState<M>) -> CallResult {
        if saved.core.interface != self.core.interface {
            return Err(super::failure::Failure::error(format!(
                "the state was saved by a {} instance; this one is for {}",
                saved.core.interface.name(),
                self.core.interface.name()
            )));
        }
        self.core = saved.core.clone();
        self.info(&format!(
            "fmi2SetFMUstate: restored the state at t = {} s",
            self.core.time_s
        ));
        Ok(fmi2Status::fmi2OK)
    }
}
