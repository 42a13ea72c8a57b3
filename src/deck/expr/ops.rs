//! The operators and the math functions of formulas, and how each is applied.

use super::*;
use std::f64::consts::PI;

/// The value `stride()` returns once its sequence is exhausted: LIGGGHTS 3.8 prints it as
/// `9e+18` ("never again").
const STRIDE_DONE: f64 = 9.0e18;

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
    pub(super) fn apply(self, x: f64, y: f64) -> Result<f64, &'static str> {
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
pub(super) const OPERATORS: [(&str, BinaryOp); 14] = [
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
    pub(super) const ALL: [MathFunc; 22] = [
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
    pub(super) fn apply(self, args: &[f64], ctx: &mut dyn Context) -> Result<f64, String> {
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
