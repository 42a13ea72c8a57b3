//! The `lattice` command (LIGGGHTS lattice.html): a unit cell with basis atoms, scaled,
//! rotated and shifted into the box, replicated without end. `create_atoms` puts particles on
//! its points; `region ... units lattice` (and others) use its spacings as distance units.
//!
//! Geometry. A lattice point of cell (i, j, k) and basis atom b = (bx, by, bz) (fractions of
//! the cell) has lattice coordinates p = (i + bx, j + by, k + bz) and box position
//!
//! ```text
//!     x = R (s (px a1 + py a2 + pz a3)) + origin ∘ spacing
//! ```
//!
//! where a1, a2, a3 are the cell's edge vectors, s the scale (the lattice constant in
//! distance units: wetdem has only `units si` and `cgs`, never `lj`, where LIGGGHTS would read
//! a reduced density instead), R the rotation whose rows are the normalised `orient x`,
//! `orient y`, `orient z` directions, and `origin ∘ spacing` the component-wise product
//! of the `origin` fractions and the lattice spacings (checked against LIGGGHTS 3.8:
//! `lattice sc 1.0 origin 0.5 0 0 spacing 2 1 1` puts points at integer x, so the shift is
//! 0.5 times the spacing 2, not 0.5 times the cell).
//!
//! Spacings (what LIGGGHTS prints as `Lattice spacing in x,y,z = ...`): with the `spacing`
//! keyword, s times its three values; otherwise the extent (max - min) in x, y and z of the
//! eight corners of the rotated, scaled unit cell (no origin shift).

use crate::deck::args::Args;
use crate::deck::diagnostic::DeckResult;
use crate::deck::suggest::did_you_mean;
use crate::engine::particles::Vec3;
use crate::regions::Region;
use nalgebra::Matrix3;

/// The unit cells LIGGGHTS offers for 3d simulations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LatticeStyle {
    /// No unit cell: only spacings (s in every direction), for distance units.
    None,
    /// Simple cubic: 1 basis atom at the cube's corner.
    Sc,
    /// Body-centred cubic: corner and cube centre.
    Bcc,
    /// Face-centred cubic: corner and the three face centres.
    Fcc,
    /// Hexagonal close-packed: a1 = (1,0,0), a2 = (0,√3,0), a3 = (0,0,√(8/3)), 4 basis atoms.
    Hcp,
    /// Diamond cubic: 8 basis atoms.
    Diamond,
    /// User cell: `a1`, `a2`, `a3` and `basis` keywords.
    Custom,
}

impl LatticeStyle {
    /// The style's name in a deck.
    pub fn name(self) -> &'static str {
        match self {
            LatticeStyle::None => "none",
            LatticeStyle::Sc => "sc",
            LatticeStyle::Bcc => "bcc",
            LatticeStyle::Fcc => "fcc",
            LatticeStyle::Hcp => "hcp",
            LatticeStyle::Diamond => "diamond",
            LatticeStyle::Custom => "custom",
        }
    }
}

/// Lattice styles accepted by `lattice` (the 2d ones only to reject them with a clear message).
const STYLE_NAMES: &[&str] = &[
    "none", "sc", "bcc", "fcc", "hcp", "diamond", "custom", "sq", "sq2", "hex",
];

/// Keywords of the `lattice` command.
const KEYWORDS: &[&str] = &["origin", "orient", "spacing", "a1", "a2", "a3", "basis"];

/// A defined lattice: unit cell, basis, and the map from lattice to box coordinates
/// (see the module documentation for the formulas). Lengths are in distance units.
#[derive(Clone, Debug, PartialEq)]
pub struct Lattice {
    /// The unit cell's style.
    pub style: LatticeStyle,
    /// Scale factor s: the lattice constant in distance units (m in SI).
    pub scale: f64,
    /// Unit-cell edge vectors, in units of the scale.
    pub a1: Vec3,
    /// See `a1`.
    pub a2: Vec3,
    /// See `a1`.
    pub a3: Vec3,
    /// Basis atoms, fractional coordinates of the cell in [0, 1), in creation order.
    pub basis: Vec<Vec3>,
    /// Shift of the lattice, in fractions of the spacing in each box direction, in [0, 1).
    pub origin: Vec3,
    /// The integer lattice directions laid along box x, y and z (`orient`).
    pub orient: [[i64; 3]; 3],
    /// Rows: the `orient` directions, normalised.
    rotation: Matrix3<f64>,
    /// Lattice spacings in box x, y, z (distance units).
    spacing: Vec3,
}

impl Default for Lattice {
    /// LIGGGHTS's lattice before any `lattice` command: `lattice none 1.0`.
    fn default() -> Self {
        Lattice::none(1.0)
    }
}

impl Lattice {
    /// `lattice none SCALE`: no points, spacing SCALE in every direction.
    pub fn none(scale: f64) -> Self {
        Lattice::build(
            LatticeStyle::None,
            scale,
            [Vec3::x(), Vec3::y(), Vec3::z()],
            Vec::new(),
            Vec3::zeros(),
            [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
            None,
        )
    }

    /// Parses the arguments of `lattice STYLE SCALE [origin x y z] [orient dim i j k]
    /// [spacing dx dy dz] [a1|a2|a3 x y z] [basis x y z]` with LIGGGHTS's checks: scale > 0;
    /// origin and basis fractions in [0, 1); orient directions mutually orthogonal and
    /// right-handed; a1..a3 and basis only for `custom`, which needs at least one basis atom;
    /// no keyword for `none`; the 2d styles sq, sq2, hex are refused (wetdem is 3d only).
    pub fn parse(args: Args) -> DeckResult<Lattice> {
        let style_word = args.word(0, "lattice style")?;
        let name = args.choice(0, "lattice style", STYLE_NAMES)?;
        let style = match name {
            "none" => LatticeStyle::None,
            "sc" => LatticeStyle::Sc,
            "bcc" => LatticeStyle::Bcc,
            "fcc" => LatticeStyle::Fcc,
            "hcp" => LatticeStyle::Hcp,
            "diamond" => LatticeStyle::Diamond,
            "custom" => LatticeStyle::Custom,
            two_d => {
                return Err(style_word
                    .error(format!(
                        "lattice style '{two_d}' is for 2d simulations; wetdem is 3d only"
                    ))
                    .hint("use sc, bcc, fcc, hcp, diamond or custom"))
            }
        };
        let scale = args.positive_f64(1, "lattice scale")?;
        let (mut cell, mut basis) = standard_cell(style);
        let mut origin = Vec3::zeros();
        let mut orient = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
        let mut spacing = None;
        let mut custom_basis = Vec::new();
        let mut i = 2;
        while i < args.len() {
            let key = &args.words[i];
            if style == LatticeStyle::None {
                return Err(key
                    .error(format!(
                        "unexpected argument '{}': lattice none takes no keywords",
                        key.text
                    ))
                    .expected("lattice none SCALE"));
            }
            match key.as_str() {
                "origin" => {
                    origin = fractions(&args, i + 1, "origin")?;
                    i += 4;
                }
                "orient" => {
                    let dim = args.choice(i + 1, "orient dimension", &["x", "y", "z"])?;
                    let row = match dim {
                        "x" => 0,
                        "y" => 1,
                        _ => 2,
                    };
                    for (c, value) in orient[row].iter_mut().enumerate() {
                        *value = args.i64(i + 2 + c, &format!("orient {dim} direction"))?;
                    }
                    if orient[row] == [0, 0, 0] {
                        return Err(
                            args.words[i + 2].error(format!("orient {dim} direction is zero"))
                        );
                    }
                    i += 5;
                }
                "spacing" => {
                    let mut s = Vec3::zeros();
                    for c in 0..3 {
                        s[c] = args.positive_f64(i + 1 + c, "lattice spacing")?;
                    }
                    spacing = Some(s);
                    i += 4;
                }
                "a1" | "a2" | "a3" => {
                    only_custom(style, key)?;
                    let which = usize::from(key.as_str().as_bytes()[1] - b'1');
                    let mut v = Vec3::zeros();
                    for c in 0..3 {
                        v[c] = args.f64(i + 1 + c, &format!("{} component", key.text))?;
                    }
                    cell[which] = v;
                    i += 4;
                }
                "basis" => {
                    only_custom(style, key)?;
                    custom_basis.push(fractions(&args, i + 1, "basis")?);
                    i += 4;
                }
                other => {
                    return Err(key
                        .error(format!(
                            "unknown lattice keyword '{other}'{}",
                            did_you_mean(other, KEYWORDS.iter().copied())
                        ))
                        .expected("origin, orient, spacing, a1, a2, a3 or basis"))
                }
            }
        }
        if style == LatticeStyle::Custom {
            if custom_basis.is_empty() {
                return Err(style_word
                    .error("lattice custom has no basis atoms")
                    .hint("add at least one 'basis x y z'"));
            }
            basis = custom_basis;
            if cell[0].dot(&cell[1].cross(&cell[2])) == 0.0 {
                return Err(style_word.error("lattice custom: a1, a2 and a3 lie in one plane"));
            }
        }
        check_orient(&orient).map_err(|m| style_word.error(m))?;
        Ok(Lattice::build(
            style, scale, cell, basis, origin, orient, spacing,
        ))
    }

    fn build(
        style: LatticeStyle,
        scale: f64,
        cell: [Vec3; 3],
        basis: Vec<Vec3>,
        origin: Vec3,
        orient: [[i64; 3]; 3],
        spacing_factors: Option<Vec3>,
    ) -> Lattice {
        let mut rotation = Matrix3::zeros();
        for (r, row) in orient.iter().enumerate() {
            let v = Vec3::new(row[0] as f64, row[1] as f64, row[2] as f64);
            let inv_len = 1.0 / v.norm();
            for c in 0..3 {
                rotation[(r, c)] = v[c] * inv_len;
            }
        }
        let mut lattice = Lattice {
            style,
            scale,
            a1: cell[0],
            a2: cell[1],
            a3: cell[2],
            basis,
            origin,
            orient,
            rotation,
            spacing: Vec3::zeros(),
        };
        lattice.spacing = match spacing_factors {
            Some(f) => f * scale,
            None => {
                let mut lo = Vec3::repeat(f64::INFINITY);
                let mut hi = Vec3::repeat(f64::NEG_INFINITY);
                for corner in 0..8 {
                    let p = Vec3::new(
                        (corner & 1) as f64,
                        ((corner >> 1) & 1) as f64,
                        ((corner >> 2) & 1) as f64,
                    );
                    let x = lattice.unshifted(&p);
                    lo = lo.inf(&x);
                    hi = hi.sup(&x);
                }
                hi - lo
            }
        };
        lattice
    }

    /// Lattice spacings in box x, y, z (distance units): the factors `region ... units
    /// lattice` applies, printed by LIGGGHTS as `Lattice spacing in x,y,z = ...`.
    pub fn spacing(&self) -> Vec3 {
        self.spacing
    }

    /// Whether the lattice has points (every style but `none`; LIGGGHTS's create_atoms
    /// refuses a `none` lattice: "Cannot create atoms with undefined lattice").
    pub fn has_points(&self) -> bool {
        self.style != LatticeStyle::None && !self.basis.is_empty()
    }

    /// R (s (px a1 + py a2 + pz a3)), evaluated term by term in this order.
    fn unshifted(&self, p: &Vec3) -> Vec3 {
        let mut q = Vec3::zeros();
        for c in 0..3 {
            q[c] = self.a1[c] * p.x + self.a2[c] * p.y + self.a3[c] * p.z;
        }
        q *= self.scale;
        let r = &self.rotation;
        Vec3::new(
            r[(0, 0)] * q.x + r[(0, 1)] * q.y + r[(0, 2)] * q.z,
            r[(1, 0)] * q.x + r[(1, 1)] * q.y + r[(1, 2)] * q.z,
            r[(2, 0)] * q.x + r[(2, 1)] * q.y + r[(2, 2)] * q.z,
        )
    }

    /// Box position of lattice coordinates p (cell index plus basis fraction):
    /// x = R (s (px a1 + py a2 + pz a3)) + origin ∘ spacing.
    pub fn to_box(&self, p: &Vec3) -> Vec3 {
        let x = self.unshifted(p);
        Vec3::new(
            x.x + self.origin.x * self.spacing.x,
            x.y + self.origin.y * self.spacing.y,
            x.z + self.origin.z * self.spacing.z,
        )
    }

    /// All lattice points with lo <= x <= hi in every dimension (both faces included), in
    /// the order LIGGGHTS's create_atoms creates them (and so numbers them): cells by
    /// increasing k (the a3 index), then j, then i, and within a cell the basis atoms in
    /// order. That is the loop order over lattice cells, also when `orient` rotates the cell
    /// (checked with `orient x 1 1 0 orient y -1 1 0`). Empty for style `none` or an empty
    /// box.
    pub fn points_in(&self, lo: Vec3, hi: Vec3) -> Vec<Vec3> {
        let mut out = Vec::new();
        if !self.has_points() || !(0..3).all(|d| lo[d] <= hi[d]) {
            return out;
        }
        let Some((cell_lo, cell_hi)) = self.cell_range(&lo, &hi) else {
            return out;
        };
        for k in cell_lo[2]..=cell_hi[2] {
            for j in cell_lo[1]..=cell_hi[1] {
                for i in cell_lo[0]..=cell_hi[0] {
                    for b in &self.basis {
                        let p = Vec3::new(i as f64 + b.x, j as f64 + b.y, k as f64 + b.z);
                        let x = self.to_box(&p);
                        if (0..3).all(|d| lo[d] <= x[d] && x[d] <= hi[d]) {
                            out.push(x);
                        }
                    }
                }
            }
        }
        out
    }

    /// The points `create_atoms TYPE box` (region `None`) or `create_atoms TYPE region ID`
    /// creates in the box [box_lo, box_hi), in creation order. As LIGGGHTS 3.8 does (serial
    /// run, checked for `boundary f f f` and `p p p`): a point belongs to the box when
    /// lo <= x < hi in every dimension (the upper faces are left out: `lattice sc 1` in a box
    /// 0..2 gives 8 atoms, not 27), and must also be inside the region (faces included).
    pub fn create_atoms_points(
        &self,
        box_lo: Vec3,
        box_hi: Vec3,
        region: Option<&dyn Region>,
    ) -> Vec<Vec3> {
        let (mut lo, mut hi) = (box_lo, box_hi);
        if let Some((rlo, rhi)) = region.and_then(|r| r.bounding_box()) {
            // Narrow the loop to the region's bounding box, widened by a few ulps so that a
            // point the region accepts after rounding is never cut off here.
            for d in 0..3 {
                let pad = 1e-12 * (rhi[d] - rlo[d]).abs().max(rlo[d].abs()).max(rhi[d].abs());
                lo[d] = lo[d].max(rlo[d] - pad);
                hi[d] = hi[d].min(rhi[d] + pad);
            }
        }
        self.points_in(lo, hi)
            .into_iter()
            .filter(|x| (0..3).all(|d| box_lo[d] <= x[d] && x[d] < box_hi[d]))
            .filter(|x| region.is_none_or(|r| r.contains(x)))
            .collect()
    }

    /// The inclusive range of cell indices whose points can fall inside [lo, hi]: the
    /// lattice coordinates of the box's corners, floored/ceiled and widened by one cell.
    fn cell_range(&self, lo: &Vec3, hi: &Vec3) -> Option<([i64; 3], [i64; 3])> {
        let mut m = Matrix3::zeros();
        for c in 0..3 {
            m[(c, 0)] = self.a1[c];
            m[(c, 1)] = self.a2[c];
            m[(c, 2)] = self.a3[c];
        }
        let inverse = (self.rotation * m * self.scale).try_inverse()?;
        let shift = self.origin.component_mul(&self.spacing);
        let mut plo = Vec3::repeat(f64::INFINITY);
        let mut phi = Vec3::repeat(f64::NEG_INFINITY);
        for corner in 0..8 {
            let x = Vec3::new(
                if corner & 1 == 0 { lo.x } else { hi.x },
                if corner & 2 == 0 { lo.y } else { hi.y },
                if corner & 4 == 0 { lo.z } else { hi.z },
            );
            let p = inverse * (x - shift);
            plo = plo.inf(&p);
            phi = phi.sup(&p);
        }
        let mut cl = [0i64; 3];
        let mut ch = [0i64; 3];
        for d in 0..3 {
            if !plo[d].is_finite() || !phi[d].is_finite() {
                return None;
            }
            cl[d] = (plo[d].floor() as i64).saturating_sub(1);
            ch[d] = (phi[d].ceil() as i64).saturating_add(1);
        }
        Some((cl, ch))
    }
}

/// Edge vectors and basis of the built-in cells (custom starts from the unit cube).
fn standard_cell(style: LatticeStyle) -> ([Vec3; 3], Vec<Vec3>) {
    let cube = [Vec3::x(), Vec3::y(), Vec3::z()];
    let v = Vec3::new;
    match style {
        LatticeStyle::None | LatticeStyle::Custom => (cube, Vec::new()),
        LatticeStyle::Sc => (cube, vec![v(0.0, 0.0, 0.0)]),
        LatticeStyle::Bcc => (cube, vec![v(0.0, 0.0, 0.0), v(0.5, 0.5, 0.5)]),
        LatticeStyle::Fcc => (
            cube,
            vec![
                v(0.0, 0.0, 0.0),
                v(0.5, 0.5, 0.0),
                v(0.5, 0.0, 0.5),
                v(0.0, 0.5, 0.5),
            ],
        ),
        LatticeStyle::Hcp => (
            [
                Vec3::x(),
                v(0.0, 3.0f64.sqrt(), 0.0),
                v(0.0, 0.0, (8.0f64 / 3.0).sqrt()),
            ],
            vec![
                v(0.0, 0.0, 0.0),
                v(0.5, 0.5, 0.0),
                v(0.5, 5.0 / 6.0, 0.5),
                v(0.0, 1.0 / 3.0, 0.5),
            ],
        ),
        LatticeStyle::Diamond => (
            cube,
            vec![
                v(0.0, 0.0, 0.0),
                v(0.0, 0.5, 0.5),
                v(0.5, 0.0, 0.5),
                v(0.5, 0.5, 0.0),
                v(0.25, 0.25, 0.25),
                v(0.25, 0.75, 0.75),
                v(0.75, 0.25, 0.75),
                v(0.75, 0.75, 0.25),
            ],
        ),
    }
}

/// Three fractions of a unit cell, each in [0, 1), from arguments i..i+3.
fn fractions(args: &Args, i: usize, what: &str) -> DeckResult<Vec3> {
    let mut v = Vec3::zeros();
    for c in 0..3 {
        let value = args.f64(i + c, &format!("{what} fraction"))?;
        if !(0.0..1.0).contains(&value) {
            return Err(args.words[i + c]
                .error(format!("{what} fraction must be in [0, 1), found {value}"))
                .hint("lattice origin and basis are fractions of a unit cell: 0 <= x < 1"));
        }
        v[c] = value;
    }
    Ok(v)
}

fn only_custom(style: LatticeStyle, key: &crate::deck::words::Word) -> DeckResult<()> {
    if style == LatticeStyle::Custom {
        Ok(())
    } else {
        Err(key
            .error(format!(
                "keyword '{}' is only for lattice custom, not lattice {}",
                key.text,
                style.name()
            ))
            .hint("a1, a2, a3 and basis define the cell of 'lattice custom'"))
    }
}

/// LIGGGHTS's orient checks: the three directions mutually orthogonal, (x × y) · z > 0.
fn check_orient(o: &[[i64; 3]; 3]) -> Result<(), String> {
    let dot = |a: [i64; 3], b: [i64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    if dot(o[0], o[1]) != 0 || dot(o[1], o[2]) != 0 || dot(o[0], o[2]) != 0 {
        return Err("lattice orient directions are not mutually orthogonal".into());
    }
    let [x, y, z] = *o;
    let cross = [
        x[1] * y[2] - x[2] * y[1],
        x[2] * y[0] - x[0] * y[2],
        x[0] * y[1] - x[1] * y[0],
    ];
    if dot(cross, z) <= 0 {
        return Err(
            "lattice orient directions are not right-handed: (x × y) must point along z".into(),
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    //! Numbers marked "LIGGGHTS" come from the Debian `liggghts` 3.8.0 binary: a deck with
    //! `atom_style granular`, `boundary f f f`, `units si`, `region box block ...`,
    //! `create_box 1 box`, the `lattice` line, `region R block ...`, `create_atoms 1 region
    //! R` (or `create_atoms 1 box`) and `write_data`; positions are its `%.16e` columns,
    //! listed by atom ID, spacings its `Lattice spacing in x,y,z` line.

    use super::*;
    use crate::regions::testutil::{p, Line, Store};

    /// 1 / 1.4142135623730951 as LIGGGHTS's normalised `orient x 1 1 0` has it (one ulp
    /// below the correctly rounded 1/sqrt(2)); twice it is LIGGGHTS's spacing for that cell.
    const HALF_SQRT_2: f64 = 0.7071067811865475;

    fn lattice(line: &str) -> Lattice {
        let line = Line::new(&format!("lattice {line}"));
        Lattice::parse(line.args()).unwrap_or_else(|e| panic!("{}", e.message))
    }

    fn error(line: &str) -> crate::deck::diagnostic::Diagnostic {
        let line = Line::new(&format!("lattice {line}"));
        Lattice::parse(line.args()).unwrap_err()
    }

    /// What `create_atoms 1 region R` makes with region `region` in the box.
    fn created(lat: &str, box_lo: f64, box_hi: f64, region: &str) -> Vec<Vec3> {
        let mut s = Store::new().with_box([box_lo; 3], [box_hi; 3]);
        let r = s.define(&format!("region R {region}"));
        lattice(lat).create_atoms_points(Vec3::repeat(box_lo), Vec3::repeat(box_hi), Some(r))
    }

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).norm() <= 1e-5 * b.norm().max(1.0)
    }

    #[test]
    fn spacings_match_liggghts() {
        // LIGGGHTS: "Lattice spacing in x,y,z = ..." (printed to 6 digits).
        let cases = [
            ("sc 0.004 origin 0.5 0.5 0.5", p(0.004, 0.004, 0.004)),
            ("fcc 2.0", p(2.0, 2.0, 2.0)),
            ("bcc 0.0025", p(0.0025, 0.0025, 0.0025)),
            ("hcp 1.0", p(1.0, 1.73205, 1.63299)),
            ("diamond 1.0", p(1.0, 1.0, 1.0)),
            (
                "sc 1.0 orient x 1 1 0 orient y -1 1 0 orient z 0 0 1",
                p(2.0 * HALF_SQRT_2, 2.0 * HALF_SQRT_2, 1.0),
            ),
            (
                "fcc 1.5 orient x 1 1 1 orient y -1 1 0 orient z -1 -1 2",
                p(2.59808, 2.12132, 2.44949),
            ),
            (
                "custom 1.0 a1 1.0 0.0 0.0 a2 0.5 1.0 0.0 a3 0.0 0.0 0.5 basis 0 0 0",
                p(1.5, 1.0, 0.5),
            ),
            ("fcc 2 spacing 1 2 3", p(2.0, 4.0, 6.0)),
            ("none 2.0", p(2.0, 2.0, 2.0)),
            (
                "custom 1.3 a1 1.0 0.2 0.0 a2 -0.3 1.0 0.1 a3 0.1 0.0 0.9 basis 0.0 0.0 0.0 \
                 orient x 2 1 0 orient y -1 2 0 orient z 0 0 1",
                p(1.62786, 1.74413, 1.3),
            ),
        ];
        for (line, expected) in cases {
            let got = lattice(line).spacing();
            assert!(close(got, expected), "{line}: {got:?}");
        }
        assert_eq!(lattice("fcc 2.0").spacing(), p(2.0, 2.0, 2.0));
        assert_eq!(Lattice::default().spacing(), p(1.0, 1.0, 1.0));
        assert!(!Lattice::default().has_points());
    }

    #[test]
    fn fcc_points_come_in_liggghts_id_order() {
        // LIGGGHTS: box -1..5, lattice fcc 2.0, region R block 0 2 0 2 0 2 -> 14 atoms with
        // IDs 1..14 at these positions: cells by z, then y, then x; basis atoms in order.
        let expected = [
            (0., 0., 0.),
            (1., 1., 0.),
            (1., 0., 1.),
            (0., 1., 1.),
            (2., 0., 0.),
            (2., 1., 1.),
            (0., 2., 0.),
            (1., 2., 1.),
            (2., 2., 0.),
            (0., 0., 2.),
            (1., 1., 2.),
            (2., 0., 2.),
            (0., 2., 2.),
            (2., 2., 2.),
        ];
        let got = created("fcc 2.0", -1.0, 5.0, "block 0 2 0 2 0 2");
        let expected: Vec<Vec3> = expected.iter().map(|&(x, y, z)| p(x, y, z)).collect();
        assert_eq!(got, expected);
        // The same points, in the same order, from points_in on the block itself.
        assert_eq!(
            lattice("fcc 2.0").points_in(p(0.0, 0.0, 0.0), p(2.0, 2.0, 2.0)),
            expected
        );
    }

    #[test]
    fn sc_block_on_lattice_points_includes_both_faces() {
        // LIGGGHTS: box -1..5, lattice sc 1.0, block 0 2 0 2 0 2 -> 27, IDs by z, y, x.
        let got = created("sc 1.0", -1.0, 5.0, "block 0 2 0 2 0 2");
        assert_eq!(got.len(), 27);
        assert_eq!(got[1], p(1.0, 0.0, 0.0));
        assert_eq!(got[3], p(0.0, 1.0, 0.0));
        assert_eq!(got[9], p(0.0, 0.0, 1.0));
        assert_eq!(got[26], p(2.0, 2.0, 2.0));
    }

    #[test]
    fn exact_boundary_follows_floating_point_positions() {
        // LIGGGHTS: box -1..1, lattice sc 0.1, block 0 0.3 0 0.3 0 0.3 -> 27, not 64: the
        // point 3 * 0.1 = 0.30000000000000004 lies beyond 0.3. Same with fcc 0.1 -> 108.
        let got = created("sc 0.1", -1.0, 1.0, "block 0 0.3 0 0.3 0 0.3");
        assert_eq!(got.len(), 27);
        assert_eq!(got[1], p(0.1, 0.0, 0.0));
        assert_eq!(got[26], p(0.2, 0.2, 0.2));
        let got = created("fcc 0.1", -1.0, 1.0, "block 0 0.3 0 0.3 0 0.3");
        assert_eq!(got.len(), 108);
        assert_eq!(got[106], p(0.25, 0.2, 0.25));
        assert_eq!(got[107], p(0.2, 0.25, 0.25));
        // LIGGGHTS: box -0.01..0.01, bcc 0.0025, block 0 0.005 0 0.005 0 0.005 -> 35 (2 *
        // 0.0025 is exactly 0.005: that face is kept).
        let got = created("bcc 0.0025", -0.01, 0.01, "block 0 0.005 0 0.005 0 0.005");
        assert_eq!(got.len(), 35);
        assert_eq!(
            &got[..4],
            &[
                p(0.0, 0.0, 0.0),
                p(0.00125, 0.00125, 0.00125),
                p(0.0025, 0.0, 0.0),
                p(0.00375, 0.00125, 0.00125)
            ]
        );
        assert_eq!(got[34], p(0.005, 0.005, 0.005));
    }

    #[test]
    fn heat_bed_lattice_with_origin() {
        // LIGGGHTS (shared/regression/heat_bed): box 0..0.016 x 0..0.016 x 0..0.02,
        // lattice sc 0.004 origin 0.5 0.5 0.5, block 0.0 0.016 0.0 0.016 0.0 0.008 -> 32.
        let mut s = Store::new();
        let r = s.define("region bed block 0.0 0.016 0.0 0.016 0.0 0.008");
        let l = lattice("sc 0.004 origin 0.5 0.5 0.5");
        let got = l.create_atoms_points(Vec3::zeros(), p(0.016, 0.016, 0.02), Some(r));
        assert_eq!(got.len(), 32);
        assert_eq!(
            &got[..4],
            &[
                p(0.002, 0.002, 0.002),
                p(0.006, 0.002, 0.002),
                p(0.01, 0.002, 0.002),
                p(0.014, 0.002, 0.002)
            ]
        );
        assert_eq!(got[4], p(0.002, 0.006, 0.002));
        assert_eq!(got[31], p(0.014, 0.014, 0.006));
    }

    #[test]
    fn create_atoms_box_leaves_out_the_upper_faces() {
        // LIGGGHTS: box 0..2 (boundary f f f and p p p alike), sc 1, create_atoms 1 box -> 8.
        let l = lattice("sc 1.0");
        assert_eq!(
            l.create_atoms_points(Vec3::zeros(), Vec3::repeat(2.0), None)
                .len(),
            8
        );
        assert_eq!(l.points_in(Vec3::zeros(), Vec3::repeat(2.0)).len(), 27);
        // LIGGGHTS: box 0..0.01, fcc 0.003 origin 0.1 0.2 0.3, create_atoms 1 box -> 172.
        let l = lattice("fcc 0.003 origin 0.1 0.2 0.3");
        let got = l.create_atoms_points(Vec3::zeros(), Vec3::repeat(0.01), None);
        assert_eq!(got.len(), 172);
        assert_eq!(
            got[0],
            p(0.00030000000000000003, 0.0006000000000000001, 0.0009)
        );
        assert_eq!(got[1], p(0.0018, 0.0021000000000000003, 0.0009));
    }

    #[test]
    fn oriented_lattices_keep_the_loop_order_over_cells() {
        // LIGGGHTS: box -3..3, lattice sc 1.0 origin 0.25 0 0 orient x 1 1 0 orient y -1 1 0
        // orient z 0 0 1, block 0 2 0 2 0 1 -> 10 atoms; the first 5 (z = 0) are the cells
        // (i, j) = (0,0), (-1,1), (0,1), (1,1), (0,2): by j, then i, as for any lattice.
        let got = created(
            "sc 1.0 origin 0.25 0 0 orient x 1 1 0 orient y -1 1 0 orient z 0 0 1",
            -3.0,
            3.0,
            "block 0 2 0 2 0 1",
        );
        let expected = [
            p(0.35355339059327373, 0.0, 0.0),
            p(0.35355339059327373, 2.0 * HALF_SQRT_2, 0.0),
            p(1.0606601717798212, 0.7071067811865475, 0.0),
            p(1.7677669529663687, 0.0, 0.0),
            p(1.7677669529663687, 2.0 * HALF_SQRT_2, 0.0),
        ];
        assert_eq!(got.len(), 10);
        assert_eq!(&got[..5], &expected);
        assert_eq!(got[5], p(0.35355339059327373, 0.0, 1.0));
        // LIGGGHTS: box -5..5, a non-orthogonal custom cell, rotated and shifted, block
        // -2 2 -2 2 -2 2 -> 62 atoms; the first three, bit for bit.
        let got = created(
            "custom 1.3 a1 1.0 0.2 0.0 a2 -0.3 1.0 0.1 a3 0.1 0.0 0.9 basis 0.0 0.0 0.0 \
             basis 0.5 0.25 0.75 orient x 2 1 0 orient y -1 2 0 orient z 0 0 1 origin 0.3 0.6 0.9",
            -5.0,
            5.0,
            "block -2 2 -2 2 -2 2",
        );
        assert_eq!(got.len(), 62);
        assert_eq!(
            &got[..3],
            &[
                p(-0.819742520551423, -0.988342046054907, -1.6899999999999997),
                p(
                    0.45928836257845673,
                    -1.3371686505448743,
                    -1.6899999999999997
                ),
                p(1.738319245708336, -1.6859952550348412, -1.6899999999999997),
            ]
        );
    }

    #[test]
    fn hcp_and_diamond_basis_order() {
        // LIGGGHTS: box -1..4, hcp 1.0, block 0 3 0 3 0 3 -> 50 atoms, the first 4 being the
        // basis of cell (0,0,0); diamond 1.0, block 0 2 0 2 0 2 -> 95 atoms.
        let got = created("hcp 1.0", -1.0, 4.0, "block 0 3 0 3 0 3");
        assert_eq!(got.len(), 50);
        let expected = [
            p(0.0, 0.0, 0.0),
            p(0.5, 0.8660254037844386, 0.0),
            p(0.5, 1.4433756729740643, 0.816496580927726),
            p(0.0, 0.5773502691896257, 0.816496580927726),
            p(1.0, 0.0, 0.0),
        ];
        for (g, e) in got.iter().zip(&expected) {
            assert!((g - e).norm() < 1e-15, "{g:?} {e:?}");
        }
        let got = created("diamond 1.0", -1.0, 4.0, "block 0 2 0 2 0 2");
        assert_eq!(got.len(), 95);
        assert_eq!(got[4], p(0.25, 0.25, 0.25));
        assert_eq!(got[7], p(0.75, 0.75, 0.25));
        assert_eq!(got[8], p(1.0, 0.0, 0.0));
        // LIGGGHTS: custom 1.0 a1 1 0 0 a2 0.5 1 0 a3 0 0 0.5 basis 0 0 0 basis 0.5 0.5 0.5
        // (the manual's example), block 0 2 0 2 0 1 -> 32.
        let got = created(
            "custom 1.0 a1 1.0 0.0 0.0 a2 0.5 1.0 0.0 a3 0.0 0.0 0.5 basis 0.0 0.0 0.0 basis 0.5 0.5 0.5",
            -1.0,
            4.0,
            "block 0 2 0 2 0 1",
        );
        assert_eq!(got.len(), 32);
    }

    #[test]
    fn points_in_an_empty_box_or_of_lattice_none() {
        assert!(lattice("sc 1")
            .points_in(p(1.0, 0.0, 0.0), p(0.0, 1.0, 1.0))
            .is_empty());
        assert!(lattice("none 1")
            .points_in(Vec3::zeros(), Vec3::repeat(3.0))
            .is_empty());
        assert_eq!(
            lattice("sc 1").points_in(Vec3::repeat(0.5), Vec3::repeat(0.5)),
            Vec::<Vec3>::new()
        );
        assert_eq!(
            lattice("sc 1").points_in(Vec3::repeat(1.0), Vec3::repeat(1.0)),
            vec![p(1.0, 1.0, 1.0)]
        );
    }

    #[test]
    fn errors_are_located_and_explained() {
        let e = error("sq 1.0");
        assert!(e.message.contains("2d"), "{}", e.message);
        assert_eq!(e.loc.unwrap().col, 9);
        let e = error("fc 1.0");
        assert!(e.message.contains("did you mean 'fcc'"), "{}", e.message);
        let e = error("sc -1.0");
        assert!(e.message.contains("must be positive"));
        let e = error("sc");
        assert!(e.message.starts_with("missing lattice scale"));
        let e = error("sc 1.0 origin 1.0 0 0");
        assert!(e.message.contains("[0, 1)"));
        assert_eq!(e.loc.unwrap().col, 23);
        let e = error("sc 1.0 orient x 1 1 0");
        assert!(e.message.contains("orthogonal"));
        let e = error("sc 1.0 orient x 0 1 0 orient y 1 0 0");
        assert!(e.message.contains("right-handed"));
        let e = error("none 1.0 origin 0 0 0");
        assert!(e.message.contains("no keywords"));
        let e = error("custom 1.0");
        assert!(e.message.contains("no basis atoms"));
        let e = error("fcc 1.0 basis 0 0 0");
        assert!(e.message.contains("only for lattice custom"));
        let e = error("fcc 1.0 orgin 0 0 0");
        assert!(e.message.contains("did you mean 'origin'"), "{}", e.message);
        let e = error("fcc 1.0 spacing 1 0 1");
        assert!(e.message.contains("must be positive"));
        let e = error("custom 1.0 a1 1 0 0 a2 0 1 0 a3 1 1 0 basis 0 0 0");
        assert!(e.message.contains("one plane"));
        let e = error("fcc 1.0 orient x 1 0");
        assert!(e.message.starts_with("missing orient x direction"));
    }
}
