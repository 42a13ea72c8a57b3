//! The variable table of the deck language (LIGGGHTS `variable` command), with the
//! redefinition and exhaustion rules of its manual.

use indexmap::IndexMap;

/// A variable's style and stored strings.
#[derive(Clone, Debug, PartialEq)]
pub enum Variable {
    /// `index` (also `world`, `universe`, `file`): a list of strings and which one is current.
    Index {
        /// The strings.
        values: Vec<String>,
        /// 0-based position of the current string.
        current: usize,
    },
    /// `loop N1 N2 [pad]` (also `uloop`): the integers N1..=N2, optionally zero-padded.
    Loop {
        /// Current value.
        current: i64,
        /// Last value.
        last: i64,
        /// Width to zero-pad to, 0 for none.
        pad: usize,
    },
    /// `string`: one string, redefinable.
    Str(String),
    /// `getenv`: the value of an environment variable, read when used.
    Getenv(String),
    /// `equal`: a formula evaluated when used.
    Equal(String),
    /// `atom`: a formula evaluated per particle.
    Atom(String),
    /// `format`: an equal-style variable's value rendered with a printf format.
    Format {
        /// Name of the equal-style variable.
        variable: String,
        /// The printf format, e.g. `%.3f`.
        format: String,
    },
}

impl Variable {
    /// The style name, as written in the deck.
    pub fn style(&self) -> &'static str {
        match self {
            Variable::Index { .. } => "index",
            Variable::Loop { .. } => "loop",
            Variable::Str(_) => "string",
            Variable::Getenv(_) => "getenv",
            Variable::Equal(_) => "equal",
            Variable::Atom(_) => "atom",
            Variable::Format { .. } => "format",
        }
    }

    /// Styles that a later `variable` command redefines instead of ignoring.
    fn redefinable(&self) -> bool {
        matches!(
            self,
            Variable::Str(_)
                | Variable::Getenv(_)
                | Variable::Equal(_)
                | Variable::Atom(_)
                | Variable::Format { .. }
        )
    }

    /// The current string of a list style, or `None` for formula styles.
    pub fn current_text(&self) -> Option<String> {
        match self {
            Variable::Index { values, current } => Some(values[*current].clone()),
            Variable::Loop { current, pad, .. } => Some(format!("{current:0pad$}")),
            Variable::Str(s) => Some(s.clone()),
            Variable::Getenv(name) => Some(std::env::var(name).unwrap_or_default()),
            _ => None,
        }
    }
}

/// What a `variable` command did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defined {
    /// The variable is new or was redefined.
    Set,
    /// The variable existed with a list style and the command was ignored (manual rule).
    Ignored,
}

/// All variables of a run, in definition order.
#[derive(Clone, Debug, Default)]
pub struct Variables {
    table: IndexMap<String, Variable>,
}

impl Variables {
    /// Defines `name` following the manual: an existing index/loop variable is kept and the
    /// command ignored; string/getenv/equal/atom/format are redefined; a style change of a
    /// kept variable is an error.
    pub fn define(&mut self, name: &str, var: Variable) -> Result<Defined, String> {
        match self.table.get_mut(name) {
            None => {
                self.table.insert(name.to_string(), var);
                Ok(Defined::Set)
            }
            Some(old) if old.redefinable() && var.redefinable() => {
                *old = var;
                Ok(Defined::Set)
            }
            Some(old) if old.style() == var.style() || !old.redefinable() && !var.redefinable() => {
                Ok(Defined::Ignored)
            }
            Some(old) => Err(format!(
                "variable '{name}' is already defined with style {}; it cannot be redefined as {}",
                old.style(),
                var.style()
            )),
        }
    }

    /// Removes a variable; returns whether it existed.
    pub fn delete(&mut self, name: &str) -> bool {
        self.table.shift_remove(name).is_some()
    }

    /// Looks a variable up.
    pub fn get(&self, name: &str) -> Option<&Variable> {
        self.table.get(name)
    }

    /// All names, for suggestions.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.table.keys().map(String::as_str)
    }

    /// Advances a list variable (`next`). Returns `Ok(true)` when it was exhausted and has
    /// been removed (the caller then skips the next `jump`).
    pub fn advance(&mut self, name: &str) -> Result<bool, String> {
        let exhausted = match self.table.get_mut(name) {
            None => return Err(format!("variable '{name}' is not defined")),
            Some(Variable::Index { values, current }) => {
                *current += 1;
                *current >= values.len()
            }
            Some(Variable::Loop { current, last, .. }) => {
                *current += 1;
                *current > *last
            }
            Some(other) => {
                return Err(format!(
                    "'next' needs an index or loop variable; '{name}' has style {}",
                    other.style()
                ))
            }
        };
        if exhausted {
            self.table.shift_remove(name);
        }
        Ok(exhausted)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn index(values: &[&str]) -> Variable {
        Variable::Index {
            values: values.iter().map(|s| s.to_string()).collect(),
            current: 0,
        }
    }

    #[test]
    fn index_variables_are_not_redefined_so_command_line_values_win() {
        let mut v = Variables::default();
        assert_eq!(v.define("N", index(&["5000"])), Ok(Defined::Set));
        assert_eq!(v.define("N", index(&["1000"])), Ok(Defined::Ignored));
        assert_eq!(v.get("N").unwrap().current_text().unwrap(), "5000");
    }

    #[test]
    fn equal_and_string_variables_are_redefined() {
        let mut v = Variables::default();
        v.define("a", Variable::Equal("1".into())).unwrap();
        v.define("a", Variable::Equal("2".into())).unwrap();
        assert_eq!(v.get("a"), Some(&Variable::Equal("2".into())));
        assert!(v.define("a", index(&["x"])).is_err());
    }

    #[test]
    fn loops_pad_and_exhaust() {
        let mut v = Variables::default();
        let lp = Variable::Loop {
            current: 9,
            last: 10,
            pad: 3,
        };
        v.define("i", lp).unwrap();
        assert_eq!(v.get("i").unwrap().current_text().unwrap(), "009");
        assert_eq!(v.advance("i"), Ok(false));
        assert_eq!(v.get("i").unwrap().current_text().unwrap(), "010");
        assert_eq!(v.advance("i"), Ok(true));
        assert!(v.get("i").is_none());
    }
}
