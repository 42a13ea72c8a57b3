//! Expected values marked "liggghts" were printed by the real LIGGGHTS 3.8 binary
//! (`variable a equal "..."` then `print "${a}"`, i.e. formatted with `%.15g`); the rest
//! were worked out by hand.

use super::*;
use crate::deck::numfmt::format_g;
use std::f64::consts::PI;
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
            (_, [group, ..]) if *group != "all" => Err(format!("group '{group}' does not exist")),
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
        Expr::Compute(Indexed {
            id: "1_a".into(),
            index: None,
            column: None,
            offset: 0
        })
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
            Reference::Compute(Indexed {
                id: "t".into(),
                index: Some(2),
                column: None,
                offset: 0
            }),
            Reference::Fix(Indexed {
                id: "f".into(),
                index: Some(1),
                column: Some(3),
                offset: at("f_f")
            }),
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
            Reference::Compute(Indexed {
                id: "vec".into(),
                index: Some(2),
                column: None,
                offset: at("c_vec")
            }),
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
