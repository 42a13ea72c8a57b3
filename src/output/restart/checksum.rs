//! The 64-bit FNV-1a hash (Fowler, Noll, Vo; parameters of the IETF draft
//! draft-eastlake-fnv) that a restart snapshot carries over its whole content, so that a
//! file whose values were damaged after writing is refused instead of read into a wrong
//! state. Written here rather than taken from a crate: it is eight lines, and the file
//! format must not change with a dependency's version.

/// FNV-1a, 64-bit: `h = (h ^ byte) * 0x100000001b3` from `h = 0xcbf29ce484222325`.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a64(u64);

impl Default for Fnv1a64 {
    fn default() -> Self {
        Fnv1a64(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv1a64 {
    /// Feeds bytes.
    pub fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }

    /// Feeds a length-prefixed run of reals (their IEEE bits, little-endian).
    pub fn reals(&mut self, values: &[f64]) {
        self.bytes(&(values.len() as u64).to_le_bytes());
        for v in values {
            self.bytes(&v.to_bits().to_le_bytes());
        }
    }

    /// Feeds a length-prefixed run of integers (little-endian).
    pub fn integers(&mut self, values: &[i64]) {
        self.bytes(&(values.len() as u64).to_le_bytes());
        for v in values {
            self.bytes(&v.to_le_bytes());
        }
    }

    /// Feeds a length-prefixed text.
    pub fn text(&mut self, value: &str) {
        self.bytes(&(value.len() as u64).to_le_bytes());
        self.bytes(value.as_bytes());
    }

    /// The hash so far.
    pub fn finish(&self) -> u64 {
        self.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Published test vectors of FNV-1a 64: "" -> cbf29ce484222325, "a" -> af63dc4c8601ec8c,
    /// "foobar" -> 85944171f73967e8.
    #[test]
    fn matches_the_published_vectors() {
        for (input, hash) in [
            ("", 0xcbf2_9ce4_8422_2325u64),
            ("a", 0xaf63_dc4c_8601_ec8c),
            ("foobar", 0x8594_4171_f739_67e8),
        ] {
            let mut h = Fnv1a64::default();
            h.bytes(input.as_bytes());
            assert_eq!(h.finish(), hash, "{input}");
        }
    }
}
