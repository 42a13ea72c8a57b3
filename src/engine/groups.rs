//! Named groups of particles (LIGGGHTS `group`): at most 32, each a bit in the particles'
//! `mask`. Group `all` is bit 0 and always exists.

/// The most groups a simulation can have, as in LIGGGHTS.
pub const MAX_GROUPS: usize = 32;

/// Group names and their bits.
#[derive(Clone, Debug)]
pub struct Groups {
    names: Vec<Option<String>>,
}

impl Default for Groups {
    fn default() -> Self {
        let mut names = vec![None; MAX_GROUPS];
        names[0] = Some("all".to_string());
        Groups { names }
    }
}

impl Groups {
    /// The bit of a group, if it exists.
    pub fn bit(&self, name: &str) -> Option<u32> {
        self.names
            .iter()
            .position(|n| n.as_deref() == Some(name))
            .map(|i| 1u32 << i)
    }

    /// The bit of `name`, creating the group if needed; an error when all 32 are taken.
    pub fn find_or_create(&mut self, name: &str) -> Result<u32, String> {
        if let Some(bit) = self.bit(name) {
            return Ok(bit);
        }
        let free = self.names.iter().position(Option::is_none).ok_or_else(|| {
            format!("cannot create group '{name}': all {MAX_GROUPS} groups are in use")
        })?;
        self.names[free] = Some(name.to_string());
        Ok(1 << free)
    }

    /// Removes a group (not `all`); returns its bit.
    pub fn delete(&mut self, name: &str) -> Option<u32> {
        let bit = self.bit(name)?;
        if bit == 1 {
            return None;
        }
        self.names[bit.trailing_zeros() as usize] = None;
        Some(bit)
    }

    /// The name held by each of the 32 bits (`None`: free), for a restart snapshot.
    pub fn slots(&self) -> &[Option<String>] {
        &self.names
    }

    /// Restores what [`Self::slots`] gave; bit 0 stays `all`.
    pub fn restore_slots(&mut self, slots: Vec<Option<String>>) {
        self.names = slots;
        self.names.resize(MAX_GROUPS, None);
        self.names[0] = Some("all".to_string());
    }

    /// Names of existing groups.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.names.iter().flatten().map(String::as_str)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_get_distinct_bits_and_all_is_permanent() {
        let mut g = Groups::default();
        assert_eq!(g.bit("all"), Some(1));
        let a = g.find_or_create("a").unwrap();
        let b = g.find_or_create("b").unwrap();
        assert_eq!((a, b), (2, 4));
        assert_eq!(g.find_or_create("a"), Ok(2));
        assert_eq!(g.delete("all"), None);
        assert_eq!(g.delete("a"), Some(2));
        assert_eq!(g.find_or_create("c"), Ok(2));
        for k in 0..29 {
            g.find_or_create(&format!("g{k}")).unwrap();
        }
        assert!(g.find_or_create("one_too_many").is_err());
    }
}
