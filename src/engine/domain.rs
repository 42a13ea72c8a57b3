//! The simulation box and its boundaries (LIGGGHTS `boundary`, `create_box`).

use super::particles::Vec3;

/// One face's boundary condition (boundary.html).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Boundary {
    /// `p`: periodic.
    Periodic,
    /// `f`: fixed; particles leaving it are lost.
    Fixed,
    /// `s`: shrink-wrapped to the particles.
    Shrink,
    /// `m`: shrink-wrapped, but never inside the bound set by `create_box`.
    ShrinkMin,
}

impl Boundary {
    /// The letter LIGGGHTS uses for it (and writes in dump headers).
    pub fn letter(self) -> char {
        match self {
            Boundary::Periodic => 'p',
            Boundary::Fixed => 'f',
            Boundary::Shrink => 's',
            Boundary::ShrinkMin => 'm',
        }
    }

    fn from_letter(c: char) -> Option<Boundary> {
        Some(match c {
            'p' => Boundary::Periodic,
            'f' => Boundary::Fixed,
            's' => Boundary::Shrink,
            'm' => Boundary::ShrinkMin,
            _ => return None,
        })
    }
}

/// Boundary conditions of the three dimensions, lower and upper face each.
pub type Boundaries = [[Boundary; 2]; 3];

/// Parses one `boundary` argument: one letter for both faces or two (lower, upper);
/// `p` must be on both faces or on none.
pub fn parse_boundary(word: &str) -> Result<[Boundary; 2], String> {
    let letters: Vec<char> = word.chars().collect();
    let pair = match letters.as_slice() {
        [a] => [*a, *a],
        [a, b] => [*a, *b],
        _ => return Err(format!("expected one or two of p f s m, found '{word}'")),
    };
    let lo = Boundary::from_letter(pair[0]);
    let hi = Boundary::from_letter(pair[1]);
    match (lo, hi) {
        (Some(lo), Some(hi)) if (lo == Boundary::Periodic) == (hi == Boundary::Periodic) => {
            Ok([lo, hi])
        }
        (Some(_), Some(_)) => Err(format!(
            "'{word}': a periodic boundary must be periodic on both faces"
        )),
        _ => Err(format!("expected one or two of p f s m, found '{word}'")),
    }
}

/// The orthogonal simulation box.
#[derive(Clone, Debug, PartialEq)]
pub struct Domain {
    /// Lower corner (length).
    pub lo: Vec3,
    /// Upper corner (length).
    pub hi: Vec3,
    /// The corners `create_box` set: the minimum extent of `m` boundaries.
    pub initial_lo: Vec3,
    /// See `initial_lo`.
    pub initial_hi: Vec3,
    /// Boundary conditions.
    pub boundary: Boundaries,
}

impl Domain {
    /// A box with these corners and boundaries.
    pub fn new(lo: Vec3, hi: Vec3, boundary: Boundaries) -> Self {
        Domain {
            lo,
            hi,
            initial_lo: lo,
            initial_hi: hi,
            boundary,
        }
    }

    /// Whether dimension d is periodic.
    pub fn periodic(&self, d: usize) -> bool {
        self.boundary[d][0] == Boundary::Periodic
    }

    /// Whether any dimension is periodic.
    pub fn any_periodic(&self) -> bool {
        self.periodic(0) || self.periodic(1) || self.periodic(2)
    }

    /// Whether the box can change during a run: some face is shrink-wrapped (`s` or `m`).
    pub fn can_change(&self) -> bool {
        (self.boundary.iter().flatten())
            .any(|b| matches!(b, Boundary::Shrink | Boundary::ShrinkMin))
    }

    /// Box lengths.
    pub fn lengths(&self) -> Vec3 {
        self.hi - self.lo
    }

    /// Box volume.
    pub fn volume(&self) -> f64 {
        let l = self.lengths();
        l.x * l.y * l.z
    }

    /// The minimum-image separation `a - b`, wrapped across periodic dimensions.
    pub fn minimum_image(&self, mut delta: Vec3) -> Vec3 {
        let l = self.lengths();
        for d in 0..3 {
            if self.periodic(d) {
                let half = 0.5 * l[d];
                if delta[d] > half {
                    delta[d] -= l[d];
                } else if delta[d] < -half {
                    delta[d] += l[d];
                }
            }
        }
        delta
    }

    /// The position `x` of a particle with image counters `image`, unwrapped across periodic
    /// boundaries: `x + image * L` per dimension.
    pub fn unwrap(&self, x: &Vec3, image: &[i32; 3]) -> Vec3 {
        let l = self.lengths();
        Vec3::new(
            x.x + image[0] as f64 * l.x,
            x.y + image[1] as f64 * l.y,
            x.z + image[2] as f64 * l.z,
        )
    }

    /// Wraps a position into the box across periodic dimensions, counting image crossings.
    /// One period at a time (exact for particles that crossed a face); a position many
    /// periods away is first moved by a whole number of periods, and one too far for the
    /// image counters (or not finite) is left where it is.
    pub fn wrap(&self, x: &mut Vec3, image: &mut [i32; 3]) {
        let l = self.lengths();
        for d in 0..3 {
            if !self.periodic(d) || !x[d].is_finite() {
                continue;
            }
            let periods = ((x[d] - self.lo[d]) / l[d]).floor();
            if periods.abs() > 2.0 {
                let shifted = image[d] as f64 + periods;
                if shifted.abs() >= i32::MAX as f64 {
                    continue;
                }
                x[d] -= periods * l[d];
                image[d] = shifted as i32;
            }
            while x[d] >= self.hi[d] {
                x[d] -= l[d];
                image[d] += 1;
            }
            while x[d] < self.lo[d] {
                x[d] += l[d];
                image[d] -= 1;
            }
        }
    }

    /// Whether a position is inside the box in its non-periodic, fixed dimensions (shrink-wrapped
    /// dimensions follow the particles, so nothing is outside them).
    pub fn contains_fixed(&self, x: &Vec3) -> bool {
        (0..3).all(|d| {
            let lo_ok = self.boundary[d][0] != Boundary::Fixed || x[d] >= self.lo[d];
            let hi_ok = self.boundary[d][1] != Boundary::Fixed || x[d] < self.hi[d];
            lo_ok && hi_ok
        })
    }

    /// Shrink-wraps `s` and `m` faces to the extent of the particle centres plus a margin
    /// `small = 1e-4 * (initial box length)` (`m` never inside the initial box), as LIGGGHTS
    /// resets its box at set-up and each reneighbouring (docs/dev/liggghts-behaviour.md
    /// section 10): `lo = min - small`, `hi = max + small`.
    pub fn shrink_wrap(&mut self, positions: &[Vec3]) {
        if positions.is_empty() {
            return;
        }
        for d in 0..3 {
            let small = 1.0e-4 * (self.initial_hi[d] - self.initial_lo[d]);
            let min = positions.iter().map(|x| x[d]).fold(f64::INFINITY, f64::min) - small;
            let max = positions
                .iter()
                .map(|x| x[d])
                .fold(f64::NEG_INFINITY, f64::max)
                + small;
            match self.boundary[d][0] {
                Boundary::Shrink => self.lo[d] = min,
                Boundary::ShrinkMin => self.lo[d] = min.min(self.initial_lo[d]),
                _ => {}
            }
            match self.boundary[d][1] {
                Boundary::Shrink => self.hi[d] = max,
                Boundary::ShrinkMin => self.hi[d] = max.max(self.initial_hi[d]),
                _ => {}
            }
        }
    }

    /// The dump-header code of dimension d: lower and upper letters (`pp`, `ff`, `mm`).
    pub fn boundary_code(&self, d: usize) -> String {
        let [lo, hi] = self.boundary[d];
        format!("{}{}", lo.letter(), hi.letter())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_words_parse_as_the_manual_says() {
        assert_eq!(parse_boundary("p"), Ok([Boundary::Periodic; 2]));
        assert_eq!(
            parse_boundary("fm"),
            Ok([Boundary::Fixed, Boundary::ShrinkMin])
        );
        assert!(parse_boundary("pf").is_err());
        assert!(parse_boundary("x").is_err());
    }

    #[test]
    fn shrink_wrap_adds_liggghts_margin_of_1e_4_initial_lengths() {
        // LIGGGHTS 3.8, box 0..0.1, `boundary m s m`, centres y 0.05/0.07, z 0.05/0.2:
        // dump BOX BOUNDS "0 0.1" / "0.04999 0.07001" / "0 0.20001".
        let mut d = Domain::new(
            Vec3::zeros(),
            Vec3::new(0.1, 0.1, 0.1),
            [
                [Boundary::ShrinkMin; 2],
                [Boundary::Shrink; 2],
                [Boundary::ShrinkMin; 2],
            ],
        );
        d.shrink_wrap(&[Vec3::new(0.05, 0.05, 0.2), Vec3::new(0.06, 0.07, 0.05)]);
        assert_eq!((d.lo.x, d.hi.x), (0.0, 0.1));
        assert_eq!((d.lo.y, d.hi.y), (0.05 - 1e-5, 0.07 + 1e-5));
        assert_eq!((d.lo.z, d.hi.z), (0.0, 0.2 + 1e-5));
    }

    #[test]
    fn periodic_wrap_counts_images_and_minimum_image_is_short() {
        let d = Domain::new(
            Vec3::zeros(),
            Vec3::new(1.0, 1.0, 1.0),
            [
                [Boundary::Periodic; 2],
                [Boundary::Periodic; 2],
                [Boundary::Fixed; 2],
            ],
        );
        let mut x = Vec3::new(1.25, -0.5, 0.5);
        let mut image = [0; 3];
        d.wrap(&mut x, &mut image);
        assert!((x - Vec3::new(0.25, 0.5, 0.5)).norm() < 1e-15);
        assert_eq!(image, [1, -1, 0]);
        let m = d.minimum_image(Vec3::new(0.9, -0.9, 0.9));
        assert!((m - Vec3::new(-0.1, 0.1, 0.9)).norm() < 1e-15);
    }
}
