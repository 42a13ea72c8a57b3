//! The per-particle quantities a dump writes (dump.html "custom args"): particle attributes,
//! per-particle compute values (`c_ID`, `c_ID[k]`), per-particle properties (`f_NAME`,
//! `f_NAME[k]`) and atom-style variables (`v_NAME`), each evaluated for the dumped particles.

use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::evaluate::Evaluator;
use crate::deck::references::check_variable;
use crate::deck::suggest::did_you_mean;
use crate::deck::variables::{Variable, Variables};
use crate::deck::words::Word;
use crate::engine::particles::Vec3;
use crate::engine::Simulation;

/// A particle attribute, in SI (or the deck's) units.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Attribute {
    /// Particle ID.
    Id,
    /// Atom type.
    Type,
    /// Position component (length), as stored: wrapped into periodic boxes at the last
    /// neighbour-list rebuild.
    X(usize),
    /// Unwrapped position component `x + i * L` (image count i, box length L).
    Unwrapped(usize),
    /// Periodic image count.
    Image(usize),
    /// Velocity component (length/time).
    V(usize),
    /// Force component (force), gravity and walls included.
    F(usize),
    /// Angular velocity component (rad/time).
    Omega(usize),
    /// Torque component (force*length).
    Torque(usize),
    /// Radius (length).
    Radius,
    /// Diameter `2 r` (length).
    Diameter,
    /// Mass.
    Mass,
    /// Density (mass/length^3).
    Density,
}

/// The attribute keywords of dump custom, with what each names.
pub const ATTRIBUTES: &[(&str, Attribute)] = &[
    ("id", Attribute::Id),
    ("type", Attribute::Type),
    ("x", Attribute::X(0)),
    ("y", Attribute::X(1)),
    ("z", Attribute::X(2)),
    ("xu", Attribute::Unwrapped(0)),
    ("yu", Attribute::Unwrapped(1)),
    ("zu", Attribute::Unwrapped(2)),
    ("ix", Attribute::Image(0)),
    ("iy", Attribute::Image(1)),
    ("iz", Attribute::Image(2)),
    ("vx", Attribute::V(0)),
    ("vy", Attribute::V(1)),
    ("vz", Attribute::V(2)),
    ("fx", Attribute::F(0)),
    ("fy", Attribute::F(1)),
    ("fz", Attribute::F(2)),
    ("omegax", Attribute::Omega(0)),
    ("omegay", Attribute::Omega(1)),
    ("omegaz", Attribute::Omega(2)),
    ("tqx", Attribute::Torque(0)),
    ("tqy", Attribute::Torque(1)),
    ("tqz", Attribute::Torque(2)),
    ("radius", Attribute::Radius),
    ("diameter", Attribute::Diameter),
    ("mass", Attribute::Mass),
    ("density", Attribute::Density),
];

/// LIGGGHTS dump attributes wetdem does not write yet.
const NOT_YET: &[&str] = &[
    "mol",
    "id_multisphere",
    "element",
    "xs",
    "ys",
    "zs",
    "xsu",
    "ysu",
    "zsu",
    "q",
    "mux",
    "muy",
    "muz",
    "mu",
    "angmomx",
    "angmomy",
    "angmomz",
    "p",
    "rho",
    "shapex",
    "shapey",
    "shapez",
    "blockiness1",
    "blockiness2",
    "quat1",
    "quat2",
    "quat3",
    "quat4",
];

/// Where a column's values come from.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// A particle attribute.
    Attribute(Attribute),
    /// `c_ID` (None) or `c_ID[k]` (k >= 1): a compute's per-particle values.
    Compute(String, Option<usize>),
    /// `f_NAME` or `f_NAME[k]`: a per-particle property (see [`Simulation::fix_per_atom`]).
    Fix(String, Option<usize>),
    /// `v_NAME`: an atom-style variable.
    Variable(String),
}

/// One dumped quantity.
#[derive(Clone, Debug)]
pub struct Column {
    /// The word as written in the dump command (`x`, `c_ke`, `f_Temp[0]`); the column header.
    pub word: Word,
    /// What it shows.
    pub source: Source,
}

impl Column {
    /// The header text.
    pub fn name(&self) -> &str {
        &self.word.text
    }

    /// Whether the values are integers (`id type ix iy iz`, written `%d`); all others are
    /// reals (`%g`).
    pub fn integer(&self) -> bool {
        matches!(
            self.source,
            Source::Attribute(Attribute::Id | Attribute::Type | Attribute::Image(_))
        )
    }
}

/// The values of one column for the dumped particles, in row order.
#[derive(Clone, Debug, PartialEq)]
pub enum Values {
    /// Integer column.
    Int(Vec<i64>),
    /// Real column.
    Real(Vec<f64>),
}

impl Values {
    /// Number of rows.
    pub fn len(&self) -> usize {
        match self {
            Values::Int(v) => v.len(),
            Values::Real(v) => v.len(),
        }
    }

    /// Whether there are no rows.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Row k as a real number.
    pub fn real(&self, k: usize) -> f64 {
        match self {
            Values::Int(v) => v[k] as f64,
            Values::Real(v) => v[k],
        }
    }
}

/// Parses the column words of a dump command. Attributes, computes and per-particle
/// properties must exist now (as LIGGGHTS checks them when the dump is defined); variables
/// are checked when a run starts ([`check_variables`]), since they may be defined later.
pub fn parse(words: &[Word], sim: &Simulation) -> DeckResult<Vec<Column>> {
    words.iter().map(|w| column(w, sim)).collect()
}

fn column(word: &Word, sim: &Simulation) -> DeckResult<Column> {
    let text = word.as_str();
    let source = if let Some(rest) = text.strip_prefix("c_") {
        let (id, index) = reference(word, rest)?;
        let compute = sim.computes.get(&id).ok_or_else(|| {
            word.error(format!(
                "compute ID '{id}' does not exist{}",
                did_you_mean(&id, sim.computes.keys().map(String::as_str))
            ))
        })?;
        if index == Some(0) {
            return Err(word.error(format!("{text}: compute columns are numbered from 1")));
        }
        if compute.per_atom(sim, index).is_none() {
            return Err(word.error(format!(
                "compute {id} ({}) has no per-particle values{}",
                compute.style(),
                index.map_or(String::new(), |k| format!(" in column {k}"))
            )));
        }
        Source::Compute(id, index)
    } else if let Some(rest) = text.strip_prefix("f_") {
        let (name, index) = reference(word, rest)?;
        sim.per_atom_property(&name, index)
            .map_err(|m| word.error(m))?;
        Source::Fix(name, index)
    } else if let Some(name) = text.strip_prefix("v_") {
        if name.is_empty() {
            return Err(word.error("v_ needs a variable name"));
        }
        Source::Variable(name.to_string())
    } else if let Some((_, a)) = ATTRIBUTES.iter().find(|(k, _)| *k == text) {
        Source::Attribute(*a)
    } else if NOT_YET.contains(&text) {
        return Err(word.error(format!("not supported yet: dump attribute '{text}'")));
    } else {
        return Err(word.error(format!(
            "unknown dump attribute '{text}'{}",
            did_you_mean(text, ATTRIBUTES.iter().map(|(k, _)| *k))
        ))
        .hint("attributes are id type x y z xu yu zu ix iy iz vx vy vz fx fy fz omegax omegay omegaz tqx tqy tqz radius diameter mass density, or c_ID, c_ID[k], f_NAME, f_NAME[k], v_NAME"));
    };
    Ok(Column {
        word: word.clone(),
        source,
    })
}

/// Splits `ID[k]` into the ID and the index.
fn reference(word: &Word, rest: &str) -> DeckResult<(String, Option<usize>)> {
    match rest.split_once('[') {
        Some((id, index)) => {
            let k = index
                .strip_suffix(']')
                .and_then(|k| k.parse::<usize>().ok())
                .ok_or_else(|| {
                    word.error(format!(
                        "'{}': the index must be an integer in brackets",
                        word.text
                    ))
                })?;
            Ok((id.to_string(), Some(k)))
        }
        None => Ok((rest.to_string(), None)),
    }
}

/// Checks, at the start of a run, that each `v_NAME` column names an atom-style variable
/// and that all its formula names exists ([`check_variable`]).
pub fn check_variables(columns: &[Column], sim: &Simulation, vars: &Variables) -> DeckResult<()> {
    for c in columns {
        if let Source::Variable(name) = &c.source {
            if let Some(other) = vars.get(name).filter(|v| !matches!(v, Variable::Atom(_))) {
                return Err(c.word.error(format!(
                    "variable '{name}' is {}-style; a dump needs an atom-style variable \
                     (one value per particle)",
                    other.style()
                )));
            }
            check_variable(vars, sim, name).map_err(|m| c.word.error(m))?;
        }
    }
    Ok(())
}

/// The values of `column` for the particles `rows` (indices into the particle arrays).
pub fn evaluate(
    column: &Column,
    rows: &[usize],
    sim: &Simulation,
    vars: &Variables,
) -> Result<Values, Diagnostic> {
    let p = &sim.particles;
    let fail = |m: String| column.word.error(m);
    let real = |f: &dyn Fn(usize) -> f64| Values::Real(rows.iter().map(|&i| f(i)).collect());
    Ok(match &column.source {
        Source::Attribute(a) => match *a {
            Attribute::Id => Values::Int(rows.iter().map(|&i| p.id[i]).collect()),
            Attribute::Type => Values::Int(rows.iter().map(|&i| i64::from(p.kind[i])).collect()),
            Attribute::Image(d) => {
                Values::Int(rows.iter().map(|&i| i64::from(p.image[i][d])).collect())
            }
            Attribute::X(d) => real(&|i| p.x[i][d]),
            Attribute::Unwrapped(d) => real(&|i| sim.unwrapped(i)[d]),
            Attribute::V(d) => real(&|i| p.v[i][d]),
            Attribute::F(d) => real(&|i| p.f[i][d]),
            Attribute::Omega(d) => real(&|i| p.omega[i][d]),
            Attribute::Torque(d) => real(&|i| p.torque[i][d]),
            Attribute::Radius => real(&|i| p.radius[i]),
            Attribute::Diameter => real(&|i| 2.0 * p.radius[i]),
            Attribute::Mass => real(&|i| p.mass[i]),
            Attribute::Density => real(&|i| p.density[i]),
        },
        Source::Compute(id, index) => {
            let compute = sim
                .computes
                .get(id)
                .ok_or_else(|| fail(format!("compute ID '{id}' no longer exists")))?;
            let all = compute.per_atom(sim, *index).ok_or_else(|| {
                fail(format!(
                    "compute {id} ({}) has no per-particle values",
                    compute.style()
                ))
            })?;
            if all.len() != p.len() {
                return Err(fail(format!(
                    "compute {id} ({}) gave {} per-particle values for {} particles",
                    compute.style(),
                    all.len(),
                    p.len()
                )));
            }
            Values::Real(rows.iter().map(|&i| all[i]).collect())
        }
        Source::Fix(name, index) => {
            let (property, k) = sim.per_atom_property(name, *index).map_err(fail)?;
            Values::Real(
                rows.iter()
                    .map(|&i| property.values[i * property.width + k])
                    .collect(),
            )
        }
        Source::Variable(name) => {
            let mut evaluator = Evaluator::new(vars, sim);
            Values::Real(
                rows.iter()
                    .map(|&i| evaluator.atom_value_of(name, i))
                    .collect::<Result<_, _>>()
                    .map_err(fail)?,
            )
        }
    })
}

/// The positions of the particles `rows`.
pub fn positions(rows: &[usize], sim: &Simulation) -> Vec<Vec3> {
    rows.iter().map(|&i| sim.particles.x[i]).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::computes::Compute;
    use crate::deck::source::{FileId, Loc};
    use crate::engine::particles::NewParticle;

    /// Gives each particle `10 * id + column`.
    struct PerParticle;

    impl Compute for PerParticle {
        fn id(&self) -> &str {
            "pp"
        }
        fn style(&self) -> &'static str {
            "test"
        }
        fn per_atom(&self, sim: &Simulation, column: Option<usize>) -> Option<Vec<f64>> {
            let k = column.unwrap_or(0) as f64;
            Some(
                sim.particles
                    .id
                    .iter()
                    .map(|&id| 10.0 * id as f64 + k)
                    .collect(),
            )
        }
    }

    fn words(text: &str) -> Vec<Word> {
        text.split(' ')
            .map(|t| Word {
                text: t.to_string(),
                loc: Loc {
                    file: FileId(0),
                    line: 1,
                    col: 1,
                },
                width: t.len(),
                quoted: false,
            })
            .collect()
    }

    fn sim() -> Simulation {
        let mut sim = Simulation::default();
        for id in [7, 3] {
            sim.particles.push(NewParticle {
                id,
                kind: 1,
                x: Vec3::zeros(),
                radius: 0.5,
                density: 1.0,
            });
        }
        sim.computes.insert("pp".into(), Box::new(PerParticle));
        sim.particles.add_property("Temp", 1, 300.0);
        let flux = sim.particles.add_property("directionalHeatFlux", 3, 0.0);
        flux.values = vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        sim
    }

    #[test]
    fn compute_and_property_columns_follow_liggghts_indexing() {
        let sim = sim();
        let vars = Variables::default();
        let cols = parse(
            &words("c_pp c_pp[2] f_Temp f_Temp[0] f_directionalHeatFlux[3] id"),
            &sim,
        )
        .unwrap();
        let values: Vec<Values> = cols
            .iter()
            .map(|c| evaluate(c, &[1, 0], &sim, &vars).unwrap())
            .collect();
        assert_eq!(values[0], Values::Real(vec![30.0, 70.0]));
        assert_eq!(values[1], Values::Real(vec![32.0, 72.0]));
        assert_eq!(values[2], Values::Real(vec![300.0, 300.0]));
        assert_eq!(values[3], values[2]);
        assert_eq!(values[4], Values::Real(vec![6.0, 3.0]), "[3] is z, 1-based");
        assert_eq!(values[5], Values::Int(vec![3, 7]));
        assert!(cols[5].integer() && !cols[0].integer());
    }

    #[test]
    fn wrong_indices_are_errors() {
        let sim = sim();
        for (text, message) in [
            ("c_pp[0]", "numbered from 1"),
            ("f_Temp[1]", "write f_Temp or f_Temp[0]"),
            (
                "f_directionalHeatFlux",
                "name one as f_directionalHeatFlux[1]",
            ),
            ("f_directionalHeatFlux[4]", "numbered from 1"),
            ("c_pp[x]", "integer in brackets"),
            ("f_Tmp", "did you mean 'Temp'"),
        ] {
            let e = parse(&words(text), &sim).unwrap_err();
            assert!(e.message.contains(message), "{text}: {}", e.message);
        }
    }
}
