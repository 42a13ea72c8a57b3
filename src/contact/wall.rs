//! Primitive granular walls of `fix ID group wall/gran ... primitive type T STYLE ARGS`
//! (manual fix_wall_gran; docs/dev/liggghts-behaviour.md 1.4, 1.5; LIGGGHTS
//! `primitive_wall_definitions.h`, `fix_wall_gran.cpp`) and their per-particle contact
//! history.

use super::spec::ModelSpec;
use crate::deck::args::Args;
use crate::deck::diagnostic::{DeckResult, Diagnostic};
use crate::engine::particles::{gather_rows, Particles, Vec3};

/// The geometry of a primitive wall. Axes are 0 = x, 1 = y, 2 = z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallShape {
    /// `xplane|yplane|zplane POS`: the plane `x[axis] = position` (m), two-sided.
    Plane {
        /// Normal axis.
        axis: usize,
        /// Position of the plane along the axis (m).
        position: f64,
    },
    /// `xcylinder|ycylinder|zcylinder RADIUS C1 C2`: an infinite cylinder along `axis`
    /// (m). `c1`, `c2` are the axis coordinates in the dimensions `(axis+1)%3` and
    /// `(axis+2)%3` (LIGGGHTS's order: x-cylinder (y, z), y-cylinder (z, x),
    /// z-cylinder (x, y)). Contact from inside and from outside.
    Cylinder {
        /// Cylinder axis.
        axis: usize,
        /// Radius (m).
        radius: f64,
        /// Axis coordinate in dimension `(axis+1)%3` (m).
        c1: f64,
        /// Axis coordinate in dimension `(axis+2)%3` (m).
        c2: f64,
    },
}

/// `shear DIM VEL`: the wall moves (without changing position) with velocity `VEL` (m/s)
/// along `DIM` (manual fix_wall_gran).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shear {
    /// Dimension 0..2.
    pub dim: usize,
    /// Speed (m/s); for a cylinder sheared across its axis it multiplies the radial
    /// distance (see [`PrimitiveWall::velocity_at`]).
    pub speed: f64,
}

/// A primitive wall: geometry, material type and motion.
#[derive(Clone, Debug, PartialEq)]
pub struct PrimitiveWall {
    /// The geometry.
    pub shape: WallShape,
    /// The wall's material (atom) type, 1-based: contacts use the per-type-pair properties
    /// `[itype][wall_type]` (doc 1.5).
    pub wall_type: u32,
    /// Tangential motion, if `shear` was given.
    pub shear: Option<Shear>,
    /// LIGGGHTS's `neighbor->cutneighmax` (m), the largest pair cutoff plus skin: particles
    /// farther than this from the wall are skipped entirely (their wall history is kept);
    /// those with `0 < gap <= cutneighmax` get their wall history zeroed (doc 1.4). The
    /// engine sets it whenever the neighbour settings or radii change; the default
    /// `f64::INFINITY` zeroes the history of every particle not in contact.
    pub cutneighmax: f64,
}

/// Where a particle is relative to a wall (doc 1.4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WallRelation {
    /// `gap > cutneighmax`: ignored, history kept.
    Far,
    /// `gap <= 0`: in contact. `gap` (m, <= 0) and `to_wall` = Δ, the vector from the centre
    /// to the wall surface (m).
    Touching {
        /// Surface gap (m), `-δ_w`.
        gap: f64,
        /// Δ (m).
        to_wall: Vec3,
    },
    /// `0 < gap <= cutneighmax`: near but not touching.
    Near {
        /// Surface gap (m), > 0.
        gap: f64,
        /// Δ (m).
        to_wall: Vec3,
    },
}

impl PrimitiveWall {
    /// A wall of material type `wall_type` (must satisfy `1 <= T <= ntypes`, LIGGGHTS:
    /// "1 <= type <= max type as defined in create_box").
    pub fn new(shape: WallShape, wall_type: u32, ntypes: usize) -> Result<Self, String> {
        if wall_type < 1 || wall_type as usize > ntypes {
            return Err(format!(
                "wall type {wall_type} is out of range: 1 <= type <= {ntypes} (the number of \
                 atom types of create_box)"
            ));
        }
        match shape {
            WallShape::Plane { axis, .. } | WallShape::Cylinder { axis, .. } if axis > 2 => {
                return Err(format!("wall axis {axis} is not 0, 1 or 2"))
            }
            WallShape::Cylinder { radius, .. } if radius <= 0.0 => {
                return Err(format!("cylinder radius must be positive, found {radius}"))
            }
            _ => {}
        }
        Ok(PrimitiveWall {
            shape,
            wall_type,
            shear: None,
            cutneighmax: f64::INFINITY,
        })
    }

    /// Adds `shear DIM VEL`. For planes the dimension must be tangential to the wall
    /// (manual fix_wall_gran: "The dimension must be tangential to walls with a planar
    /// wallstyle").
    pub fn with_shear(mut self, dim: usize, speed: f64) -> Result<Self, String> {
        if let WallShape::Plane { axis, .. } = self.shape {
            if axis == dim {
                return Err(format!(
                    "shear along {} is normal to this {}plane; the shear dimension must be \
                     tangential to a planar wall",
                    AXES[dim], AXES[axis]
                ));
            }
        }
        self.shear = Some(Shear { dim, speed });
        Ok(self)
    }

    /// The cylinder axis, `None` for planes (LIGGGHTS `PrimitiveWall::axis`).
    pub fn axis(&self) -> Option<usize> {
        match self.shape {
            WallShape::Plane { .. } => None,
            WallShape::Cylinder { axis, .. } => Some(axis),
        }
    }

    /// The surface gap (m, negative = overlap) of a sphere at `x` with radius `r` and the
    /// vector Δ from its centre to the nearest wall point (LIGGGHTS `resolveContact`):
    /// * plane (axis a, position p): if `x_a > p`: `gap = (x_a - p) - r`, else
    ///   `gap = (p - x_a) - r`; `Δ_a = p - x_a`, other components 0 (doc 1.4);
    /// * cylinder (axis a, radius R, centre c1, c2 in dims b = (a+1)%3, c = (a+2)%3):
    ///   `dy = x_b - c1`, `dz = x_c - c2`, `ρ = sqrt(dy² + dz²)`; outside (`ρ > R`):
    ///   `gap = (ρ - R) - r`, `f = (ρ - R)/ρ`, `Δ_b = -dy f`, `Δ_c = -dz f`; inside:
    ///   `gap = (R - ρ) - r`, `f = (R - ρ)/ρ`, `Δ_b = dy f`, `Δ_c = dz f`; `Δ_a = 0`.
    #[inline]
    pub fn resolve(&self, x: &Vec3, r: f64) -> (f64, Vec3) {
        // Δ built by component selects, not stores at a variable index: those made the
        // wall loop reload Δ from the stack before its stores could forward (a stall per
        // particle, 15 % of a dense bed's wall pass).
        let pick = |k: usize, (a, va): (usize, f64), (b, vb): (usize, f64)| {
            if k == a {
                va
            } else if k == b {
                vb
            } else {
                0.0
            }
        };
        let at = |a, b| Vec3::new(pick(0, a, b), pick(1, a, b), pick(2, a, b));
        match self.shape {
            WallShape::Plane { axis, position } => {
                let gap = if x[axis] > position {
                    x[axis] - position - r
                } else {
                    position - x[axis] - r
                };
                (gap, at((axis, position - x[axis]), (axis, 0.0)))
            }
            WallShape::Cylinder {
                axis,
                radius,
                c1,
                c2,
            } => {
                let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
                let dy = x[b] - c1;
                let dz = x[c] - c2;
                let dist = (dy * dy + dz * dz).sqrt();
                let (gap, delta_b, delta_c) = if dist > radius {
                    let fact = (dist - radius) / dist;
                    (dist - radius - r, -dy * fact, -dz * fact)
                } else {
                    let fact = (radius - dist) / dist;
                    (radius - dist - r, dy * fact, dz * fact)
                };
                (gap, at((b, delta_b), (c, delta_c)))
            }
        }
    }

    /// The wall's neighbour list: the particles in `group_bit` whose surface is at most
    /// `skin` (length) from the wall, `gap <= skin` (increasing indices), as LIGGGHTS 3.8
    /// builds it for planes at every neighbour rebuild (`|x_a - pos| <= R + skin`, doc 14).
    /// Until the next rebuild no particle moves more than half the skin, so a particle left
    /// out cannot touch the wall; nor has it a wall history to reset (a particle leaving
    /// contact is listed at its first step with `gap > 0`, where the history is zeroed). The
    /// forces and histories are therefore bitwise those of a pass over all particles.
    /// A plane's gap is `|x_a - pos| - R`, bitwise that of [`Self::resolve`] (`pos - x_a` is
    /// exactly `-(x_a - pos)`), without its vector Δ.
    pub fn neighbours(&self, p: &Particles, group_bit: u32, skin: f64) -> Vec<usize> {
        let listed = |i: usize, gap: f64| p.mask[i] & group_bit != 0 && gap <= skin;
        match self.shape {
            WallShape::Plane { axis, position } => (0..p.len())
                .filter(|&i| listed(i, (p.x[i][axis] - position).abs() - p.radius[i]))
                .collect(),
            WallShape::Cylinder { .. } => (0..p.len())
                .filter(|&i| listed(i, self.resolve(&p.x[i], p.radius[i]).0))
                .collect(),
        }
    }

    /// Classifies a particle for the wall force pass (doc 1.4): `Far` if
    /// `gap > cutneighmax`, `Touching` if `gap <= 0`, else `Near`.
    pub fn relation(&self, x: &Vec3, r: f64, cutneighmax: f64) -> WallRelation {
        let (gap, to_wall) = self.resolve(x, r);
        if gap > cutneighmax {
            WallRelation::Far
        } else if gap <= 0.0 {
            WallRelation::Touching { gap, to_wall }
        } else {
            WallRelation::Near { gap, to_wall }
        }
    }

    /// The wall's velocity at a contact with the particle at `x` (m/s), LIGGGHTS
    /// `fix_wall_gran.cpp`: zero without `shear`; `v[dim] = VEL` for planes and for a
    /// cylinder sheared along its axis; for a cylinder sheared across its axis the wall
    /// spins: `v = (VEL e_axis) × ρ`, with LIGGGHTS's radial vector ρ: x-cylinder
    /// `(0, y - c1, z - c2)`, z-cylinder `(x - c1, y - c2, 0)`, y-cylinder
    /// `(z - c1, 0, x - c2)` (sic: LIGGGHTS 3.8 puts the z offset in the x slot).
    /// So VEL acts as an angular velocity (1/s) there, although the manual calls it the
    /// tangential velocity.
    pub fn velocity_at(&self, x: &Vec3) -> Vec3 {
        let Some(shear) = self.shear else {
            return Vec3::zeros();
        };
        match self.shape {
            WallShape::Cylinder { axis, c1, c2, .. } if axis != shear.dim => {
                let rdist = match axis {
                    0 => Vec3::new(0.0, x.y - c1, x.z - c2),
                    1 => Vec3::new(x.z - c1, 0.0, x.x - c2),
                    _ => Vec3::new(x.x - c1, x.y - c2, 0.0),
                };
                let mut a = Vec3::zeros();
                a[axis] = shear.speed;
                Vec3::new(
                    a.y * rdist.z - a.z * rdist.y,
                    a.z * rdist.x - a.x * rdist.z,
                    a.x * rdist.y - a.y * rdist.x,
                )
            }
            _ => {
                let mut v = Vec3::zeros();
                v[shear.dim] = shear.speed;
                v
            }
        }
    }
}

const AXES: [&str; 3] = ["x", "y", "z"];

/// The particles near a primitive wall and their contact histories, `width` doubles each.
///
/// LIGGGHTS (`fix_history_primitive_`) keeps a history for every particle; wetdem keeps
/// rows only for the particles found near the wall at the last neighbour build
/// ([`PrimitiveWall::neighbours`]: gap at most the skin), the only ones the force pass
/// visits until the next build. A particle that leaves that set has left contact before
/// (it is more than a skin away, and it moved less than half a skin per step unless the
/// build was dangerous), so its history was zeroed by the force pass (doc 1.4); its row
/// is dropped, and it starts from zero if it comes near again, as it would in LIGGGHTS.
/// With six walls this saves 144 bytes per particle for tangential history.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WallHistory {
    width: usize,
    /// The particles near the wall, ascending indices.
    near: Vec<usize>,
    /// Row r (`width` values) belongs to `near[r]`.
    values: Vec<f64>,
}

impl WallHistory {
    /// No particles near yet, `width` values per near particle.
    pub fn new(width: usize) -> Self {
        WallHistory {
            width,
            ..WallHistory::default()
        }
    }

    /// A history from [`Self::near`], [`Self::values`] and the width, as a restart snapshot
    /// stored it; `values` may also hold one row per particle (the layout before commit f376a57),
    /// of which the rows of `near` are kept. `None` if the lengths fit neither layout or
    /// `near` is not ascending.
    pub fn from_parts(width: usize, near: Vec<usize>, values: Vec<f64>) -> Option<Self> {
        if near.windows(2).any(|w| w[0] >= w[1]) {
            return None;
        }
        let values = if values.len() == width * near.len() {
            values
        } else if values.len().is_multiple_of(width.max(1))
            && near.last().is_none_or(|&i| (i + 1) * width <= values.len())
        {
            gather_rows(&values, width, &near)
        } else {
            return None;
        };
        Some(WallHistory {
            width,
            near,
            values,
        })
    }

    /// Values per particle.
    pub fn width(&self) -> usize {
        self.width
    }

    /// The particles near the wall (ascending indices).
    pub fn near(&self) -> &[usize] {
        &self.near
    }

    /// All rows, in the order of [`Self::near`] (for restart files).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The near particles and their rows (row r is `values[r*width..(r+1)*width]`).
    pub fn parts_mut(&mut self) -> (&[usize], &mut [f64]) {
        (&self.near, &mut self.values)
    }

    /// Makes `near` (ascending indices, from a neighbour build) the near particles: those
    /// that were near before keep their rows, the others start from zero, and the rows of
    /// particles no longer near are dropped.
    pub fn track(&mut self, near: Vec<usize>) {
        debug_assert!(near.windows(2).all(|w| w[0] < w[1]), "near not ascending");
        let w = self.width;
        let mut values = vec![0.0; near.len() * w];
        if w > 0 {
            let mut r_old = 0;
            for (r, &i) in near.iter().enumerate() {
                r_old += self.near[r_old..].partition_point(|&o| o < i);
                if self.near.get(r_old) == Some(&i) {
                    values[r * w..(r + 1) * w]
                        .copy_from_slice(&self.values[r_old * w..(r_old + 1) * w]);
                }
            }
        }
        self.near = near;
        self.values = values;
    }

    /// Follows a re-ordering of the particles, like `Particles::reorder`: new index k holds
    /// old index `order[k]` (also for deletion: `order` lists the kept particles, and the
    /// rows of the others are dropped).
    pub fn reorder(&mut self, order: &[usize]) {
        let covered = self.near.last().map_or(0, |&i| i + 1);
        let mut new_index = vec![usize::MAX; covered];
        for (k, &old) in order.iter().enumerate() {
            if old < covered {
                new_index[old] = k;
            }
        }
        let mut rows: Vec<(usize, usize)> = self
            .near
            .iter()
            .enumerate()
            .filter(|&(_, &i)| new_index[i] != usize::MAX)
            .map(|(r, &i)| (new_index[i], r))
            .collect();
        rows.sort_unstable();
        let kept: Vec<usize> = rows.iter().map(|&(_, r)| r).collect();
        self.values = gather_rows(&self.values, self.width, &kept);
        self.near = rows.into_iter().map(|(k, _)| k).collect();
    }
}

/// `contact_area` of `fix wall/gran` and `fix heat/gran/conduction` (heat conduction;
/// manual fix_wall_gran, fix_heat_gran_conduction).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum ContactArea {
    /// `overlap` (default): from the overlap.
    #[default]
    Overlap,
    /// `projection`: `π R²` (walls), `π max(R_i, R_j)²` (pairs).
    Projection,
    /// `constant A` (m²).
    Constant(f64),
}

impl ContactArea {
    /// Parses `contact_area overlap|projection|constant A` whose keyword is word `i` of
    /// `args`; returns the mode and the number of words it takes (2 or 3).
    pub fn parse(args: Args, i: usize) -> DeckResult<(ContactArea, usize)> {
        let mode = args.choice(
            i + 1,
            "contact area mode",
            &["overlap", "projection", "constant"],
        )?;
        Ok(match mode {
            "overlap" => (ContactArea::Overlap, 2),
            "projection" => (ContactArea::Projection, 2),
            _ => (
                ContactArea::Constant(args.positive_f64(i + 2, "constant contact area (m²)")?),
                3,
            ),
        })
    }
}

/// A parsed `fix ID group wall/gran` line (primitive walls only):
/// `MODEL-PAIRS primitive type T STYLE ARGS [shear DIM VEL] [temperature T0]
/// [contact_area overlap|projection|constant A] [store_force no] MODEL-KEYWORDS`.
#[derive(Clone, Debug, PartialEq)]
pub struct WallGranSpec {
    /// The contact model of the wall (its own, independent of `pair_style`).
    pub model: ModelSpec,
    /// The wall.
    pub wall: PrimitiveWall,
    /// `temperature T0` (K), for heat conduction.
    pub temperature: Option<f64>,
    /// `contact_area` (default overlap).
    pub contact_area: ContactArea,
}

/// The wall styles and how many numbers each takes.
const WALL_STYLES: [(&str, usize); 6] = [
    ("xplane", 1),
    ("yplane", 1),
    ("zplane", 1),
    ("xcylinder", 3),
    ("ycylinder", 3),
    ("zcylinder", 3),
];

/// Words `fix wall/gran` reads between the model pairs and the model keywords.
const WALL_KEYWORDS: [&str; 12] = [
    "primitive",
    "mesh",
    "shear",
    "temperature",
    "contact_area",
    "store_force",
    "store_force_contact",
    "store_force_contact_every",
    "store_force_contact_stress",
    "track_energy",
    "n_meshes",
    "meshes",
];

impl WallGranSpec {
    /// Parses the words after `wall/gran` for a simulation with `ntypes` atom types, in
    /// LIGGGHTS's order: model pairs, wall arguments (any order, `shear` after
    /// `primitive`), model keywords.
    pub fn parse(args: Args, ntypes: usize) -> DeckResult<WallGranSpec> {
        let (mut model, mut i) = ModelSpec::parse_models(args)?;
        if model.cohesion.is_liquid_bridge() {
            let k = args.words[..i]
                .iter()
                .position(|w| w.as_str() == "cohesion")
                .map_or(0, |k| k + 1);
            return Err(args.words[k]
                .error(format!(
                    "cohesion {} can only be used in pair_style gran, not in fix wall/gran",
                    model.cohesion.name()
                ))
                .hint("the manual restricts the liquid-bridge models to particle pairs (LIGGGHTS models walls as dry); use a dry cohesion model or none for the wall"));
        }
        let mut wall: Option<PrimitiveWall> = None;
        let mut shear: Option<(&crate::deck::words::Word, usize, f64)> = None;
        let mut temperature = None;
        let mut contact_area = ContactArea::Overlap;
        while let Some(word) = args.words.get(i) {
            match word.as_str() {
                "primitive" => {
                    let t = args.word(i + 1, "'type' after 'primitive'")?;
                    if t.as_str() != "type" {
                        return Err(t
                            .error(format!("expected 'type' after 'primitive', found '{}'", t.text))
                            .expected("primitive type T xplane|yplane|zplane POS | xcylinder|ycylinder|zcylinder R C1 C2"));
                    }
                    let wall_type = args.count(i + 2, "wall material type")?;
                    let names: Vec<&str> = WALL_STYLES.iter().map(|s| s.0).collect();
                    let style = args.choice(i + 3, "primitive wall style", &names)?;
                    let nargs = WALL_STYLES.iter().find(|s| s.0 == style).unwrap().1;
                    let axis = (style.as_bytes()[0] - b'x') as usize;
                    let shape = if nargs == 1 {
                        WallShape::Plane {
                            axis,
                            position: args.f64(i + 4, "plane position")?,
                        }
                    } else {
                        WallShape::Cylinder {
                            axis,
                            radius: args.positive_f64(i + 4, "cylinder radius")?,
                            c1: args.f64(i + 5, "first axis coordinate")?,
                            c2: args.f64(i + 6, "second axis coordinate")?,
                        }
                    };
                    let wall_type = u32::try_from(wall_type).unwrap_or(u32::MAX);
                    wall = Some(
                        PrimitiveWall::new(shape, wall_type, ntypes)
                            .map_err(|e| args.words[i + 2].error(e))?,
                    );
                    i += 4 + nargs;
                }
                "shear" => {
                    if wall.is_none() {
                        return Err(word.error("'shear' must come after the primitive wall"));
                    }
                    let dim = args.choice(i + 1, "shear dimension", &["x", "y", "z"])?;
                    let dim = (dim.as_bytes()[0] - b'x') as usize;
                    let speed = args.f64(i + 2, "shear velocity")?;
                    shear = Some((word, dim, speed));
                    i += 3;
                }
                "temperature" => {
                    temperature = Some(args.f64(i + 1, "wall temperature")?);
                    i += 2;
                }
                "contact_area" => {
                    let (mode, words) = ContactArea::parse(args, i)?;
                    contact_area = mode;
                    i += words;
                }
                "store_force" | "store_force_contact" | "store_force_contact_stress" => {
                    if args.yes_no(i + 1, &format!("value of '{}'", word.text))? {
                        return Err(Diagnostic::error(format!(
                            "not supported yet: fix wall/gran {} yes",
                            word.text
                        ))
                        .at(word.loc, word.width));
                    }
                    i += 2;
                }
                "mesh" | "n_meshes" | "meshes" | "store_force_contact_every" | "track_energy" => {
                    let what = if word.as_str() == "store_force_contact_every" {
                        "fix wall/gran store_force_contact_every"
                    } else if word.as_str() == "track_energy" {
                        "fix wall/gran track_energy"
                    } else {
                        "fix wall/gran mesh"
                    };
                    return Err(Diagnostic::error(format!("not supported yet: {what}"))
                        .at(word.loc, word.width)
                        .hint("only primitive walls are implemented"));
                }
                _ => break,
            }
        }
        let rest = args.rest(i);
        if let Some(w) = rest
            .words
            .iter()
            .find(|w| WALL_KEYWORDS.contains(&w.as_str()))
        {
            return Err(w
                .error(format!("'{}' must come before the model keywords", w.text))
                .hint(
                    "LIGGGHTS reads fix wall/gran as: model pairs, wall arguments, model keywords",
                ));
        }
        let Some(mut wall) = wall else {
            let (loc, width) = args
                .words
                .get(i)
                .map(|w| (w.loc, w.width))
                .unwrap_or_else(|| args.end_loc());
            return Err(Diagnostic::error(
                "fix wall/gran needs a wall: 'primitive type T STYLE ARGS'",
            )
            .at(loc, width)
            .expected(
                "primitive type T xplane|yplane|zplane POS | xcylinder|ycylinder|zcylinder R C1 C2",
            ));
        };
        if let Some((word, dim, speed)) = shear {
            wall = wall.with_shear(dim, speed).map_err(|e| word.error(e))?;
        }
        model.parse_keywords(rest)?;
        Ok(WallGranSpec {
            model,
            wall,
            temperature,
            contact_area,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::spec::tests::words;
    use crate::contact::spec::{RollingKind, TangentialKind};

    fn parse(line: &str, ntypes: usize) -> DeckResult<WallGranSpec> {
        let (command, w) = words(line);
        WallGranSpec::parse(
            Args {
                command: &command,
                words: &w,
            },
            ntypes,
        )
    }

    #[test]
    fn wall_lines_parse() {
        let s = parse(
            "model hertz tangential history rolling_friction cdt primitive type 1 zplane 0.0 \
             torsionTorque on",
            1,
        )
        .unwrap();
        assert_eq!(s.model.tangential, TangentialKind::History);
        assert_eq!(s.model.rolling, RollingKind::Cdt);
        assert!(s.model.options.torsion_torque);
        assert_eq!(
            s.wall.shape,
            WallShape::Plane {
                axis: 2,
                position: 0.0
            }
        );
        let s = parse(
            "model hertz primitive type 2 ycylinder 0.02 0.001 -0.002 shear x 0.4 temperature 300",
            2,
        )
        .unwrap();
        assert_eq!(s.model.tangential, TangentialKind::Off, "LIGGGHTS default");
        assert_eq!(s.wall.wall_type, 2);
        assert_eq!(s.wall.shear, Some(Shear { dim: 0, speed: 0.4 }));
        assert_eq!(s.temperature, Some(300.0));
    }

    #[test]
    fn wall_line_errors() {
        let e = parse("model hertz primitive type 2 zplane 0.0", 1).unwrap_err();
        assert!(e.message.contains("1 <= type <= 1"), "{}", e.message);
        let e = parse("model hertz limitForce on primitive type 1 zplane 0.0", 1).unwrap_err();
        assert_eq!(e.message, "'primitive' must come before the model keywords");
        let e = parse(
            "model hertz primitive type 1 zplane 0.0 rolling_friction cdt",
            1,
        )
        .unwrap_err();
        assert_eq!(
            e.message,
            "'rolling_friction' must come before the model keywords"
        );
        let e = parse("model hertz primitive type 1 zplane 0.0 shear z 1.0", 1).unwrap_err();
        assert!(e.message.contains("normal to this zplane"), "{}", e.message);
        let e = parse("model hertz", 1).unwrap_err();
        assert!(e.message.contains("needs a wall"), "{}", e.message);
        let e = parse("model hertz mesh n_meshes 1 meshes cad", 1).unwrap_err();
        assert_eq!(e.message, "not supported yet: fix wall/gran mesh");
        let e = parse("model hertz primitive type 1 zplan 0.0", 1).unwrap_err();
        assert!(e.message.contains("did you mean 'zplane'"), "{}", e.message);
    }

    /// Geometry of doc 1.4: exact, since each quantity is one or two IEEE operations on
    /// exactly representable inputs.
    #[test]
    fn plane_and_cylinder_geometry() {
        let w = PrimitiveWall::new(
            WallShape::Plane {
                axis: 2,
                position: 0.5,
            },
            1,
            1,
        )
        .unwrap();
        let (gap, d) = w.resolve(&Vec3::new(3.0, 4.0, 0.75), 0.125);
        assert_eq!(gap, 0.125);
        assert_eq!(d, Vec3::new(0.0, 0.0, -0.25));
        let (gap, d) = w.resolve(&Vec3::new(0.0, 0.0, 0.25), 0.5);
        assert_eq!(gap, -0.25, "two-sided: pushes from below too");
        assert_eq!(d, Vec3::new(0.0, 0.0, 0.25));
        let c = PrimitiveWall::new(
            WallShape::Cylinder {
                axis: 2,
                radius: 2.0,
                c1: 1.0,
                c2: 0.0,
            },
            1,
            1,
        )
        .unwrap();
        // inside, 1.5 from the axis along +x: gap = 2 - 1.5 - 0.25, Δ = +0.5 x
        let (gap, d) = c.resolve(&Vec3::new(2.5, 0.0, 7.0), 0.25);
        assert_eq!(gap, 0.25);
        assert_eq!(d, Vec3::new(0.5, 0.0, 0.0));
        // outside, 3 from the axis along -y: gap = 3 - 2 - 0.5, Δ = +1 y (towards the axis)
        let (gap, d) = c.resolve(&Vec3::new(1.0, -3.0, 0.0), 0.5);
        assert_eq!(gap, 0.5);
        assert_eq!(d, Vec3::new(0.0, 1.0, 0.0));
        assert_eq!(
            c.relation(&Vec3::new(1.0, -3.0, 0.0), 0.5, 0.4),
            WallRelation::Far
        );
        let spin = c.clone().with_shear(0, 2.0).unwrap();
        // ω = 2 e_z, ρ = (1.5, 0, 0): v = ω × ρ = (0, 3, 0)
        assert_eq!(
            spin.velocity_at(&Vec3::new(2.5, 0.0, 0.0)),
            Vec3::new(0.0, 3.0, 0.0)
        );
        let axial = c.with_shear(2, 2.0).unwrap();
        assert_eq!(
            axial.velocity_at(&Vec3::new(2.5, 0.0, 0.0)),
            Vec3::new(0.0, 0.0, 2.0)
        );
    }

    #[test]
    fn history_follows_the_near_particles_and_their_order() {
        let mut h = WallHistory::new(2);
        h.track(vec![1, 3, 4]);
        let (near, values) = h.parts_mut();
        for (r, &i) in near.iter().enumerate() {
            values[2 * r..2 * r + 2].copy_from_slice(&[i as f64, 10.0 + i as f64]);
        }
        // 1 leaves, 3 and 4 stay, 0 comes near
        h.track(vec![0, 3, 4]);
        assert_eq!(h.values(), &[0.0, 0.0, 3.0, 13.0, 4.0, 14.0]);
        // particle 0 deleted, 4 and 3 swap places: new 0 = old 4, new 2 = old 3
        h.reorder(&[4, 2, 3, 1]);
        assert_eq!(h.near(), &[0, 2]);
        assert_eq!(h.values(), &[4.0, 14.0, 3.0, 13.0]);
    }

    #[test]
    fn history_from_a_snapshot_in_either_layout() {
        let rows = WallHistory::from_parts(1, vec![0, 2], vec![5.0, 7.0]).unwrap();
        assert_eq!((rows.near(), rows.values()), (&[0, 2][..], &[5.0, 7.0][..]));
        let per_particle = WallHistory::from_parts(1, vec![0, 2], vec![5.0, 6.0, 7.0, 8.0]);
        assert_eq!(per_particle, Some(rows));
        assert_eq!(
            WallHistory::from_parts(1, vec![0, 5], vec![5.0, 6.0, 7.0]),
            None
        );
        assert_eq!(WallHistory::from_parts(1, vec![2, 0], vec![5.0, 7.0]), None);
        // per particle, none near: no rows
        let none_near = WallHistory::from_parts(2, Vec::new(), vec![1.0; 6]).unwrap();
        assert!(none_near.values().is_empty());
        assert_eq!(WallHistory::from_parts(2, vec![0], vec![1.0; 3]), None);
    }
}
