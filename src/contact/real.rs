//! The numbers the contact formulas are written for: one contact (`f64`) or four at once
//! ([`F4`], one lane per contact).
//!
//! The formulas shared by the scalar models and the kernel's four-contact path
//! ([`super::kernel`]: the relative motion of [`super::surface`], the Hertz coefficients of
//! [`super::normal::hertz`], the shear spring of [`super::tangential::history`]) are
//! generic over [`Real`], so that each is written once. Every lane of an [`F4`] operation
//! is the `f64` operation on that lane (IEEE 754 rounds packed and scalar operations
//! alike), and a branch of the scalar code is a [`Real::select`] of both sides, each
//! computed by the same expression: a contact gets bitwise the same result whichever path
//! evaluates it.

use std::ops::{Add, BitAnd, Div, Mul, Neg, Sub};
use wide::{f64x4, CmpEq, CmpGt, CmpLt};

/// Contacts evaluated together by the kernel's packed path.
pub const LANES: usize = 4;

/// `[f(0), f(1), f(2), f(3)]`, one value per lane, written out (`std::array::from_fn` is
/// not always inlined, and a call per lane undoes the packing).
#[inline(always)]
pub fn per_lane<T>(mut f: impl FnMut(usize) -> T) -> [T; LANES] {
    [f(0), f(1), f(2), f(3)]
}

/// `[f(0), f(1), f(2)]`, one value per vector component, written out.
#[inline(always)]
pub fn per_component<T>(mut f: impl FnMut(usize) -> T) -> [T; 3] {
    [f(0), f(1), f(2)]
}

/// A number, or [`LANES`] numbers operated on lane by lane.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// The result of a comparison (one truth value per lane).
    type Mask: Copy + BitAnd<Output = Self::Mask>;

    /// `x` in every lane.
    fn splat(x: f64) -> Self;
    /// The square root (IEEE 754, correctly rounded).
    fn sqrt(self) -> Self;
    /// `self` to the power `e`, [`f64::powf`] in every lane (so lanes agree bit for bit
    /// with one number).
    fn powf(self, e: f64) -> Self;
    /// The absolute value.
    fn abs(self) -> Self;
    /// `self < other` (false if either is NaN).
    fn lt(self, other: Self) -> Self::Mask;
    /// `self > other` (false if either is NaN).
    fn gt(self, other: Self) -> Self::Mask;
    /// `self != other` (true if either is NaN).
    fn ne(self, other: Self) -> Self::Mask;
    /// `a` where `mask` holds, else `b`.
    fn select(mask: Self::Mask, a: Self, b: Self) -> Self;
    /// `a()` where `mask` holds, else `b()`, for a vector: one contact computes only the
    /// side it takes (a branch), several compute both and select lane by lane.
    fn select3(
        mask: Self::Mask,
        a: impl FnOnce() -> [Self; 3],
        b: impl FnOnce() -> [Self; 3],
    ) -> [Self; 3];
}

impl Real for f64 {
    type Mask = bool;

    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }

    #[inline(always)]
    fn powf(self, e: f64) -> Self {
        f64::powf(self, e)
    }

    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }

    #[inline(always)]
    fn lt(self, other: Self) -> bool {
        self < other
    }

    #[inline(always)]
    fn gt(self, other: Self) -> bool {
        self > other
    }

    #[inline(always)]
    fn ne(self, other: Self) -> bool {
        self != other
    }

    #[inline(always)]
    fn select(mask: bool, a: Self, b: Self) -> Self {
        if mask {
            a
        } else {
            b
        }
    }

    #[inline(always)]
    fn select3(mask: bool, a: impl FnOnce() -> [f64; 3], b: impl FnOnce() -> [f64; 3]) -> [f64; 3] {
        if mask {
            a()
        } else {
            b()
        }
    }
}

/// [`LANES`] doubles, in one AVX register where the build targets AVX (two SSE2 registers
/// otherwise; `wide`'s `f64x4`, which the build's `target-cpu` selects, see
/// `.cargo/config.toml`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct F4(pub f64x4);

/// One truth value per lane of an [`F4`] (all bits set in a lane that holds).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Mask4(f64x4);

impl F4 {
    /// The lanes `f(0), f(1), ...`.
    #[inline(always)]
    pub fn from_fn(f: impl FnMut(usize) -> f64) -> Self {
        F4(f64x4::new(per_lane(f)))
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn lanes(self) -> [f64; LANES] {
        self.0.to_array()
    }
}

impl Mask4 {
    /// The lanes `f(0), f(1), ...`.
    #[inline(always)]
    pub fn from_fn(mut f: impl FnMut(usize) -> bool) -> Self {
        let lane = |b: bool| if b { f64::from_bits(u64::MAX) } else { 0.0 };
        Mask4(f64x4::new(per_lane(|l| lane(f(l)))))
    }

    /// The lanes as an array.
    #[inline(always)]
    pub fn lanes(self) -> [bool; LANES] {
        let bits = self.0.move_mask();
        per_lane(|l| bits & (1 << l) != 0)
    }
}

impl Add for F4 {
    type Output = F4;
    #[inline(always)]
    fn add(self, other: F4) -> F4 {
        F4(self.0 + other.0)
    }
}

impl Sub for F4 {
    type Output = F4;
    #[inline(always)]
    fn sub(self, other: F4) -> F4 {
        F4(self.0 - other.0)
    }
}

impl Mul for F4 {
    type Output = F4;
    #[inline(always)]
    fn mul(self, other: F4) -> F4 {
        F4(self.0 * other.0)
    }
}

impl Div for F4 {
    type Output = F4;
    #[inline(always)]
    fn div(self, other: F4) -> F4 {
        F4(self.0 / other.0)
    }
}

impl Neg for F4 {
    type Output = F4;
    /// The sign bit flipped, as the scalar `-x` (not `0 - x`, which differs for zeros).
    #[inline(always)]
    fn neg(self) -> F4 {
        F4(self.0 ^ f64x4::splat(-0.0))
    }
}

impl BitAnd for Mask4 {
    type Output = Mask4;
    #[inline(always)]
    fn bitand(self, other: Mask4) -> Mask4 {
        Mask4(self.0 & other.0)
    }
}

impl Real for F4 {
    type Mask = Mask4;

    #[inline(always)]
    fn splat(x: f64) -> Self {
        F4(f64x4::splat(x))
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        F4(self.0.sqrt())
    }

    #[inline(always)]
    fn powf(self, e: f64) -> Self {
        let x = self.lanes();
        F4::from_fn(|l| x[l].powf(e))
    }

    #[inline(always)]
    fn abs(self) -> Self {
        F4(self.0.abs())
    }

    #[inline(always)]
    fn lt(self, other: Self) -> Mask4 {
        Mask4(self.0.cmp_lt(other.0))
    }

    #[inline(always)]
    fn gt(self, other: Self) -> Mask4 {
        Mask4(self.0.cmp_gt(other.0))
    }

    /// Not `cmp_eq` (`wide`'s `cmp_ne` is false for NaN lanes with AVX, true with SSE2).
    #[inline(always)]
    fn ne(self, other: Self) -> Mask4 {
        Mask4(!self.0.cmp_eq(other.0))
    }

    #[inline(always)]
    fn select(mask: Mask4, a: Self, b: Self) -> Self {
        F4(mask.0.blend(a.0, b.0))
    }

    /// Only the side every lane takes when they agree (a branch: a dense bed's contacts
    /// all stick, and the sliding side's square root and divisions then leave the
    /// contacts' chain of dependent operations); both sides and a select otherwise.
    #[inline(always)]
    fn select3(mask: Mask4, a: impl FnOnce() -> [F4; 3], b: impl FnOnce() -> [F4; 3]) -> [F4; 3] {
        match mask.0.move_mask() {
            0 => b(),
            0b1111 => a(),
            _ => {
                let (a, b) = (a(), b());
                per_component(|c| F4::select(mask, a[c], b[c]))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every lane operation is the scalar one, bit for bit, including signed zeros, NaN
    /// and infinities (the packed path's results must equal the scalar path's).
    #[test]
    fn lanes_equal_scalar_operations() {
        let (la, lb) = (
            [1.5, -0.0, f64::NAN, 3.0e-300],
            [-2.25, 0.0, 1.0, f64::INFINITY],
        );
        let (a, b) = (F4::from_fn(|l| la[l]), F4::from_fn(|l| lb[l]));
        let bits = |x: F4| x.lanes().map(f64::to_bits);
        let each = |f: fn(f64, f64) -> f64| F4::from_fn(|l| f(la[l], lb[l]));
        assert_eq!(bits(a + b), bits(each(|x, y| x + y)));
        assert_eq!(bits(a - b), bits(each(|x, y| x - y)));
        assert_eq!(bits(a * b), bits(each(|x, y| x * y)));
        assert_eq!(bits(a / b), bits(each(|x, y| x / y)));
        assert_eq!(bits(-a), bits(F4::from_fn(|l| -la[l])));
        assert_eq!(bits(a.sqrt()), bits(F4::from_fn(|l| la[l].sqrt())));
        assert_eq!(bits(a.abs()), bits(F4::from_fn(|l| la[l].abs())));
        assert_eq!(bits(a.powf(0.2)), bits(F4::from_fn(|l| la[l].powf(0.2))));
        assert_eq!(a.lt(b).lanes(), [false, false, false, true]);
        assert_eq!(a.gt(b).lanes(), [true, false, false, false]);
        assert_eq!(a.ne(b).lanes(), [true, false, true, true]);
        let m = Mask4::from_fn(|l| l % 2 == 0);
        let picked = F4::from_fn(|l| [1.5, 0.0, f64::NAN, f64::INFINITY][l]);
        assert_eq!(bits(F4::select(m, a, b)), bits(picked));
        let both = m & Mask4::from_fn(|l| l < 2);
        assert_eq!(both.lanes(), [true, false, false, false]);
    }

    /// `select3` gives each lane its side, whether the lanes agree or not.
    #[test]
    fn select3_gives_each_lane_its_side() {
        let a = || per_component(|c| F4::from_fn(|l| (10 * c + l) as f64));
        let b = || per_component(|c| F4::from_fn(|l| -((10 * c + l) as f64)));
        for bits in 0..16u32 {
            let mask = Mask4::from_fn(|l| bits & (1 << l) != 0);
            let got = F4::select3(mask, a, b);
            for (c, got) in got.iter().enumerate() {
                let want = F4::from_fn(|l| {
                    let x = (10 * c + l) as f64;
                    if bits & (1 << l) != 0 {
                        x
                    } else {
                        -x
                    }
                });
                assert_eq!(got.lanes(), want.lanes(), "mask {bits:04b}, component {c}");
            }
        }
    }
}
