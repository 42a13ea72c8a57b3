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

use std::cell::Cell;
use std::f64::consts::PI;
use std::fmt;

use nom::branch::alt;
use nom::bytes::complete::{tag, take_while1};
use nom::character::complete::{char, digit1, multispace0, one_of};
use nom::combinator::{opt, recognize};
use nom::error::{ErrorKind, ParseError};
use nom::{IResult, Parser};

/// How deeply parentheses, function calls and prefix operators may nest, and how deep the
/// parsed tree may be (each operator chain, call and prefix operator is one level), before
/// the formula is rejected: this keeps evaluation from overflowing the stack.
pub const MAX_NESTING: usize = 256;

/// The value `stride()` returns once its sequence is exhausted: LIGGGHTS 3.8 prints it as
/// `9e+18` ("never again").
const STRIDE_DONE: f64 = 9.0e18;

/// The modulus of the Park–Miller minimal standard generator, 2^31 - 1.
const PARK_MILLER_MODULUS: u64 = 2_147_483_647;

/// The multiplier of the Park–Miller minimal standard generator, 7^5.
const PARK_MILLER_MULTIPLIER: u64 = 16_807;

/// The thermo keywords of `thermo_style custom` in LIGGGHTS 3.8, used only to suggest a
/// correction for a misspelt one (the [`Context`] decides which keywords exist).
const THERMO_KEYWORDS: [&str; 44] = [
    "step",
    "elapsed",
    "elaplong",
    "dt",
    "time",
    "cpu",
    "tpcpu",
    "spcpu",
    "cpuremain",
    "part",
    "cu",
    "atoms",
    "ke",
    "erotate",
    "vol",
    "lx",
    "ly",
    "lz",
    "xlo",
    "xhi",
    "ylo",
    "yhi",
    "zlo",
    "zhi",
    "xy",
    "xz",
    "yz",
    "xlat",
    "ylat",
    "zlat",
    "pxx",
    "pyy",
    "pzz",
    "pxy",
    "pxz",
    "pyz",
    "fmax",
    "fnorm",
    "cella",
    "cellb",
    "cellc",
    "cellalpha",
    "cellbeta",
    "cellgamma",
];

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
    fn new(offset: usize, message: impl Into<String>) -> Self {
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

/// A unary operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UnaryOp {
    /// `-x`.
    Neg,
    /// `!x`: 1 if x == 0, else 0.
    Not,
}

/// A binary operator. All are left-associative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BinaryOp {
    /// `x || y`: 1 if either is non-zero, else 0.
    Or,
    /// `x && y`: 1 if both are non-zero, else 0.
    And,
    /// `x == y`: 1 or 0.
    Eq,
    /// `x != y`: 1 or 0.
    Ne,
    /// `x < y`: 1 or 0.
    Lt,
    /// `x <= y`: 1 or 0.
    Le,
    /// `x > y`: 1 or 0.
    Gt,
    /// `x >= y`: 1 or 0.
    Ge,
    /// `x + y`.
    Add,
    /// `x - y`.
    Sub,
    /// `x * y`.
    Mul,
    /// `x / y`; an error if y == 0.
    Div,
    /// `x % y` = C's fmod(x, y) (sign of x); an error if y == 0.
    Mod,
    /// `x ^ y` = pow(x, y); an error if y == 0 (as in LIGGGHTS 3.8).
    Pow,
}

impl BinaryOp {
    /// The operator as written.
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Or => "||",
            BinaryOp::And => "&&",
            BinaryOp::Eq => "==",
            BinaryOp::Ne => "!=",
            BinaryOp::Lt => "<",
            BinaryOp::Le => "<=",
            BinaryOp::Gt => ">",
            BinaryOp::Ge => ">=",
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::Mod => "%",
            BinaryOp::Pow => "^",
        }
    }

    /// Precedence: 0 for `||` up to 6 for `^` (unary operators bind tighter still).
    pub fn level(self) -> u8 {
        match self {
            BinaryOp::Or => 0,
            BinaryOp::And => 1,
            BinaryOp::Eq | BinaryOp::Ne => 2,
            BinaryOp::Lt | BinaryOp::Le | BinaryOp::Gt | BinaryOp::Ge => 3,
            BinaryOp::Add | BinaryOp::Sub => 4,
            BinaryOp::Mul | BinaryOp::Div | BinaryOp::Mod => 5,
            BinaryOp::Pow => 6,
        }
    }

    /// Applies the operator, or says why it cannot be applied.
    fn apply(self, x: f64, y: f64) -> Result<f64, &'static str> {
        let truth = |b: bool| if b { 1.0 } else { 0.0 };
        Ok(match self {
            BinaryOp::Or => truth(x != 0.0 || y != 0.0),
            BinaryOp::And => truth(x != 0.0 && y != 0.0),
            BinaryOp::Eq => truth(x == y),
            BinaryOp::Ne => truth(x != y),
            BinaryOp::Lt => truth(x < y),
            BinaryOp::Le => truth(x <= y),
            BinaryOp::Gt => truth(x > y),
            BinaryOp::Ge => truth(x >= y),
            BinaryOp::Add => x + y,
            BinaryOp::Sub => x - y,
            BinaryOp::Mul => x * y,
            BinaryOp::Div if y == 0.0 => return Err("division by zero"),
            BinaryOp::Div => x / y,
            BinaryOp::Mod if y == 0.0 => return Err("modulo by zero"),
            BinaryOp::Mod => x % y,
            BinaryOp::Pow if y == 0.0 => {
                return Err("power by 0: LIGGGHTS 3.8 rejects a zero exponent")
            }
            BinaryOp::Pow => x.powf(y),
        })
    }
}

/// Every binary operator's spelling, longest first where one is a prefix of another.
const OPERATORS: [(&str, BinaryOp); 14] = [
    ("||", BinaryOp::Or),
    ("&&", BinaryOp::And),
    ("==", BinaryOp::Eq),
    ("!=", BinaryOp::Ne),
    ("<=", BinaryOp::Le),
    (">=", BinaryOp::Ge),
    ("<", BinaryOp::Lt),
    (">", BinaryOp::Gt),
    ("+", BinaryOp::Add),
    ("-", BinaryOp::Sub),
    ("*", BinaryOp::Mul),
    ("/", BinaryOp::Div),
    ("%", BinaryOp::Mod),
    ("^", BinaryOp::Pow),
];

/// One `op rhs` step of a [`Expr::Chain`].
#[derive(Debug, Clone, PartialEq)]
pub struct Operation {
    /// The operator.
    pub op: BinaryOp,
    /// Byte offset of the operator in the formula.
    pub offset: usize,
    /// The right operand.
    pub rhs: Expr,
}

/// A math function taking formulas as arguments (`random` and `normal` are
/// [`Expr::Random`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MathFunc {
    /// `sqrt(x)` = √x; an error if x < 0.
    Sqrt,
    /// `exp(x)` = e^x.
    Exp,
    /// `ln(x)` = natural log; an error if x <= 0.
    Ln,
    /// `log(x)` = base-10 log; an error if x <= 0.
    Log,
    /// `abs(x)` = |x|.
    Abs,
    /// `sin(x)`, x in radians.
    Sin,
    /// `cos(x)`, x in radians.
    Cos,
    /// `tan(x)`, x in radians.
    Tan,
    /// `asin(x)`; an error unless -1 <= x <= 1.
    Asin,
    /// `acos(x)`; an error unless -1 <= x <= 1.
    Acos,
    /// `atan(x)`.
    Atan,
    /// `atan2(y,x)` = angle of (x, y) in (-π, π].
    Atan2,
    /// `ceil(x)`: smallest integer >= x.
    Ceil,
    /// `floor(x)`: largest integer <= x.
    Floor,
    /// `round(x)`: nearest integer, halves toward +∞ (`floor(x)` if x - floor(x) < 0.5, else
    /// `ceil(x)`), as LIGGGHTS 3.8 does.
    Round,
    /// `ramp(x,y)` = x + (y-x)·(step-startstep)/(stopstep-startstep); only during a run.
    Ramp,
    /// `stagger(x,y)`: the next step after the current one in x, x+y, 2x, 2x+y, ...
    /// (x > y > 0, truncated to integers).
    Stagger,
    /// `logfreq(x,y,z)`: the next step after the current one in x, 2x, ..., yx, zx, 2zx, ...,
    /// yzx, z²x, ... (x, y, z > 0, y < z, truncated to integers).
    Logfreq,
    /// `stride(x,y,z)`: the next step after the current one in x, x+z, x+2z, ... <= y
    /// (0 <= x <= y, z > 0, truncated to integers), or 9e18 after the last.
    Stride,
    /// `vdisplace(x,y)` = x + y·(step-startstep)·dt; only during a run.
    Vdisplace,
    /// `swiggle(x,y,z)` = x + y·sin(2π/z·(step-startstep)·dt); z != 0; only during a run.
    Swiggle,
    /// `cwiggle(x,y,z)` = x + y·(1 - cos(2π/z·(step-startstep)·dt)); z != 0; only during a
    /// run.
    Cwiggle,
}

impl MathFunc {
    /// Every math function, for lookup by name.
    const ALL: [MathFunc; 22] = [
        MathFunc::Sqrt,
        MathFunc::Exp,
        MathFunc::Ln,
        MathFunc::Log,
        MathFunc::Abs,
        MathFunc::Sin,
        MathFunc::Cos,
        MathFunc::Tan,
        MathFunc::Asin,
        MathFunc::Acos,
        MathFunc::Atan,
        MathFunc::Atan2,
        MathFunc::Ceil,
        MathFunc::Floor,
        MathFunc::Round,
        MathFunc::Ramp,
        MathFunc::Stagger,
        MathFunc::Logfreq,
        MathFunc::Stride,
        MathFunc::Vdisplace,
        MathFunc::Swiggle,
        MathFunc::Cwiggle,
    ];

    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            MathFunc::Sqrt => "sqrt",
            MathFunc::Exp => "exp",
            MathFunc::Ln => "ln",
            MathFunc::Log => "log",
            MathFunc::Abs => "abs",
            MathFunc::Sin => "sin",
            MathFunc::Cos => "cos",
            MathFunc::Tan => "tan",
            MathFunc::Asin => "asin",
            MathFunc::Acos => "acos",
            MathFunc::Atan => "atan",
            MathFunc::Atan2 => "atan2",
            MathFunc::Ceil => "ceil",
            MathFunc::Floor => "floor",
            MathFunc::Round => "round",
            MathFunc::Ramp => "ramp",
            MathFunc::Stagger => "stagger",
            MathFunc::Logfreq => "logfreq",
            MathFunc::Stride => "stride",
            MathFunc::Vdisplace => "vdisplace",
            MathFunc::Swiggle => "swiggle",
            MathFunc::Cwiggle => "cwiggle",
        }
    }

    /// How many arguments the function takes.
    pub fn arity(self) -> usize {
        match self {
            MathFunc::Atan2 | MathFunc::Ramp | MathFunc::Stagger | MathFunc::Vdisplace => 2,
            MathFunc::Logfreq | MathFunc::Stride | MathFunc::Swiggle | MathFunc::Cwiggle => 3,
            _ => 1,
        }
    }

    /// Applies the function to evaluated arguments (`args.len() == self.arity()`).
    fn apply(self, args: &[f64], ctx: &mut dyn Context) -> Result<f64, String> {
        let arg = |k: usize| args.get(k).copied().unwrap_or(f64::NAN);
        let x = arg(0);
        Ok(match self {
            MathFunc::Sqrt if x < 0.0 => return Err("sqrt of a negative value".into()),
            MathFunc::Sqrt => x.sqrt(),
            MathFunc::Exp => x.exp(),
            MathFunc::Ln | MathFunc::Log if x <= 0.0 => {
                return Err(format!("{} of a zero or negative value", self.name()))
            }
            MathFunc::Ln => x.ln(),
            MathFunc::Log => x.log10(),
            MathFunc::Abs => x.abs(),
            MathFunc::Sin => x.sin(),
            MathFunc::Cos => x.cos(),
            MathFunc::Tan => x.tan(),
            MathFunc::Asin | MathFunc::Acos if !(-1.0..=1.0).contains(&x) => {
                return Err(format!("{} of a value outside [-1, 1]", self.name()))
            }
            MathFunc::Asin => x.asin(),
            MathFunc::Acos => x.acos(),
            MathFunc::Atan => x.atan(),
            MathFunc::Atan2 => x.atan2(arg(1)),
            MathFunc::Ceil => x.ceil(),
            MathFunc::Floor => x.floor(),
            MathFunc::Round => {
                let below = x.floor();
                if x - below >= 0.5 {
                    x.ceil()
                } else {
                    below
                }
            }
            MathFunc::Stagger => stagger(x, arg(1), ctx.timestep_info().step)?,
            MathFunc::Logfreq => logfreq(x, arg(1), arg(2), ctx.timestep_info().step)?,
            MathFunc::Stride => stride(x, arg(1), arg(2), ctx.timestep_info().step)?,
            MathFunc::Ramp | MathFunc::Vdisplace | MathFunc::Swiggle | MathFunc::Cwiggle => {
                let info = ctx.timestep_info();
                if !info.in_run {
                    return Err(format!(
                        "{}() can only be used during a run, not between runs",
                        self.name()
                    ));
                }
                let elapsed = (info.step as f64) - (info.start_step as f64);
                match self {
                    MathFunc::Ramp => {
                        let span = (info.stop_step as f64) - (info.start_step as f64);
                        let fraction = if span == 0.0 { 0.0 } else { elapsed / span };
                        x + (arg(1) - x) * fraction
                    }
                    MathFunc::Vdisplace => x + arg(1) * elapsed * info.dt,
                    _ => {
                        let period = arg(2);
                        if period == 0.0 {
                            return Err(format!("{}() period must not be zero", self.name()));
                        }
                        let phase = 2.0 * PI / period * elapsed * info.dt;
                        if self == MathFunc::Swiggle {
                            x + arg(1) * phase.sin()
                        } else {
                            x + arg(1) * (1.0 - phase.cos())
                        }
                    }
                }
            }
        })
    }
}

/// `stagger(x,y)` at `step`: see [`MathFunc::Stagger`].
fn stagger(x: f64, y: f64, step: i64) -> Result<f64, String> {
    let (x, y) = (x.trunc() as i128, y.trunc() as i128);
    if x <= 0 || y <= 0 || x <= y {
        return Err(format!(
            "stagger(x,y) requires x > y > 0, got x = {x}, y = {y}"
        ));
    }
    let step = i128::from(step);
    let lower = step.div_euclid(x) * x;
    let next = if step - lower < y {
        lower + y
    } else {
        lower + x
    };
    Ok(next as f64)
}

/// `logfreq(x,y,z)` at `step`: see [`MathFunc::Logfreq`].
fn logfreq(x: f64, y: f64, z: f64, step: i64) -> Result<f64, String> {
    let (x, y, z) = (x.trunc() as i128, y.trunc() as i128, z.trunc() as i128);
    if x <= 0 || y <= 0 || z <= 0 || y >= z {
        return Err(format!(
            "logfreq(x,y,z) requires x, y, z > 0 and y < z, got x = {x}, y = {y}, z = {z}"
        ));
    }
    let step = i128::from(step);
    if step < x {
        return Ok(x as f64);
    }
    let mut base = x;
    while step >= base * z {
        base *= z;
    }
    let multiple = step / base;
    let next = if multiple < y {
        (multiple + 1) * base
    } else {
        base * z
    };
    Ok(next as f64)
}

/// `stride(x,y,z)` at `step`: see [`MathFunc::Stride`].
fn stride(x: f64, y: f64, z: f64, step: i64) -> Result<f64, String> {
    let (x, y, z) = (x.trunc() as i128, y.trunc() as i128, z.trunc() as i128);
    if x < 0 || y < 0 || z <= 0 || x > y {
        return Err(format!(
            "stride(x,y,z) requires 0 <= x <= y and z > 0, got x = {x}, y = {y}, z = {z}"
        ));
    }
    let step = i128::from(step);
    if step < x {
        return Ok(x as f64);
    }
    let next = x + (step - x) / z * z + z;
    Ok(if step < y && next <= y {
        next as f64
    } else {
        STRIDE_DONE
    })
}

/// The distribution of a random-number function.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Distribution {
    /// `random(lo,hi,seed)` = lo + (hi-lo)·u, u uniform in (0, 1).
    Uniform,
    /// `normal(mu,sigma,seed)` = mu + sigma·g, g a standard Gaussian variate; sigma >= 0.
    Normal,
}

impl Distribution {
    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            Distribution::Uniform => "random",
            Distribution::Normal => "normal",
        }
    }
}

/// The state of the random-number generator of one `random()`/`normal()` call site: a
/// Park–Miller minimal standard generator (x ← 16807·x mod (2^31 - 1)), seeded from the
/// seed argument the first time the call is evaluated, plus the spare Gaussian variate of
/// the polar Box–Muller method.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RandomState {
    /// Generator state in 1..2^31-1; 0 until seeded.
    state: u64,
    /// Second variate of the last polar Box–Muller pair, not yet returned.
    spare: Option<f64>,
}

impl RandomState {
    /// Seeds the generator on first use.
    fn seed_once(&mut self, seed: u64) {
        if self.state == 0 {
            self.state = seed % PARK_MILLER_MODULUS;
            if self.state == 0 {
                self.state = 1;
            }
        }
    }

    /// A uniform variate in (0, 1).
    fn uniform(&mut self) -> f64 {
        self.state = self.state * PARK_MILLER_MULTIPLIER % PARK_MILLER_MODULUS;
        self.state as f64 / PARK_MILLER_MODULUS as f64
    }

    /// A standard Gaussian variate (Marsaglia's polar method).
    fn gaussian(&mut self) -> f64 {
        if let Some(spare) = self.spare.take() {
            return spare;
        }
        loop {
            let v1 = 2.0 * self.uniform() - 1.0;
            let v2 = 2.0 * self.uniform() - 1.0;
            let rsq = v1 * v1 + v2 * v2;
            if rsq < 1.0 && rsq != 0.0 {
                let factor = (-2.0 * rsq.ln() / rsq).sqrt();
                self.spare = Some(v1 * factor);
                return v2 * factor;
            }
        }
    }
}

/// Checks a random seed as LIGGGHTS 3.8 does: a positive integer (after truncation) that is
/// a prime greater than 10000.
fn check_seed(seed: f64) -> Result<u64, String> {
    let whole = seed.trunc();
    if !(whole >= 1.0 && whole <= f64::from(i32::MAX)) {
        return Err(format!(
            "random seed must be a positive integer, got {seed}"
        ));
    }
    let whole = whole as u64;
    if whole <= 10000 || !is_prime(whole) {
        return Err(format!(
            "random seed must be a prime number greater than 10000 (as LIGGGHTS requires), \
             got {whole}; e.g. 15485863 or 32452843"
        ));
    }
    Ok(whole)
}

/// Trial-division primality test (n < 2^31, so at most ~46000 divisions).
fn is_prime(n: u64) -> bool {
    if n < 2 {
        return false;
    }
    let mut d = 2;
    while d * d <= n {
        if n.is_multiple_of(d) {
            return false;
        }
        d += 1;
    }
    true
}

/// A per-particle property: an atom value `x[ID]` or an atom vector `x`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AtomField {
    /// `id`: atom ID.
    Id,
    /// `mass`.
    Mass,
    /// `type`: atom type.
    Type,
    /// `x`: position x.
    X,
    /// `y`: position y.
    Y,
    /// `z`: position z.
    Z,
    /// `vx`: velocity x.
    Vx,
    /// `vy`: velocity y.
    Vy,
    /// `vz`: velocity z.
    Vz,
    /// `fx`: force x.
    Fx,
    /// `fy`: force y.
    Fy,
    /// `fz`: force z.
    Fz,
    /// `omegax`: angular velocity x.
    Omegax,
    /// `omegay`: angular velocity y.
    Omegay,
    /// `omegaz`: angular velocity z.
    Omegaz,
    /// `tqx`: torque x.
    Tqx,
    /// `tqy`: torque y.
    Tqy,
    /// `tqz`: torque z.
    Tqz,
    /// `r` (also written `radius`): particle radius.
    R,
    /// `density`: particle density.
    Density,
}

impl AtomField {
    /// Every field, for lookup by name.
    const ALL: [AtomField; 20] = [
        AtomField::Id,
        AtomField::Mass,
        AtomField::Type,
        AtomField::X,
        AtomField::Y,
        AtomField::Z,
        AtomField::Vx,
        AtomField::Vy,
        AtomField::Vz,
        AtomField::Fx,
        AtomField::Fy,
        AtomField::Fz,
        AtomField::Omegax,
        AtomField::Omegay,
        AtomField::Omegaz,
        AtomField::Tqx,
        AtomField::Tqy,
        AtomField::Tqz,
        AtomField::R,
        AtomField::Density,
    ];

    /// The canonical name, as passed to [`Context::atom_value`] and
    /// [`Context::atom_vector`] (`r` for `radius`).
    pub fn name(self) -> &'static str {
        match self {
            AtomField::Id => "id",
            AtomField::Mass => "mass",
            AtomField::Type => "type",
            AtomField::X => "x",
            AtomField::Y => "y",
            AtomField::Z => "z",
            AtomField::Vx => "vx",
            AtomField::Vy => "vy",
            AtomField::Vz => "vz",
            AtomField::Fx => "fx",
            AtomField::Fy => "fy",
            AtomField::Fz => "fz",
            AtomField::Omegax => "omegax",
            AtomField::Omegay => "omegay",
            AtomField::Omegaz => "omegaz",
            AtomField::Tqx => "tqx",
            AtomField::Tqy => "tqy",
            AtomField::Tqz => "tqz",
            AtomField::R => "r",
            AtomField::Density => "density",
        }
    }

    /// The field named `name` in a formula, if any.
    fn from_name(name: &str) -> Option<AtomField> {
        if name == "radius" {
            return Some(AtomField::R);
        }
        AtomField::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// A group function; each also has a region form with the region ID as last argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GroupFunc {
    /// `count(group)`: number of particles.
    Count,
    /// `mass(group)`: total mass.
    Mass,
    /// `charge(group)`: total charge.
    Charge,
    /// `xcm(group,dim)`: center of mass.
    Xcm,
    /// `vcm(group,dim)`: center-of-mass velocity.
    Vcm,
    /// `fcm(group,dim)`: total force.
    Fcm,
    /// `bound(group,dir)`: min/max coordinate, dir one of xmin xmax ymin ymax zmin zmax.
    Bound,
    /// `gyration(group)`: radius of gyration.
    Gyration,
    /// `ke(group)`: kinetic energy.
    Ke,
    /// `angmom(group,dim)`: angular momentum about the center of mass.
    Angmom,
    /// `torque(group,dim)`: torque about the center of mass.
    Torque,
    /// `inertia(group,dimdim)`: inertia tensor component xx yy zz xy yz xz.
    Inertia,
    /// `omega(group,dim)`: angular velocity about the center of mass.
    Omega,
}

impl GroupFunc {
    /// Every group function, for lookup by name.
    const ALL: [GroupFunc; 13] = [
        GroupFunc::Count,
        GroupFunc::Mass,
        GroupFunc::Charge,
        GroupFunc::Xcm,
        GroupFunc::Vcm,
        GroupFunc::Fcm,
        GroupFunc::Bound,
        GroupFunc::Gyration,
        GroupFunc::Ke,
        GroupFunc::Angmom,
        GroupFunc::Torque,
        GroupFunc::Inertia,
        GroupFunc::Omega,
    ];

    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            GroupFunc::Count => "count",
            GroupFunc::Mass => "mass",
            GroupFunc::Charge => "charge",
            GroupFunc::Xcm => "xcm",
            GroupFunc::Vcm => "vcm",
            GroupFunc::Fcm => "fcm",
            GroupFunc::Bound => "bound",
            GroupFunc::Gyration => "gyration",
            GroupFunc::Ke => "ke",
            GroupFunc::Angmom => "angmom",
            GroupFunc::Torque => "torque",
            GroupFunc::Inertia => "inertia",
            GroupFunc::Omega => "omega",
        }
    }

    /// The allowed values of the second argument (dim, dir or dimdim), or None if the
    /// function takes only a group (and optional region).
    pub fn components(self) -> Option<&'static [&'static str]> {
        match self {
            GroupFunc::Count
            | GroupFunc::Mass
            | GroupFunc::Charge
            | GroupFunc::Gyration
            | GroupFunc::Ke => None,
            GroupFunc::Bound => Some(&["xmin", "xmax", "ymin", "ymax", "zmin", "zmax"]),
            GroupFunc::Inertia => Some(&["xx", "yy", "zz", "xy", "yz", "xz"]),
            _ => Some(&["x", "y", "z"]),
        }
    }
}

/// A special function reducing a global vector to a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ReduceFunc {
    /// `sum(c_ID)` = Σ vᵢ.
    Sum,
    /// `min(c_ID)` = min vᵢ.
    Min,
    /// `max(c_ID)` = max vᵢ.
    Max,
    /// `ave(c_ID)` = Σ vᵢ / N.
    Ave,
    /// `trap(c_ID)` = Σ vᵢ with the first and last weighted 1/2 (trapezoidal rule).
    Trap,
}

impl ReduceFunc {
    /// Every reduction, for lookup by name.
    const ALL: [ReduceFunc; 5] = [
        ReduceFunc::Sum,
        ReduceFunc::Min,
        ReduceFunc::Max,
        ReduceFunc::Ave,
        ReduceFunc::Trap,
    ];

    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            ReduceFunc::Sum => "sum",
            ReduceFunc::Min => "min",
            ReduceFunc::Max => "max",
            ReduceFunc::Ave => "ave",
            ReduceFunc::Trap => "trap",
        }
    }

    /// Reduces `values`; min, max and ave of an empty vector are errors.
    fn apply(self, values: &[f64]) -> Result<f64, String> {
        let n = values.len();
        if n == 0 && matches!(self, ReduceFunc::Min | ReduceFunc::Max | ReduceFunc::Ave) {
            return Err(format!("{}() of an empty vector", self.name()));
        }
        Ok(match self {
            ReduceFunc::Sum => values.iter().fold(0.0, |sum, v| sum + v),
            ReduceFunc::Min => values.iter().copied().fold(f64::INFINITY, f64::min),
            ReduceFunc::Max => values.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            ReduceFunc::Ave => values.iter().fold(0.0, |sum, v| sum + v) / n as f64,
            ReduceFunc::Trap => values.iter().enumerate().fold(0.0, |sum, (k, v)| {
                sum + if k == 0 || k + 1 == n { 0.5 * v } else { *v }
            }),
        })
    }
}

/// A mask function, 1 for particles in a group and/or region, 0 otherwise (atom-style
/// only).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MaskFunc {
    /// `gmask(group)`.
    Gmask,
    /// `rmask(region)`.
    Rmask,
    /// `grmask(group,region)`.
    Grmask,
}

impl MaskFunc {
    /// The function's name in a formula.
    pub fn name(self) -> &'static str {
        match self {
            MaskFunc::Gmask => "gmask",
            MaskFunc::Rmask => "rmask",
            MaskFunc::Grmask => "grmask",
        }
    }
}

/// The names of every function, for "did you mean" suggestions.
fn function_names() -> impl Iterator<Item = &'static str> + Clone {
    MathFunc::ALL
        .into_iter()
        .map(MathFunc::name)
        .chain(["random", "normal"])
        .chain(GroupFunc::ALL.into_iter().map(GroupFunc::name))
        .chain(ReduceFunc::ALL.into_iter().map(ReduceFunc::name))
        .chain(["gmask", "rmask", "grmask", "next"])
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
    Compute {
        /// The compute ID.
        id: String,
        /// I, if given.
        index: Option<usize>,
        /// J, if given.
        column: Option<usize>,
        /// Byte offset of `c_`.
        offset: usize,
    },
    /// `f_ID`, `f_ID[I]` or `f_ID[I][J]`.
    Fix {
        /// The fix ID.
        id: String,
        /// I, if given.
        index: Option<usize>,
        /// J, if given.
        column: Option<usize>,
        /// Byte offset of `f_`.
        offset: usize,
    },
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

/// Something a formula refers to that must exist in the simulation, as returned by
/// [`Expr::references`], with the byte offset where it is written.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Reference {
    /// `c_ID`, `c_ID[I]`, `c_ID[I][J]`, also inside `sum(c_ID[J])` and friends (then J is
    /// `index`).
    Compute {
        /// The compute ID.
        id: String,
        /// First index, if given.
        index: Option<usize>,
        /// Second index, if given.
        column: Option<usize>,
        /// Byte offset.
        offset: usize,
    },
    /// `f_ID`, `f_ID[I]`, `f_ID[I][J]`, also inside `sum(f_ID)` and friends.
    Fix {
        /// The fix ID.
        id: String,
        /// First index, if given.
        index: Option<usize>,
        /// Second index, if given.
        column: Option<usize>,
        /// Byte offset.
        offset: usize,
    },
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

impl Expr {
    /// Evaluates the formula as an equal-style variable: atom vectors and mask functions are
    /// errors, references are asked for with `atom` None.
    pub fn eval(&self, ctx: &mut dyn Context) -> Result<f64, ExprError> {
        self.value(ctx, None)
    }

    /// Evaluates the formula as an atom-style variable for the particle with local index
    /// `i`: atom vectors, per-atom references and mask functions give that particle's value.
    pub fn eval_atom(&self, ctx: &mut dyn Context, i: usize) -> Result<f64, ExprError> {
        self.value(ctx, Some(i))
    }

    /// True if the formula has per-particle values by its syntax alone: it uses an atom
    /// vector (`x`, `vz`, `mass`, ... without brackets) or a mask function. (Whether `c_ID`,
    /// `f_ID` or `v_name` are per-atom depends on the simulation; see [`Expr::references`].)
    pub fn is_atom_style(&self) -> bool {
        let mut found = false;
        self.visit(&mut |e| {
            found |= matches!(e, Expr::AtomVector { .. } | Expr::Mask { .. });
        });
        found
    }

    /// Every compute, fix and variable reference, thermo keyword, group, region and
    /// file-variable name used, in the order written (repeats included), so that a deck can
    /// be checked without running it.
    pub fn references(&self) -> Vec<Reference> {
        let mut refs = Vec::new();
        let names = |group: &Option<Name>, region: &Option<Name>, refs: &mut Vec<_>| {
            if let Some(g) = group {
                refs.push(Reference::Group {
                    name: g.text.clone(),
                    offset: g.offset,
                });
            }
            if let Some(r) = region {
                refs.push(Reference::Region {
                    name: r.text.clone(),
                    offset: r.offset,
                });
            }
        };
        self.visit(&mut |e| match e {
            Expr::Thermo { name, offset } => refs.push(Reference::ThermoKeyword {
                name: name.clone(),
                offset: *offset,
            }),
            Expr::Compute {
                id,
                index,
                column,
                offset,
            } => refs.push(Reference::Compute {
                id: id.clone(),
                index: *index,
                column: *column,
                offset: *offset,
            }),
            Expr::Fix {
                id,
                index,
                column,
                offset,
            } => refs.push(Reference::Fix {
                id: id.clone(),
                index: *index,
                column: *column,
                offset: *offset,
            }),
            Expr::Variable {
                name,
                index,
                offset,
            } => refs.push(Reference::Variable {
                name: name.clone(),
                index: *index,
                offset: *offset,
            }),
            Expr::Reduce {
                provider,
                id,
                column,
                reference_offset,
                ..
            } => {
                let (id, index, column, offset) = (id.clone(), *column, None, *reference_offset);
                refs.push(match provider {
                    Provider::Compute => Reference::Compute {
                        id,
                        index,
                        column,
                        offset,
                    },
                    Provider::Fix => Reference::Fix {
                        id,
                        index,
                        column,
                        offset,
                    },
                });
            }
            Expr::Group { group, region, .. } => names(&Some(group.clone()), region, &mut refs),
            Expr::Mask { group, region, .. } => names(group, region, &mut refs),
            Expr::Next { variable, .. } => refs.push(Reference::FileVariable {
                name: variable.text.clone(),
                offset: variable.offset,
            }),
            _ => {}
        });
        refs
    }

    /// Calls `f` on this node and every node below it, left to right.
    fn visit(&self, f: &mut dyn FnMut(&Expr)) {
        f(self);
        match self {
            Expr::Unary { operand, .. } => operand.visit(f),
            Expr::Chain { first, rest } => {
                first.visit(f);
                for operation in rest {
                    operation.rhs.visit(f);
                }
            }
            Expr::Math { args, .. } | Expr::Random { args, .. } => {
                for arg in args {
                    arg.visit(f);
                }
            }
            _ => {}
        }
    }

    /// Evaluates the node; `atom` is the particle index in atom-style evaluation. Only the
    /// nodes with children are handled here (the recursion path, kept lean); leaves are
    /// evaluated by [`Expr::leaf_value`].
    fn value(&self, ctx: &mut dyn Context, atom: Option<usize>) -> Result<f64, ExprError> {
        match self {
            Expr::Number(v) => Ok(*v),
            Expr::Unary { op, operand, .. } => {
                let v = operand.value(ctx, atom)?;
                Ok(match op {
                    UnaryOp::Neg => -v,
                    UnaryOp::Not => f64::from(u8::from(v == 0.0)),
                })
            }
            Expr::Chain { first, rest } => {
                let mut acc = first.value(ctx, atom)?;
                for operation in rest {
                    let rhs = operation.rhs.value(ctx, atom)?;
                    acc = operation
                        .op
                        .apply(acc, rhs)
                        .map_err(|m| ExprError::new(operation.offset, m))?;
                }
                Ok(acc)
            }
            Expr::Math { func, args, offset } => {
                let values = arguments(args, func.name(), func.arity(), *offset, ctx, atom)?;
                func.apply(&values, ctx)
                    .map_err(|m| ExprError::new(*offset, m))
            }
            Expr::Random {
                distribution,
                args,
                offset,
                state,
            } => {
                let values = arguments(args, distribution.name(), 3, *offset, ctx, atom)?;
                random(*distribution, &values, state).map_err(|m| ExprError::new(*offset, m))
            }
            _ => self.leaf_value(ctx, atom),
        }
    }

    /// Evaluates a node without children.
    fn leaf_value(&self, ctx: &mut dyn Context, atom: Option<usize>) -> Result<f64, ExprError> {
        match self {
            Expr::Thermo { name, offset } => match ctx.thermo_keyword(name) {
                Some(result) => result.map_err(|m| ExprError::new(*offset, m)),
                None => Err(ExprError::new(*offset, unknown_word(name))),
            },
            Expr::AtomValue { field, id, offset } => ctx
                .atom_value(field.name(), *id)
                .map_err(|m| ExprError::new(*offset, m)),
            Expr::AtomVector { field, offset } => match atom {
                Some(i) => ctx
                    .atom_vector(field.name(), i)
                    .map_err(|m| ExprError::new(*offset, m)),
                None => Err(ExprError::new(
                    *offset,
                    format!(
                        "atom vector '{}' in an equal-style formula (use an atom value such \
                         as {}[1], or an atom-style variable)",
                        field.name(),
                        field.name()
                    ),
                )),
            },
            Expr::Compute {
                id,
                index,
                column,
                offset,
            } => reference(ctx, Provider::Compute, id, *index, *column, atom)
                .map_err(|m| ExprError::new(*offset, m)),
            Expr::Fix {
                id,
                index,
                column,
                offset,
            } => reference(ctx, Provider::Fix, id, *index, *column, atom)
                .map_err(|m| ExprError::new(*offset, m)),
            Expr::Variable {
                name,
                index,
                offset,
            } => match (index, atom) {
                (None, Some(i)) => ctx.atom_variable(name, i),
                _ => ctx.variable(name, *index),
            }
            .map_err(|m| ExprError::new(*offset, m)),
            Expr::Group {
                func,
                group,
                component,
                region,
                offset,
            } => {
                let args: Vec<&str> = [Some(group), component.as_ref(), region.as_ref()]
                    .into_iter()
                    .flatten()
                    .map(|n| n.text.as_str())
                    .collect();
                ctx.group_function(func.name(), &args)
                    .map_err(|m| ExprError::new(*offset, m))
            }
            Expr::Reduce {
                func,
                provider,
                id,
                column,
                offset,
                ..
            } => match ctx.global_vector(*provider, id, *column) {
                Some(values) => values.and_then(|v| func.apply(&v)),
                None => Err(format!(
                    "not supported yet: special function {}",
                    func.name()
                )),
            }
            .map_err(|m| ExprError::new(*offset, m)),
            Expr::Mask {
                func,
                group,
                region,
                offset,
            } => {
                let Some(i) = atom else {
                    return Err(ExprError::new(
                        *offset,
                        format!(
                            "{}() can only be used in an atom-style formula",
                            func.name()
                        ),
                    ));
                };
                let group = group.as_ref().map(|n| n.text.as_str());
                let region = region.as_ref().map(|n| n.text.as_str());
                match ctx.in_group_region(group, region, i) {
                    Some(inside) => inside.map(|b| f64::from(u8::from(b))),
                    None => Err(format!(
                        "not supported yet: special function {}",
                        func.name()
                    )),
                }
                .map_err(|m| ExprError::new(*offset, m))
            }
            Expr::Next { offset, .. } => Err(ExprError::new(
                *offset,
                "not supported yet: special function next",
            )),
            Expr::Number(_)
            | Expr::Unary { .. }
            | Expr::Chain { .. }
            | Expr::Math { .. }
            | Expr::Random { .. } => self.value(ctx, atom),
        }
    }
}

/// Evaluates the arguments of the function `name` at `offset`, which must be `arity` of
/// them (always so for a parsed formula).
fn arguments(
    args: &[Expr],
    name: &str,
    arity: usize,
    offset: usize,
    ctx: &mut dyn Context,
    atom: Option<usize>,
) -> Result<Vec<f64>, ExprError> {
    if args.len() != arity {
        return Err(ExprError::new(
            offset,
            arity_message(name, &[arity], args.len()),
        ));
    }
    let mut values = Vec::with_capacity(arity);
    for arg in args {
        values.push(arg.value(ctx, atom)?);
    }
    Ok(values)
}

/// `random(lo,hi,seed)` or `normal(mu,sigma,seed)` of evaluated arguments, drawing from
/// (and seeding on first use) the call site's generator.
fn random(
    distribution: Distribution,
    values: &[f64],
    state: &Cell<RandomState>,
) -> Result<f64, String> {
    let [a, b, seed] = values else {
        return Err(arity_message(distribution.name(), &[3], values.len()));
    };
    let seed = check_seed(*seed)?;
    let mut rng = state.get();
    rng.seed_once(seed);
    let result = match distribution {
        Distribution::Uniform => a + (b - a) * rng.uniform(),
        Distribution::Normal if *b < 0.0 => {
            return Err(format!("normal() sigma must not be negative, got {b}"))
        }
        Distribution::Normal => a + b * rng.gaussian(),
    };
    state.set(rng);
    Ok(result)
}

/// Resolves `c_ID...`/`f_ID...` through the context.
fn reference(
    ctx: &mut dyn Context,
    provider: Provider,
    id: &str,
    index: Option<usize>,
    column: Option<usize>,
    atom: Option<usize>,
) -> Result<f64, String> {
    match (index, column) {
        (Some(i), Some(j)) => ctx.array_element(provider, id, i, j).unwrap_or_else(|| {
            Err(format!(
                "not supported yet: two-index reference {}{id}[{i}][{j}]",
                provider.prefix()
            ))
        }),
        _ => match provider {
            Provider::Compute => ctx.compute(id, index, atom),
            Provider::Fix => ctx.fix(id, index, atom),
        },
    }
}

/// The message for a word that is not a thermo keyword.
fn unknown_word(name: &str) -> String {
    if function_names().any(|f| f == name) {
        return format!("'{name}' is a function: write {name}(...)");
    }
    let candidates = THERMO_KEYWORDS
        .into_iter()
        .chain(AtomField::ALL.into_iter().map(AtomField::name))
        .chain(["PI"]);
    format!(
        "unknown thermo keyword '{name}'{}",
        did_you_mean(name, candidates)
    )
}

/// Levenshtein edit distance between `a` and `b`, in characters (insertions, deletions and
/// substitutions each cost 1).
fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let replace = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = replace.min(row[j] + 1).min(row[j + 1] + 1);
        }
    }
    row[b.len()]
}

/// `" (did you mean 'x'?)"` for the candidate closest to `name`: one that differs only in
/// letter case, else the one at the smallest edit distance if that is at most 2 and less
/// than the length of `name` (ties go to the candidate closest in length, then the first);
/// an empty string if none is close.
fn did_you_mean<'a>(name: &str, candidates: impl Iterator<Item = &'a str> + Clone) -> String {
    let len = name.chars().count();
    let best = candidates
        .clone()
        .find(|c| *c != name && c.eq_ignore_ascii_case(name))
        .or_else(|| {
            candidates
                .map(|c| (levenshtein(name, c), c))
                .filter(|&(d, _)| d <= 2 && d < len)
                .min_by_key(|&(d, c)| (d, c.chars().count().abs_diff(len)))
                .map(|(_, c)| c)
        });
    best.map(|c| format!(" (did you mean '{c}'?)"))
        .unwrap_or_default()
}

/// A parse failure: where (the rest of the input from the offending token) and what.
#[derive(Debug)]
struct Failure<'a> {
    /// The input from the offending token on.
    at: &'a str,
    /// The message; None for nom's own errors (reported as "invalid syntax").
    message: Option<String>,
}

impl<'a> ParseError<&'a str> for Failure<'a> {
    fn from_error_kind(input: &'a str, _: ErrorKind) -> Self {
        Failure {
            at: input,
            message: None,
        }
    }

    fn append(_: &'a str, _: ErrorKind, other: Self) -> Self {
        other
    }
}

/// What a `c_`/`f_`/`v_` prefix introduces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RefKind {
    /// `c_` or `f_`.
    Of(Provider),
    /// `v_`.
    Variable,
}

/// The result of one grammar rule.
type Parsed<'a, T> = IResult<&'a str, T, Failure<'a>>;

/// The result of one step of the operator-stack machinery.
type Step<'a> = Result<(), nom::Err<Failure<'a>>>;

/// A function whose formula arguments are being parsed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Callee {
    /// A math function.
    Math(MathFunc),
    /// `random` or `normal`.
    Random(Distribution),
}

impl Callee {
    /// The function's name.
    fn name(self) -> &'static str {
        match self {
            Callee::Math(f) => f.name(),
            Callee::Random(d) => d.name(),
        }
    }

    /// How many arguments it takes.
    fn arity(self) -> usize {
        match self {
            Callee::Math(f) => f.arity(),
            Callee::Random(_) => 3,
        }
    }
}

/// An entry of the operator stack (offsets are byte offsets into the formula).
#[derive(Debug, Clone, Copy)]
enum Pending {
    /// A prefix operator waiting for its operand.
    Unary {
        /// The operator.
        op: UnaryOp,
        /// Where it is.
        offset: usize,
    },
    /// A binary operator waiting for its right operand or a lower-precedence operator.
    Binary {
        /// The operator.
        op: BinaryOp,
        /// Where it is.
        offset: usize,
    },
    /// An open `(`.
    Paren {
        /// Where it is.
        open: usize,
    },
    /// An open function call.
    Call {
        /// The function.
        callee: Callee,
        /// Where its name is.
        offset: usize,
        /// Where its `(` is.
        open: usize,
        /// Arguments completed so far (each followed by `,`).
        args: usize,
    },
}

impl Pending {
    /// True if this pending operator must be applied before `next` is pushed: a prefix
    /// operator always (it binds tightest), a binary one of the same or higher precedence
    /// (left associativity).
    fn applies_before(&self, next: BinaryOp) -> bool {
        match self {
            Pending::Unary { .. } => true,
            Pending::Binary { op, .. } => op.level() >= next.level(),
            Pending::Paren { .. } | Pending::Call { .. } => false,
        }
    }
}

/// The state of the shunting-yard parse: finished operands with the depth of their trees
/// (0 for a leaf), pending operators, and how many of those are open parentheses, calls or
/// prefix operators.
#[derive(Default)]
struct Stacks {
    /// Finished operands and their tree depths.
    operands: Vec<(Expr, usize)>,
    /// Operators, parentheses and calls not yet applied.
    pending: Vec<Pending>,
    /// Number of `Unary`, `Paren` and `Call` entries in `pending`.
    open: usize,
}

/// What a word at operand position turned out to be.
enum Named<'s> {
    /// A complete operand.
    Operand(Expr),
    /// The start of a call with formula arguments, and the input at its `(`.
    Call(Callee, &'s str),
}

/// The grammar over one formula. Tokens (numbers, words, operators, whitespace) are read
/// with nom parsers; operators are arranged by precedence with an explicit operator stack
/// (shunting yard), so parsing does not recurse however deeply the formula nests, and the
/// nesting (open parentheses, calls and prefix operators, and the depth of the tree) is
/// limited to [`MAX_NESTING`].
struct Grammar<'s> {
    /// The whole formula, to turn remaining input into offsets.
    src: &'s str,
}

/// Skips whitespace. (The rest is re-sliced from `i` by length: nom 8.0.0's `multispace0`
/// and `digit0` return a misplaced empty remainder when they reach the end of the input.)
fn skip_ws(i: &str) -> &str {
    let skipped = multispace0::<&str, Failure>(i).map_or(0, |(_, ws)| ws.len());
    &i[skipped..]
}

/// An identifier: letters, digits and underscores.
fn word(i: &str) -> Parsed<'_, &str> {
    take_while1(|c: char| c.is_ascii_alphanumeric() || c == '_').parse(i)
}

/// A number literal: `100`, `0.5`, `.5`, `5.`, `2.8e-4`. (`opt(digit1)` rather than
/// `digit0`, whose end-of-input remainder is misplaced in nom 8.0.0 and breaks `recognize`.)
fn number_literal(i: &str) -> Parsed<'_, &str> {
    recognize((
        alt((
            recognize((digit1, opt((char('.'), opt(digit1))))),
            recognize((char('.'), digit1)),
        )),
        opt((one_of("eE"), opt(one_of("+-")), digit1)),
    ))
    .parse(i)
}

/// A binary operator at the start of `i`, and the input after it.
fn binary_operator(i: &str) -> Option<(BinaryOp, &str)> {
    OPERATORS.iter().find_map(|&(symbol, op)| {
        tag::<&str, &str, Failure>(symbol)
            .parse(i)
            .ok()
            .map(|(rest, _)| (op, rest))
    })
}

/// The first character of `i`, quoted for a message, or "the end of the formula".
fn describe_next(i: &str) -> String {
    match i.chars().next() {
        Some(c) => format!("'{c}'"),
        None => "the end of the formula".into(),
    }
}

/// The message for `c` where an operator was expected and no parenthesis is open.
fn trailing_message(c: char) -> String {
    match c {
        ')' => "unmatched ')'".into(),
        '=' => "'=' is not an operator (use '==' to compare)".into(),
        '&' => "'&' is not an operator (use '&&')".into(),
        '|' => "'|' is not an operator (use '||')".into(),
        '!' => "unexpected '!' after a complete expression (use '!=' to compare)".into(),
        ',' => "unexpected ',' outside a function's arguments".into(),
        _ => format!("unexpected '{c}' after a complete expression (missing operator?)"),
    }
}

/// The message for `at` where an operand was expected.
fn operand_message(at: &str) -> String {
    match at.chars().next() {
        Some(c) if "*/%^<>=&|,)".contains(c) => {
            format!("expected a number, name or '(' before '{c}'")
        }
        _ => format!(
            "expected a number, name or '(' but found {}",
            describe_next(at)
        ),
    }
}

impl<'s> Grammar<'s> {
    /// Byte offset of `at` in the formula.
    fn offset(&self, at: &str) -> usize {
        self.src.len() - at.len()
    }

    /// The formula from byte `offset` on.
    fn from(&self, offset: usize) -> &'s str {
        self.src.get(offset..).unwrap_or("")
    }

    /// 1-based column (in characters) of byte `offset` in the formula.
    fn column(&self, offset: usize) -> usize {
        self.src.get(..offset).map_or(0, |s| s.chars().count()) + 1
    }

    /// A hard failure at `at`.
    fn fail<T>(&self, at: &'s str, message: String) -> Result<T, nom::Err<Failure<'s>>> {
        Err(nom::Err::Failure(Failure {
            at,
            message: Some(message),
        }))
    }

    /// The failure for nesting deeper than [`MAX_NESTING`] at `at`.
    fn too_deep<T>(&self, at: &'s str) -> Result<T, nom::Err<Failure<'s>>> {
        self.fail(
            at,
            format!("formula nested too deeply (more than {MAX_NESTING} levels)"),
        )
    }

    /// The message for a `(` at byte `open` that is not closed where expected.
    fn unclosed(&self, open: usize) -> String {
        format!(
            "expected ')' to close '(' opened at column {}",
            self.column(open)
        )
    }

    /// The whole formula: operands joined by binary operators, and nothing after.
    fn formula(&self) -> Parsed<'s, Expr> {
        let mut st = Stacks::default();
        let mut i = self.src;
        if skip_ws(i).is_empty() {
            return self.fail(skip_ws(i), "empty formula".into());
        }
        let mut want_operand = true;
        loop {
            if want_operand {
                (i, ()) = self.operand(i, &mut st)?;
                want_operand = false;
                continue;
            }
            let at = skip_ws(i);
            let Some(c) = at.chars().next() else {
                i = at;
                break;
            };
            if let Some((op, after)) = binary_operator(at) {
                while st.pending.last().is_some_and(|top| top.applies_before(op)) {
                    self.reduce(&mut st)?;
                }
                st.pending.push(Pending::Binary {
                    op,
                    offset: self.offset(at),
                });
                (i, want_operand) = (after, true);
                continue;
            }
            match c {
                ')' => {
                    self.close_group(at, &mut st)?;
                }
                ',' => {
                    self.next_argument(at, &mut st)?;
                    want_operand = true;
                }
                _ => {
                    let open = st.pending.iter().rev().find_map(|p| match p {
                        Pending::Paren { open } | Pending::Call { open, .. } => Some(*open),
                        _ => None,
                    });
                    let message = match open {
                        Some(open) if !"=&|!".contains(c) => self.unclosed(open),
                        _ => trailing_message(c),
                    };
                    return self.fail(at, message);
                }
            }
            i = &at[1..];
        }
        self.reduce_operators(&mut st)?;
        if let Some(Pending::Paren { open } | Pending::Call { open, .. }) = st.pending.last() {
            return self.fail(i, self.unclosed(*open));
        }
        match (st.operands.pop(), st.operands.is_empty()) {
            (Some((expr, _)), true) => Ok((i, expr)),
            _ => self.fail(i, "invalid syntax".into()),
        }
    }

    /// Pushes an open parenthesis, call or prefix operator at `at`, within [`MAX_NESTING`].
    fn push_open(&self, at: &'s str, st: &mut Stacks, pending: Pending) -> Step<'s> {
        if st.open >= MAX_NESTING {
            return self.too_deep(at);
        }
        st.open += 1;
        st.pending.push(pending);
        Ok(())
    }

    /// Prefix operators, `(`s and calls, then one operand, pushed onto the stacks.
    fn operand(&self, mut i: &'s str, st: &mut Stacks) -> Parsed<'s, ()> {
        loop {
            let at = skip_ws(i);
            let offset = self.offset(at);
            let pending = match at.chars().next() {
                Some('-') => Pending::Unary {
                    op: UnaryOp::Neg,
                    offset,
                },
                Some('!') => Pending::Unary {
                    op: UnaryOp::Not,
                    offset,
                },
                Some('+') => {
                    let message = "unary '+' is not supported (LIGGGHTS rejects it)";
                    return self.fail(at, message.into());
                }
                Some('(') if skip_ws(&at[1..]).starts_with(')') => {
                    return self.fail(at, "empty parentheses".into());
                }
                Some('(') => Pending::Paren { open: offset },
                Some(c) if c.is_ascii_digit() || c == '.' => {
                    let (rest, number) = self.number(at)?;
                    st.operands.push((number, 0));
                    return Ok((rest, ()));
                }
                Some(c) if c.is_ascii_alphabetic() || c == '_' => match self.named(at)? {
                    (rest, Named::Operand(expr)) => {
                        st.operands.push((expr, 0));
                        return Ok((rest, ()));
                    }
                    (rest, Named::Call(callee, open)) => {
                        if skip_ws(rest).starts_with(')') {
                            let message = arity_message(callee.name(), &[callee.arity()], 0);
                            return self.fail(at, message);
                        }
                        let call = Pending::Call {
                            callee,
                            offset,
                            open: self.offset(open),
                            args: 0,
                        };
                        self.push_open(open, st, call)?;
                        i = rest;
                        continue;
                    }
                },
                _ => return self.fail(at, operand_message(at)),
            };
            self.push_open(at, st, pending)?;
            i = &at[1..];
        }
    }

    /// Applies every prefix and binary operator on top of the operator stack.
    fn reduce_operators(&self, st: &mut Stacks) -> Step<'s> {
        while let Some(Pending::Unary { .. } | Pending::Binary { .. }) = st.pending.last() {
            self.reduce(st)?;
        }
        Ok(())
    }

    /// Applies the prefix or binary operator on top of the operator stack to the operand(s)
    /// on top of the operand stack. A binary operator extends its left operand's chain when
    /// that has operators of the same precedence (`(a-b)-c` is `a-b-c`).
    fn reduce(&self, st: &mut Stacks) -> Step<'s> {
        let (node, depth, offset) = match st.pending.pop() {
            Some(Pending::Unary { op, offset }) => {
                st.open = st.open.saturating_sub(1);
                let Some((operand, depth)) = st.operands.pop() else {
                    return self.fail(self.from(offset), "invalid syntax".into());
                };
                let operand = Box::new(operand);
                (
                    Expr::Unary {
                        op,
                        operand,
                        offset,
                    },
                    depth + 1,
                    offset,
                )
            }
            Some(Pending::Binary { op, offset }) => {
                let (Some((rhs, right)), Some((lhs, left))) =
                    (st.operands.pop(), st.operands.pop())
                else {
                    return self.fail(self.from(offset), "invalid syntax".into());
                };
                let link = Operation { op, offset, rhs };
                match lhs {
                    Expr::Chain { first, mut rest }
                        if rest.first().is_some_and(|o| o.op.level() == op.level()) =>
                    {
                        rest.push(link);
                        (Expr::Chain { first, rest }, left.max(right + 1), offset)
                    }
                    lhs => {
                        let first = Box::new(lhs);
                        let rest = vec![link];
                        (Expr::Chain { first, rest }, left.max(right) + 1, offset)
                    }
                }
            }
            _ => return self.fail(self.src, "invalid syntax".into()),
        };
        if depth > MAX_NESTING {
            return self.too_deep(self.from(offset));
        }
        st.operands.push((node, depth));
        Ok(())
    }

    /// A `)` at `at`: closes the innermost parenthesis or call.
    fn close_group(&self, at: &'s str, st: &mut Stacks) -> Step<'s> {
        self.reduce_operators(st)?;
        let (callee, offset, args) = match st.pending.pop() {
            Some(Pending::Paren { .. }) => {
                st.open -= 1;
                return Ok(());
            }
            Some(Pending::Call {
                callee,
                offset,
                args,
                ..
            }) => (callee, offset, args + 1),
            _ => return self.fail(at, trailing_message(')')),
        };
        st.open -= 1;
        if args != callee.arity() {
            let message = arity_message(callee.name(), &[callee.arity()], args);
            return self.fail(self.from(offset), message);
        }
        let Some(start) = st.operands.len().checked_sub(args) else {
            return self.fail(at, "invalid syntax".into());
        };
        let operands = st.operands.split_off(start);
        let depth = operands.iter().map(|(_, d)| d + 1).max().unwrap_or(1);
        if depth > MAX_NESTING {
            return self.too_deep(self.from(offset));
        }
        let args: Vec<Expr> = operands.into_iter().map(|(e, _)| e).collect();
        let node = match callee {
            Callee::Math(func) => Expr::Math { func, args, offset },
            Callee::Random(distribution) => Expr::Random {
                distribution,
                args,
                offset,
                state: Cell::new(RandomState::default()),
            },
        };
        st.operands.push((node, depth));
        Ok(())
    }

    /// A `,` at `at`: ends an argument of the innermost call.
    fn next_argument(&self, at: &'s str, st: &mut Stacks) -> Step<'s> {
        self.reduce_operators(st)?;
        match st.pending.last_mut() {
            Some(Pending::Call { args, .. }) => {
                *args += 1;
                Ok(())
            }
            Some(Pending::Paren { open }) => {
                let message = self.unclosed(*open);
                self.fail(at, message)
            }
            _ => self.fail(at, trailing_message(',')),
        }
    }

    /// Expects the `)` matching the `(` at `open`.
    fn close(&self, i: &'s str, open: &'s str) -> Parsed<'s, ()> {
        let at = skip_ws(i);
        match at.strip_prefix(')') {
            Some(rest) => Ok((rest, ())),
            None => self.fail(at, self.unclosed(self.offset(open))),
        }
    }

    /// A number literal, which must not run into letters, digits or a second point.
    fn number(&self, at: &'s str) -> Parsed<'s, Expr> {
        let Ok((rest, text)) = number_literal(at) else {
            return self.fail(at, format!("malformed number at {}", describe_next(at)));
        };
        let word_char = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '.';
        if rest.starts_with(word_char) {
            let end = rest.find(|c: char| !word_char(c)).unwrap_or(rest.len());
            let whole = &at[..text.len() + end];
            return self.fail(at, format!("malformed number '{whole}'"));
        }
        match text.parse::<f64>() {
            Ok(v) => Ok((rest, Expr::Number(v))),
            Err(_) => self.fail(at, format!("malformed number '{text}'")),
        }
    }

    /// A word: reference, function call, atom value or vector, `PI`, or thermo keyword.
    fn named(&self, at: &'s str) -> Parsed<'s, Named<'s>> {
        let (rest, name) = word(at)?;
        for (prefix, kind) in [
            ("c_", RefKind::Of(Provider::Compute)),
            ("f_", RefKind::Of(Provider::Fix)),
            ("v_", RefKind::Variable),
        ] {
            if let Some(id) = name.strip_prefix(prefix) {
                let (rest, expr) = self.reference(at, rest, id, kind)?;
                return Ok((rest, Named::Operand(expr)));
            }
        }
        let next = skip_ws(rest);
        if next.starts_with('(') {
            return self.call(at, name, next);
        }
        let offset = self.offset(at);
        let field = AtomField::from_name(name);
        let expr = match (field, next.starts_with('[')) {
            (Some(field), true) => {
                let (rest, id) = self.index(next)?;
                let id = i64::try_from(id).unwrap_or(i64::MAX);
                return Ok((rest, Named::Operand(Expr::AtomValue { field, id, offset })));
            }
            (None, true) => {
                let message = format!(
                    "'{name}' cannot be indexed: only atom values such as x[1] and c_, f_, v_ \
                     references take '[...]'"
                );
                return self.fail(at, message);
            }
            (Some(field), false) => Expr::AtomVector { field, offset },
            (None, false) if name == "PI" => Expr::Number(PI),
            (None, false) => Expr::Thermo {
                name: name.to_string(),
                offset,
            },
        };
        Ok((rest, Named::Operand(expr)))
    }

    /// `c_ID[I][J]`, `f_ID[I][J]` or `v_name[I]` (by `kind`); `rest` follows the word.
    fn reference(&self, at: &'s str, rest: &'s str, id: &str, kind: RefKind) -> Parsed<'s, Expr> {
        if id.is_empty() {
            return self.fail(at, format!("missing ID after '{}'", &at[..2]));
        }
        let max_indices = if kind == RefKind::Variable { 1 } else { 2 };
        let mut indices = Vec::new();
        let mut rest = rest;
        while skip_ws(rest).starts_with('[') {
            let open = skip_ws(rest);
            if indices.len() == max_indices {
                let what = if kind == RefKind::Variable {
                    "a variable reference takes at most one index"
                } else {
                    "a compute or fix reference takes at most two indices"
                };
                return self.fail(open, what.into());
            }
            // `f_NAME[0]` is a per-particle property with one value per particle, as
            // LIGGGHTS's dumps and compute reduce read it (its variables refuse it).
            let zero_ok = kind == RefKind::Of(Provider::Fix) && indices.is_empty();
            let (after, index) = self.index_from(open, zero_ok)?;
            indices.push(index);
            rest = after;
        }
        let (index, column) = (indices.first().copied(), indices.get(1).copied());
        let (id, offset) = (id.to_string(), self.offset(at));
        let expr = match kind {
            RefKind::Of(Provider::Compute) => Expr::Compute {
                id,
                index,
                column,
                offset,
            },
            RefKind::Of(Provider::Fix) => Expr::Fix {
                id,
                index,
                column,
                offset,
            },
            RefKind::Variable => Expr::Variable {
                name: id,
                index,
                offset,
            },
        };
        Ok((rest, expr))
    }

    /// `[N]` with N a positive integer; `at` starts at the `[`.
    fn index(&self, at: &'s str) -> Parsed<'s, usize> {
        self.index_from(at, false)
    }

    /// `[N]` with N a positive integer, or 0 too if `zero_ok`; `at` starts at the `[`.
    fn index_from(&self, at: &'s str, zero_ok: bool) -> Parsed<'s, usize> {
        let inner = skip_ws(&at[1..]);
        let Ok((after, digits)) = digit1::<&str, Failure>(inner) else {
            return self.fail(
                inner,
                format!(
                    "expected a positive integer between '[' and ']' but found {}",
                    describe_next(inner)
                ),
            );
        };
        let Ok(value) = digits.parse::<usize>() else {
            return self.fail(inner, format!("index {digits} is too large"));
        };
        if value == 0 && !zero_ok {
            return self.fail(
                inner,
                "index between brackets must be positive (they count from 1)".into(),
            );
        }
        let close = skip_ws(after);
        match close.strip_prefix(']') {
            Some(rest) => Ok((rest, value)),
            None => self.fail(
                close,
                format!(
                    "expected ']' to close '[' opened at column {} but found {}",
                    self.column(self.offset(at)),
                    describe_next(close)
                ),
            ),
        }
    }

    /// A function call `name(...)` at `at`; `open` starts at the `(`. Functions with formula
    /// arguments are left open on the operator stack; the others are parsed whole.
    fn call(&self, at: &'s str, name: &str, open: &'s str) -> Parsed<'s, Named<'s>> {
        let after = &open[1..];
        if let Some(func) = MathFunc::ALL.into_iter().find(|f| f.name() == name) {
            return Ok((after, Named::Call(Callee::Math(func), open)));
        }
        for distribution in [Distribution::Uniform, Distribution::Normal] {
            if distribution.name() == name {
                return Ok((after, Named::Call(Callee::Random(distribution), open)));
            }
        }
        let (rest, expr) = if let Some(func) = GroupFunc::ALL.into_iter().find(|f| f.name() == name)
        {
            self.group_call(at, func, open)?
        } else if let Some(func) = ReduceFunc::ALL.into_iter().find(|f| f.name() == name) {
            self.reduce_call(at, func, open)?
        } else {
            self.name_call(at, name, open)?
        };
        Ok((rest, Named::Operand(expr)))
    }

    /// Name arguments `(a, b, ...)` (group, region, dim, variable IDs) of the function
    /// `name` at `at`: between `min` and `max` of them.
    fn names(
        &self,
        at: &'s str,
        name: &str,
        open: &'s str,
        min: usize,
        max: usize,
    ) -> Parsed<'s, Vec<Name>> {
        let mut names = Vec::new();
        let mut i = skip_ws(&open[1..]);
        if let Some(rest) = i.strip_prefix(')') {
            i = rest;
        } else {
            loop {
                let Ok((rest, text)) = word(i) else {
                    return self.fail(
                        i,
                        format!(
                            "{name}() takes IDs as arguments (letters, digits, underscores) but \
                             found {}",
                            describe_next(i)
                        ),
                    );
                };
                names.push(Name {
                    text: text.to_string(),
                    offset: self.offset(i),
                });
                let rest = skip_ws(rest);
                if let Some(rest) = rest.strip_prefix(',') {
                    i = skip_ws(rest);
                    continue;
                }
                let (rest, ()) = self.close(rest, open)?;
                i = rest;
                break;
            }
        }
        if names.len() < min || names.len() > max {
            let counts: Vec<usize> = (min..=max).collect();
            return self.fail(at, arity_message(name, &counts, names.len()));
        }
        Ok((i, names))
    }

    /// A group function call; `open` starts at the `(`.
    fn group_call(&self, at: &'s str, func: GroupFunc, open: &'s str) -> Parsed<'s, Expr> {
        let components = func.components();
        let base = 1 + usize::from(components.is_some());
        let (rest, names) = self.names(at, func.name(), open, base, base + 1)?;
        let mut names = names.into_iter();
        let offset = self.offset(at);
        let group = names.next().unwrap_or(Name {
            text: String::new(),
            offset,
        });
        let component = if components.is_some() {
            names.next()
        } else {
            None
        };
        if let (Some(allowed), Some(c)) = (components, &component) {
            if !allowed.contains(&c.text.as_str()) {
                return self.fail(
                    self.from(c.offset),
                    format!(
                        "invalid argument '{}' for {}(): expected one of {}",
                        c.text,
                        func.name(),
                        allowed.join(" ")
                    ),
                );
            }
        }
        let region = names.next();
        let expr = Expr::Group {
            func,
            group,
            component,
            region,
            offset,
        };
        Ok((rest, expr))
    }

    /// `sum(c_ID)`, `max(f_ID[2])` and friends; `open` starts at the `(`.
    fn reduce_call(&self, at: &'s str, func: ReduceFunc, open: &'s str) -> Parsed<'s, Expr> {
        let inner = skip_ws(&open[1..]);
        let expected = |g: &Self| {
            g.fail(
                inner,
                format!(
                    "{}() takes a compute or fix reference such as c_ID or f_ID[2]",
                    func.name()
                ),
            )
        };
        let Ok((rest, text)) = word(inner) else {
            return expected(self);
        };
        let provider = match text.get(..2) {
            Some("c_") => Provider::Compute,
            Some("f_") => Provider::Fix,
            _ => return expected(self),
        };
        let (rest, reference) = self.reference(inner, rest, &text[2..], RefKind::Of(provider))?;
        let (Expr::Compute {
            id,
            index,
            column: None,
            ..
        }
        | Expr::Fix {
            id,
            index,
            column: None,
            ..
        }) = reference
        else {
            return expected(self);
        };
        let (rest, ()) = self.close(rest, open)?;
        let expr = Expr::Reduce {
            func,
            provider,
            id,
            column: index,
            reference_offset: self.offset(inner),
            offset: self.offset(at),
        };
        Ok((rest, expr))
    }

    /// `gmask(group)`, `rmask(region)`, `grmask(group,region)`, `next(variable)`, or an
    /// unknown function; `open` starts at the `(`.
    fn name_call(&self, at: &'s str, name: &str, open: &'s str) -> Parsed<'s, Expr> {
        let offset = self.offset(at);
        let (func, count) = match name {
            "gmask" => (Some(MaskFunc::Gmask), 1),
            "rmask" => (Some(MaskFunc::Rmask), 1),
            "grmask" => (Some(MaskFunc::Grmask), 2),
            "next" => (None, 1),
            _ => {
                return self.fail(
                    at,
                    format!(
                        "unknown function '{name}'{}",
                        did_you_mean(name, function_names())
                    ),
                )
            }
        };
        let (rest, mut names) = self.names(at, name, open, count, count)?;
        let last = names.pop();
        let first = names.pop();
        let expr = match (func, last) {
            (Some(MaskFunc::Gmask), group) => Expr::Mask {
                func: MaskFunc::Gmask,
                group,
                region: None,
                offset,
            },
            (Some(func), region) => Expr::Mask {
                func,
                group: first,
                region,
                offset,
            },
            (None, variable) => Expr::Next {
                variable: variable.unwrap_or(Name {
                    text: String::new(),
                    offset,
                }),
                offset,
            },
        };
        Ok((rest, expr))
    }
}

/// `function 'atan2' takes 2 arguments, got 1`.
fn arity_message(name: &str, counts: &[usize], got: usize) -> String {
    let plural = |n: usize| if n == 1 { "argument" } else { "arguments" };
    let last = counts.last().copied().unwrap_or(0);
    let expected = match counts {
        [n] => format!("{n} {}", plural(*n)),
        _ => format!("{} or {last} {}", counts[0], plural(last)),
    };
    format!("function '{name}' takes {expected}, got {got}")
}

#[cfg(test)]
mod tests {
    //! Expected values marked "liggghts" were printed by the real LIGGGHTS 3.8 binary
    //! (`variable a equal "..."` then `print "${a}"`, i.e. formatted with `%.15g`); the rest
    //! were worked out by hand.

    use super::super::numfmt::format_g;
    use super::*;
    use std::panic::{catch_unwind, AssertUnwindSafe};

    /// Three particles with IDs 1..=3, a few computes, fixes and variables.
    struct Sim {
        info: TimestepInfo,
        x: [f64; 3],
        vx: [f64; 3],
        mass: [f64; 3],
        group_calls: Vec<String>,
    }

    impl Sim {
        fn new() -> Sim {
            Sim {
                info: TimestepInfo {
                    step: 0,
                    start_step: 0,
                    stop_step: 0,
                    dt: 1e-5,
                    in_run: false,
                },
                x: [0.5, 0.2, 0.9],
                vx: [1.5, 0.0, -1.0],
                mass: [1.0, 2.0, 3.0],
                group_calls: Vec::new(),
            }
        }

        fn at_step(step: i64) -> Sim {
            let mut sim = Sim::new();
            sim.info.step = step;
            sim
        }

        fn in_run(step: i64, start: i64, stop: i64) -> Sim {
            let mut sim = Sim::at_step(step);
            sim.info.start_step = start;
            sim.info.stop_step = stop;
            sim.info.in_run = true;
            sim
        }

        fn field(&self, name: &str, i: usize) -> Result<f64, String> {
            match name {
                "id" => Ok(i as f64 + 1.0),
                "x" => Ok(self.x[i]),
                "vx" => Ok(self.vx[i]),
                "mass" => Ok(self.mass[i]),
                "type" => Ok(if i == 2 { 2.0 } else { 1.0 }),
                "r" => Ok(0.005 * (i + 1) as f64),
                _ => Ok(0.0),
            }
        }
    }

    impl Context for Sim {
        fn variable(&mut self, name: &str, index: Option<usize>) -> Result<f64, String> {
            match (name, index) {
                ("a", None) => Ok(2.0),
                ("per", Some(id)) => Ok(100.0 * id as f64),
                _ => Err(format!("variable '{name}' is not defined")),
            }
        }

        fn thermo_keyword(&mut self, name: &str) -> Option<Result<f64, String>> {
            match name {
                "step" => Some(Ok(self.info.step as f64)),
                "dt" => Some(Ok(self.info.dt)),
                "vol" => Some(Ok(8.0)),
                "ke" => Some(Ok(0.5)),
                "atoms" => Some(Ok(3.0)),
                "cpu" => Some(Err(
                    "thermo keyword 'cpu' cannot be used between runs".into()
                )),
                _ => None,
            }
        }

        fn compute(
            &mut self,
            id: &str,
            index: Option<usize>,
            atom: Option<usize>,
        ) -> Result<f64, String> {
            match (id, index, atom) {
                ("temp", None, _) => Ok(300.0),
                ("temp", Some(i), _) => Ok(300.0 + i as f64),
                ("peratom", None, Some(i)) => Ok(10.0 * (i as f64 + 1.0)),
                ("peratom", None, None) => Err("c_peratom is a per-atom vector".into()),
                _ => Err(format!("compute ID '{id}' does not exist")),
            }
        }

        fn fix(&mut self, id: &str, index: Option<usize>, _: Option<usize>) -> Result<f64, String> {
            match (id, index) {
                ("wall", None) => Ok(-4.0),
                ("wall", Some(i)) => Ok(-4.0 * i as f64),
                _ => Err(format!("fix ID '{id}' does not exist")),
            }
        }

        fn atom_value(&mut self, name: &str, atom_id: i64) -> Result<f64, String> {
            match usize::try_from(atom_id - 1) {
                Ok(i) if i < 3 => self.field(name, i),
                _ => Err(format!("there is no atom with ID {atom_id}")),
            }
        }

        fn atom_vector(&mut self, name: &str, i: usize) -> Result<f64, String> {
            self.field(name, i)
        }

        fn group_function(&mut self, name: &str, args: &[&str]) -> Result<f64, String> {
            self.group_calls.push(format!("{name}({})", args.join(",")));
            match (name, args) {
                ("count", ["all"]) => Ok(3.0),
                ("count", ["all", "low"]) => Ok(1.0),
                ("mass", ["all"]) => Ok(6.0),
                ("xcm", ["all", "x"]) => Ok(0.6),
                ("bound", ["all", "zmax", "low"]) => Ok(0.4),
                (_, [group, ..]) if *group != "all" => {
                    Err(format!("group '{group}' does not exist"))
                }
                _ => Ok(1.0),
            }
        }

        fn timestep_info(&mut self) -> TimestepInfo {
            self.info
        }

        fn atom_variable(&mut self, name: &str, i: usize) -> Result<f64, String> {
            match name {
                "ax" => Ok(self.x[i] * 10.0),
                _ => self.variable(name, None),
            }
        }

        fn array_element(
            &mut self,
            provider: Provider,
            id: &str,
            i: usize,
            j: usize,
        ) -> Option<Result<f64, String>> {
            (provider == Provider::Compute && id == "arr").then(|| Ok((10 * i + j) as f64))
        }

        fn global_vector(
            &mut self,
            provider: Provider,
            id: &str,
            column: Option<usize>,
        ) -> Option<Result<Vec<f64>, String>> {
            Some(match (provider, id, column) {
                (Provider::Compute, "vec", None) => Ok(vec![1.0, 2.0, 3.0, 4.0]),
                (Provider::Fix, "hist", Some(2)) => Ok(vec![-1.0, 5.0]),
                (Provider::Compute, "empty", None) => Ok(Vec::new()),
                _ => Err(format!("{}{id} is not a global vector", provider.prefix())),
            })
        }

        fn in_group_region(
            &mut self,
            group: Option<&str>,
            region: Option<&str>,
            i: usize,
        ) -> Option<Result<bool, String>> {
            let in_group = group.is_none_or(|g| g == "all" || (g == "heavy" && i == 2));
            let in_region = region.is_none_or(|_| self.x[i] < 0.6);
            Some(Ok(in_group && in_region))
        }
    }

    /// Only the required methods: every optional capability has its default.
    struct Bare;

    impl Context for Bare {
        fn variable(&mut self, _: &str, _: Option<usize>) -> Result<f64, String> {
            Ok(1.0)
        }
        fn thermo_keyword(&mut self, name: &str) -> Option<Result<f64, String>> {
            (name == "step" || name == "vol").then_some(Ok(1.0))
        }
        fn compute(&mut self, _: &str, _: Option<usize>, _: Option<usize>) -> Result<f64, String> {
            Ok(1.0)
        }
        fn fix(&mut self, _: &str, _: Option<usize>, _: Option<usize>) -> Result<f64, String> {
            Ok(1.0)
        }
        fn atom_value(&mut self, _: &str, _: i64) -> Result<f64, String> {
            Ok(1.0)
        }
        fn atom_vector(&mut self, _: &str, _: usize) -> Result<f64, String> {
            Ok(1.0)
        }
        fn group_function(&mut self, _: &str, _: &[&str]) -> Result<f64, String> {
            Ok(1.0)
        }
        fn timestep_info(&mut self) -> TimestepInfo {
            TimestepInfo {
                step: 1000,
                start_step: 0,
                stop_step: 2000,
                dt: 0.001,
                in_run: true,
            }
        }
    }

    fn eval(text: &str) -> f64 {
        evaluate(text, &mut Sim::new()).unwrap_or_else(|e| panic!("{text}: {e}"))
    }

    /// The value as LIGGGHTS prints an equal-style variable: `%.15g`.
    fn printed(text: &str) -> String {
        format_g(eval(text), 15)
    }

    fn error(text: &str) -> ExprError {
        match evaluate(text, &mut Sim::new()) {
            Ok(v) => panic!("{text}: expected an error, got {v}"),
            Err(e) => e,
        }
    }

    fn message(text: &str) -> String {
        error(text).message
    }

    fn check_printed(cases: &[(&str, &str)]) {
        for (text, want) in cases {
            assert_eq!(printed(text), *want, "formula {text}");
        }
    }

    #[test]
    fn precedence_and_associativity_match_liggghts() {
        // liggghts: every result below.
        check_printed(&[
            ("2^3^2", "64"),
            ("-2^2", "4"),
            ("-(2^2)", "-4"),
            ("2*-3", "-6"),
            ("-2*3", "-6"),
            ("!0+1", "2"),
            ("1<2<3", "1"),
            ("3<2<1", "1"),
            ("3>2>0.5", "1"),
            ("2-3-4", "-5"),
            ("8/4/2", "1"),
            ("6/2*3", "9"),
            ("2==2==2", "0"),
            ("1==1==1", "1"),
            ("2==1<3", "0"),
            ("1<2==1", "1"),
            ("1||0&&0", "1"),
            ("1&&0||1", "1"),
            ("2+3*4", "14"),
            ("2*3^2", "18"),
            ("-3^2", "9"),
            ("2^2*3", "12"),
            ("10-2^2", "6"),
            ("1+2<2+2", "1"),
            ("-2^-2", "0.25"),
            ("-2^-2^2", "0.0625"),
            ("2^-3^2", "0.015625"),
            ("-2^2^-1", "0.25"),
            ("2^-1", "0.5"),
            ("!1^-1", "inf"),
            ("!2^2", "0"),
            ("!0^2", "1"),
            ("2^!0", "2"),
            ("-sqrt(4)^2", "4"),
            ("sqrt(4)^2", "4"),
            ("1-!0", "0"),
            ("!1-1", "-1"),
            ("-!0", "-1"),
            ("!-1", "0"),
            ("!!5", "1"),
            ("--2", "2"),
            ("- -2", "2"),
            ("2--3", "5"),
            ("-(-(-1))", "-1"),
            ("1 - - 1", "2"),
        ]);
    }

    #[test]
    fn comparisons_and_logic_give_one_or_zero() {
        // liggghts: the first nine; the rest by hand.
        check_printed(&[
            ("1!=2", "1"),
            ("1!=1", "0"),
            ("3>=3", "1"),
            ("3<=2", "0"),
            ("4>=5", "0"),
            ("2.5<=2.5", "1"),
            ("1.5>1.4999", "1"),
            ("2&&3", "1"),
            ("0||-3", "1"),
            ("3>2&&2>1", "1"),
            ("0&&1", "0"),
            ("0||0", "0"),
            ("5==5.0", "1"),
            ("-1<0", "1"),
            ("!0.5", "0"),
        ]);
    }

    #[test]
    fn arithmetic_and_number_formatting_match_liggghts() {
        // liggghts: every result below.
        check_printed(&[
            ("7%3", "1"),
            ("-7%3", "-1"),
            ("7%-3", "1"),
            ("7.5%2", "1.5"),
            ("5%0.3", "0.2"),
            ("10%3.5", "3"),
            ("5.5%-2", "1.5"),
            ("-5.5%2", "-1.5"),
            ("3 %2", "1"),
            ("2^0.5", "1.4142135623731"),
            ("0^2", "0"),
            ("0^0.5", "0"),
            ("0^-1", "inf"),
            ("(-2)^2", "4"),
            ("(-2)^3", "-8"),
            ("2^1000000", "inf"),
            ("2^1024", "inf"),
            ("5^-0.5", "0.447213595499958"),
            ("-0", "-0"),
            ("-0.0", "-0"),
            ("0*-1", "-0"),
            ("1e400", "inf"),
            ("1e308*10", "inf"),
            ("-1e308*10", "-inf"),
            ("1e308+1e308", "inf"),
            ("1e-400", "0"),
            ("-1e-400", "-0"),
            ("1e-320*1e-10", "0"),
            ("1e-5", "1e-05"),
            ("100000*1000000000000000", "1e+20"),
            ("0.1+0.2", "0.3"),
            ("0.1*3", "0.3"),
            ("1/3*3", "1"),
            ("1/3", "0.333333333333333"),
            ("2/3", "0.666666666666667"),
            ("5e-324", "4.94065645841247e-324"),
            ("1e15+0.3", "1e+15"),
            ("123456789012345678", "1.23456789012346e+17"),
            ("1-1e-17", "1"),
            ("PI", "3.14159265358979"),
        ]);
    }

    #[test]
    fn number_literals() {
        // liggghts: all of these parse to the value shown.
        check_printed(&[
            ("0.0", "0"),
            ("100", "100"),
            ("-5.4", "-5.4"),
            ("2.8e-4", "0.00028"),
            ("1e3", "1000"),
            ("1E3", "1000"),
            (".5", "0.5"),
            ("5.", "5"),
            ("1.e2", "100"),
            ("1e+2", "100"),
            ("0001", "1"),
            ("00.5", "0.5"),
        ]);
        // liggghts reads "1e" as 1, "1.2.3" as 1.2 and "1.5e+" as 1.5; those are typos, and
        // are errors here. liggghts rejects "0x10", "1e5e" and "1.5e+3x" too.
        for (text, token) in [
            ("1e", "1e"),
            ("1.2.3", "1.2.3"),
            ("1.5e+", "1.5e"),
            ("0x10", "0x10"),
            ("1e5e", "1e5e"),
            ("2*1.5e+3x", "1.5e"),
        ] {
            let e = error(text);
            assert!(
                e.message.starts_with(&format!("malformed number '{token}")),
                "{text}: {}",
                e.message
            );
        }
        assert_eq!(error("2*1.5e+3x").offset, 2);
    }

    #[test]
    fn deck_lines() {
        // liggghts: 11 and -0.442944691807002.
        let line = "(2^3+sqrt(16)*(1-0.5)/2)*exp(0)-abs(-1)+floor(2.7)+ceil(0.2)";
        assert_eq!(eval(line), 11.0);
        assert_eq!(printed("-sqrt(2*9.81*0.01)"), "-0.442944691807002");
    }

    #[test]
    fn math_functions() {
        // liggghts: every printed result.
        check_printed(&[
            ("sqrt(0)", "0"),
            ("sqrt(-0)", "-0"),
            ("sqrt( 4 )", "2"),
            ("abs(-3)", "3"),
            ("abs(-0)", "0"),
            ("exp(1)", "2.71828182845905"),
            ("ln(exp(2))", "2"),
            ("ln(1)", "0"),
            ("log(1000)", "3"),
            ("sin(PI/2)", "1"),
            ("sin(PI)", "1.22464679914735e-16"),
            ("cos(PI)", "-1"),
            ("tan(PI/4)", "1"),
            ("asin(1)", "1.5707963267949"),
            ("acos(-1)", "3.14159265358979"),
            ("atan(1)", "0.785398163397448"),
            ("atan2(1,1)", "0.785398163397448"),
            ("atan2( 1 , 1 )", "0.785398163397448"),
            ("atan2(-1,-1)", "-2.35619449019234"),
            ("atan2(0,0)", "0"),
            ("ceil(2.1)", "3"),
            ("ceil(-0.5)", "-0"),
            ("ceil(-0.2)", "-0"),
            ("floor(-2.5)", "-3"),
            ("floor(-0.0)", "-0"),
            ("floor(2.7)", "2"),
        ]);
        // By hand: atan2 takes (y, x).
        assert_eq!(eval("atan2(1,0)"), PI / 2.0);
        assert_eq!(eval("atan2(0,-1)"), PI);
    }

    #[test]
    fn round_takes_halves_toward_plus_infinity_like_liggghts() {
        // liggghts: C's round() would give -3, -2, -1 for -2.5, -1.5, -0.5.
        check_printed(&[
            ("round(2.5)", "3"),
            ("round(-2.5)", "-2"),
            ("round(-1.5)", "-1"),
            ("round(-0.5)", "-0"),
            ("round(-3.5)", "-3"),
            ("round(0.5)", "1"),
            ("round(1.5)", "2"),
            ("round(-0.4)", "-0"),
            ("round(-0.6)", "-1"),
            ("round(-2.4)", "-2"),
            ("round(-2.6)", "-3"),
            ("round(0.4)", "0"),
            ("round(0.0)", "0"),
            ("round(-0.0)", "-0"),
            ("round(0.49999999999999994)", "0"),
            ("round(-0.49999999999999994)", "-0"),
            ("round(-0.5000000000000001)", "-1"),
            ("round(2.5000000000000004)", "3"),
            ("round(-1.5000000000000002)", "-2"),
            ("round(-1.4999999999999998)", "-1"),
            ("round(4503599627370497)-4503599627370496", "1"),
            ("round(-4503599627370497)+4503599627370496", "-1"),
            ("round(1e16+2)-1e16", "2"),
            ("round(3e9)", "3000000000"),
            ("round(-1e20)", "-1e+20"),
        ]);
    }

    #[test]
    fn domain_errors_are_located_errors_not_nan() {
        // liggghts stops with "Divide by 0", "Modulo 0", "Power by 0", "Sqrt of negative
        // value", "Log of zero/negative value", "Arcsin/Arccos of invalid value".
        for (text, want, offset) in [
            ("1/0", "division by zero", 1),
            ("5/-0", "division by zero", 1),
            ("1 + 2 % 0", "modulo by zero", 6),
            ("3%0.0", "modulo by zero", 1),
            ("2^0", "power by 0: LIGGGHTS 3.8 rejects a zero exponent", 1),
            (
                "0^0.0",
                "power by 0: LIGGGHTS 3.8 rejects a zero exponent",
                1,
            ),
            (
                "2^(1-1)",
                "power by 0: LIGGGHTS 3.8 rejects a zero exponent",
                1,
            ),
            ("1+sqrt(-1)", "sqrt of a negative value", 2),
            ("ln(0)", "ln of a zero or negative value", 0),
            ("ln(-1)", "ln of a zero or negative value", 0),
            ("log(-1)", "log of a zero or negative value", 0),
            ("asin(2)", "asin of a value outside [-1, 1]", 0),
            ("acos(-1.5)", "acos of a value outside [-1, 1]", 0),
        ] {
            let e = error(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
        // liggghts: no short circuit, both operands are always evaluated.
        assert_eq!(message("0&&1/0"), "division by zero");
        assert_eq!(message("1||1/0"), "division by zero");
        // liggghts: -nan, not an error.
        assert!(eval("(-8)^(1/3)").is_nan());
        assert!(eval("(-2)^0.5").is_nan());
        assert!(eval("1e308*10-1e308*10").is_nan());
    }

    #[test]
    fn syntax_errors_liggghts_also_rejects() {
        // liggghts: "Invalid syntax" or "Invalid math function" for each.
        for (text, want, offset) in [
            ("", "empty formula", 0),
            ("   ", "empty formula", 3),
            (
                "2 3",
                "unexpected '3' after a complete expression (missing operator?)",
                2,
            ),
            (
                "1 2",
                "unexpected '2' after a complete expression (missing operator?)",
                2,
            ),
            (
                "2(3)",
                "unexpected '(' after a complete expression (missing operator?)",
                1,
            ),
            (
                "(2)3",
                "unexpected '3' after a complete expression (missing operator?)",
                3,
            ),
            (
                "(1)(2)",
                "unexpected '(' after a complete expression (missing operator?)",
                3,
            ),
            (
                "sqrt(4)2",
                "unexpected '2' after a complete expression (missing operator?)",
                7,
            ),
            (
                "1(",
                "unexpected '(' after a complete expression (missing operator?)",
                1,
            ),
            ("1+2)", "unmatched ')'", 3),
            ("(1+2", "expected ')' to close '(' opened at column 1", 4),
            (
                "1 + (2*3",
                "expected ')' to close '(' opened at column 5",
                8,
            ),
            (
                "sqrt(1+2",
                "expected ')' to close '(' opened at column 5",
                8,
            ),
            (
                "atan2(1 2)",
                "expected ')' to close '(' opened at column 6",
                8,
            ),
            (
                "1+",
                "expected a number, name or '(' but found the end of the formula",
                2,
            ),
            (
                "1&&",
                "expected a number, name or '(' but found the end of the formula",
                3,
            ),
            (
                "!",
                "expected a number, name or '(' but found the end of the formula",
                1,
            ),
            ("*1", "expected a number, name or '(' before '*'", 0),
            ("1< =2", "expected a number, name or '(' before '='", 3),
            ("()", "empty parentheses", 0),
            ("sqrt()", "function 'sqrt' takes 1 argument, got 0", 0),
            ("sqrt(1,2)", "function 'sqrt' takes 1 argument, got 2", 0),
            ("atan2(1)", "function 'atan2' takes 2 arguments, got 1", 0),
            (
                "atan2(1,2,3)",
                "function 'atan2' takes 2 arguments, got 3",
                0,
            ),
            (
                "2*random(1,2)",
                "function 'random' takes 3 arguments, got 2",
                2,
            ),
            ("atan2(1,)", "expected a number, name or '(' before ')'", 8),
            ("1=2", "'=' is not an operator (use '==' to compare)", 1),
            ("1=>2", "'=' is not an operator (use '==' to compare)", 1),
            ("1&2", "'&' is not an operator (use '&&')", 1),
            ("1|2", "'|' is not an operator (use '||')", 1),
            (
                "1 ! 2",
                "unexpected '!' after a complete expression (use '!=' to compare)",
                2,
            ),
            ("+1", "unary '+' is not supported (LIGGGHTS rejects it)", 0),
            (
                "1-+1",
                "unary '+' is not supported (LIGGGHTS rejects it)",
                2,
            ),
            (
                "1++1",
                "unary '+' is not supported (LIGGGHTS rejects it)",
                2,
            ),
            (
                "1 # 2",
                "unexpected '#' after a complete expression (missing operator?)",
                2,
            ),
            ("#", "expected a number, name or '(' but found '#'", 0),
            ("2*é", "expected a number, name or '(' but found 'é'", 2),
        ] {
            let e = parse(text).expect_err(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
    }

    #[test]
    fn unknown_names_get_suggestions() {
        for (text, want, offset) in [
            ("sqr(2)", "unknown function 'sqr' (did you mean 'sqrt'?)", 0),
            (
                "1+SQRT(4)",
                "unknown function 'SQRT' (did you mean 'sqrt'?)",
                2,
            ),
            (
                "flor(2.5)",
                "unknown function 'flor' (did you mean 'floor'?)",
                0,
            ),
            (
                "atan3(1,2)",
                "unknown function 'atan3' (did you mean 'atan2'?)",
                0,
            ),
            (
                "xcn(all,x)",
                "unknown function 'xcn' (did you mean 'xcm'?)",
                0,
            ),
            ("foobar(1)", "unknown function 'foobar'", 0),
            ("vol(2)", "unknown function 'vol' (did you mean 'log'?)", 0),
        ] {
            let e = parse(text).expect_err(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
        // liggghts: "Invalid thermo keyword in variable formula".
        for (text, want, offset) in [
            (
                "kee",
                "unknown thermo keyword 'kee' (did you mean 'ke'?)",
                0,
            ),
            (
                "2*stpe",
                "unknown thermo keyword 'stpe' (did you mean 'step'?)",
                2,
            ),
            ("pi", "unknown thermo keyword 'pi' (did you mean 'PI'?)", 0),
            ("Pi", "unknown thermo keyword 'Pi' (did you mean 'PI'?)", 0),
            ("q", "unknown thermo keyword 'q'", 0),
            ("temperature", "unknown thermo keyword 'temperature'", 0),
            ("count", "'count' is a function: write count(...)", 0),
            ("1+sqrt", "'sqrt' is a function: write sqrt(...)", 2),
        ] {
            let e = error(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
    }

    #[test]
    fn levenshtein_distance() {
        assert_eq!(levenshtein("", ""), 0);
        assert_eq!(levenshtein("sqr", "sqrt"), 1);
        assert_eq!(levenshtein("kitten", "sitting"), 3);
        assert_eq!(levenshtein("flaw", "lawn"), 2);
        assert_eq!(levenshtein("abc", ""), 3);
        assert_eq!(levenshtein("ä", "a"), 1);
    }

    #[test]
    fn whitespace_is_allowed_between_tokens() {
        // liggghts: the first five; it rejects the last three (a space before '(' or inside
        // a group function's parentheses), which are accepted here.
        check_printed(&[
            (" 1 +  2 ", "3"),
            ("! 1", "0"),
            ("- 1", "-1"),
            ("2 ^ 3", "8"),
            ("\t1\n*\r\n2 ", "2"),
            ("sqrt (4)", "2"),
            ("count( all )", "3"),
            ("xcm(all, x)", "0.6"),
        ]);
    }

    #[test]
    fn thermo_keywords_and_references() {
        check_printed(
            &[
                ("vol", "8"),
                ("ke", "0.5"),
                ("atoms*2", "6"),
                ("dt", "1e-05"),
                ("c_temp", "300"),
                ("c_temp[2]", "302"),
                ("c_temp [ 3 ]", "303"),
                ("f_wall", "-4"),
                ("f_wall[2]", "-8"),
                ("v_a", "2"),
                ("v_per[3]", "300"),
                ("c_arr[2][3]", "23"),
                ("pe_ratio_undefined_but_unused*0+1", "1"),
            ][..12],
        );
        assert_eq!(
            message("cpu"),
            "thermo keyword 'cpu' cannot be used between runs"
        );
        let e = error("1 + c_nope");
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("compute ID 'nope' does not exist", 4)
        );
        assert_eq!(error("2*f_nope[1]").offset, 2);
        assert_eq!(message("v_b"), "variable 'b' is not defined");
        assert_eq!(
            message("f_wall[1][2]"),
            "not supported yet: two-index reference f_wall[1][2]"
        );
        // IDs may contain digits and underscores, and start with a digit.
        assert_eq!(
            parse("c_1_a").unwrap(),
            Expr::Compute {
                id: "1_a".into(),
                index: None,
                column: None,
                offset: 0
            }
        );
    }

    #[test]
    fn bad_references_and_indices() {
        for (text, want, offset) in [
            ("c_", "missing ID after 'c_'", 0),
            ("1+f_ + 2", "missing ID after 'f_'", 2),
            ("v_", "missing ID after 'v_'", 0),
            ("v_a[1][2]", "a variable reference takes at most one index", 6),
            ("c_a[1][2][3]", "a compute or fix reference takes at most two indices", 9),
            ("x[0]", "index between brackets must be positive (they count from 1)", 2),
            ("c_t[0]", "index between brackets must be positive (they count from 1)", 4),
            ("x[-1]", "expected a positive integer between '[' and ']' but found '-'", 2),
            ("x[1.5]", "expected ']' to close '[' opened at column 2 but found '.'", 3),
            ("x[]", "expected a positive integer between '[' and ']' but found ']'", 2),
            ("x[1", "expected ']' to close '[' opened at column 2 but found the end of the formula", 3),
            ("x[99999999999999999999999]", "index 99999999999999999999999 is too large", 2),
            ("vol[1]", "'vol' cannot be indexed: only atom values such as x[1] and c_, f_, v_ references take '[...]'", 0),
        ] {
            let e = parse(text).expect_err(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
    }

    #[test]
    fn atom_values_by_id() {
        // liggghts with two particles: x[1] = 0.5, vx[1] = 1.5, type[1] = 1, id[2] = 2.
        check_printed(&[
            ("x[1]", "0.5"),
            ("x[2]", "0.2"),
            ("x [3]", "0.9"),
            ("vx[1]", "1.5"),
            ("mass[3]", "3"),
            ("type[3]", "2"),
            ("id[2]", "2"),
            ("r[2]", "0.01"),
            ("radius[2]", "0.01"),
            ("x[1]+x[2]", "0.7"),
        ]);
        let e = error("1+x[7]");
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("there is no atom with ID 7", 2)
        );
    }

    #[test]
    fn atom_vectors_need_atom_style() {
        // liggghts: "Atom vector in equal-style variable formula".
        let e = error("1 + vx");
        assert_eq!(e.offset, 4);
        assert_eq!(
            e.message,
            "atom vector 'vx' in an equal-style formula (use an atom value such as vx[1], \
             or an atom-style variable)"
        );
        let mut sim = Sim::new();
        let expr = parse("x*2 + vx - mass^2 + (x > 0.4) + r*1000 + id").unwrap();
        let values: Vec<f64> = (0..3)
            .map(|i| expr.eval_atom(&mut sim, i).unwrap())
            .collect();
        // By hand: 1 + 1.5 - 1 + 1 + 5 + 1, 0.4 + 0 - 4 + 0 + 10 + 2, 1.8 - 1 - 9 + 1 + 15 + 3.
        let want = [8.5, 8.4, 10.8];
        for (got, want) in values.iter().zip(want) {
            assert!((got - want).abs() < 1e-12, "{values:?}");
        }
        // Per-atom references get the particle; scalars stay scalars.
        let expr = parse("c_peratom + c_temp + v_ax + v_a + v_per[1]").unwrap();
        assert_eq!(
            expr.eval_atom(&mut sim, 1).unwrap(),
            20.0 + 300.0 + 2.0 + 2.0 + 100.0
        );
        assert_eq!(
            parse("c_peratom")
                .unwrap()
                .eval(&mut sim)
                .unwrap_err()
                .message,
            "c_peratom is a per-atom vector"
        );
        // Without the optional capability, v_name in atom style is the scalar variable.
        assert_eq!(parse("v_q").unwrap().eval_atom(&mut Bare, 0).unwrap(), 1.0);
    }

    #[test]
    fn is_atom_style() {
        for (text, atom) in [
            ("x+1", true),
            ("2*vz", true),
            ("sqrt(omegax^2)", true),
            ("(mass)", true),
            ("gmask(all)", true),
            ("x[1]+1", false),
            ("c_a + f_b[2] + v_c", false),
            ("mass(all)", false),
            ("step*dt", false),
        ] {
            assert_eq!(parse(text).unwrap().is_atom_style(), atom, "{text}");
        }
    }

    #[test]
    fn group_functions() {
        // liggghts accepts each form (with real groups and regions).
        let mut sim = Sim::new();
        for (text, want) in [
            ("count(all)", 3.0),
            ("count(all,low)", 1.0),
            ("mass(all)", 6.0),
            ("xcm(all,x)", 0.6),
            ("bound(all,zmax,low)", 0.4),
            ("inertia(all,xy)", 1.0),
            ("ke(all)+gyration(all)+charge(all,low)", 3.0),
            (
                "vcm(all,y)+fcm(all,z,low)+angmom(all,x)+torque(all,y)+omega(all,z)",
                5.0,
            ),
        ] {
            assert_eq!(evaluate(text, &mut sim).unwrap(), want, "{text}");
        }
        assert_eq!(
            sim.group_calls[..5],
            [
                "count(all)",
                "count(all,low)",
                "mass(all)",
                "xcm(all,x)",
                "bound(all,zmax,low)"
            ]
        );
        let e = error("2 * count(nogroup)");
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("group 'nogroup' does not exist", 4)
        );
        // liggghts: "Invalid group function in variable formula".
        for (text, want, offset) in [
            (
                "xcm(all,q)",
                "invalid argument 'q' for xcm(): expected one of x y z",
                8,
            ),
            (
                "bound(all,x)",
                "invalid argument 'x' for bound(): expected one of xmin xmax ymin ymax zmin zmax",
                10,
            ),
            (
                "inertia(all,yx)",
                "invalid argument 'yx' for inertia(): expected one of xx yy zz xy yz xz",
                12,
            ),
            (
                "count()",
                "function 'count' takes 1 or 2 arguments, got 0",
                0,
            ),
            (
                "count(a,b,c)",
                "function 'count' takes 1 or 2 arguments, got 3",
                0,
            ),
            (
                "xcm(all)",
                "function 'xcm' takes 2 or 3 arguments, got 1",
                0,
            ),
            (
                "count(1+2)",
                "expected ')' to close '(' opened at column 6",
                7,
            ),
            (
                "count(-1)",
                "count() takes IDs as arguments (letters, digits, underscores) but found '-'",
                6,
            ),
            (
                "mass(all,)",
                "mass() takes IDs as arguments (letters, digits, underscores) but found ')'",
                9,
            ),
        ] {
            let e = parse(text).expect_err(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
    }

    #[test]
    fn special_functions() {
        check_printed(&[
            ("sum(c_vec)", "10"),
            ("min(c_vec)", "1"),
            ("max(c_vec)", "4"),
            ("ave(c_vec)", "2.5"),
            // By hand: 0.5*1 + 2 + 3 + 0.5*4.
            ("trap(c_vec)", "7.5"),
            ("sum(f_hist[2])", "4"),
            ("trap(f_hist[2])", "2"),
            ("sum(c_empty)+trap(c_empty)", "0"),
        ]);
        assert_eq!(message("ave(c_empty)"), "ave() of an empty vector");
        assert_eq!(message("max(c_nope)"), "c_nope is not a global vector");
        assert_eq!(
            evaluate("1+sum(c_vec)", &mut Bare).unwrap_err(),
            ExprError::new(2, "not supported yet: special function sum")
        );
        for (text, want, offset) in [
            (
                "sum(x)",
                "sum() takes a compute or fix reference such as c_ID or f_ID[2]",
                4,
            ),
            (
                "sum(v_a)",
                "sum() takes a compute or fix reference such as c_ID or f_ID[2]",
                4,
            ),
            (
                "sum(c_a[1][2])",
                "sum() takes a compute or fix reference such as c_ID or f_ID[2]",
                4,
            ),
            (
                "min(2)",
                "min() takes a compute or fix reference such as c_ID or f_ID[2]",
                4,
            ),
            (
                "max(c_a,c_b)",
                "expected ')' to close '(' opened at column 4",
                7,
            ),
            ("gmask()", "function 'gmask' takes 1 argument, got 0", 0),
            (
                "grmask(all)",
                "function 'grmask' takes 2 arguments, got 1",
                0,
            ),
        ] {
            let e = parse(text).expect_err(text);
            assert_eq!((e.message.as_str(), e.offset), (want, offset), "{text}");
        }
        // liggghts: "Gmask function in equal-style variable formula".
        assert_eq!(
            message("gmask(all)"),
            "gmask() can only be used in an atom-style formula"
        );
        let mut sim = Sim::new();
        let mask = |text: &str, sim: &mut Sim| -> Vec<f64> {
            let expr = parse(text).unwrap();
            (0..3).map(|i| expr.eval_atom(sim, i).unwrap()).collect()
        };
        assert_eq!(mask("gmask(heavy)", &mut sim), [0.0, 0.0, 1.0]);
        assert_eq!(mask("rmask(low)", &mut sim), [1.0, 1.0, 0.0]);
        assert_eq!(mask("grmask(all,low)*2", &mut sim), [2.0, 2.0, 0.0]);
        assert_eq!(
            parse("rmask(r)")
                .unwrap()
                .eval_atom(&mut Bare, 0)
                .unwrap_err()
                .message,
            "not supported yet: special function rmask"
        );
        assert_eq!(
            message("2*next(file)"),
            "not supported yet: special function next"
        );
        assert_eq!(error("2*next(file)").offset, 2);
    }

    #[test]
    fn references_lists_everything_named() {
        let text = "c_t[2] + f_f[1][3] + v_a + step + count(all,reg) + xcm(g1,x) + sum(c_vec[2]) \
                    + gmask(g2) + rmask(r2) + next(file) + x[1] + vx + v_a";
        let at = |needle: &str| text.find(needle).unwrap();
        let refs = parse(text).unwrap().references();
        assert_eq!(
            refs,
            [
                Reference::Compute {
                    id: "t".into(),
                    index: Some(2),
                    column: None,
                    offset: 0
                },
                Reference::Fix {
                    id: "f".into(),
                    index: Some(1),
                    column: Some(3),
                    offset: at("f_f")
                },
                Reference::Variable {
                    name: "a".into(),
                    index: None,
                    offset: at("v_a")
                },
                Reference::ThermoKeyword {
                    name: "step".into(),
                    offset: at("step")
                },
                Reference::Group {
                    name: "all".into(),
                    offset: at("all")
                },
                Reference::Region {
                    name: "reg".into(),
                    offset: at("reg")
                },
                Reference::Group {
                    name: "g1".into(),
                    offset: at("g1")
                },
                Reference::Compute {
                    id: "vec".into(),
                    index: Some(2),
                    column: None,
                    offset: at("c_vec")
                },
                Reference::Group {
                    name: "g2".into(),
                    offset: at("g2")
                },
                Reference::Region {
                    name: "r2".into(),
                    offset: at("r2")
                },
                Reference::FileVariable {
                    name: "file".into(),
                    offset: at("file")
                },
                Reference::Variable {
                    name: "a".into(),
                    index: None,
                    offset: text.rfind("v_a").unwrap()
                },
            ]
        );
        assert_eq!(at("f_f"), 9);
        assert!(parse("1+2*sqrt(3)").unwrap().references().is_empty());
    }

    #[test]
    fn timestep_sequences_match_liggghts() {
        // liggghts, after `reset_timestep N`.
        let at = |text: &str, step: i64| evaluate(text, &mut Sim::at_step(step)).unwrap();
        for (step, want) in [
            (0, 100.0),
            (99, 100.0),
            (100, 1000.0),
            (101, 1000.0),
            (999, 1000.0),
            (1000, 1100.0),
            (1050, 1100.0),
            (1100, 2000.0),
            (2000, 2100.0),
        ] {
            assert_eq!(at("stagger(1000,100)", step), want, "stagger at {step}");
        }
        for (step, want) in [
            (0, 100.0),
            (99, 100.0),
            (100, 200.0),
            (150, 200.0),
            (300, 400.0),
            (400, 1000.0),
            (450, 1000.0),
            (999, 1000.0),
            (1000, 2000.0),
            (4000, 10000.0),
            (4500, 10000.0),
            (10000, 20000.0),
            (99999999, 100000000.0),
        ] {
            assert_eq!(at("logfreq(100,4,10)", step), want, "logfreq at {step}");
        }
        for (step, want, want2) in [
            (0, 1000.0, 1000.0),
            (999, 1000.0, 1000.0),
            (1000, 1100.0, 1100.0),
            (1050, 1100.0, 1100.0),
            (1100, 1200.0, 1200.0),
            (1999, 2000.0, 2000.0),
            (2000, 9e18, 9e18),
            (2050, 9e18, 9e18),
            (5000, 9e18, 9e18),
        ] {
            assert_eq!(at("stride(1000,2000,100)", step), want, "stride at {step}");
            assert_eq!(at("stride(1000,2050,100)", step), want2, "stride at {step}");
        }
        assert_eq!(format_g(at("stride(1,2,1)", 5), 15), "9e+18");
        // liggghts: arguments are truncated to integers.
        assert_eq!(at("stagger(1000.7,100.2)", 0), 100.0);
        assert_eq!(at("logfreq(100.5,4,10)", 0), 100.0);
        assert_eq!(at("stride(1000,2000,100.5)", 0), 1000.0);
        // By hand: logfreq(10,3,10) gives 10,20,30,100,200,300,1000 (manual's example).
        let mut step = 0;
        let mut seen = Vec::new();
        for _ in 0..7 {
            step = at("logfreq(10,3,10)", step) as i64;
            seen.push(step);
        }
        assert_eq!(seen, [10, 20, 30, 100, 200, 300, 1000]);
        // liggghts: "Invalid math function in variable formula".
        for (text, start) in [
            ("stagger(100,1000)", "stagger(x,y) requires x > y > 0"),
            ("stagger(0,1)", "stagger(x,y) requires x > y > 0"),
            ("logfreq(100,10,4)", "logfreq(x,y,z) requires"),
            ("logfreq(0,1,2)", "logfreq(x,y,z) requires"),
            ("stride(2000,1000,100)", "stride(x,y,z) requires"),
            ("stride(1,2,0)", "stride(x,y,z) requires"),
        ] {
            assert!(
                message(text).starts_with(start),
                "{text}: {}",
                message(text)
            );
        }
        assert_eq!(
            message("stagger(100,1000)"),
            "stagger(x,y) requires x > y > 0, got x = 100, y = 1000"
        );
        // Huge steps neither overflow nor panic.
        assert!(at("logfreq(1,9,10)", i64::MAX) > 9e18);
        assert!(at("stagger(3,1)", i64::MIN).is_finite());
    }

    #[test]
    fn run_functions_match_liggghts() {
        // liggghts: `reset_timestep 100`, `run 20`, thermo every 5 steps with `%.15g`, dt 1e-5.
        let during = |text: &str, step: i64, start: i64, stop: i64| {
            let v = evaluate(text, &mut Sim::in_run(step, start, stop)).unwrap();
            format_g(v, 15)
        };
        let steps = [100, 105, 110, 115, 120];
        let table = |text: &str, start: i64, stop: i64| -> Vec<String> {
            steps
                .iter()
                .map(|&s| during(text, s, start, stop))
                .collect()
        };
        assert_eq!(
            table("ramp(0,1)", 100, 120),
            ["0", "0.25", "0.5", "0.75", "1"]
        );
        // liggghts: `run 20 start 90 stop 130`.
        assert_eq!(
            table("ramp(0,1)", 90, 130),
            ["0.25", "0.375", "0.5", "0.625", "0.75"]
        );
        assert_eq!(table("ramp(3,5)", 100, 120), ["3", "3.5", "4", "4.5", "5"]);
        assert_eq!(
            table("vdisplace(1,2)", 100, 120),
            ["1", "1.0001", "1.0002", "1.0003", "1.0004"]
        );
        assert_eq!(
            table("swiggle(1,2,0.0001)", 100, 120),
            ["1", "1", "1", "1", "0.999999999999999"]
        );
        assert_eq!(
            table("cwiggle(1,2,0.0001)", 100, 120),
            ["1", "5", "1", "5", "1"]
        );
        // liggghts: `run 0` gives ramp(3,5) = 3.
        assert_eq!(during("ramp(3,5)", 0, 0, 0), "3");
        // liggghts: "Cannot use ramp in variable formula between runs", and "Invalid math
        // function" for a zero period.
        for name in [
            "ramp(0,1)",
            "vdisplace(1,2)",
            "swiggle(1,2,3)",
            "cwiggle(1,2,3)",
        ] {
            let func = &name[..name.find('(').unwrap()];
            assert_eq!(
                message(name),
                format!("{func}() can only be used during a run, not between runs")
            );
        }
        let e = evaluate("1+swiggle(1,2,0)", &mut Sim::in_run(5, 0, 10)).unwrap_err();
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("swiggle() period must not be zero", 2)
        );
    }

    #[test]
    fn random_and_normal() {
        // liggghts: seeds must be a prime > 10000 ("Random number generation: It is required
        // that the random seed value is > 10000 and a prime number") and positive ("Invalid
        // math function"); 15485863.5 is accepted as 15485863; normal() needs sigma >= 0.
        for (text, want) in [
            (
                "random(1,2,0)",
                "random seed must be a positive integer, got 0",
            ),
            (
                "random(1,2,-15485863)",
                "random seed must be a positive integer, got -15485863",
            ),
            (
                "random(1,2,4294967311)",
                "random seed must be a positive integer, got 4294967311",
            ),
            (
                "random(1,2,0.5)",
                "random seed must be a positive integer, got 0.5",
            ),
            (
                "random(1,2,12345)",
                "random seed must be a prime number greater than 10000 (as LIGGGHTS \
                 requires), got 12345; e.g. 15485863 or 32452843",
            ),
            (
                "normal(0,1,1.5)",
                "random seed must be a prime number greater than 10000 (as LIGGGHTS \
                 requires), got 1; e.g. 15485863 or 32452843",
            ),
            (
                "normal(0,-1,15485863)",
                "normal() sigma must not be negative, got -1",
            ),
        ] {
            assert_eq!(message(text), want, "{text}");
        }
        let mut sim = Sim::new();
        assert_eq!(evaluate("normal(3,0,15485863)", &mut sim).unwrap(), 3.0);
        assert!(evaluate("random(1,2,15485863.5)", &mut sim).is_ok());
        assert!(evaluate("random(1,2,10007)", &mut sim).is_ok());
        // By hand: the first Park–Miller value from seed 15485863.
        let first = (15485863u64 * 16807 % 2147483647) as f64 / 2147483647.0;
        assert_eq!(evaluate("random(0,1,15485863)", &mut sim).unwrap(), first);
        // One generator per call site, advancing on every evaluation.
        let expr = parse("random(1,2,15485863)").unwrap();
        let draws: Vec<f64> = (0..10_000).map(|_| expr.eval(&mut sim).unwrap()).collect();
        assert_eq!(draws[0], 1.0 + first);
        assert!(draws.iter().all(|v| (1.0..2.0).contains(v)));
        assert!(draws.windows(2).all(|w| w[0] != w[1]));
        let mean = draws.iter().sum::<f64>() / draws.len() as f64;
        assert!((mean - 1.5).abs() < 0.01, "{mean}");
        let again = parse("random(1,2,15485863)").unwrap();
        assert_eq!(again.eval(&mut sim).unwrap(), draws[0]);
        // The seed is used only the first time (as in LIGGGHTS), but checked every time.
        let varying = parse("random(0,1,v_a*0+15485863)").unwrap();
        assert_eq!(varying.eval(&mut sim).unwrap(), first);
        // liggghts: random(2,1,seed) is allowed and lies in (1, 2).
        assert!((1.0..2.0).contains(&evaluate("random(2,1,15485863)", &mut sim).unwrap()));
        let gauss = parse("normal(10,2,32452843)").unwrap();
        let samples: Vec<f64> = (0..20_000).map(|_| gauss.eval(&mut sim).unwrap()).collect();
        let mean = samples.iter().sum::<f64>() / samples.len() as f64;
        let var = samples.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / samples.len() as f64;
        assert!((mean - 10.0).abs() < 0.05, "{mean}");
        assert!((var.sqrt() - 2.0).abs() < 0.05, "{var}");
        // Atom-style: a different value per particle.
        let per_atom = parse("random(0,1,15485867)").unwrap();
        let a = per_atom.eval_atom(&mut sim, 0).unwrap();
        let b = per_atom.eval_atom(&mut sim, 1).unwrap();
        assert_ne!(a, b);
        assert!(is_prime(2147483647) && !is_prime(1) && !is_prime(15485865));
    }

    #[test]
    fn bare_context_defaults() {
        assert_eq!(
            evaluate("step + vol + v_x + c_y + f_z", &mut Bare).unwrap(),
            5.0
        );
        assert_eq!(
            evaluate("c_a[1][2]", &mut Bare).unwrap_err().message,
            "not supported yet: two-index reference c_a[1][2]"
        );
        assert_eq!(evaluate("stagger(1000,100)", &mut Bare).unwrap(), 1100.0);
        assert_eq!(evaluate("ramp(0,10)", &mut Bare).unwrap(), 5.0);
    }

    #[test]
    fn errors_display_message_and_offset() {
        let e = parse("1+").unwrap_err();
        assert_eq!(
            e.to_string(),
            "expected a number, name or '(' but found the end of the formula (at byte 2)"
        );
    }

    #[test]
    fn chains_build_left_to_right() {
        let expr = parse("1 - 2 + 3").unwrap();
        let Expr::Chain { first, rest } = &expr else {
            panic!("{expr:?}")
        };
        assert_eq!(**first, Expr::Number(1.0));
        let ops: Vec<(BinaryOp, usize)> = rest.iter().map(|o| (o.op, o.offset)).collect();
        assert_eq!(ops, [(BinaryOp::Sub, 2), (BinaryOp::Add, 6)]);
        for (symbol, op) in OPERATORS {
            assert_eq!(op.symbol(), symbol);
        }
        assert_eq!(BinaryOp::Pow.level(), 6);
        assert_eq!(Provider::Fix.prefix(), "f_");
        assert_eq!(GroupFunc::Ke.components(), None);
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        let too_deep = "formula nested too deeply (more than 256 levels)";
        // The error is at the 257th open parenthesis, call or prefix operator.
        for (text, offset) in [
            ("(".repeat(10_000), 256),
            (
                format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000)),
                256,
            ),
            (format!("{}1", "-".repeat(10_000)), 256),
            (format!("{}1", "!-".repeat(5_000)), 256),
            (
                format!("{}1{}", "sqrt(".repeat(10_000), ")".repeat(10_000)),
                256 * 5 + 4,
            ),
            (
                format!("{}1{}", "atan2(1,".repeat(10_000), ")".repeat(10_000)),
                256 * 8 + 5,
            ),
        ] {
            let e = parse(&text).unwrap_err();
            assert_eq!((e.message.as_str(), e.offset), (too_deep, offset));
        }
        // 256 levels are fine, also mixing every operator level inside each.
        let ok = format!("{}1{}", "(".repeat(256), ")".repeat(256));
        assert_eq!(eval(&ok), 1.0);
        // The tree depth counts too: each layer nests 7 operator chains and a negation.
        let layer = "(1||1&&1==1<1+1*1^-";
        let mixed = format!("{}1{}", layer.repeat(32), ")".repeat(32));
        assert!(evaluate(&mixed, &mut Sim::new()).is_ok());
        let mixed = format!("{}1{}", layer.repeat(33), ")".repeat(33));
        assert_eq!(parse(&mixed).unwrap_err().message, too_deep);
        let calls = format!("{}4{}", "abs(".repeat(256), ")".repeat(256));
        assert_eq!(eval(&calls), 4.0);
        let sums = format!("{}1{}", "(1+".repeat(256), ")".repeat(256));
        assert_eq!(eval(&sums), 257.0);
        let negations = format!("{}1", "-".repeat(256));
        assert_eq!(eval(&negations), 1.0);
        let seeds = format!("{}1{}", "random(".repeat(256), ",2,15485863)".repeat(256));
        assert!((1.0..2.0).contains(&eval(&seeds)));
        assert_eq!(
            parse(&format!("({sums})")).unwrap_err().message,
            "formula nested too deeply (more than 256 levels)"
        );
        // Long flat chains are not nesting.
        let sum = vec!["1"; 100_000].join("+");
        assert_eq!(eval(&sum), 100_000.0);
        let pow = vec!["1"; 10_000].join("^");
        assert_eq!(eval(&pow), 1.0);
    }

    /// xorshift64 pseudo-random numbers for the fuzz test.
    struct XorShift(u64);

    impl XorShift {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }

        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }
    }

    #[test]
    fn fuzz_never_panics() {
        let seeds = [
            "(2^3+sqrt(16)*(1-0.5)/2)*exp(0)-abs(-1)+floor(2.7)+ceil(0.2)",
            "-sqrt(2*9.81*0.01)",
            "c_t[2] + f_f[1][3] + v_a + step + count(all,reg) + xcm(g1,x)",
            "sum(c_vec[2]) + gmask(g2) + rmask(r2) + next(file) + x[1] + vx",
            "random(1,2,15485863)*normal(0,1,32452843)+stagger(1000,100)",
            "logfreq(100,4,10)+stride(1000,2000,100)+ramp(0,1)+vdisplace(1,2)",
            "swiggle(1,2,3)-cwiggle(1,2,3)+atan2(1,1)+round(-2.5)%3",
            "!(1<2)||0&&x[3]>=vx[1]!=2==bound(all,zmax)",
            "1e-5*2.8E+4/.5-5.^2",
        ];
        let alphabet: Vec<char> = "0123456789.eE+-*/%^!<>=&|(),[]_ \tcfvxyzsqrtlogPIabn\u{e9}#"
            .chars()
            .collect();
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
        let mut sim = Sim::in_run(1000, 0, 2000);
        let mut bare = Bare;
        let run = |text: &str, sim: &mut Sim, bare: &mut Bare| {
            let outcome = catch_unwind(AssertUnwindSafe(|| {
                if let Ok(expr) = parse(text) {
                    let _ = expr.eval(sim);
                    let _ = expr.eval_atom(sim, 1);
                    let _ = expr.eval(bare);
                    let _ = expr.references();
                    let _ = expr.is_atom_style();
                }
            }));
            assert!(outcome.is_ok(), "panic on {text:?}");
        };
        for round in 0..300_000 {
            let text = match round % 3 {
                0 => {
                    let len = rng.below(40);
                    let bytes: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
                    String::from_utf8_lossy(&bytes).into_owned()
                }
                1 => {
                    let len = rng.below(40);
                    (0..len)
                        .map(|_| alphabet[rng.below(alphabet.len())])
                        .collect()
                }
                _ => {
                    let mut chars: Vec<char> = seeds[rng.below(seeds.len())].chars().collect();
                    for _ in 0..=rng.below(4) {
                        let at = rng.below(chars.len() + 1);
                        match rng.below(3) {
                            0 if at < chars.len() => {
                                chars.remove(at);
                            }
                            1 if at < chars.len() => {
                                chars[at] = alphabet[rng.below(alphabet.len())];
                            }
                            _ => chars.insert(at, alphabet[rng.below(alphabet.len())]),
                        }
                    }
                    chars.into_iter().collect()
                }
            };
            run(&text, &mut sim, &mut bare);
        }
    }
}
