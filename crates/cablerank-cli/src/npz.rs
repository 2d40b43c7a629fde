//! NPZ files (what `numpy.load` reads): each array an `.npy` entry written by `npyz`, the
//! entries stored (not compressed) in a zip archive written by the `zip` crate. Layout only.

use npyz::WriterBuilder;
use std::io::{Cursor, Write};

/// An NPZ archive being built in memory.
pub struct Npz {
    zip: zip::ZipWriter<Cursor<Vec<u8>>>,
}

impl Default for Npz {
    fn default() -> Self {
        Self::new()
    }
}

impl Npz {
    pub fn new() -> Npz {
        Npz {
            zip: zip::ZipWriter::new(Cursor::new(Vec::new())),
        }
    }

    fn add<T: npyz::AutoSerialize + Copy>(
        &mut self,
        name: &str,
        shape: &[usize],
        data: &[T],
    ) -> Result<(), String> {
        let n: usize = shape.iter().product();
        if n != data.len() {
            return Err(format!(
                "array {name}: shape {shape:?} needs {n} values, found {}",
                data.len()
            ));
        }
        let mut buf = Vec::new();
        {
            let shape: Vec<u64> = shape.iter().map(|&s| s as u64).collect();
            let mut w = npyz::WriteOptions::new()
                .default_dtype()
                .shape(&shape)
                .writer(&mut buf)
                .begin_nd()
                .map_err(|e| format!("array {name}: {e}"))?;
            w.extend(data.iter().copied())
                .map_err(|e| format!("array {name}: {e}"))?;
            w.finish().map_err(|e| format!("array {name}: {e}"))?;
        }
        // Large maps need zip64 entries (over 4 GiB); numpy reads both.
        let opts = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Stored)
            .large_file(buf.len() as u64 >= u32::MAX as u64);
        self.zip
            .start_file(format!("{name}.npy"), opts)
            .map_err(|e| format!("array {name}: {e}"))?;
        self.zip
            .write_all(&buf)
            .map_err(|e| format!("array {name}: {e}"))
    }

    pub fn add_f64(&mut self, name: &str, shape: &[usize], data: &[f64]) -> Result<(), String> {
        self.add(name, shape, data)
    }

    pub fn add_i64(&mut self, name: &str, shape: &[usize], data: &[i64]) -> Result<(), String> {
        self.add(name, shape, data)
    }

    pub fn add_u8(&mut self, name: &str, shape: &[usize], data: &[u8]) -> Result<(), String> {
        self.add(name, shape, data)
    }

    pub fn add_bool(&mut self, name: &str, shape: &[usize], data: &[bool]) -> Result<(), String> {
        self.add(name, shape, data)
    }

    /// The archive's bytes.
    pub fn finish(self) -> Result<Vec<u8>, String> {
        self.zip
            .finish()
            .map(|c| c.into_inner())
            .map_err(|e| format!("cannot finish the zip archive: {e}"))
    }
}
