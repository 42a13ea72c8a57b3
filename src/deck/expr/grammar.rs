//! The formula grammar: text to [`Expr`] with nom, with the offset and a message for the
//! first error.

use super::*;
use nom::branch::alt;
use nom::bytes::complete::{tag, take_while1};
use nom::character::complete::{char, digit1, multispace0, one_of};
use nom::combinator::{opt, recognize};
use nom::error::{ErrorKind, ParseError};
use nom::{IResult, Parser};
use std::f64::consts::PI;

/// A parse failure: where (the rest of the input from the offending token) and what.
#[derive(Debug)]
pub(super) struct Failure<'a> {
    /// The input from the offending token on.
    pub(super) at: &'a str,
    /// The message; None for nom's own errors (reported as "invalid syntax").
    pub(super) message: Option<String>,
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
pub(super) struct Grammar<'s> {
    /// The whole formula, to turn remaining input into offsets.
    pub(super) src: &'s str,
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
    pub(super) fn formula(&self) -> Parsed<'s, Expr> {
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
            RefKind::Of(provider) => {
                let r = Indexed {
                    id,
                    index,
                    column,
                    offset,
                };
                match provider {
                    Provider::Compute => Expr::Compute(r),
                    Provider::Fix => Expr::Fix(r),
                }
            }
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
        let (Expr::Compute(Indexed {
            id,
            index,
            column: None,
            ..
        })
        | Expr::Fix(Indexed {
            id,
            index,
            column: None,
            ..
        })) = reference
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
pub(super) fn arity_message(name: &str, counts: &[usize], got: usize) -> String {
    let plural = |n: usize| if n == 1 { "argument" } else { "arguments" };
    let last = counts.last().copied().unwrap_or(0);
    let expected = match counts {
        [n] => format!("{n} {}", plural(*n)),
        _ => format!("{} or {last} {}", counts[0], plural(last)),
    };
    format!("function '{name}' takes {expected}, got {got}")
}
