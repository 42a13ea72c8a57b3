//! The contact-model part of `pair_style gran ...` and `fix ... wall/gran ...`:
//! `model N [tangential T] [cohesion C] [rolling_friction R] [surface S] [keyword on|off ...]`
//! (manual pair_gran, fix_wall_gran, gran_*).
//!
//! What LIGGGHTS 3.8 accepts, checked by running the installed `liggghts` on small decks:
//! * the model pairs must come in the order `model`, `tangential`, `cohesion`,
//!   `rolling_friction`, `surface` (any of the later ones may be left out); anything else is
//!   `Unknown argument or wrong keyword order`;
//! * defaults: tangential **off** (no friction at all, for `pair_style gran` and for
//!   `fix wall/gran`, although the wall/gran manual page claims `history`), rolling_friction
//!   off, cohesion off, surface default. Without `model`, `pair_style gran` silently computes
//!   no force and `fix wall/gran` fails ("Invalid model specified"); wetdem requires `model`;
//! * keywords follow all model pairs, in any order, each with the value `on` or `off` only
//!   (`yes` is rejected); a repeated keyword takes its last value;
//! * a keyword the chosen models do not register (e.g. `torsionTorque` without a rolling
//!   model, `ktToKnUser` with hertz, `absolute_damping` with hooke) is an error.

use std::fmt;
use std::sync::OnceLock;

use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::deck::suggest::did_you_mean;
use crate::deck::words::Word;
use crate::registry::liggghts_names::{
    COHESION_MODELS, NORMAL_MODELS, ROLLING_MODELS, SURFACE_MODELS, TANGENTIAL_MODELS,
};
use crate::registry::Registry;

/// Normal models (`model ...`), doc sections 1–2.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum NormalKind {
    /// `hertz` (doc 1).
    Hertz,
    /// `hooke` (doc 2.1).
    Hooke,
    /// `hertz/stiffness` (doc 2.2).
    HertzStiffness,
    /// `hooke/stiffness` (doc 2.3).
    HookeStiffness,
    /// `hooke/hysteresis` (doc 2.4).
    HookeHysteresis,
}

/// Tangential models (`tangential ...`), doc section 3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum TangentialKind {
    /// `off`: no tangential force (LIGGGHTS's default).
    Off,
    /// `history` (doc 3.1).
    History,
    /// `no_history` (doc 3.2).
    NoHistory,
}

/// Cohesion models (`cohesion ...`), doc section 5.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CohesionKind {
    /// `off` (default).
    Off,
    /// `sjkr`.
    Sjkr,
    /// `sjkr2`.
    Sjkr2,
    /// `easo/capillary/viscous`: liquid bridge, Soulie capillary force (docs/liquid-bridges.md).
    Easo,
    /// `washino/capillary/viscous`: liquid bridge, Rabinovich capillary force
    /// (docs/liquid-bridges.md).
    Washino,
}

/// Rolling-friction models (`rolling_friction ...`), doc section 4.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RollingKind {
    /// `off` (default).
    Off,
    /// `cdt` (doc 4.1).
    Cdt,
    /// `epsd` (doc 4.3).
    Epsd,
    /// `epsd2` (doc 4.2).
    Epsd2,
}

/// Surface models (`surface ...`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SurfaceKind {
    /// `default`: spheres (doc 0).
    Default,
}

impl NormalKind {
    /// The deck name.
    pub fn name(self) -> &'static str {
        match self {
            NormalKind::Hertz => "hertz",
            NormalKind::Hooke => "hooke",
            NormalKind::HertzStiffness => "hertz/stiffness",
            NormalKind::HookeStiffness => "hooke/stiffness",
            NormalKind::HookeHysteresis => "hooke/hysteresis",
        }
    }
}

impl TangentialKind {
    /// The deck name.
    pub fn name(self) -> &'static str {
        match self {
            TangentialKind::Off => "off",
            TangentialKind::History => "history",
            TangentialKind::NoHistory => "no_history",
        }
    }
}

impl CohesionKind {
    /// The deck name.
    pub fn name(self) -> &'static str {
        match self {
            CohesionKind::Off => "off",
            CohesionKind::Sjkr => "sjkr",
            CohesionKind::Sjkr2 => "sjkr2",
            CohesionKind::Easo => "easo/capillary/viscous",
            CohesionKind::Washino => "washino/capillary/viscous",
        }
    }

    /// Whether the model is a liquid bridge: it needs the per-particle liquid content and the
    /// liquid transport step (`crate::liquid`), and acts beyond contact.
    pub fn is_liquid_bridge(self) -> bool {
        matches!(self, CohesionKind::Easo | CohesionKind::Washino)
    }
}

impl RollingKind {
    /// The deck name.
    pub fn name(self) -> &'static str {
        match self {
            RollingKind::Off => "off",
            RollingKind::Cdt => "cdt",
            RollingKind::Epsd => "epsd",
            RollingKind::Epsd2 => "epsd2",
        }
    }
}

impl SurfaceKind {
    /// The deck name.
    pub fn name(self) -> &'static str {
        match self {
            SurfaceKind::Default => "default",
        }
    }
}

/// The on/off switches of the models, with LIGGGHTS's defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelOptions {
    /// `tangential_damping` (normal models; default on): `gammat = 0` when off.
    pub tangential_damping: bool,
    /// `limitForce` (hertz, hooke, */stiffness; default off): `Fn = max(Fn, 0)`.
    pub limit_force: bool,
    /// `absolute_damping` (hooke/stiffness; default off).
    pub absolute_damping: bool,
    /// `ktToKnUser` (hooke; default off): `kt = 0.285714286 kn`.
    pub kt_to_kn_user: bool,
    /// `torsionTorque` (cdt, epsd, epsd2; default off).
    pub torsion_torque: bool,
    /// `tangential_reduce` (sjkr, sjkr2, easo and washino liquid bridges; default off).
    pub tangential_reduce: bool,
    /// `limitLiquidContent` (washino; default off): clamp the liquid content to the
    /// per-type `maxLiquidContent`.
    pub limit_liquid_content: bool,
    /// `modifyLbVolume` (washino; default off): the bridge takes the fraction
    /// `lbVolumeFraction` of the two films instead of 0.05.
    pub modify_lb_volume: bool,
}

impl Default for ModelOptions {
    fn default() -> Self {
        ModelOptions {
            tangential_damping: true,
            limit_force: false,
            absolute_damping: false,
            kt_to_kn_user: false,
            torsion_torque: false,
            tangential_reduce: false,
            limit_liquid_content: false,
            modify_lb_volume: false,
        }
    }
}

/// One parsed contact-model line: the sub-model of each kind and the switches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelSpec {
    /// The normal model.
    pub normal: NormalKind,
    /// The tangential model (default off).
    pub tangential: TangentialKind,
    /// The cohesion model (default off).
    pub cohesion: CohesionKind,
    /// The rolling-friction model (default off).
    pub rolling: RollingKind,
    /// The surface model (default `default`).
    pub surface: SurfaceKind,
    /// The keyword switches.
    pub options: ModelOptions,
}

/// The model-pair words in the order LIGGGHTS requires.
pub const MODEL_STAGES: [&str; 5] = [
    "model",
    "tangential",
    "cohesion",
    "rolling_friction",
    "surface",
];

/// The form of a contact-model specification, for error messages.
pub const MODEL_USAGE: &str =
    "model NAME [tangential NAME] [cohesion NAME] [rolling_friction NAME] \
                               [surface default] [keyword on|off ...]";

pub fn normal_registry() -> &'static Registry<NormalKind> {
    static R: OnceLock<Registry<NormalKind>> = OnceLock::new();
    R.get_or_init(|| {
        let mut r = Registry::new("normal model", "model", NORMAL_MODELS);
        r.add(
            "hertz",
            "model hertz [tangential_damping on|off] [limitForce on|off]",
            NormalKind::Hertz,
        )
        .add(
            "hooke",
            "model hooke [tangential_damping on|off] [limitForce on|off] [ktToKnUser on|off] \
             [viscous off]",
            NormalKind::Hooke,
        )
        .add(
            "hertz/stiffness",
            "model hertz/stiffness [tangential_damping on|off] [limitForce on|off]",
            NormalKind::HertzStiffness,
        )
        .add(
            "hooke/stiffness",
            "model hooke/stiffness [tangential_damping on|off] [limitForce on|off] \
             [absolute_damping on|off]",
            NormalKind::HookeStiffness,
        )
        .add(
            "hooke/hysteresis",
            "model hooke/hysteresis [tangential_damping on|off] [viscous off]",
            NormalKind::HookeHysteresis,
        );
        r
    })
}

pub fn tangential_registry() -> &'static Registry<TangentialKind> {
    static R: OnceLock<Registry<TangentialKind>> = OnceLock::new();
    R.get_or_init(|| {
        let mut r = Registry::new("tangential model", "tangential", TANGENTIAL_MODELS);
        r.add("off", "tangential off", TangentialKind::Off)
            .add("history", "tangential history", TangentialKind::History)
            .add(
                "no_history",
                "tangential no_history",
                TangentialKind::NoHistory,
            );
        r
    })
}

pub fn cohesion_registry() -> &'static Registry<CohesionKind> {
    static R: OnceLock<Registry<CohesionKind>> = OnceLock::new();
    R.get_or_init(|| {
        let mut r = Registry::new("cohesion model", "cohesion", COHESION_MODELS);
        r.add("off", "cohesion off", CohesionKind::Off)
            .add(
                "sjkr",
                "cohesion sjkr [tangential_reduce on|off]",
                CohesionKind::Sjkr,
            )
            .add(
                "sjkr2",
                "cohesion sjkr2 [tangential_reduce on|off]",
                CohesionKind::Sjkr2,
            )
            .add(
                "easo/capillary/viscous",
                "cohesion easo/capillary/viscous [tangential_reduce on|off]",
                CohesionKind::Easo,
            )
            .add(
                "washino/capillary/viscous",
                "cohesion washino/capillary/viscous [tangential_reduce on|off] \
                 [limitLiquidContent on|off] [modifyLbVolume on|off]",
                CohesionKind::Washino,
            );
        r
    })
}

pub fn rolling_registry() -> &'static Registry<RollingKind> {
    static R: OnceLock<Registry<RollingKind>> = OnceLock::new();
    R.get_or_init(|| {
        let mut r = Registry::new("rolling_friction model", "rolling_friction", ROLLING_MODELS);
        r.add("off", "rolling_friction off", RollingKind::Off)
            .add(
                "cdt",
                "rolling_friction cdt [torsionTorque on|off]",
                RollingKind::Cdt,
            )
            .add(
                "epsd",
                "rolling_friction epsd [torsionTorque on|off]",
                RollingKind::Epsd,
            )
            .add(
                "epsd2",
                "rolling_friction epsd2 [torsionTorque on|off]",
                RollingKind::Epsd2,
            );
        r
    })
}

pub fn surface_registry() -> &'static Registry<SurfaceKind> {
    static R: OnceLock<Registry<SurfaceKind>> = OnceLock::new();
    R.get_or_init(|| {
        let mut r = Registry::new("surface model", "surface", SURFACE_MODELS);
        r.add("default", "surface default", SurfaceKind::Default);
        r
    })
}

/// Whether a keyword is used by the chosen models.
enum Use {
    /// The chosen models read it.
    Used,
    /// No chosen model registers it (LIGGGHTS: "Unknown argument").
    Unused,
    /// LIGGGHTS registers it for this model but never reads it.
    IgnoredByLiggghts,
}

/// One model keyword: its name, which models own it, and where its value goes.
struct Keyword {
    name: &'static str,
    owners: &'static str,
    uses: fn(&ModelSpec) -> Use,
    get: fn(&ModelOptions) -> bool,
    set: fn(&mut ModelOptions, bool),
}

fn used_if(b: bool) -> Use {
    if b {
        Use::Used
    } else {
        Use::Unused
    }
}

const KEYWORDS: &[Keyword] = &[
    Keyword {
        name: "tangential_damping",
        owners: "every normal model",
        uses: |_| Use::Used,
        get: |o| o.tangential_damping,
        set: |o, v| o.tangential_damping = v,
    },
    Keyword {
        name: "limitForce",
        owners: "model hertz, hooke, hertz/stiffness, hooke/stiffness",
        uses: |s| match s.normal {
            NormalKind::HookeHysteresis => Use::IgnoredByLiggghts,
            _ => Use::Used,
        },
        get: |o| o.limit_force,
        set: |o, v| o.limit_force = v,
    },
    Keyword {
        name: "absolute_damping",
        owners: "model hooke/stiffness",
        uses: |s| used_if(s.normal == NormalKind::HookeStiffness),
        get: |o| o.absolute_damping,
        set: |o, v| o.absolute_damping = v,
    },
    Keyword {
        name: "ktToKnUser",
        owners: "model hooke",
        uses: |s| match s.normal {
            NormalKind::Hooke => Use::Used,
            NormalKind::HookeHysteresis => Use::IgnoredByLiggghts,
            _ => Use::Unused,
        },
        get: |o| o.kt_to_kn_user,
        set: |o, v| o.kt_to_kn_user = v,
    },
    Keyword {
        name: "torsionTorque",
        owners: "rolling_friction cdt, epsd, epsd2",
        uses: |s| used_if(s.rolling != RollingKind::Off),
        get: |o| o.torsion_torque,
        set: |o, v| o.torsion_torque = v,
    },
    Keyword {
        name: "tangential_reduce",
        owners: "cohesion sjkr, sjkr2, easo/capillary/viscous, washino/capillary/viscous",
        uses: |s| used_if(s.cohesion != CohesionKind::Off),
        get: |o| o.tangential_reduce,
        set: |o, v| o.tangential_reduce = v,
    },
    Keyword {
        name: "limitLiquidContent",
        owners: "cohesion washino/capillary/viscous",
        uses: |s| used_if(s.cohesion == CohesionKind::Washino),
        get: |o| o.limit_liquid_content,
        set: |o, v| o.limit_liquid_content = v,
    },
    Keyword {
        name: "modifyLbVolume",
        owners: "cohesion washino/capillary/viscous",
        uses: |s| used_if(s.cohesion == CohesionKind::Washino),
        get: |o| o.modify_lb_volume,
        set: |o, v| o.modify_lb_volume = v,
    },
];

/// LIGGGHTS keywords for features wetdem does not implement: `off` (their default, no
/// effect) is accepted, `on` is `not supported yet`.
const UNSUPPORTED_KEYWORDS: &[&str] = &[
    "heating_normal_hertz",
    "heating_normal_hooke",
    "heating_tangential_history",
    "heating_tracking",
    "computeElasticPotential",
    "computeDissipatedEnergy",
    "disableNormalWhenBonded",
    "disableTangentialWhenBonded",
];

impl ModelSpec {
    /// A spec with the given normal model and every other choice at LIGGGHTS's default.
    pub fn new(normal: NormalKind) -> Self {
        ModelSpec {
            normal,
            tangential: TangentialKind::Off,
            cohesion: CohesionKind::Off,
            rolling: RollingKind::Off,
            surface: SurfaceKind::Default,
            options: ModelOptions::default(),
        }
    }

    /// Parses the complete contact-model specification (the words after `pair_style gran`):
    /// model pairs, then keywords; every word must be used.
    pub fn parse(args: Args) -> DeckResult<ModelSpec> {
        let (mut spec, used) = ModelSpec::parse_models(args)?;
        spec.parse_keywords(args.rest(used))?;
        Ok(spec)
    }

    /// Parses the leading model pairs (`model N [tangential T] ...`) and returns the spec
    /// with default switches and the number of words used. `fix wall/gran` continues with
    /// its wall arguments after these.
    pub fn parse_models(args: Args) -> DeckResult<(ModelSpec, usize)> {
        let first = args.word(0, "contact model ('model NAME')")?;
        if first.as_str() != "model" {
            let msg = if MODEL_STAGES.contains(&first.as_str()) {
                format!("'{}' must come after 'model NAME'", first.text)
            } else {
                format!(
                    "expected 'model' to choose the normal contact model, found '{}'",
                    first.text
                )
            };
            return Err(first
                .error(msg)
                .expected(MODEL_USAGE)
                .hint("wetdem requires an explicit normal model, e.g. 'model hertz'"));
        }
        let name = args.word(1, "normal model name after 'model'")?;
        let mut spec = ModelSpec::new(normal_registry().lookup(name)?.make);
        let mut stage = 0;
        let mut i = 2;
        while let Some(word) = args.words.get(i) {
            let Some(s) = MODEL_STAGES.iter().position(|&k| k == word.as_str()) else {
                break;
            };
            if s <= stage {
                let msg = if s == stage {
                    format!("'{}' is given twice", word.text)
                } else {
                    format!("'{}' must come before '{}'", word.text, MODEL_STAGES[stage])
                };
                return Err(word
                    .error(msg)
                    .expected(MODEL_USAGE)
                    .hint("LIGGGHTS requires the order model, tangential, cohesion, rolling_friction, surface"));
            }
            stage = s;
            let what = format!("{} model name after '{}'", word.text, word.text);
            let name = args.word(i + 1, &what)?;
            match s {
                1 => spec.tangential = tangential_registry().lookup(name)?.make,
                2 => spec.cohesion = cohesion_registry().lookup(name)?.make,
                3 => spec.rolling = rolling_registry().lookup(name)?.make,
                _ => spec.surface = surface_registry().lookup(name)?.make,
            }
            i += 2;
        }
        Ok((spec, i))
    }

    /// Parses `keyword on|off` pairs (after all model pairs); every word must be used.
    pub fn parse_keywords(&mut self, args: Args) -> DeckResult<()> {
        let mut i = 0;
        while let Some(word) = args.words.get(i) {
            let name = word.as_str();
            if MODEL_STAGES.contains(&name) {
                return Err(word
                    .error(format!("'{name}' must come before the model keywords"))
                    .expected(MODEL_USAGE)
                    .hint("LIGGGHTS reads all model pairs first, then the keywords"));
            }
            if name == "viscous" {
                self.parse_viscous(args, i)?;
                i += 2;
                continue;
            }
            let keyword = KEYWORDS.iter().find(|k| k.name == name);
            let unsupported = UNSUPPORTED_KEYWORDS.contains(&name);
            if keyword.is_none() && !unsupported {
                let known = KEYWORDS
                    .iter()
                    .map(|k| k.name)
                    .chain(["viscous"])
                    .chain(UNSUPPORTED_KEYWORDS.iter().copied());
                return Err(word
                    .error(format!(
                        "unknown contact model keyword '{}'{}",
                        word.text,
                        did_you_mean(name, known)
                    ))
                    .expected(MODEL_USAGE));
            }
            let value = on_off(args, i)?;
            if unsupported {
                if value {
                    return Err(Diagnostic::error(format!("not supported yet: {name} on"))
                        .at(word.loc, word.width)
                        .hint("this LIGGGHTS feature is not implemented in wetdem yet; remove the keyword or set it off"));
                }
                i += 2;
                continue;
            }
            let keyword = keyword.expect("checked above");
            match (keyword.uses)(self) {
                Use::Used => (keyword.set)(&mut self.options, value),
                Use::Unused => {
                    return Err(word
                        .error(format!(
                            "keyword '{name}' is not used by {}",
                            self.describe_models()
                        ))
                        .hint(format!("'{name}' belongs to {}", keyword.owners)))
                }
                Use::IgnoredByLiggghts => {
                    return Err(word
                        .error(format!(
                            "keyword '{name}' has no effect with model {}",
                            self.normal.name()
                        ))
                        .hint(format!(
                            "LIGGGHTS 3.8 accepts '{name}' for model {} but ignores it; remove it",
                            self.normal.name()
                        )))
                }
            }
            i += 2;
        }
        Ok(())
    }

    /// `viscous on|off` of hooke and hooke/hysteresis (Stokes-number dependent restitution,
    /// doc 2.1): `off` is the default, `on` is not implemented.
    fn parse_viscous(&self, args: Args, i: usize) -> DeckResult<()> {
        let word = &args.words[i];
        if !matches!(self.normal, NormalKind::Hooke | NormalKind::HookeHysteresis) {
            return Err(word
                .error(format!(
                    "keyword 'viscous' is not used by {}",
                    self.describe_models()
                ))
                .hint("'viscous' belongs to model hooke, hooke/hysteresis"));
        }
        if on_off(args, i)? {
            return Err(Diagnostic::error(format!(
                "not supported yet: model {} viscous on",
                self.normal.name()
            ))
            .at(word.loc, word.width)
            .hint("the Stokes-number dependent restitution of LIGGGHTS is not implemented in wetdem yet"));
        }
        Ok(())
    }

    /// `model N tangential T cohesion C rolling_friction R surface S`, for messages.
    pub fn describe_models(&self) -> String {
        format!(
            "model {} tangential {} cohesion {} rolling_friction {} surface {}",
            self.normal.name(),
            self.tangential.name(),
            self.cohesion.name(),
            self.rolling.name(),
            self.surface.name()
        )
    }
}

/// The `on`/`off` value of the keyword at `i` (LIGGGHTS `registerOnOff`).
fn on_off(args: Args, i: usize) -> DeckResult<bool> {
    let keyword = &args.words[i];
    let value: &Word = args.word(i + 1, &format!("on|off after '{}'", keyword.text))?;
    match value.as_str() {
        "on" => Ok(true),
        "off" => Ok(false),
        other => {
            let mut d = value
                .error(format!(
                    "expected on or off after '{}', found '{}'",
                    keyword.text, value.text
                ))
                .expected(format!("{} on|off", keyword.text));
            if matches!(other, "yes" | "no" | "true" | "false" | "1" | "0") {
                d = d.hint("LIGGGHTS contact-model keywords take only 'on' or 'off'");
            }
            Err(d)
        }
    }
}

/// The canonical line: model pairs followed by every switch the chosen models use.
impl fmt::Display for ModelSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.describe_models())?;
        for k in KEYWORDS {
            if let Use::Used = (k.uses)(self) {
                let value = if (k.get)(&self.options) { "on" } else { "off" };
                write!(f, " {} {value}", k.name)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::deck::source::{FileId, Loc};

    /// Words of a line, located at column = position (1-based) on line 1.
    pub(crate) fn words(line: &str) -> (Word, Vec<Word>) {
        let mut col = 1;
        let mut out = Vec::new();
        for part in line.split(' ') {
            if !part.is_empty() {
                out.push(Word {
                    text: part.to_string(),
                    loc: Loc {
                        file: FileId(0),
                        line: 1,
                        col,
                    },
                    width: part.chars().count(),
                    quoted: false,
                });
            }
            col += part.chars().count() as u32 + 1;
        }
        let command = Word {
            text: "pair_style".into(),
            loc: Loc {
                file: FileId(0),
                line: 1,
                col: 1,
            },
            width: 10,
            quoted: false,
        };
        (command, out)
    }

    pub(crate) fn parse(line: &str) -> DeckResult<ModelSpec> {
        let (command, w) = words(line);
        ModelSpec::parse(Args {
            command: &command,
            words: &w,
        })
    }

    fn error(line: &str) -> Diagnostic {
        parse(line).expect_err(line)
    }

    #[test]
    fn regression_deck_lines_parse() {
        let s = parse("model hertz tangential history").unwrap();
        assert_eq!(s.normal, NormalKind::Hertz);
        assert_eq!(s.tangential, TangentialKind::History);
        assert_eq!(s.rolling, RollingKind::Off);
        assert_eq!(s.cohesion, CohesionKind::Off);
        assert!(s.options.tangential_damping);
        let s = parse("model hertz tangential history rolling_friction epsd2").unwrap();
        assert_eq!(s.rolling, RollingKind::Epsd2);
        let s = parse("model hertz tangential history cohesion sjkr").unwrap();
        assert_eq!(s.cohesion, CohesionKind::Sjkr);
        let s = parse(
            "model hooke tangential no_history cohesion sjkr2 rolling_friction cdt surface default \
             ktToKnUser on limitForce on tangential_damping off torsionTorque on \
             tangential_reduce on limitForce off",
        )
        .unwrap();
        assert_eq!(s.normal, NormalKind::Hooke);
        assert_eq!(s.tangential, TangentialKind::NoHistory);
        let o = s.options;
        assert!(
            o.kt_to_kn_user && !o.tangential_damping && o.torsion_torque && o.tangential_reduce
        );
        assert!(!o.limit_force, "the last value of a repeated keyword wins");
        let s = parse("model hooke/stiffness absolute_damping on").unwrap();
        assert!(s.options.absolute_damping);
        assert_eq!(s.tangential, TangentialKind::Off, "LIGGGHTS default");
        assert_eq!(
            s.to_string(),
            "model hooke/stiffness tangential off cohesion off rolling_friction off surface \
             default tangential_damping on limitForce off absolute_damping on"
        );
        assert!(parse("model hooke viscous off").is_ok());
        assert!(parse("model hertz computeDissipatedEnergy off").is_ok());
    }

    #[test]
    fn unknown_names_suggest_the_nearest() {
        let e = error("model hertz tangential history rolling_friction cdx");
        assert_eq!(
            e.message,
            "unknown rolling_friction model 'cdx' (did you mean 'cdt'?)"
        );
        assert_eq!(e.loc.unwrap().col, 49);
        let e = error("model herz");
        assert!(
            e.message
                .starts_with("unknown normal model 'herz' (did you mean 'hertz'"),
            "{}",
            e.message
        );
        let e = error("model hertz tangential histroy");
        assert!(
            e.message.contains("did you mean 'history'"),
            "{}",
            e.message
        );
        let e = error("model hertz surface sphere");
        assert!(
            e.message.starts_with("unknown surface model 'sphere'"),
            "{}",
            e.message
        );
        let e = error("model hertz limitforce on");
        assert_eq!(
            e.message,
            "unknown contact model keyword 'limitforce' (did you mean 'limitForce'?)"
        );
    }

    #[test]
    fn liggghts_names_not_implemented_say_so() {
        let e = error("model hertz cohesion bond");
        assert_eq!(e.message, "not supported yet: cohesion bond");
        let e = error("model edinburgh");
        assert_eq!(e.message, "not supported yet: model edinburgh");
        let e = error("model hertz rolling_friction epsd3");
        assert_eq!(e.message, "not supported yet: rolling_friction epsd3");
        let e = error("model hertz surface superquadric");
        assert_eq!(e.message, "not supported yet: surface superquadric");
        let e = error("model hooke viscous on");
        assert_eq!(e.message, "not supported yet: model hooke viscous on");
        let e = error("model hertz computeDissipatedEnergy on");
        assert_eq!(e.message, "not supported yet: computeDissipatedEnergy on");
    }

    #[test]
    fn keywords_the_models_do_not_use_are_errors() {
        let e = error("model hertz tangential history torsionTorque on");
        assert!(
            e.message
                .starts_with("keyword 'torsionTorque' is not used by model hertz"),
            "{}",
            e.message
        );
        assert_eq!(
            e.hint.as_deref(),
            Some("'torsionTorque' belongs to rolling_friction cdt, epsd, epsd2")
        );
        let e = error("model hertz ktToKnUser on");
        assert!(e.message.contains("not used"), "{}", e.message);
        let e = error("model hooke absolute_damping on");
        assert!(e.message.contains("not used"), "{}", e.message);
        let e = error("model hertz tangential_reduce on");
        assert!(e.message.contains("not used"), "{}", e.message);
        let e = error("model hooke/hysteresis limitForce on");
        assert!(
            e.message
                .contains("has no effect with model hooke/hysteresis"),
            "{}",
            e.message
        );
    }

    #[test]
    fn order_values_and_required_model() {
        let e = error("model hertz tangential history rolling_friction cdt cohesion sjkr");
        assert_eq!(e.message, "'cohesion' must come before 'rolling_friction'");
        let e = error("tangential history model hertz");
        assert_eq!(e.message, "'tangential' must come after 'model NAME'");
        let e = error("model hertz limitForce on tangential history");
        assert_eq!(
            e.message,
            "'tangential' must come before the model keywords"
        );
        let e = error("model hertz tangential history tangential no_history");
        assert_eq!(e.message, "'tangential' is given twice");
        let e = error("model hertz limitForce yes");
        assert_eq!(
            e.message,
            "expected on or off after 'limitForce', found 'yes'"
        );
        assert!(e.hint.is_some());
        let e = error("model hertz limitForce");
        assert_eq!(e.message, "missing on|off after 'limitForce'");
        let e = error("model");
        assert_eq!(e.message, "missing normal model name after 'model'");
        let e = error("hertz");
        assert!(e.message.starts_with("expected 'model'"), "{}", e.message);
        let (command, w) = words("");
        let e = ModelSpec::parse(Args {
            command: &command,
            words: &w,
        })
        .unwrap_err();
        assert_eq!(e.message, "missing contact model ('model NAME')");
    }
}
