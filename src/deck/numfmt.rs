//! C `printf`-compatible number formatting, as LIGGGHTS prints numbers.
//!
//! LIGGGHTS formats numbers with the C library: `print "${a}"` substitutes an equal-style
//! variable with `%.15g`, `$(...)` immediate formulas with `%.20g`, thermo output with `%8d`
//! and `%12.8g` (or whatever `thermo_modify format` sets), dumps with `%g`. This module
//! reproduces glibc's output byte for byte: [`format_g`], [`format_e`] and [`format_f`] for
//! single values, and [`Printf`] for whole format strings with literal text, flags, width and
//! precision.
//!
//! Digits come from Rust's exact (correctly rounded, ties-to-even on the exact binary value)
//! float formatting, which is what glibc does in the default rounding mode; this module only
//! arranges them the way C does (exponent with a sign and at least two digits, `%g`'s choice
//! between fixed and exponential notation, trailing-zero removal, flags and padding).

use std::fmt;

/// Largest width or precision accepted in a format string, to keep a typo such as
/// `%99999999d` from allocating gigabytes.
const MAX_FIELD: usize = 4096;

/// C's `%.{precision}g`: `precision` significant digits (0 is taken as 1), exponential
/// notation when the decimal exponent `X` of the rounded value is `X < -4` or
/// `X >= precision`, fixed notation otherwise, trailing zeros and a trailing decimal point
/// removed. Non-finite values print as glibc does: `inf`, `-inf`, `nan`, `-nan`.
///
/// `format_g(1e-5, 6) == "1e-05"`, `format_g(2.0 / 3.0, 15) == "0.666666666666667"`.
pub fn format_g(value: f64, precision: usize) -> String {
    let mut out = String::new();
    general(&mut out, value.abs(), precision, false, false);
    with_sign(value, out)
}

/// C's `%.{precision}e`: one digit, a decimal point (omitted when `precision` is 0),
/// `precision` digits, then `e`, the exponent's sign and at least two exponent digits.
///
/// `format_e(1.0 / 3.0, 16) == "3.3333333333333331e-01"`.
pub fn format_e(value: f64, precision: usize) -> String {
    let mut out = String::new();
    exponential(&mut out, value.abs(), precision, false, false);
    with_sign(value, out)
}

/// C's `%.{precision}f`: all integer digits, a decimal point (omitted when `precision` is 0)
/// and exactly `precision` fraction digits.
///
/// `format_f(-0.0, 3) == "-0.000"`.
pub fn format_f(value: f64, precision: usize) -> String {
    let mut out = String::new();
    fixed(&mut out, value.abs(), precision, false, false);
    with_sign(value, out)
}

/// Prefixes `-` when the sign bit of `value` is set (C prints `-0` and `-nan` too).
fn with_sign(value: f64, body: String) -> String {
    if value.is_sign_negative() {
        format!("-{body}")
    } else {
        body
    }
}

/// Writes `inf`/`nan` (upper case on request) and returns true if `magnitude` is not finite.
fn non_finite(out: &mut String, magnitude: f64, upper: bool) -> bool {
    let text = if magnitude.is_nan() {
        "nan"
    } else if magnitude.is_infinite() {
        "inf"
    } else {
        return false;
    };
    if upper {
        out.push_str(&text.to_ascii_uppercase());
    } else {
        out.push_str(text);
    }
    true
}

/// Decimal digits of `magnitude` rounded to `precision + 1` significant digits, and the
/// decimal exponent of the first one: `(digits, exponent)` with `digits.len() == precision + 1`.
fn significant_digits(magnitude: f64, precision: usize) -> (String, i32) {
    let text = format!("{magnitude:.precision$e}");
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
    (digits, exponent.parse().unwrap_or(0))
}

/// `%e` body (no sign) of a non-negative `magnitude`.
fn exponential(out: &mut String, magnitude: f64, precision: usize, alternate: bool, upper: bool) {
    if non_finite(out, magnitude, upper) {
        return;
    }
    let (digits, exponent) = significant_digits(magnitude, precision);
    let (first, rest) = digits.split_at(1);
    out.push_str(first);
    if precision > 0 || alternate {
        out.push('.');
    }
    out.push_str(rest);
    push_exponent(out, exponent, upper);
}

/// `e+05`, `e-123`, `E+00`: the exponent as C prints it, with at least two digits.
fn push_exponent(out: &mut String, exponent: i32, upper: bool) {
    out.push(if upper { 'E' } else { 'e' });
    out.push(if exponent < 0 { '-' } else { '+' });
    out.push_str(&format!("{:02}", exponent.unsigned_abs()));
}

/// `%f` body (no sign) of a non-negative `magnitude`.
fn fixed(out: &mut String, magnitude: f64, precision: usize, alternate: bool, upper: bool) {
    if non_finite(out, magnitude, upper) {
        return;
    }
    out.push_str(&format!("{magnitude:.precision$}"));
    if precision == 0 && alternate {
        out.push('.');
    }
}

/// `%g` body (no sign) of a non-negative `magnitude`; `alternate` (the `#` flag) keeps
/// trailing zeros and the decimal point.
fn general(out: &mut String, magnitude: f64, precision: usize, alternate: bool, upper: bool) {
    if non_finite(out, magnitude, upper) {
        return;
    }
    let precision = precision.max(1);
    let (_, exponent) = significant_digits(magnitude, precision - 1);
    let start = out.len();
    let exponent_form = exponent < -4 || i64::from(exponent) >= precision as i64;
    if exponent_form {
        exponential(out, magnitude, precision - 1, alternate, upper);
    } else {
        // -4 <= exponent < precision, so this is in 0..=precision + 3.
        let fraction = (precision as i64 - 1 - i64::from(exponent)) as usize;
        fixed(out, magnitude, fraction, alternate, upper);
    }
    if !alternate {
        strip_trailing_zeros(out, start, exponent_form);
    }
}

/// Removes trailing fraction zeros (and a bare decimal point) from the number written at
/// `out[start..]`, before the exponent if there is one.
fn strip_trailing_zeros(out: &mut String, start: usize, exponent_form: bool) {
    let body = &out[start..];
    let mantissa_end = if exponent_form {
        body.find(['e', 'E']).unwrap_or(body.len())
    } else {
        body.len()
    };
    let mantissa = &body[..mantissa_end];
    if !mantissa.contains('.') {
        return;
    }
    let kept = mantissa.trim_end_matches('0').trim_end_matches('.').len();
    out.replace_range(start + kept..start + mantissa_end, "");
}

/// An error in a format string or in the values given to it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FormatError {
    /// What is wrong, e.g. `unsupported conversion '%x'`.
    pub message: String,
    /// Byte offset into the format string of the conversion (its `%`) that is at fault, or
    /// the format's length when a value has no conversion left.
    pub offset: usize,
}

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at byte {})", self.message, self.offset)
    }
}

impl std::error::Error for FormatError {}

/// One value for a [`Printf`] conversion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Arg<'a> {
    /// An integer: formatted as is by `%d`/`%i`, converted to a double by `%g %e %f`.
    Int(i64),
    /// A double: formatted as is by `%g %e %f`, truncated toward zero by `%d`/`%i` (as
    /// LIGGGHTS does for integer-formatted thermo columns; NaN gives 0, out-of-range
    /// values saturate).
    Float(f64),
    /// A string, for `%s` only.
    Str(&'a str),
}

/// The conversion character of a [`Printf`] conversion.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Conversion {
    /// `%d` or `%i`.
    Integer,
    /// `%e`, or `%E`.
    Exponential {
        /// `%E`: upper-case `E`, `INF`, `NAN`.
        upper: bool,
    },
    /// `%f`.
    Fixed,
    /// `%g`, or `%G`.
    General {
        /// `%G`: upper-case `E`, `INF`, `NAN`.
        upper: bool,
    },
    /// `%s`.
    Str,
}

/// One `%...` conversion: flags, width, precision and conversion character.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Spec {
    /// `-`: pad on the right.
    left: bool,
    /// `+`: always print a sign.
    plus: bool,
    /// ` `: a space where a plus sign would go.
    space: bool,
    /// `0`: pad numbers with zeros after the sign.
    zero: bool,
    /// `#`: alternate form (keep the decimal point, and `%g`'s trailing zeros).
    alternate: bool,
    /// Minimum field width.
    width: usize,
    /// Precision, if given (`.` alone means 0).
    precision: Option<usize>,
    /// Conversion character.
    conversion: Conversion,
    /// Byte offset of the `%` in the format string.
    offset: usize,
}

/// A piece of a parsed format string.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Piece {
    /// Text copied to the output as is (`%%` already turned into `%`).
    Literal(String),
    /// A conversion consuming one [`Arg`].
    Convert(Spec),
}

/// A parsed C format string: literal text and conversions
/// `%[flags][width][.precision][length](d|i|g|G|e|E|f|s)` and `%%`, with the flags
/// `-`, `+`, space, `0` and `#` meaning what they mean to C. Length modifiers
/// (`h hh l ll L j z t`) are accepted and ignored, since LIGGGHTS decks write `%ld` for
/// 8-byte step counts; `*` widths are not supported.
///
/// ```text
/// Printf::parse("%8d %14.8g")?.render(&[Arg::Int(10), Arg::Float(1.5)])? == "      10            1.5"
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Printf {
    /// Literal text and conversions in order.
    pieces: Vec<Piece>,
    /// Length of the format string, for errors about missing conversions.
    len: usize,
}

impl Printf {
    /// Parses a format string; fails on an incomplete or unsupported conversion, with the
    /// offset of its `%`.
    pub fn parse(format: &str) -> Result<Printf, FormatError> {
        let bytes = format.as_bytes();
        let mut pieces = Vec::new();
        let mut literal = String::new();
        let mut rest = format;
        while let Some(at) = rest.find('%') {
            literal.push_str(&rest[..at]);
            let offset = format.len() - rest.len() + at;
            if bytes.get(offset + 1) == Some(&b'%') {
                literal.push('%');
                rest = &format[offset + 2..];
                continue;
            }
            let (spec, end) = parse_spec(format, offset)?;
            if !literal.is_empty() {
                pieces.push(Piece::Literal(std::mem::take(&mut literal)));
            }
            pieces.push(Piece::Convert(spec));
            rest = &format[end..];
        }
        literal.push_str(rest);
        if !literal.is_empty() {
            pieces.push(Piece::Literal(literal));
        }
        Ok(Printf {
            pieces,
            len: format.len(),
        })
    }

    /// Number of conversions (`%%` not counted), i.e. how many values [`Printf::render`]
    /// takes.
    pub fn conversions(&self) -> usize {
        self.pieces
            .iter()
            .filter(|p| matches!(p, Piece::Convert(_)))
            .count()
    }

    /// Formats `args`, one per conversion in order, exactly as C's `printf` would. Fails if
    /// the number of values differs from [`Printf::conversions`] or a string is given to a
    /// numeric conversion (or a number to `%s`).
    pub fn render(&self, args: &[Arg]) -> Result<String, FormatError> {
        let mut out = String::new();
        let mut next = args.iter();
        let mut used = 0;
        for piece in &self.pieces {
            match piece {
                Piece::Literal(text) => out.push_str(text),
                Piece::Convert(spec) => {
                    let arg = next.next().ok_or_else(|| FormatError {
                        message: format!(
                            "the format has {} conversions but {} values were given",
                            self.conversions(),
                            args.len()
                        ),
                        offset: spec.offset,
                    })?;
                    convert(&mut out, spec, *arg)?;
                    used += 1;
                }
            }
        }
        if used < args.len() {
            return Err(FormatError {
                message: format!(
                    "the format has {used} conversions but {} values were given",
                    args.len()
                ),
                offset: self.len,
            });
        }
        Ok(out)
    }
}

/// Parses the conversion whose `%` is at `offset`; returns it and the offset just past it.
fn parse_spec(format: &str, offset: usize) -> Result<(Spec, usize), FormatError> {
    let bytes = format.as_bytes();
    let error = |message: String| FormatError { message, offset };
    let mut spec = Spec {
        left: false,
        plus: false,
        space: false,
        zero: false,
        alternate: false,
        width: 0,
        precision: None,
        conversion: Conversion::Str,
        offset,
    };
    let mut at = offset + 1;
    while let Some(&flag) = bytes.get(at) {
        match flag {
            b'-' => spec.left = true,
            b'+' => spec.plus = true,
            b' ' => spec.space = true,
            b'0' => spec.zero = true,
            b'#' => spec.alternate = true,
            _ => break,
        }
        at += 1;
    }
    let (width, after) =
        parse_number(bytes, at).ok_or_else(|| error("field width too large".into()))?;
    spec.width = width;
    at = after;
    if bytes.get(at) == Some(&b'.') {
        let (precision, after) =
            parse_number(bytes, at + 1).ok_or_else(|| error("precision too large".into()))?;
        spec.precision = Some(precision);
        at = after;
    }
    while let Some(b'h' | b'l' | b'L' | b'j' | b'z' | b't') = bytes.get(at) {
        at += 1;
    }
    spec.conversion = match bytes.get(at) {
        Some(b'd' | b'i') => Conversion::Integer,
        Some(b'e') => Conversion::Exponential { upper: false },
        Some(b'E') => Conversion::Exponential { upper: true },
        Some(b'f') => Conversion::Fixed,
        Some(b'g') => Conversion::General { upper: false },
        Some(b'G') => Conversion::General { upper: true },
        Some(b's') => Conversion::Str,
        Some(b'*') => return Err(error("'*' widths and precisions are not supported".into())),
        None => {
            return Err(error(format!(
                "incomplete conversion '{}' at the end of the format",
                &format[offset..]
            )))
        }
        Some(_) => {
            let tail = &format[at..];
            let c = tail.chars().next().unwrap_or('?');
            return Err(error(format!(
                "unsupported conversion '{}{c}' (expected one of d i g G e E f s)",
                &format[offset..at]
            )));
        }
    };
    Ok((spec, at + 1))
}

/// Reads decimal digits at `at` (none means 0); None if the number exceeds [`MAX_FIELD`].
fn parse_number(bytes: &[u8], mut at: usize) -> Option<(usize, usize)> {
    let mut value = 0usize;
    while let Some(&d) = bytes.get(at).filter(|b| b.is_ascii_digit()) {
        value = value * 10 + usize::from(d - b'0');
        if value > MAX_FIELD {
            return None;
        }
        at += 1;
    }
    Some((value, at))
}

/// Appends one converted value to `out`.
fn convert(out: &mut String, spec: &Spec, arg: Arg) -> Result<(), FormatError> {
    let mismatch = |wanted: &str| FormatError {
        message: format!("conversion at byte {} needs {wanted}", spec.offset),
        offset: spec.offset,
    };
    match spec.conversion {
        Conversion::Str => {
            let Arg::Str(text) = arg else {
                return Err(mismatch("a string, got a number"));
            };
            let shown = match spec.precision {
                Some(p) if p < text.len() => {
                    let mut end = p;
                    while !text.is_char_boundary(end) {
                        end -= 1;
                    }
                    &text[..end]
                }
                _ => text,
            };
            pad(out, spec, "", shown, false);
        }
        Conversion::Integer => {
            let value = match arg {
                Arg::Int(v) => v,
                // `as` truncates toward zero and saturates; NaN becomes 0.
                Arg::Float(v) => v as i64,
                Arg::Str(_) => return Err(mismatch("a number, got a string")),
            };
            let mut digits = value.unsigned_abs().to_string();
            if let Some(p) = spec.precision {
                if p == 0 && value == 0 {
                    digits.clear();
                } else if digits.len() < p {
                    digits.insert_str(0, &"0".repeat(p - digits.len()));
                }
            }
            let sign = sign_text(spec, value < 0);
            pad(out, spec, sign, &digits, spec.precision.is_none());
        }
        Conversion::Exponential { .. } | Conversion::Fixed | Conversion::General { .. } => {
            let value = match arg {
                Arg::Int(v) => v as f64,
                Arg::Float(v) => v,
                Arg::Str(_) => return Err(mismatch("a number, got a string")),
            };
            let precision = spec.precision.unwrap_or(6);
            let magnitude = value.abs();
            let mut body = String::new();
            match spec.conversion {
                Conversion::Exponential { upper } => {
                    exponential(&mut body, magnitude, precision, spec.alternate, upper)
                }
                Conversion::General { upper } => {
                    general(&mut body, magnitude, precision, spec.alternate, upper)
                }
                _ => fixed(&mut body, magnitude, precision, spec.alternate, false),
            }
            let sign = sign_text(spec, value.is_sign_negative());
            pad(out, spec, sign, &body, value.is_finite());
        }
    }
    Ok(())
}

/// The sign C prints for a number: `-`, or `+`/space when those flags ask for one.
fn sign_text(spec: &Spec, negative: bool) -> &'static str {
    if negative {
        "-"
    } else if spec.plus {
        "+"
    } else if spec.space {
        " "
    } else {
        ""
    }
}

/// Writes `sign` and `body` padded to the field width: with spaces on the left (or right
/// with `-`), or with zeros between sign and digits when the `0` flag applies (`zero_ok`:
/// not for strings, non-finite numbers, or integers with a precision).
fn pad(out: &mut String, spec: &Spec, sign: &str, body: &str, zero_ok: bool) {
    let len = sign.len() + body.len();
    let fill = spec.width.saturating_sub(len);
    if spec.left {
        out.push_str(sign);
        out.push_str(body);
        out.extend(std::iter::repeat_n(' ', fill));
    } else if spec.zero && zero_ok {
        out.push_str(sign);
        out.extend(std::iter::repeat_n('0', fill));
        out.push_str(body);
    } else {
        out.extend(std::iter::repeat_n(' ', fill));
        out.push_str(sign);
        out.push_str(body);
    }
}

#[cfg(test)]
mod tests {
    //! Every expected string below was printed by glibc's printf (a small C program compiled
    //! with gcc on this machine), never written by eye.

    use super::*;

    fn render(format: &str, arg: Arg) -> String {
        let printf = Printf::parse(format).unwrap_or_else(|e| panic!("{format}: {e}"));
        printf
            .render(&[arg])
            .unwrap_or_else(|e| panic!("{format}: {e}"))
    }

    /// The conversions of the table columns, in order.
    const COLUMNS: [&str; 14] = [
        "%14.8g", "%.15g", "%.20g", "%.16e", "%g", "%12.8g", "%14.4f", "%e", "%f", "%.0f", "%.0e",
        "%.1g", "%G", "%E",
    ];

    /// value, its output under each of [`COLUMNS`], and under `%8d` after C's truncation
    /// `(long long)value` ("" where that is out of range).
    #[rustfmt::skip]
    const TABLE: &[(f64, &[&str; 14], &str)] = &[
        (0.0, &["             0", "0", "0", "0.0000000000000000e+00", "0", "           0", "        0.0000", "0.000000e+00", "0.000000", "0", "0e+00", "0", "0", "0.000000E+00"], "       0"),
        (-0.0, &["            -0", "-0", "-0", "-0.0000000000000000e+00", "-0", "          -0", "       -0.0000", "-0.000000e+00", "-0.000000", "-0", "-0e+00", "-0", "-0", "-0.000000E+00"], "       0"),
        (1e-5, &["         1e-05", "1e-05", "1.0000000000000000818e-05", "1.0000000000000001e-05", "1e-05", "       1e-05", "        0.0000", "1.000000e-05", "0.000010", "0", "1e-05", "1e-05", "1E-05", "1.000000E-05"], "       0"),
        (123456789.0, &[" 1.2345679e+08", "123456789", "123456789", "1.2345678900000000e+08", "1.23457e+08", "1.2345679e+08", "123456789.0000", "1.234568e+08", "123456789.000000", "123456789", "1e+08", "1e+08", "1.23457E+08", "1.234568E+08"], "123456789"),
        (0.1 + 0.2, &["           0.3", "0.3", "0.30000000000000004441", "3.0000000000000004e-01", "0.3", "         0.3", "        0.3000", "3.000000e-01", "0.300000", "0", "3e-01", "0.3", "0.3", "3.000000E-01"], "       0"),
        (1e300, &["        1e+300", "1e+300", "1.0000000000000000525e+300", "1.0000000000000001e+300", "1e+300", "      1e+300", "1000000000000000052504760255204420248704468581108159154915854115511802457988908195786371375080447864043704443832883878176942523235360430575644792184786706982848387200926575803737830233794788090059368953234970799945081119038967640880074652742780142494579258788820056842838115669472196386865459400540160.0000", "1.000000e+300", "1000000000000000052504760255204420248704468581108159154915854115511802457988908195786371375080447864043704443832883878176942523235360430575644792184786706982848387200926575803737830233794788090059368953234970799945081119038967640880074652742780142494579258788820056842838115669472196386865459400540160.000000", "1000000000000000052504760255204420248704468581108159154915854115511802457988908195786371375080447864043704443832883878176942523235360430575644792184786706982848387200926575803737830233794788090059368953234970799945081119038967640880074652742780142494579258788820056842838115669472196386865459400540160", "1e+300", "1e+300", "1E+300", "1.000000E+300"], ""),
        (5e-324, &["4.9406565e-324", "4.94065645841247e-324", "4.9406564584124654418e-324", "4.9406564584124654e-324", "4.94066e-324", "4.9406565e-324", "        0.0000", "4.940656e-324", "0.000000", "0", "5e-324", "5e-324", "4.94066E-324", "4.940656E-324"], "       0"),
        (2.0 / 3.0, &["    0.66666667", "0.666666666666667", "0.66666666666666662966", "6.6666666666666663e-01", "0.666667", "  0.66666667", "        0.6667", "6.666667e-01", "0.666667", "1", "7e-01", "0.7", "0.666667", "6.666667E-01"], "       0"),
        (-2.0 / 3.0, &["   -0.66666667", "-0.666666666666667", "-0.66666666666666662966", "-6.6666666666666663e-01", "-0.666667", " -0.66666667", "       -0.6667", "-6.666667e-01", "-0.666667", "-1", "-7e-01", "-0.7", "-0.666667", "-6.666667E-01"], "       0"),
        (1.5, &["           1.5", "1.5", "1.5", "1.5000000000000000e+00", "1.5", "         1.5", "        1.5000", "1.500000e+00", "1.500000", "2", "2e+00", "2", "1.5", "1.500000E+00"], "       1"),
        (-1.5, &["          -1.5", "-1.5", "-1.5", "-1.5000000000000000e+00", "-1.5", "        -1.5", "       -1.5000", "-1.500000e+00", "-1.500000", "-2", "-2e+00", "-2", "-1.5", "-1.500000E+00"], "      -1"),
        (1e20, &["         1e+20", "1e+20", "1e+20", "1.0000000000000000e+20", "1e+20", "       1e+20", "100000000000000000000.0000", "1.000000e+20", "100000000000000000000.000000", "100000000000000000000", "1e+20", "1e+20", "1E+20", "1.000000E+20"], ""),
        (1e21, &["         1e+21", "1e+21", "1e+21", "1.0000000000000000e+21", "1e+21", "       1e+21", "1000000000000000000000.0000", "1.000000e+21", "1000000000000000000000.000000", "1000000000000000000000", "1e+21", "1e+21", "1E+21", "1.000000E+21"], ""),
        (1e-300, &["        1e-300", "1e-300", "1.0000000000000000251e-300", "1.0000000000000000e-300", "1e-300", "      1e-300", "        0.0000", "1.000000e-300", "0.000000", "0", "1e-300", "1e-300", "1E-300", "1.000000E-300"], "       0"),
        (123456.789, &["     123456.79", "123456.789", "123456.78900000000431", "1.2345678900000000e+05", "123457", "   123456.79", "   123456.7890", "1.234568e+05", "123456.789000", "123457", "1e+05", "1e+05", "123457", "1.234568E+05"], "  123456"),
        (0.0001, &["        0.0001", "0.0001", "0.00010000000000000000479", "1.0000000000000000e-04", "0.0001", "      0.0001", "        0.0001", "1.000000e-04", "0.000100", "0", "1e-04", "0.0001", "0.0001", "1.000000E-04"], "       0"),
        (0.00001234, &["     1.234e-05", "1.234e-05", "1.2340000000000000437e-05", "1.2340000000000000e-05", "1.234e-05", "   1.234e-05", "        0.0000", "1.234000e-05", "0.000012", "0", "1e-05", "1e-05", "1.234E-05", "1.234000E-05"], "       0"),
        (1e15, &["         1e+15", "1e+15", "1000000000000000", "1.0000000000000000e+15", "1e+15", "       1e+15", "1000000000000000.0000", "1.000000e+15", "1000000000000000.000000", "1000000000000000", "1e+15", "1e+15", "1E+15", "1.000000E+15"], "1000000000000000"),
        (1e16, &["         1e+16", "1e+16", "10000000000000000", "1.0000000000000000e+16", "1e+16", "       1e+16", "10000000000000000.0000", "1.000000e+16", "10000000000000000.000000", "10000000000000000", "1e+16", "1e+16", "1E+16", "1.000000E+16"], "10000000000000000"),
        (9.9999999e-5, &[" 9.9999999e-05", "9.9999999e-05", "9.9999998999999995235e-05", "9.9999998999999995e-05", "0.0001", "9.9999999e-05", "        0.0001", "1.000000e-04", "0.000100", "0", "1e-04", "0.0001", "0.0001", "1.000000E-04"], "       0"),
        (0.5, &["           0.5", "0.5", "0.5", "5.0000000000000000e-01", "0.5", "         0.5", "        0.5000", "5.000000e-01", "0.500000", "0", "5e-01", "0.5", "0.5", "5.000000E-01"], "       0"),
        (100.0, &["           100", "100", "100", "1.0000000000000000e+02", "100", "         100", "      100.0000", "1.000000e+02", "100.000000", "100", "1e+02", "1e+02", "100", "1.000000E+02"], "     100"),
        (-273.15, &["       -273.15", "-273.15", "-273.14999999999997726", "-2.7314999999999998e+02", "-273.15", "     -273.15", "     -273.1500", "-2.731500e+02", "-273.150000", "-273", "-3e+02", "-3e+02", "-273.15", "-2.731500E+02"], "    -273"),
        (6.02214076e23, &[" 6.0221408e+23", "6.02214076e+23", "6.0221407599999998702e+23", "6.0221407599999999e+23", "6.02214e+23", "6.0221408e+23", "602214075999999987023872.0000", "6.022141e+23", "602214075999999987023872.000000", "602214075999999987023872", "6e+23", "6e+23", "6.02214E+23", "6.022141E+23"], ""),
        (1.7976931348623157e308, &["1.7976931e+308", "1.79769313486232e+308", "1.7976931348623157081e+308", "1.7976931348623157e+308", "1.79769e+308", "1.7976931e+308", "179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.0000", "1.797693e+308", "179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368.000000", "179769313486231570814527423731704356798070567525844996598917476803157260780028538760589558632766878171540458953514382464234321326889464182768467546703537516986049910576551282076245490090389328944075868508455133942304583236903222948165808559332123348274797826204144723168738177180919299881250404026184124858368", "2e+308", "2e+308", "1.79769E+308", "1.797693E+308"], ""),
        (2.2250738585072014e-308, &["2.2250739e-308", "2.2250738585072e-308", "2.2250738585072013831e-308", "2.2250738585072014e-308", "2.22507e-308", "2.2250739e-308", "        0.0000", "2.225074e-308", "0.000000", "0", "2e-308", "2e-308", "2.22507E-308", "2.225074E-308"], "       0"),
        (0.125, &["         0.125", "0.125", "0.125", "1.2500000000000000e-01", "0.125", "       0.125", "        0.1250", "1.250000e-01", "0.125000", "0", "1e-01", "0.1", "0.125", "1.250000E-01"], "       0"),
        (2.5, &["           2.5", "2.5", "2.5", "2.5000000000000000e+00", "2.5", "         2.5", "        2.5000", "2.500000e+00", "2.500000", "2", "2e+00", "2", "2.5", "2.500000E+00"], "       2"),
        (1e-10, &["         1e-10", "1e-10", "1.0000000000000000364e-10", "1.0000000000000000e-10", "1e-10", "       1e-10", "        0.0000", "1.000000e-10", "0.000000", "0", "1e-10", "1e-10", "1E-10", "1.000000E-10"], "       0"),
    ];

    #[test]
    fn table_matches_glibc() {
        for (value, outputs, as_int) in TABLE {
            for (format, want) in COLUMNS.iter().zip(outputs.iter()) {
                assert_eq!(
                    render(format, Arg::Float(*value)),
                    *want,
                    "{format} of {value:e}"
                );
            }
            if !as_int.is_empty() {
                assert_eq!(
                    render("%8d", Arg::Float(*value)),
                    *as_int,
                    "%8d of {value:e}"
                );
            }
        }
    }

    #[test]
    fn single_value_functions_match_printf() {
        for (value, outputs, _) in TABLE {
            assert_eq!(format_g(*value, 15), outputs[1]);
            assert_eq!(format_g(*value, 20), outputs[2]);
            assert_eq!(format_e(*value, 16), outputs[3]);
            assert_eq!(format_g(*value, 6), outputs[4]);
            assert_eq!(format_e(*value, 6), outputs[7]);
            assert_eq!(format_f(*value, 6), outputs[8]);
            assert_eq!(format_f(*value, 0), outputs[9]);
            assert_eq!(format_e(*value, 0), outputs[10]);
            assert_eq!(format_g(*value, 1), outputs[11]);
            // Precision 0 means 1 for %g.
            assert_eq!(format_g(*value, 0), outputs[11]);
        }
        assert_eq!(format_g(2.0 / 3.0, 15), "0.666666666666667");
        assert_eq!(format_e(1.0 / 3.0, 16), "3.3333333333333331e-01");
        assert_eq!(format_f(-0.0, 3), "-0.000");
    }

    #[test]
    fn non_finite_values_match_glibc() {
        let formats = [
            "%g", "%14.8g", "%.15g", "%e", "%f", "%010g", "%-6g|", "%+g", "% g", "%G", "%E",
        ];
        #[rustfmt::skip]
        let table: [(f64, [&str; 11]); 4] = [
        (f64::INFINITY, ["inf", "           inf", "inf", "inf", "inf", "       inf", "inf   |", "+inf", " inf", "INF", "INF"]),
        (f64::NEG_INFINITY, ["-inf", "          -inf", "-inf", "-inf", "-inf", "      -inf", "-inf  |", "-inf", "-inf", "-INF", "-INF"]),
        (f64::NAN, ["nan", "           nan", "nan", "nan", "nan", "       nan", "nan   |", "+nan", " nan", "NAN", "NAN"]),
        (-f64::NAN, ["-nan", "          -nan", "-nan", "-nan", "-nan", "      -nan", "-nan  |", "-nan", "-nan", "-NAN", "-NAN"]),
        ];
        for (value, outputs) in table {
            for (format, want) in formats.iter().zip(outputs) {
                assert_eq!(
                    render(format, Arg::Float(value)),
                    want,
                    "{format} of {value}"
                );
            }
            assert_eq!(format_g(value, 15), outputs[0]);
            assert_eq!(format_e(value, 3), outputs[3]);
            assert_eq!(format_f(value, 2), outputs[4]);
        }
    }

    #[test]
    fn flags_width_and_precision_match_glibc() {
        #[rustfmt::skip]
        let cases: [(&str, f64, &str); 24] = [
            ("%-10.3f|", 3.24159, "3.242     |"),
            ("%+.3e", 12345.678, "+1.235e+04"),
            ("% .4f", 2.5, " 2.5000"),
            ("%010.3f", -3.24159, "-00003.242"),
            ("%#g", 1.0, "1.00000"),
            ("%#.3g", 100.0, "100."),
            ("%#.0f", 3.0, "3."),
            ("%#.0e", 3.0, "3.e+00"),
            ("%#g", 0.0001, "0.000100000"),
            ("%.0g", 0.5, "0.5"),
            ("%.3g", 9995.0, "1e+04"),
            ("%.3g", 0.00099949, "0.000999"),
            ("%-+12.4e|", 0.000123, "+1.2300e-04 |"),
            ("%+08.2f", 2.5, "+0002.50"),
            ("%-08.2f|", 2.5, "2.50    |"),
            ("%.3f", 2.0005, "2.001"),
            ("%.2f", 0.125, "0.12"),
            ("%.2f", 0.375, "0.38"),
            ("%.0f", 0.5, "0"),
            ("%.0f", 1.5, "2"),
            ("%.0f", 2.5, "2"),
            ("%5.1e", 9.96, "1.0e+01"),
            ("%Lg", 1e-7, "1e-07"),
            ("%lf", 1.25, "1.250000"),
        ];
        for (format, value, want) in cases {
            assert_eq!(
                render(format, Arg::Float(value)),
                want,
                "{format} of {value}"
            );
        }
    }

    #[test]
    fn integers_match_glibc() {
        let formats = [
            "%d", "%8d", "%-8d|", "%+d", "% d", "%05d", "%-05d|", "%.3d", "%8.3d", "%.0d", "%+.0d",
            "%i", "%#d", "%08.3d",
        ];
        #[rustfmt::skip]
        let table: [(i64, [&str; 14]); 6] = [
(0, ["0", "       0", "0       |", "+0", " 0", "00000", "0    |", "000", "     000", "", "+", "0", "0", "     000"]),
            (42, ["42", "      42", "42      |", "+42", " 42", "00042", "42   |", "042", "     042", "42", "+42", "42", "42", "     042"]),
            (-42, ["-42", "     -42", "-42     |", "-42", "-42", "-0042", "-42  |", "-042", "    -042", "-42", "-42", "-42", "-42", "    -042"]),
            (7, ["7", "       7", "7       |", "+7", " 7", "00007", "7    |", "007", "     007", "7", "+7", "7", "7", "     007"]),
            (123456789012, ["123456789012", "123456789012", "123456789012|", "+123456789012", " 123456789012", "123456789012", "123456789012|", "123456789012", "123456789012", "123456789012", "+123456789012", "123456789012", "123456789012", "123456789012"]),
            (i64::MIN, ["-9223372036854775808", "-9223372036854775808", "-9223372036854775808|", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808|", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808", "-9223372036854775808"]),
        ];
        for (value, outputs) in table {
            for (format, want) in formats.iter().zip(outputs) {
                assert_eq!(render(format, Arg::Int(value)), want, "{format} of {value}");
            }
        }
        // Length modifiers are accepted and change nothing (glibc: %ld, %lld of 42).
        for format in ["%ld", "%lld", "%hd", "%8ld"] {
            let want = if format == "%8ld" { "      42" } else { "42" };
            assert_eq!(render(format, Arg::Int(42)), want);
        }
        // glibc: printf("%8lld", (long long)v) for 2.9, -2.9, 1e10, -0.5.
        for (value, want) in [
            (2.9, "       2"),
            (-2.9, "      -2"),
            (1e10, "10000000000"),
            (-0.5, "       0"),
        ] {
            assert_eq!(render("%8d", Arg::Float(value)), want);
        }
        // %g of an integer formats it as a double.
        assert_eq!(render("%g", Arg::Int(1234567)), "1.23457e+06");
        assert_eq!(render("%14.8g", Arg::Int(-3)), "            -3");
    }

    #[test]
    fn strings_and_literal_text_match_glibc() {
        let printf = Printf::parse("[%s][%10s][%-10s][%.2s][%5.1s][%05s][%s]").unwrap();
        let args = ["abc", "abc", "abc", "abc", "abc", "ab", ""].map(Arg::Str);
        assert_eq!(
            printf.render(&args).unwrap(),
            "[abc][       abc][abc       ][ab][    a][   ab][]"
        );
        let printf = Printf::parse("[step %8d: %14.8g %s %%]").unwrap();
        assert_eq!(printf.conversions(), 3);
        let out = printf
            .render(&[Arg::Int(100), Arg::Float(0.5), Arg::Str("ok")])
            .unwrap();
        assert_eq!(out, "[step      100:            0.5 ok %]");
        let plain = Printf::parse("100%% done").unwrap();
        assert_eq!(plain.conversions(), 0);
        assert_eq!(plain.render(&[]).unwrap(), "100% done");
        // Precision cuts at a character boundary.
        assert_eq!(render("%.2s", Arg::Str("\u{e9}t\u{e9}")), "\u{e9}");
    }

    #[test]
    fn format_errors_are_located() {
        for (format, message, offset) in [
            ("%", "incomplete conversion '%' at the end of the format", 0),
            (
                "x = %5.",
                "incomplete conversion '%5.' at the end of the format",
                4,
            ),
            (
                "%5.2x",
                "unsupported conversion '%5.2x' (expected one of d i g G e E f s)",
                0,
            ),
            (
                "ab %q",
                "unsupported conversion '%q' (expected one of d i g G e E f s)",
                3,
            ),
            (
                "%u",
                "unsupported conversion '%u' (expected one of d i g G e E f s)",
                0,
            ),
            ("%*d", "'*' widths and precisions are not supported", 0),
            ("%99999d", "field width too large", 0),
            ("%.99999g", "precision too large", 0),
            (
                "%\u{e9}",
                "unsupported conversion '%\u{e9}' (expected one of d i g G e E f s)",
                0,
            ),
        ] {
            let e = Printf::parse(format).unwrap_err();
            assert_eq!(
                (e.message.as_str(), e.offset),
                (message, offset),
                "{format}"
            );
        }
        let printf = Printf::parse("a %d b %g").unwrap();
        let e = printf.render(&[Arg::Int(1)]).unwrap_err();
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("the format has 2 conversions but 1 values were given", 7)
        );
        let e = printf
            .render(&[Arg::Int(1), Arg::Int(2), Arg::Int(3)])
            .unwrap_err();
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("the format has 2 conversions but 3 values were given", 9)
        );
        let e = printf.render(&[Arg::Str("x"), Arg::Int(2)]).unwrap_err();
        assert_eq!(
            (e.message.as_str(), e.offset),
            ("conversion at byte 2 needs a number, got a string", 2)
        );
        let e = Printf::parse("%s")
            .unwrap()
            .render(&[Arg::Float(1.0)])
            .unwrap_err();
        assert_eq!(
            e.message,
            "conversion at byte 0 needs a string, got a number"
        );
        assert_eq!(
            e.to_string(),
            "conversion at byte 0 needs a string, got a number (at byte 0)"
        );
    }

    #[test]
    fn fuzz_never_panics() {
        let alphabet: Vec<char> = "%%%-+ 0#123456789.hlLdigGeEfsxq*\u{e9}a".chars().collect();
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..100_000 {
            let len = (next() % 12) as usize;
            let format: String = (0..len)
                .map(|_| alphabet[(next() % alphabet.len() as u64) as usize])
                .collect();
            let value = f64::from_bits(next());
            let outcome = std::panic::catch_unwind(|| {
                if let Ok(printf) = Printf::parse(&format) {
                    let n = printf.conversions();
                    let _ = printf.render(&vec![Arg::Float(value); n]);
                    let _ = printf.render(&vec![Arg::Int(value.to_bits() as i64); n]);
                    let _ = printf.render(&vec![Arg::Str("\u{e9}x"); n]);
                }
                let _ = format_g(value, (value.to_bits() % 40) as usize);
            });
            assert!(outcome.is_ok(), "panic on {format:?} with {value:e}");
        }
    }
}
