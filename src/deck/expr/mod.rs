//! The formula language of LIGGGHTS 3.8 equal-style and atom-style variables.
//!
//! A formula such as `(2^3+sqrt(16)*(1-0.5)/2)*exp(0)-abs(-1)` or `x*vy/vol + c_temp[2]` is
//! parsed once with [`parse`] into an [`Expr`] tree and then evaluated any number of times:
//! [`Expr::eval`] for an equal-style variable (one number), [`Expr::eval_atom`] for an
//! atom-style variable (one number per particle). Everything that lives in the simulation
//! (thermo keywords, computes, fixes, other variables, particle properties, group functions,
//! the timestep) is asked for through the [`Context`] trait, so this module has no engine
//! dependency and can be tested on its own.
//!
//! The language follows the LIGGGHTS manual (`variable` command) and, where the manual is
//! silent or wrong, what the real `liggghts` 3.8 binary does (the tests record each such
//! finding):
//!
//! * precedence, highest first: unary `-` and `!`; `^`; `* / %`; `+ -`; `< <= > >=`;
//!   `== !=`; `&&`; `||`. Every binary operator is left-associative, also `^`
//!   (`2^3^2` is 64) and the comparisons (`3<2<1` is 1); unary minus binds tighter than
//!   `^` (`-2^2` is 4). There is no unary `+`.
//! * comparisons and logical operators give 1.0 or 0.0; both operands of `&&` and `||` are
//!   always evaluated (no short circuit: `0&&1/0` is an error).
//! * `x/0`, `x%0`, `sqrt` of a negative, `ln`/`log` of a non-positive value, `asin`/`acos`
//!   outside [-1, 1] are errors, and so is `x^0` ("Power by 0" in LIGGGHTS 3.8). A negative
//!   base to a fractional power gives NaN, as in LIGGGHTS.
//! * `round` rounds halves toward +infinity (`round(-2.5)` is -2), unlike C's `round`.
//! * `random()`/`normal()` seeds must be primes greater than 10000.
//!
//! Deliberate differences: whitespace is allowed between any two tokens (LIGGGHTS rejects
//! `sqrt (4)` and `count(all )`), malformed numbers such as `1e` or `1.2.3` are errors
//! (LIGGGHTS reads them as 1 and 1.2), and `radius` and `density` are accepted as atom
//! fields (the manual lists `density`, LIGGGHTS 3.8 rejects both; `radius` means `r`).
//!
//! Files: here the tree ([`Expr`], [`Reference`]), its errors and the [`Context`] it asks;
//! `grammar` turns text into the tree, `eval` evaluates it, `ops` holds the operators and
//! math functions, `functions` the atom fields and the group, reduction and mask
//! functions, `random` the generators of `random()` and `normal()`, and `tests` the cases,
//! each LIGGGHTS finding among them.

use std::cell::Cell;
use std::fmt;

mod eval;
mod functions;
mod grammar;
mod ops;
mod random;
#[cfg(test)]
mod tests;

use eval::*;
pub use functions::*;
use grammar::*;
pub use ops::*;
pub use random::*;

/// How deeply parentheses, function calls and prefix operators may nest, and how deep the
/// parsed tree may be (each operator chain, call and prefix operator is one level), before
/// the formula is rejected: this keeps evaluation from overflowing the stack.
pub const MAX_NESTING: usize = 256;

/// An error in a formula: where it is and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ExprError {
    /// Byte offset into the formula text of the offending token (the formula's length when
    /// the formula ends too early).
    pub offset: usize,
    /// What is wrong, e.g. `unknown function 'sqr' (did you mean 'sqrt'?)`.
    pub message: String,
}

impl ExprError {
    /// An error at `offset` with `message`.
    pub fn new(offset: usize, message: impl Into<String>) -> Self {
        ExprError {
            offset,
            message: message.into(),
        }
    }
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at byte {})", self.message, self.offset)
    }
}

impl std::error::Error for ExprError {}

/// Where the simulation is in time, for the functions that depend on the timestep
/// (`ramp`, `stagger`, `logfreq`, `stride`, `vdisplace`, `swiggle`, `cwiggle`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TimestepInfo {
    /// The current timestep.
    pub step: i64,
    /// The step the current run (or series of runs, with `run ... start N`) began on:
    /// "startstep" in the manual's formulas.
    pub start_step: i64,
    /// The step the current run (or series, with `run ... stop N`) ends on: "stopstep".
    pub stop_step: i64,
    /// The timestep size.
    pub dt: f64,
    /// True while a run is in progress; `ramp`, `vdisplace`, `swiggle` and `cwiggle` are
    /// errors between runs, as in LIGGGHTS.
    pub in_run: bool,
}

/// Which kind of command a `c_`/`f_` reference names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Provider {
    /// A compute (`c_ID`).
    Compute,
    /// A fix (`f_ID`).
    Fix,
}

impl Provider {
    /// The reference prefix: `c_` or `f_`.
    pub fn prefix(self) -> &'static str {
        match self {
            Provider::Compute => "c_",
            Provider::Fix => "f_",
        }
    }
}

/// What a formula asks of the simulation. Every method returns the value or an error
/// message (which becomes the [`ExprError`] message, located at the reference).
///
/// In atom-style evaluation ([`Expr::eval_atom`]) the particle's local index is passed as
/// `atom`/`i`, so that per-atom quantities resolve to that particle's value; in equal-style
/// evaluation it is `None`.
///
/// The methods with default bodies are optional capabilities: the defaults report that the
/// feature is not supported.
pub trait Context {
    /// `v_name` (`index` None) or `v_name[I]` (`index` Some(I): atom I's value of an
    /// atom-style variable) in an equal-style formula, and `v_name[I]` in an atom-style one.
    fn variable(&mut self, name: &str, index: Option<usize>) -> Result<f64, String>;

    /// The thermo keyword `name` (`step`, `dt`, `vol`, `xlo`, `atoms`, `ke`, ...), or None if
    /// there is no such keyword (the formula then reports `unknown thermo keyword`).
    fn thermo_keyword(&mut self, name: &str) -> Option<Result<f64, String>>;

    /// `c_ID` (`index` None) or `c_ID[I]`: a global scalar or the Ith element of a global
    /// vector when `atom` is None; with `atom` Some(i) (atom-style), particle i's value of a
    /// per-atom vector, or of column I of a per-atom array (a global value stays global).
    fn compute(
        &mut self,
        id: &str,
        index: Option<usize>,
        atom: Option<usize>,
    ) -> Result<f64, String>;

    /// `f_ID` or `f_ID[I]`, with the same meaning of `index` and `atom` as [`Context::compute`].
    fn fix(&mut self, id: &str, index: Option<usize>, atom: Option<usize>) -> Result<f64, String>;

    /// An atom value: `name[atom_id]` (`x[3]`, `vz[1]`, `mass[2]`) for the particle with
    /// that atom ID. `name` is one of [`AtomField::name`].
    fn atom_value(&mut self, name: &str, atom_id: i64) -> Result<f64, String>;

    /// An atom vector (`x`, `vz`, `mass`, `r`, ...) in atom-style evaluation: the value for
    /// the particle with local index `i`. `name` is one of [`AtomField::name`].
    fn atom_vector(&mut self, name: &str, i: usize) -> Result<f64, String>;

    /// A group function such as `count(all)`, `mass(g)`, `xcm(g,x)`, `bound(all,zmax)`,
    /// `inertia(g,xy)`, or its region form `count(g,region)`, `xcm(g,x,region)`: `name` is
    /// the function, `args` the group ID, then the dim/dir/dimdim if the function takes one,
    /// then the region ID if given.
    fn group_function(&mut self, name: &str, args: &[&str]) -> Result<f64, String>;

    /// The current step, the run's start/stop steps and dt.
    fn timestep_info(&mut self) -> TimestepInfo;

    /// `v_name` (no index) in atom-style evaluation: particle i's value of an atom-style
    /// variable, or the value of an equal-style one. Default: `variable(name, None)`.
    fn atom_variable(&mut self, name: &str, i: usize) -> Result<f64, String> {
        let _ = i;
        self.variable(name, None)
    }

    /// `c_ID[I][J]` or `f_ID[I][J]`: element I,J of a global array, or atom I's Jth value of
    /// a per-atom array. None if not supported (the default).
    fn array_element(
        &mut self,
        provider: Provider,
        id: &str,
        i: usize,
        j: usize,
    ) -> Option<Result<f64, String>> {
        let _ = (provider, id, i, j);
        None
    }

    /// The global vector of a compute or fix (`column` None), or column J of its global
    /// array (`column` Some(J)), for `sum() min() max() ave() trap()`. None if not
    /// supported (the default).
    fn global_vector(
        &mut self,
        provider: Provider,
        id: &str,
        column: Option<usize>,
    ) -> Option<Result<Vec<f64>, String>> {
        let _ = (provider, id, column);
        None
    }

    /// Whether the particle with local index `i` is in `group` (`gmask`), in `region`
    /// (`rmask`), or in both (`grmask`). None if not supported (the default).
    fn in_group_region(
        &mut self,
        group: Option<&str>,
        region: Option<&str>,
        i: usize,
    ) -> Option<Result<bool, String>> {
        let _ = (group, region, i);
        None
    }
}

/// A name written in a formula (group ID, region ID, dim, variable name) and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Name {
    /// The name as written.
    pub text: String,
    /// Byte offset of the name in the formula.
    pub offset: usize,
}

/// A parsed formula. Every variant that can fail at evaluation keeps the byte offset of its
/// token, so that errors point at it.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    /// A number literal, or the constant `PI`.
    Number(f64),
    /// `-x` or `!x`.
    Unary {
        /// The operator.
        op: UnaryOp,
        /// The operand.
        operand: Box<Expr>,
        /// Byte offset of the operator.
        offset: usize,
    },
    /// `first op1 rhs1 op2 rhs2 ...` with operators of one precedence level, evaluated left
    /// to right: ((first op1 rhs1) op2 rhs2) ...
    Chain {
        /// The leftmost operand.
        first: Box<Expr>,
        /// The operations, left to right.
        rest: Vec<Operation>,
    },
    /// A math function call such as `sqrt(x)` or `stagger(x,y)`.
    Math {
        /// The function.
        func: MathFunc,
        /// The arguments, `func.arity()` of them.
        args: Vec<Expr>,
        /// Byte offset of the function name.
        offset: usize,
    },
    /// `random(lo,hi,seed)` or `normal(mu,sigma,seed)`, with the generator state of this
    /// call site.
    Random {
        /// Uniform or normal.
        distribution: Distribution,
        /// The three arguments.
        args: Vec<Expr>,
        /// Byte offset of the function name.
        offset: usize,
        /// The generator, seeded on first evaluation.
        state: Cell<RandomState>,
    },
    /// A thermo keyword such as `step` or `vol`, resolved by [`Context::thermo_keyword`].
    Thermo {
        /// The keyword.
        name: String,
        /// Byte offset of the keyword.
        offset: usize,
    },
    /// An atom value `x[ID]`: a property of the particle with atom ID `id`.
    AtomValue {
        /// The property.
        field: AtomField,
        /// The atom ID between the brackets (positive).
        id: i64,
        /// Byte offset of the property name.
        offset: usize,
    },
    /// An atom vector such as `x` or `vz`: one value per particle (atom-style only).
    AtomVector {
        /// The property.
        field: AtomField,
        /// Byte offset of the name.
        offset: usize,
    },
    /// `c_ID`, `c_ID[I]` or `c_ID[I][J]`.
    Compute(Indexed),
    /// `f_ID`, `f_ID[I]` or `f_ID[I][J]`.
    Fix(Indexed),
    /// `v_name` or `v_name[I]`.
    Variable {
        /// The variable name.
        name: String,
        /// I, if given.
        index: Option<usize>,
        /// Byte offset of `v_`.
        offset: usize,
    },
    /// A group function such as `xcm(g,x)` or `count(all,region)`.
    Group {
        /// The function.
        func: GroupFunc,
        /// The group ID.
        group: Name,
        /// The dim/dir/dimdim argument, for functions that take one.
        component: Option<Name>,
        /// The region ID, for the region form.
        region: Option<Name>,
        /// Byte offset of the function name.
        offset: usize,
    },
    /// `sum() min() max() ave() trap()` of a compute's or fix's global vector
    /// (`c_ID`) or global array column (`c_ID[J]`).
    Reduce {
        /// The reduction.
        func: ReduceFunc,
        /// Compute or fix.
        provider: Provider,
        /// Its ID.
        id: String,
        /// The array column J, if given.
        column: Option<usize>,
        /// Byte offset of the `c_`/`f_` reference.
        reference_offset: usize,
        /// Byte offset of the function name.
        offset: usize,
    },
    /// `gmask(group)`, `rmask(region)` or `grmask(group,region)` (atom-style only).
    Mask {
        /// The function.
        func: MaskFunc,
        /// The group, for gmask and grmask.
        group: Option<Name>,
        /// The region, for rmask and grmask.
        region: Option<Name>,
        /// Byte offset of the function name.
        offset: usize,
    },
    /// `next(name)` of a file-style variable; parsed, but evaluating it is not supported.
    Next {
        /// The file-style variable.
        variable: Name,
        /// Byte offset of the function name.
        offset: usize,
    },
}

/// A compute or fix reference with its indices: `c_ID`, `c_ID[I]` or `c_ID[I][J]` (or `f_`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Indexed {
    /// The compute or fix ID.
    pub id: String,
    /// I, if given.
    pub index: Option<usize>,
    /// J, if given.
    pub column: Option<usize>,
    /// Byte offset of `c_` or `f_`.
    pub offset: usize,
}

/// Something a formula refers to that must exist in the simulation, as returned by
/// [`Expr::references`], with the byte offset where it is written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Reference {
    /// `c_ID`, `c_ID[I]`, `c_ID[I][J]`, also inside `sum(c_ID[J])` and friends (then J is
    /// `index`).
    Compute(Indexed),
    /// `f_ID`, `f_ID[I]`, `f_ID[I][J]`, also inside `sum(f_ID)` and friends.
    Fix(Indexed),
    /// `v_name` or `v_name[I]`.
    Variable {
        /// The variable name.
        name: String,
        /// The index, if given.
        index: Option<usize>,
        /// Byte offset.
        offset: usize,
    },
    /// A thermo keyword.
    ThermoKeyword {
        /// The keyword.
        name: String,
        /// Byte offset.
        offset: usize,
    },
    /// A group ID in a group or mask function.
    Group {
        /// The group ID.
        name: String,
        /// Byte offset.
        offset: usize,
    },
    /// A region ID in a group or mask function.
    Region {
        /// The region ID.
        name: String,
        /// Byte offset.
        offset: usize,
    },
    /// The file-style variable of `next(name)`.
    FileVariable {
        /// The variable name.
        name: String,
        /// Byte offset.
        offset: usize,
    },
}

/// Parses a formula into an [`Expr`], or reports the first syntax error with its offset.
pub fn parse(text: &str) -> Result<Expr, ExprError> {
    match (Grammar { src: text }).formula() {
        Ok((_, expr)) => Ok(expr),
        Err(nom::Err::Error(e) | nom::Err::Failure(e)) => Err(ExprError::new(
            text.len() - e.at.len(),
            e.message.unwrap_or_else(|| "invalid syntax".into()),
        )),
        Err(nom::Err::Incomplete(_)) => Err(ExprError::new(text.len(), "incomplete formula")),
    }
}

/// Parses and evaluates an equal-style formula: `parse(text)?.eval(ctx)`.
pub fn evaluate(text: &str, ctx: &mut dyn Context) -> Result<f64, ExprError> {
    parse(text)?.eval(ctx)
}
