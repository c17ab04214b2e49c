//! Position stage: segment poses, velocities and Jacobians, then muscle path lengths,
//! lengthening speeds and exact moment arms. Reads q, u; writes `seg`, `mtu_*`, `dl_dq`.

use super::{perp, SegmentKin, State};
use crate::model::{rot, Mobilizer, Model, PathPoint, PathPointKind, VecN};
use nalgebra::{Matrix2, Vector2};

/// Tolerance of OpenSim's ConditionalPathPoint range test (ConditionalPathPoint.cpp).
pub(crate) const CONDITIONAL_SLACK: f64 = 1e-5;

/// Stage 1: poses, velocities, Jacobians and bias accelerations of all segments.
/// Each segment is written in place, next to its parent (parents come first).
pub fn kinematics(model: &Model, st: &mut State) {
    let ground = SegmentKin { rot: Matrix2::identity(), ..Default::default() };
    for (si, s) in model.segments.iter().enumerate() {
        let (done, rest) = st.seg.split_at_mut(si);
        let kin = &mut rest[0];
        match &s.mobilizer {
            Mobilizer::Planar { rotation, tx, ty } => {
                kin.origin = Vector2::new(st.q[*tx], st.q[*ty]);
                kin.angle = st.q[*rotation];
                kin.rot = rot(st.q[*rotation]);
                kin.vel = Vector2::new(st.u[*tx], st.u[*ty]);
                kin.omega = st.u[*rotation];
                kin.bias = Vector2::zeros();
                kin.jx = VecN::zeros();
                kin.jy = VecN::zeros();
                kin.jt = VecN::zeros();
                kin.jx[*tx] = 1.0;
                kin.jy[*ty] = 1.0;
                kin.jt[*rotation] = 1.0;
            }
            Mobilizer::Revolute { coordinate, offset, frame_angle, frame_rot, translation_x, translation_y, child_offset } => {
                let p = match s.parent {
                    Some(pi) => &done[pi],
                    None => &ground,
                };
                let (c, qc, uc) = (*coordinate, st.q[*coordinate], st.u[*coordinate]);
                // the joint centre may translate along splines of the coordinate (OpenSim's CustomJoint knee)
                let (tx, tx1, tx2) = translation_x.as_ref().map(|sp| sp.eval(qc)).unwrap_or((0.0, 0.0, 0.0));
                let (ty, ty1, ty2) = translation_y.as_ref().map(|sp| sp.eval(qc)).unwrap_or((0.0, 0.0, 0.0));
                let rf = *frame_rot;
                let ws = p.rot * (offset + rf * Vector2::new(tx, ty));
                let ws1 = p.rot * (rf * Vector2::new(tx1, ty1));
                let ws2 = p.rot * (rf * Vector2::new(tx2, ty2));
                let pws = perp(ws);
                let vj = p.vel + p.omega * pws + ws1 * uc;
                let bj = p.bias - p.omega * p.omega * ws + 2.0 * p.omega * perp(ws1) * uc + ws2 * uc * uc;
                let angle = p.angle + frame_angle + qc;
                let omega = p.omega + uc;
                let r = rot(angle);
                let rc = -(r * child_offset);
                let prc = perp(rc);
                kin.jt = p.jt;
                kin.jt[c] += 1.0;
                kin.jx = p.jx + p.jt * pws.x;
                kin.jy = p.jy + p.jt * pws.y;
                kin.jx[c] += ws1.x;
                kin.jy[c] += ws1.y;
                kin.jx += kin.jt * prc.x;
                kin.jy += kin.jt * prc.y;
                kin.origin = p.origin + ws + rc;
                kin.angle = angle;
                kin.rot = r;
                kin.vel = vj + omega * prc;
                kin.omega = omega;
                kin.bias = bj - omega * omega * rc;
            }
        }
    }
}

/// World position of a path point, and the extra velocity/Jacobian of a moving point.
#[inline]
pub(crate) fn path_point(st: &State, p: &PathPoint) -> (Vector2<f64>, Option<(usize, Vector2<f64>)>) {
    let k = &st.seg[p.segment];
    match &p.kind {
        PathPointKind::Moving { coordinate, x, y, range } => {
            // OpenSim's MovingPathPoint: the location follows the coordinate clamped to its
            // range, while its derivative (which carries the muscle's generalized force) is
            // the spline's slope at the unclamped value (docs/models.md).
            let qc = st.q[*coordinate];
            let ql = qc.clamp(range[0], range[1]);
            let ((vx, mut dx, _), (vy, mut dy, _)) = (x.eval(ql), y.eval(ql));
            if ql != qc {
                dx = x.eval(qc).1;
                dy = y.eval(qc).1;
            }
            let rf = p.frame_rot;
            let local = p.frame_origin + rf * Vector2::new(vx, vy);
            let dlocal = k.rot * (rf * Vector2::new(dx, dy));
            (k.point(&local), Some((*coordinate, dlocal)))
        }
        _ => (k.point(&p.pos), None),
    }
}

#[inline]
pub(crate) fn point_active(st: &State, p: &PathPoint) -> bool {
    match &p.kind {
        PathPointKind::Conditional { coordinate, range } => {
            // OpenSim's ConditionalPathPoint::isActive allows 1e-5 beyond the range.
            let q = st.q[*coordinate];
            q >= range[0] - CONDITIONAL_SLACK && q <= range[1] + CONDITIONAL_SLACK
        }
        _ => true,
    }
}

/// A path point's motion under a coordinate: (coordinate, d position / d coordinate).
pub(crate) type PointMotion = Option<(usize, Vector2<f64>)>;

/// Stage 2: musculotendon lengths, lengthening speeds and dl/dq from the path geometry.
/// dl/dq is exact (sum over segments of the unit vector times the relative point
/// Jacobian), so moment arms need no finite differences.
pub fn muscle_geometry(model: &Model, st: &mut State) {
    for (mi, m) in model.muscles.iter().enumerate() {
        let mut length = 0.0;
        let mut dl = VecN::zeros();
        let mut prev: Option<(&PathPoint, Vector2<f64>, PointMotion)> = None;
        for p in &m.path {
            if !point_active(st, p) {
                continue;
            }
            let (pos, moving) = path_point(st, p);
            if let Some((a, ppos, pmoving)) = prev {
                let d = pos - ppos;
                let dz = p.z - a.z;
                let len = (d.norm_squared() + dz * dz).sqrt();
                if len > 1e-12 {
                    // d len / d q = (d_xy / len) . d(d_xy)/dq, since dz is constant.
                    let e = d * (1.0 / len);
                    length += len;
                    // Two points on one segment keep their distance under every coordinate
                    // except through moving points (handled below).
                    if a.segment != p.segment {
                        add_relative_jacobian(&st.seg[a.segment], &st.seg[p.segment], &ppos, &pos, &e, &m.crossed, &mut dl);
                    }
                    if let Some((c, v)) = moving {
                        dl[c] += e.dot(&v);
                    }
                    if let Some((c, v)) = pmoving {
                        dl[c] -= e.dot(&v);
                    }
                }
            }
            prev = Some((p, pos, moving));
        }
        let mut speed = 0.0;
        for &j in &m.crossed {
            speed += dl[j] * st.u[j];
        }
        st.mtu_length[mi] = length;
        st.mtu_speed[mi] = speed;
        st.dl_dq[mi] = dl;
    }
}

/// dl[j] += e . (J_b - J_a)_j over the crossed coordinates, for the path segment from `pa`
/// on segment `ka` to `pb` on `kb` (world points) with unit direction `e`.
#[inline]
fn add_relative_jacobian(ka: &SegmentKin, kb: &SegmentKin, pa: &Vector2<f64>, pb: &Vector2<f64>, e: &Vector2<f64>,
    crossed: &[usize], dl: &mut VecN) {
    let (ra, rb) = (pa - ka.origin, pb - kb.origin);
    for &j in crossed {
        dl[j] += e.dot(&(kb.offset_jacobian(&rb, j) - ka.offset_jacobian(&ra, j)));
    }
}
