//! Sphere-plane contact: Hunt-Crossley normal force and Simbody's friction model
//! (static, dynamic and viscous friction blended over a transition velocity).

use crate::model::ContactMaterial;

/// Normal force for penetration `depth` (> 0) and penetration rate `rate` (> 0 when
/// sinking), with its partial derivatives with respect to depth and rate.
#[inline]
pub fn hunt_crossley(stiffness: f64, dissipation: f64, depth: f64, rate: f64) -> (f64, f64, f64) {
    if depth <= 0.0 {
        return (0.0, 0.0, 0.0);
    }
    let sq = depth.sqrt();
    let elastic = stiffness * depth * sq;
    let damp = 1.0 + 1.5 * dissipation * rate;
    let f = elastic * damp;
    if f <= 0.0 {
        // The dissipative term cannot pull the foot into the ground.
        return (0.0, 0.0, 0.0);
    }
    (f, 1.5 * stiffness * sq * damp, elastic * 1.5 * dissipation)
}

/// Simbody's friction coefficient as a function of slip speed (>= 0) and its slope.
#[inline]
pub(crate) fn friction_coefficient(m: &ContactMaterial, slip: f64) -> (f64, f64) {
    let vt = m.transition_velocity;
    let x = slip / vt;
    let ms = m.static_friction;
    let md = m.dynamic_friction;
    let stribeck = md + 2.0 * (ms - md) / (1.0 + x * x);
    let dstribeck = -2.0 * (ms - md) * 2.0 * x / ((1.0 + x * x) * (1.0 + x * x)) / vt;
    let (ramp, dramp) = if x < 1.0 { (x, 1.0 / vt) } else { (1.0, 0.0) };
    let mu = ramp * stribeck + m.viscous_friction * x;
    let dmu = dramp * stribeck + ramp * dstribeck + m.viscous_friction / vt;
    (mu, dmu)
}

/// Tangential friction force for tangential velocity `v` and normal force `normal`, and
/// its derivative with respect to `v`.
#[inline]
pub fn friction_force(m: &ContactMaterial, v: f64, normal: f64) -> (f64, f64) {
    let (mu, dmu) = friction_coefficient(m, v.abs());
    (-mu * normal * v.signum(), -dmu * normal)
}

#[cfg(test)]
mod tests {
    use super::*;
    fn mat() -> ContactMaterial {
        ContactMaterial { dissipation: 1.0, static_friction: 0.9, dynamic_friction: 0.6, viscous_friction: 0.0, transition_velocity: 0.1 }
    }
    #[test]
    fn friction_peaks_at_static_at_transition_velocity() {
        let m = mat();
        assert!((friction_coefficient(&m, 0.1).0 - 0.9).abs() < 1e-12);
        assert!(friction_coefficient(&m, 0.0).0.abs() < 1e-12);
        assert!((friction_coefficient(&m, 100.0).0 - 0.6).abs() < 1e-5);
        // slope is consistent with the value
        for &v in &[0.03, 0.2, 0.5] {
            let h = 1e-7;
            let fd = (friction_coefficient(&m, v + h).0 - friction_coefficient(&m, v - h).0) / (2.0 * h);
            assert!((fd - friction_coefficient(&m, v).1).abs() < 1e-5, "slope at {v}");
        }
    }
    #[test]
    fn hunt_crossley_is_hertz_at_rest_and_never_pulls() {
        let (f, dfd, _) = hunt_crossley(5e5, 1.0, 0.01, 0.0);
        assert!((f - 5e5 * 0.001).abs() < 1e-9);
        assert!((dfd - 1.5 * 5e5 * 0.1).abs() < 1e-6);
        assert_eq!(hunt_crossley(5e5, 1.0, 0.01, -2.0).0, 0.0);
        assert_eq!(hunt_crossley(5e5, 1.0, -0.01, 0.0).0, 0.0);
    }
}
