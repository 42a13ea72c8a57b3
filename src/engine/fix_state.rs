//! The state a fix keeps in a restart snapshot ([`super::fix::Fix::save_state`]): a small
//! typed map from keys to arrays of reals, arrays of integers or text, which the restart
//! writer stores as the datasets of the group `/fixes/<ID>` (docs/restart.md) and the reader
//! hands back to the fix of the same ID and style that the deck defines again.

use indexmap::IndexMap;

/// One value of a fix's state.
#[derive(Clone, Debug, PartialEq)]
pub enum StateValue {
    /// Reals (a scalar is a one-element array).
    Reals(Vec<f64>),
    /// Integers (counters, step numbers, random-generator states, flags as 0/1).
    Integers(Vec<i64>),
    /// Text.
    Text(String),
}

/// A fix's restart state: named values, in the order the fix put them.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FixState {
    entries: IndexMap<String, StateValue>,
    per_particle: bool,
}

impl FixState {
    /// An empty state.
    pub fn new() -> Self {
        FixState::default()
    }

    /// Marks the state as holding per-particle arrays (in the particles' order at the time
    /// of writing, which the snapshot restores): losing it changes the physics, so a
    /// restarted deck that never defines the fix again is warned about.
    pub fn with_per_particle(mut self, per_particle: bool) -> Self {
        self.per_particle = per_particle;
        self
    }

    /// Whether the state holds per-particle arrays.
    pub fn per_particle(&self) -> bool {
        self.per_particle
    }

    /// Stores reals under `key`.
    pub fn put_reals(&mut self, key: &str, values: Vec<f64>) {
        self.entries
            .insert(key.to_string(), StateValue::Reals(values));
    }

    /// Stores one real under `key`.
    pub fn put_real(&mut self, key: &str, value: f64) {
        self.put_reals(key, vec![value]);
    }

    /// Stores integers under `key`.
    pub fn put_integers(&mut self, key: &str, values: Vec<i64>) {
        self.entries
            .insert(key.to_string(), StateValue::Integers(values));
    }

    /// Stores one integer under `key`.
    pub fn put_integer(&mut self, key: &str, value: i64) {
        self.put_integers(key, vec![value]);
    }

    /// Stores text under `key`.
    pub fn put_text(&mut self, key: &str, value: &str) {
        self.entries
            .insert(key.to_string(), StateValue::Text(value.to_string()));
    }

    /// Stores a value as it is (the reader).
    pub fn put(&mut self, key: &str, value: StateValue) {
        self.entries.insert(key.to_string(), value);
    }

    /// The entries in insertion order.
    pub fn entries(&self) -> impl Iterator<Item = (&str, &StateValue)> {
        self.entries.iter().map(|(k, v)| (k.as_str(), v))
    }

    /// The reals under `key`, or an error naming what is missing or of another kind.
    pub fn reals(&self, key: &str) -> Result<&[f64], String> {
        match self.entries.get(key) {
            Some(StateValue::Reals(v)) => Ok(v),
            Some(_) => Err(format!("state entry '{key}' does not hold reals")),
            None => Err(format!("state entry '{key}' is missing")),
        }
    }

    /// The single real under `key`.
    pub fn real(&self, key: &str) -> Result<f64, String> {
        single(self.reals(key)?, key)
    }

    /// The integers under `key`.
    pub fn integers(&self, key: &str) -> Result<&[i64], String> {
        match self.entries.get(key) {
            Some(StateValue::Integers(v)) => Ok(v),
            Some(_) => Err(format!("state entry '{key}' does not hold integers")),
            None => Err(format!("state entry '{key}' is missing")),
        }
    }

    /// The single integer under `key`.
    pub fn integer(&self, key: &str) -> Result<i64, String> {
        single(self.integers(key)?, key)
    }

    /// The text under `key`.
    pub fn text(&self, key: &str) -> Result<&str, String> {
        match self.entries.get(key) {
            Some(StateValue::Text(v)) => Ok(v),
            Some(_) => Err(format!("state entry '{key}' does not hold text")),
            None => Err(format!("state entry '{key}' is missing")),
        }
    }
}

fn single<T: Copy>(values: &[T], key: &str) -> Result<T, String> {
    match values {
        [v] => Ok(*v),
        _ => Err(format!(
            "state entry '{key}' holds {} values, expected 1",
            values.len()
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_come_back_with_their_kind_and_missing_ones_are_named() {
        let mut s = FixState::new().with_per_particle(true);
        s.put_real("mass", 2.5);
        s.put_integers("ids", vec![1, 2]);
        s.put_text("mode", "exact");
        assert_eq!(s.real("mass"), Ok(2.5));
        assert_eq!(s.integers("ids"), Ok(&[1, 2][..]));
        assert_eq!(s.text("mode"), Ok("exact"));
        assert!(s.per_particle());
        assert_eq!(
            s.integer("ids").unwrap_err(),
            "state entry 'ids' holds 2 values, expected 1"
        );
        assert_eq!(
            s.real("ids").unwrap_err(),
            "state entry 'ids' does not hold reals"
        );
        assert_eq!(s.text("x").unwrap_err(), "state entry 'x' is missing");
    }
}
