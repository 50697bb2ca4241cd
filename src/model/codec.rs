//! A small, explicit little-endian byte codec for saving a simulation's state: every field is
//! written in a fixed order, and reading checks that the bytes are there and that numbers
//! are finite where they must be.

/// Appends fields to a byte buffer.
#[derive(Debug, Default)]
pub struct Writer {
    /// The bytes written so far.
    pub bytes: Vec<u8>,
}

impl Writer {
    /// Writes an `f64`.
    pub fn f64(&mut self, value: f64) {
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }
    /// Writes a `u64`.
    pub fn u64(&mut self, value: u64) {
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }
    /// Writes an `i64`.
    pub fn i64(&mut self, value: i64) {
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }
    /// Writes an `i32`.
    pub fn i32(&mut self, value: i32) {
        self.bytes.extend_from_slice(&value.to_le_bytes());
    }
    /// Writes a `u8`.
    pub fn u8(&mut self, value: u8) {
        self.bytes.push(value);
    }
    /// Writes a slice of `f64`.
    pub fn f64s(&mut self, values: &[f64]) {
        values.iter().for_each(|&v| self.f64(v));
    }
    /// Writes a byte string: its length (a `u64`), then its bytes.
    pub fn byte_string(&mut self, value: &[u8]) {
        self.u64(value.len() as u64);
        self.bytes.extend_from_slice(value);
    }
}

/// Reads fields back in the order they were written.
#[derive(Debug)]
pub struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    /// A reader over `bytes`.
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes }
    }

    /// Bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.bytes.len()
    }

    fn take<const N: usize>(&mut self, what: &str) -> Result<[u8; N], String> {
        if self.bytes.len() < N {
            return Err(format!("the state ends before {what}"));
        }
        let (head, rest) = self.bytes.split_at(N);
        self.bytes = rest;
        Ok(head.try_into().expect("split at N"))
    }

    /// Reads any `f64`.
    pub fn f64(&mut self, what: &str) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take::<8>(what)?))
    }
    /// Reads a finite `f64`.
    pub fn finite(&mut self, what: &str) -> Result<f64, String> {
        let value = self.f64(what)?;
        if value.is_finite() {
            Ok(value)
        } else {
            Err(format!("{what} = {value} is not finite"))
        }
    }
    /// Reads a finite `f64` that is not negative.
    pub fn non_negative(&mut self, what: &str) -> Result<f64, String> {
        let value = self.finite(what)?;
        if value >= 0.0 {
            Ok(value)
        } else {
            Err(format!("{what} = {value} is negative"))
        }
    }
    /// Reads an `i32` count, which is not negative.
    pub fn count_i32(&mut self, what: &str) -> Result<i32, String> {
        let value = self.i32(what)?;
        if value >= 0 {
            Ok(value)
        } else {
            Err(format!("{what} = {value} is negative"))
        }
    }
    /// Reads a `u64`.
    pub fn u64(&mut self, what: &str) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take::<8>(what)?))
    }
    /// Reads an `i64`.
    pub fn i64(&mut self, what: &str) -> Result<i64, String> {
        Ok(i64::from_le_bytes(self.take::<8>(what)?))
    }
    /// Reads an `i32`.
    pub fn i32(&mut self, what: &str) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take::<4>(what)?))
    }
    /// Reads a `u8`.
    pub fn u8(&mut self, what: &str) -> Result<u8, String> {
        Ok(self.take::<1>(what)?[0])
    }
    /// Reads a `bool` written as 0 or 1.
    pub fn bool(&mut self, what: &str) -> Result<bool, String> {
        match self.u8(what)? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!("{what} = {other} is not a boolean")),
        }
    }
    /// Reads a byte string written by [`Writer::byte_string`].
    pub fn byte_string(&mut self, what: &str) -> Result<Vec<u8>, String> {
        let length = self.u64(what)?;
        match usize::try_from(length) {
            Ok(length) if length <= self.bytes.len() => {
                let (head, rest) = self.bytes.split_at(length);
                self.bytes = rest;
                Ok(head.to_vec())
            }
            _ => Err(format!(
                "{what} announces {length} bytes, more than the state holds"
            )),
        }
    }
    /// Reads `out.len()` finite `f64`.
    pub fn finite_into(&mut self, out: &mut [f64], what: &str) -> Result<(), String> {
        for value in out.iter_mut() {
            *value = self.finite(what)?;
        }
        Ok(())
    }
}
