//! The metabolic model's elementary functions against libm, over the ranges it uses and
//! beyond (src/fastmath.rs).

use gaitsim::fastmath::{pow_0_6, quarter_turn_sin_versine};

#[test]
fn pow_and_quarter_turn_match_libm() {
    // A^0.6 and the recruitment's sin / 1 - cos replace libm calls in the step loop; they must
    // agree with libm to a few ulp over every value an activation or excitation can take.
    let mut worst_pow = 0.0f64;
    for k in 0..=20000 {
        let x = 10f64.powf(-8.0 + 9.0 * k as f64 / 20000.0); // 1e-8 .. 10
        worst_pow = worst_pow.max((pow_0_6(x) / x.powf(0.6) - 1.0).abs());
    }
    assert!(worst_pow < 1e-15, "pow_0_6 relative error {worst_pow:e}");
    assert_eq!(pow_0_6(0.0), 0.0);
    assert_eq!(pow_0_6(1.0), 1.0);
    assert!((pow_0_6(1e-100) / 1e-60 - 1.0).abs() < 1e-12); // outside the fast range: powf
    let mut worst_trig = 0.0f64;
    for k in 0..=10000 {
        let u = k as f64 / 10000.0;
        let x = std::f64::consts::FRAC_PI_2 * u;
        let (s, v) = quarter_turn_sin_versine(u);
        worst_trig = worst_trig.max((s - x.sin()).abs()).max((v - 2.0 * (0.5 * x).sin().powi(2)).abs());
    }
    assert!(worst_trig < 1e-15, "sin / versine error {worst_trig:e}");
}

