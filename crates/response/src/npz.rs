//! A minimal NumPy `.npz` writer: an uncompressed (stored) zip archive of `.npy` files
//! (format version 1.0: magic, little-endian header length, a Python-literal header padded
//! to a multiple of 64 bytes, then the data in C order).

use nalgebra::DMatrix;

/// Collects arrays and produces the archive bytes.
#[derive(Debug, Default)]
pub struct NpzWriter {
    entries: Vec<(String, Vec<u8>)>,
}

fn npy(descr: &str, shape: &[usize], data: &[u8]) -> Vec<u8> {
    let dims: Vec<String> = shape.iter().map(|d| d.to_string()).collect();
    let shape_txt = if shape.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    };
    let mut header =
        format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape_txt}, }}");
    while (10 + header.len() + 1) % 64 != 0 {
        header.push(' ');
    }
    header.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(header.len() as u16).to_le_bytes());
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(data);
    out
}

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as zip requires.
pub fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in data {
        crc ^= u32::from(b);
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

impl NpzWriter {
    /// Adds a float64 matrix (C order).
    pub fn add_f64(&mut self, name: &str, m: &DMatrix<f64>) {
        let mut data = Vec::with_capacity(8 * m.len());
        for i in 0..m.nrows() {
            for j in 0..m.ncols() {
                data.extend_from_slice(&m[(i, j)].to_le_bytes());
            }
        }
        self.entries.push((
            format!("{name}.npy"),
            npy("<f8", &[m.nrows(), m.ncols()], &data),
        ));
    }

    /// Adds a 1-D array of unicode strings (`<U` dtype, UTF-32 little endian).
    pub fn add_strings(&mut self, name: &str, items: &[String]) {
        let width = items
            .iter()
            .map(|s| s.chars().count())
            .max()
            .unwrap_or(1)
            .max(1);
        let mut data = Vec::with_capacity(4 * width * items.len());
        for s in items {
            let mut k = 0;
            for ch in s.chars() {
                data.extend_from_slice(&u32::from(ch).to_le_bytes());
                k += 1;
            }
            for _ in k..width {
                data.extend_from_slice(&0u32.to_le_bytes());
            }
        }
        self.entries.push((
            format!("{name}.npy"),
            npy(&format!("<U{width}"), &[items.len()], &data),
        ));
    }

    /// The zip archive.
    pub fn finish(self) -> Vec<u8> {
        let mut out = Vec::new();
        let mut central = Vec::new();
        for (name, data) in &self.entries {
            let offset = out.len() as u32;
            let crc = crc32(data);
            let size = data.len() as u32;
            let local = |sig: u32, central: bool| {
                let mut h = Vec::new();
                h.extend_from_slice(&sig.to_le_bytes());
                if central {
                    h.extend_from_slice(&20u16.to_le_bytes()); // version made by
                }
                h.extend_from_slice(&20u16.to_le_bytes()); // version needed
                h.extend_from_slice(&0u16.to_le_bytes()); // flags
                h.extend_from_slice(&0u16.to_le_bytes()); // stored
                h.extend_from_slice(&0u16.to_le_bytes()); // time
                h.extend_from_slice(&0x21u16.to_le_bytes()); // date 1980-01-01
                h.extend_from_slice(&crc.to_le_bytes());
                h.extend_from_slice(&size.to_le_bytes());
                h.extend_from_slice(&size.to_le_bytes());
                h.extend_from_slice(&(name.len() as u16).to_le_bytes());
                h.extend_from_slice(&0u16.to_le_bytes()); // extra
                if central {
                    h.extend_from_slice(&0u16.to_le_bytes()); // comment
                    h.extend_from_slice(&0u16.to_le_bytes()); // disk
                    h.extend_from_slice(&0u16.to_le_bytes()); // internal attrs
                    h.extend_from_slice(&0u32.to_le_bytes()); // external attrs
                    h.extend_from_slice(&offset.to_le_bytes());
                }
                h.extend_from_slice(name.as_bytes());
                h
            };
            out.extend(local(0x0403_4b50, false));
            out.extend_from_slice(data);
            central.extend(local(0x0201_4b50, true));
        }
        let cd_offset = out.len() as u32;
        let cd_size = central.len() as u32;
        out.extend(central);
        let n = self.entries.len() as u16;
        out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
        out.extend_from_slice(&0u16.to_le_bytes());
        out.extend_from_slice(&0u16.to_le_bytes());
        out.extend_from_slice(&n.to_le_bytes());
        out.extend_from_slice(&n.to_le_bytes());
        out.extend_from_slice(&cd_size.to_le_bytes());
        out.extend_from_slice(&cd_offset.to_le_bytes());
        out.extend_from_slice(&0u16.to_le_bytes());
        out
    }
}
