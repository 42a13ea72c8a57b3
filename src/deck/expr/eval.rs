//! Evaluating a parsed formula ([`Expr`]), equal-style and atom-style, and the messages for
//! unknown names.

use super::*;
use crate::deck::suggest::edit_distance;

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
            Expr::Compute(r) => refs.push(Reference::Compute(r.clone())),
            Expr::Fix(r) => refs.push(Reference::Fix(r.clone())),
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
                let r = Indexed {
                    id: id.clone(),
                    index: *column,
                    column: None,
                    offset: *reference_offset,
                };
                refs.push(match provider {
                    Provider::Compute => Reference::Compute(r),
                    Provider::Fix => Reference::Fix(r),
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
            Expr::Compute(r) => reference(ctx, Provider::Compute, r, atom),
            Expr::Fix(r) => reference(ctx, Provider::Fix, r, atom),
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
    r: &Indexed,
    atom: Option<usize>,
) -> Result<f64, ExprError> {
    let id = r.id.as_str();
    let value = match (r.index, r.column) {
        (Some(i), Some(j)) => ctx.array_element(provider, id, i, j).unwrap_or_else(|| {
            Err(format!(
                "not supported yet: two-index reference {}{id}[{i}][{j}]",
                provider.prefix()
            ))
        }),
        _ => match provider {
            Provider::Compute => ctx.compute(id, r.index, atom),
            Provider::Fix => ctx.fix(id, r.index, atom),
        },
    };
    value.map_err(|m| ExprError::new(r.offset, m))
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

/// `" (did you mean 'x'?)"` for the candidate closest to `name`: one that differs only in
/// letter case, else the one at the smallest edit distance if that is at most 2 and less
/// than the length of `name` (ties go to the candidate closest in length, then the first);
/// an empty string if none is close.
pub(super) fn did_you_mean<'a>(
    name: &str,
    candidates: impl Iterator<Item = &'a str> + Clone,
) -> String {
    let len = name.chars().count();
    let best = candidates
        .clone()
        .find(|c| *c != name && c.eq_ignore_ascii_case(name))
        .or_else(|| {
            candidates
                .map(|c| (edit_distance(name, c), c))
                .filter(|&(d, _)| d <= 2 && d < len)
                .min_by_key(|&(d, c)| (d, c.chars().count().abs_diff(len)))
                .map(|(_, c)| c)
        });
    best.map(|c| format!(" (did you mean '{c}'?)"))
        .unwrap_or_default()
}
