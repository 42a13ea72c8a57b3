//! A bracketing root finder for the monotone equations of the evaporation step.

/// The root of a non-decreasing `f` on [lo, hi] (f(lo) <= 0 <= f(hi) expected; an end is
/// returned when the sign does not change). `f` may be +-infinite (the rate at the boiling
/// point): the Illinois variant of regula falsi where both ends are finite, bisection where
/// one is not. Stops when the bracket is narrower than `rel_tol` times its larger end.
pub fn increasing_root(f: impl Fn(f64) -> f64, lo: f64, hi: f64, rel_tol: f64) -> f64 {
    increasing_root_within(f, lo, hi, rel_tol, 0.0)
}

/// [`increasing_root`] that also stops at the first x with |f(x)| <= `f_tol`: a secant
/// step on a nearly linear f lands on the root long before the far end of the bracket
/// moves, so a residual tolerance saves most of the evaluations.
pub fn increasing_root_within(
    f: impl Fn(f64) -> f64,
    mut lo: f64,
    mut hi: f64,
    rel_tol: f64,
    f_tol: f64,
) -> f64 {
    let mut f_lo = f(lo);
    if f_lo >= 0.0 {
        return lo;
    }
    let mut f_hi = f(hi);
    if f_hi <= 0.0 {
        return hi;
    }
    // Which end moved last (-1 low, +1 high), for Illinois' halving of the stale end.
    let mut last = 0;
    for _ in 0..300 {
        let secant = (lo * f_hi - hi * f_lo) / (f_hi - f_lo);
        let x = if f_lo.is_finite() && f_hi.is_finite() && secant > lo && secant < hi {
            secant
        } else {
            0.5 * (lo + hi)
        };
        let fx = f(x);
        if fx.abs() <= f_tol || fx.is_nan() {
            return x;
        }
        if fx < 0.0 {
            lo = x;
            f_lo = fx;
            if last == -1 {
                f_hi *= 0.5;
            }
            last = -1;
        } else {
            hi = x;
            f_hi = fx;
            if last == 1 {
                f_lo *= 0.5;
            }
            last = 1;
        }
        if hi - lo <= rel_tol * lo.abs().max(hi.abs()) {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_of_smooth_and_infinite_functions() {
        let r = increasing_root(|x| x * x * x - 2.0, 0.0, 2.0, 1e-14);
        assert!((r - 2f64.cbrt()).abs() < 1e-13);
        // Infinite beyond 1 (like a rate at the boiling point): root of 1/(1-x) - 4 at 0.75.
        let g = |x: f64| {
            if x >= 1.0 {
                f64::INFINITY
            } else {
                1.0 / (1.0 - x) - 4.0
            }
        };
        assert!((increasing_root(g, 0.0, 1.0, 1e-14) - 0.75).abs() < 1e-12);
        assert_eq!(increasing_root(|x| x + 1.0, 0.0, 1.0, 1e-12), 0.0);
        assert_eq!(increasing_root(|x| x - 5.0, 0.0, 1.0, 1e-12), 1.0);
    }
}
