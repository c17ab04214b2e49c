//! Elementary functions of the metabolic model, for the argument ranges it uses, in place of
//! libm's general pow and sincos, which were a tenth of the closed-loop step (docs/engine.md,
//! cost per stage). Each agrees with libm to a few ulp (tests/suite/fastmath.rs). glibc's exp is
//! already as cheap as a hand-written one (measured), so it stays.

/// 1 / n! for n = 0..=21.
const INV_FACTORIAL: [f64; 22] = {
    let mut f = [1.0; 22];
    let mut n = 1;
    while n < 22 {
        f[n] = f[n - 1] / n as f64;
        n += 1;
    }
    f
};

/// x^0.6 for x >= 0: Newton's method on y^5 = x^3 from a bit-level first guess (within 7 %),
/// four iterations to full precision (a few ulp). Umberger's activation-maintenance heat
/// takes A^0.6 for every muscle at every step. Outside [1e-60, 1e60] (never reached by
/// activations), libm's powf.
#[inline]
pub fn pow_0_6(x: f64) -> f64 {
    if !(x > 1e-60 && x < 1e60) {
        return if x == 0.0 { 0.0 } else { x.powf(0.6) };
    }
    // log2 of a positive double is roughly linear in its bits: bits(x^0.6) ~ 0.6 bits(x) + 0.4 bits(1)
    // (the bits of a positive double fit an i64, whose conversions are single instructions)
    let one = 1.0f64.to_bits() as i64 as f64;
    let mut y = f64::from_bits((0.6 * x.to_bits() as i64 as f64 + 0.4 * one) as i64 as u64);
    let x3 = x * x * x;
    for _ in 0..4 {
        let y2 = y * y;
        y = 0.8 * y + 0.2 * x3 / (y2 * y2);
    }
    y
}

/// sin(x) and 1 - cos(x) at x = pi/2 u for u in [0, 1], by their Taylor series through x^19
/// and x^20 (remainders below 3e-16 at x = pi/2); the series also gives 1 - cos without
/// cancellation at small u. Bhargava's recruitment takes both for every muscle at every step.
#[inline]
pub fn quarter_turn_sin_versine(u: f64) -> (f64, f64) {
    let x = std::f64::consts::FRAC_PI_2 * u;
    let x2 = x * x;
    // Horner in x^2 from the smallest term up.
    let (mut sin, mut versine) = (0.0, 0.0);
    for k in (0..10).rev() {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        sin = sin * x2 + sign * INV_FACTORIAL[2 * k + 1];
        versine = versine * x2 + sign * INV_FACTORIAL[2 * k + 2];
    }
    (sin * x, versine * x2)
}
