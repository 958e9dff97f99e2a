//! Muscle paths over OpenSim's WrapCylinder, as OpenSim 4.6 computes them.
//!
//! Matching OpenSim means following its algorithm, not the exact geodesic:
//! `wrap_line` is WrapCylinder::wrapLine (tangent-point candidates from each
//! end, the quadrant's choice among them, the slide along the cylinder that
//! puts both in the plane of the ends and the apex, the "beyond the length"
//! test), `spiral` its _make_spiral_path (a helix of length sqrt((r theta)^2 +
//! axial^2); with more than one wrap on the path OpenSim also slides the
//! tangent points until the helix meets the straight lines within 0.1 degree,
//! with visualization off and a single wrap it does not), and `apply` is
//! GeometryPath::applyWrapObjects (each wrap over the segments of its range,
//! the first intersecting segment or else the one lengthened least, up to 8
//! passes with several wraps, the swap of the first two after an inside
//! point). The tangent points then ride on the cylinder's body, as OpenSim's
//! PathWrapPoints do, which is how its MomentArmSolver applies the tension.
//!
//! With several wraps OpenSim 4.6 takes the helix point of the slide by turning
//! the current r1 about the axis, so r2 is checked against a point from r1 as
//! already slid in the same round; its lengths use the tangent points' ground
//! positions cached in the first pass, and its moment arms apply the tension
//! where the tangent points now are, along those cached directions (see
//! `muscles::element_length`). Both one surface and two (Rajagopal's and
//! Lai-Uhlrich's gastrocnemii) are exact against OpenSim 4.6: 5e-11 m on lengths,
//! 5e-12 m on moment arms at 100 postures, both legs (`tests/opensim_legs.rs`).

use crate::model::{Element, Model, PathWrap, WrapCylinder};
use nalgebra::{Isometry3, Point3, Rotation3, Vector3};

use super::muscles::CurrentPoint;

/// OpenSim's WrapObject::WrapAction.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum Action {
    NoWrap,
    InsideRadius,
    Wrapped,
    MandatoryWrap,
}

/// A wrap found on one segment, in the cylinder's frame.
struct Wrap {
    r1: Vector3<f64>,
    r2: Vector3<f64>,
    length: f64,
}

const DN: Vector3<f64> = Vector3::new(0.0, 0.0, 1.0);
const P0: Vector3<f64> = Vector3::new(0.0, 0.0, -1.0);
const MAX_ITERATIONS: usize = 100;
const TANGENCY_THRESHOLD: f64 = 0.1 * std::f64::consts::PI / 180.0;
/// applyWrapObjects stops its passes when the path length changes less than this, m.
const PASS_TOLERANCE_M: f64 = 0.0005;

fn dsign(x: f64) -> i8 {
    if x >= 0.0 {
        1
    } else {
        -1
    }
}

/// `v / |v|` and `|v|`; zero for a zero vector.
fn normalize_or_zero(v: &Vector3<f64>) -> (Vector3<f64>, f64) {
    let n = v.norm();
    if n > 0.0 {
        (v / n, n)
    } else {
        (Vector3::zeros(), 0.0)
    }
}

/// The point of the line through `line_pt` along `line` closest to `pt` (WrapMath::GetClosestPointOnLineToPoint).
fn closest_on_line(pt: &Vector3<f64>, line_pt: &Vector3<f64>, line: &Vector3<f64>) -> Vector3<f64> {
    let (v1, mag) = normalize_or_zero(&(pt - line_pt));
    let (v2, _) = normalize_or_zero(line);
    line_pt + v2 * (v1.dot(&v2) * mag)
}

fn distance_squared_to_axis(p: &Vector3<f64>) -> f64 {
    (p - closest_on_line(p, &P0, &DN)).norm_squared()
}

/// Closest points of lines p1p2 and p3p4, and the parameter of the first along p1p2
/// (WrapMath::IntersectLines); None for parallel lines.
fn intersect_lines(p1: &Vector3<f64>, p2: &Vector3<f64>, p3: &Vector3<f64>, p4: &Vector3<f64>) -> Option<(Vector3<f64>, f64, Vector3<f64>)> {
    let (v1, mag1) = normalize_or_zero(&(p2 - p1));
    let (v2, _) = normalize_or_zero(&(p4 - p3));
    let cross = v1.cross(&v2);
    let denom = cross.norm_squared();
    if denom.abs() <= 1e-7 {
        return None;
    }
    let w = p3 - p1;
    let det = |b: &Vector3<f64>| w.dot(&b.cross(&cross));
    let t = det(&v1) / denom;
    let s = det(&v2) / denom;
    Some((p1 + v1 * s, s / mag1, p3 + v2 * t))
}

/// Where segment pt1-pt2 meets the plane n.x + d = 0 (WrapMath::IntersectLineSegPlane).
fn intersect_segment_plane(pt1: &Vector3<f64>, pt2: &Vector3<f64>, n: &Vector3<f64>, d: f64) -> Option<Vector3<f64>> {
    const LINE_EPSILON: f64 = 0.00001;
    let v = pt2 - pt1;
    let dot = v.dot(n);
    if dot.abs() < LINE_EPSILON {
        return None;
    }
    let t = (-d - n.dot(pt1)) / dot;
    if !(-LINE_EPSILON..=1.0 + LINE_EPSILON).contains(&t) {
        return None;
    }
    Some(pt1 + v * t)
}

/// The two tangent points from `p` to the cylinder of `radius`, and p's foot on the axis and distance from it.
fn tangent_candidates(p: &Vector3<f64>, radius: f64) -> (Vector3<f64>, Vector3<f64>, Vector3<f64>, f64) {
    let foot = closest_on_line(p, &P0, &DN);
    let (vv, dist_axis) = normalize_or_zero(&(p - foot));
    let along = radius * (radius / dist_axis);
    let pp = foot + vv * along;
    let across = (radius * radius - along * along).sqrt();
    let uu = DN.cross(&vv);
    (pp + uu * across, pp - uu * across, foot, dist_axis)
}

fn angle_between(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    (a.dot(b) / (a.norm() * b.norm())).acos()
}

/// WrapCylinder::wrapLine for the segment p1-p2 given in the cylinder's frame.
fn wrap_line(c: &WrapCylinder, p1: &Vector3<f64>, p2: &Vector3<f64>, single: bool) -> (Action, Option<Wrap>) {
    let radius = c.radius_m;
    let r_squared = radius * radius;
    if distance_squared_to_axis(p1) < r_squared || distance_squared_to_axis(p2) < r_squared {
        return (Action::InsideRadius, None);
    }
    let half = 0.5 * c.length_m;
    let (near12, t12, near00) = match intersect_lines(p1, p2, &Vector3::new(0.0, 0.0, -half), &Vector3::new(0.0, 0.0, half)) {
        Some(x) => x,
        None => (Vector3::repeat(f64::NAN), f64::NAN, Vector3::repeat(f64::NAN)),
    };
    let crosses = (near12 - near00).norm_squared() < r_squared && t12 > 0.0 && t12 < 1.0;
    let mut code = Action::Wrapped;
    if c.quadrant.is_none() {
        if !crosses {
            return (Action::NoWrap, None);
        }
        code = Action::MandatoryWrap;
    }
    let (r1a, r1b, p11, p11_dist) = tangent_candidates(p1, radius);
    let (r2a, r2b, p22, p22_dist) = tangent_candidates(p2, radius);
    let (mut r1, mut r2);
    let mut far_side_wrap = false;
    let mut long_wrap = false;
    if let Some((axis, sign)) = c.quadrant {
        let on = |v: &Vector3<f64>| dsign(v[axis]) == sign;
        if on(p1) || on(p2) {
            if crosses {
                code = Action::MandatoryWrap;
            } else if dsign(p1[axis]) != dsign(p2[axis]) && !on(&near12) {
                code = Action::Wrapped;
            } else {
                return (Action::NoWrap, None);
            }
        }
        let alpha = angle_between(&(r1a - p11), &(r2b - p22));
        let beta = angle_between(&(r1b - p11), &(r2a - p22));
        // OpenSim tests `alpha > beta`; a NaN takes its else branch.
        let a_longer = alpha > beta;
        // Which candidates lie on the active side; when r1's do not decide, r2's do.
        let (first_a, far) = match (on(&r1a), on(&r1b)) {
            (true, true) | (false, false) if on(&r2a) => (false, !a_longer),
            (true, true) => (true, a_longer),
            (true, false) => (true, a_longer),
            (false, true) => (false, !a_longer),
            (false, false) if on(&r2b) => (true, a_longer),
            (false, false) => (a_longer, true),
        };
        (r1, r2) = if first_a { (r1a, r2b) } else { (r1b, r2a) };
        far_side_wrap = far;
        let sum_musc = (r1 - p1) + (r2 - p2);
        let sum_r = (r1 - p11) + (r2 - p22);
        long_wrap = sum_r.dot(&sum_musc) < 0.0;
    } else {
        let n = |v: Vector3<f64>| normalize_or_zero(&v).0;
        let (r1am, r1bm, r2am, r2bm) = (n(r1a - p11), n(r1b - p11), n(r2a - p22), n(r2b - p22));
        let (dot1, dot2, dot3, dot4) = (r1am.dot(&r2am), r1am.dot(&r2bm), r1bm.dot(&r2am), r1bm.dot(&r2bm));
        (r1, r2) = if dot1 > dot2 && dot1 > dot3 && dot1 > dot4 {
            (r1a, r2a)
        } else if dot2 > dot3 && dot2 > dot4 {
            (r1a, r2b)
        } else if dot3 > dot4 {
            (r1b, r2a)
        } else {
            (r1b, r2b)
        };
    }
    // The apex: the cylinder's edge facing the segment (or away, for a far-side wrap).
    let t = p11_dist / (p11_dist + p22_dist);
    let mpt = p1 + (p2 - p1) * t;
    let axispt = closest_on_line(&mpt, &P0, &DN);
    let l1 = normalize_or_zero(&(p1 - axispt)).0;
    let l2 = normalize_or_zero(&(p2 - axispt)).0;
    let normal = normalize_or_zero(&normalize_or_zero(&l1.cross(&l2)).0).0;
    let apex1 = axispt + normalize_or_zero(&DN.cross(&normal)).0 * radius;
    let apex2 = axispt + normalize_or_zero(&normal.cross(&DN)).0 * radius;
    let (d1, d2) = ((mpt - apex1).norm_squared(), (mpt - apex2).norm_squared());
    let apex = if (d1 < d2) != far_side_wrap { apex1 } else { apex2 };
    // Slide r1 and r2 along the cylinder into the plane of p1, p2 and the apex.
    let uu = normalize_or_zero(&(p1 - apex)).0;
    let vv = normalize_or_zero(&(p2 - apex)).0;
    let plane = normalize_or_zero(&uu.cross(&vv)).0;
    let d = -p1.dot(&plane);
    if let Some(r1p) = intersect_segment_plane(&(r1 - DN * 10.0), &(r1 + DN * 10.0), &plane, d) {
        let foot = closest_on_line(&r1p, &p11, &p22);
        if (foot - p22).norm_squared() < (p11 - p22).norm_squared() {
            r1 = r1p;
        }
    }
    if let Some(r2p) = intersect_segment_plane(&(r2 - DN * 10.0), &(r2 + DN * 10.0), &plane, d) {
        let foot = closest_on_line(&r2p, &p11, &p22);
        if (foot - p11).norm_squared() < (p22 - p11).norm_squared() {
            r2 = r2p;
        }
    }
    let beyond = |z: f64| !(-half..=half).contains(&z);
    if beyond(r1.z) && beyond(r2.z) {
        return (Action::NoWrap, None);
    }
    let length = spiral(radius, p1, p2, long_wrap, single, &mut r1, &mut r2);
    (code, Some(Wrap { r1, r2, length }))
}

/// WrapCylinder::_make_spiral_path: the helix length from r1 to r2, sliding them
/// towards tangency first unless the path has a single wrap.
fn spiral(radius: f64, p1: &Vector3<f64>, p2: &Vector3<f64>, long_wrap: bool, single: bool, r1: &mut Vector3<f64>, r2: &mut Vector3<f64>) -> f64 {
    if single {
        let r1a = closest_on_line(r1, &P0, &DN);
        let r2a = closest_on_line(r2, &P0, &DN);
        let mut theta = angle_between(&((*r1 - r1a) / radius), &((*r2 - r2a) / radius));
        if long_wrap {
            theta = 2.0 * std::f64::consts::PI - theta;
        }
        let x = radius * theta;
        return (x * x + (r2a - r1a).norm_squared()).sqrt();
    }
    let sense = if long_wrap { -1.0 } else { 1.0 };
    let mut iterations = 0;
    loop {
        let r1a = closest_on_line(r1, &P0, &DN);
        let r2a = closest_on_line(r2, &P0, &DN);
        let axial = (r2a - r1a).dot(&DN);
        let (uu, vv) = (*r1 - r1a, *r2 - r2a);
        // OpenSim 4.6 takes the angle signed about the axis (atan2), not from acos.
        let mut theta = uu.cross(&vv).dot(&DN).atan2(uu.dot(&vv));
        if long_wrap {
            theta = 2.0 * std::f64::consts::PI - theta;
        }
        let x = radius * theta;
        let length = (x * x + axial * axial).sqrt();
        let segments = ((length / 0.002) as i64).max(1);
        if segments < 2 || iterations >= MAX_ITERATIONS {
            return length;
        }
        // OpenSim 4.6 turns the current r1 about the axis to get a point of the helix,
        // so the point r2 is checked against comes from r1 as already slid this
        // round, with the angle and axial distance from before the slide.
        let point = |r1: &Vector3<f64>, t: f64| Rotation3::from_axis_angle(&Vector3::z_axis(), sense * t * theta) * r1 + DN * (t * axial);
        let t = 1.0 / segments as f64;
        let w1 = point(r1, t);
        let moved1 = adjust_tangent_point(p1, r1, &w1);
        let w2 = point(r1, 1.0 - t);
        let moved2 = adjust_tangent_point(p2, r2, &w2);
        if !(moved1 || moved2) {
            return length;
        }
        iterations += 1;
    }
}

/// WrapCylinder::_adjust_tangent_point: slide r along the cylinder when the line
/// from p and the helix towards w meet it at angles to the axis more than 0.1 degree apart.
fn adjust_tangent_point(p: &Vector3<f64>, r: &mut Vector3<f64>, w: &Vector3<f64>) -> bool {
    let pr = normalize_or_zero(&(*r - p)).0;
    let rw = normalize_or_zero(&(w - *r)).0;
    if (pr.dot(&DN).acos() - rw.dot(&DN).acos()).abs() <= TANGENCY_THRESHOLD {
        return false;
    }
    let pa = closest_on_line(p, r, &DN);
    let wa = closest_on_line(w, r, &DN);
    let to = intersect_lines(p, w, &pa, &wa).map_or(Vector3::repeat(f64::NAN), |(_, _, on_second)| on_second);
    *r += (to - *r) * 1.5;
    true
}

/// OpenSim's GeometryPath::applyWrapObjects on the current path of `e` (active
/// points, world frame, in order), inserting each wrap's tangent points.
pub fn apply(model: &Model, frames: &[Isometry3<f64>], e: &Element, path: &mut Vec<CurrentPoint>) {
    let n = e.wraps.len();
    let passes = if n < 2 { 1 } else { 8 };
    let mut order: Vec<usize> = (0..n).collect();
    let mut result = vec![Action::NoWrap; n];
    let mut last_length = f64::INFINITY;
    // OpenSim caches a tangent point's ground position the first time it is asked
    // for in a state (Point::getLocationInGround) and does not refresh it when a later
    // pass moves the point: its lengths and the directions of its tension use the
    // first position while its wrapping (and where the tension acts) uses the moved
    // one. Matching OpenSim means doing the same.
    let mut ground: Vec<Option<(Point3<f64>, Point3<f64>)>> = vec![None; n];
    for pass in 0..passes {
        for i in 0..n {
            result[i] = Action::NoWrap;
            let wi = order[i];
            remove_wrap(path, wi);
            let Some((start, end)) = range_in_path(e, &e.wraps[wi], path) else { return };
            let c = &model.wraps[e.wraps[wi].wrap];
            let frame = frames[c.body.0 as usize] * c.frame;
            let mut best: Option<(Wrap, usize)> = None;
            let mut min_change = f64::INFINITY;
            for pt1 in start..end {
                let (a, b) = (&path[pt1], &path[pt1 + 1]);
                if a.wrap.is_some() && a.wrap == b.wrap {
                    continue;
                }
                let (p1, p2) = (frame.inverse_transform_point(&a.fresh).coords, frame.inverse_transform_point(&b.fresh).coords);
                let (code, wrap) = wrap_line(c, &p1, &p2, n == 1);
                result[i] = code;
                let Some(w) = wrap else { continue };
                match code {
                    Action::MandatoryWrap => {
                        best = Some((w, pt1 + 1));
                        break;
                    }
                    Action::Wrapped => {
                        let change = (a.world - frame * Point3::from(w.r1)).norm() + w.length + (b.world - frame * Point3::from(w.r2)).norm() - (b.world - a.world).norm();
                        if change < min_change {
                            min_change = change;
                            best = Some((w, pt1 + 1));
                        }
                    }
                    _ => {}
                }
            }
            if let Some((w, at)) = best {
                let (fresh1, fresh2) = (frame * Point3::from(w.r1), frame * Point3::from(w.r2));
                let (ground1, ground2) = *ground[wi].get_or_insert((fresh1, fresh2));
                let point = |world: Point3<f64>, fresh: Point3<f64>, arc_m: f64| CurrentPoint {
                    body: c.body,
                    world,
                    fresh,
                    local_rate: Default::default(),
                    source: usize::MAX,
                    wrap: Some(wi),
                    arc_m,
                };
                path.insert(at, point(ground1, fresh1, 0.0));
                path.insert(at + 1, point(ground2, fresh2, w.length));
            }
        }
        let length = path_length(path);
        if (length - last_length).abs() < PASS_TOLERANCE_M {
            break;
        }
        last_length = length;
        if pass == 0 && n > 1 && result[0] == Action::NoWrap && result[1] == Action::InsideRadius {
            order.swap(0, 1);
            remove_wrap(path, 0);
        }
    }
}

fn remove_wrap(path: &mut Vec<CurrentPoint>, wrap: usize) {
    if let Some(j) = path.iter().position(|p| p.wrap == Some(wrap)) {
        path.drain(j..j + 2);
    }
}

/// The wrap's range as indices into the current path: the first and last active
/// path points within it (OpenSim counts inactive points in the range).
fn range_in_path(e: &Element, w: &PathWrap, path: &[CurrentPoint]) -> Option<(usize, usize)> {
    let last = e.path.len() as i32 - 1;
    let from = if w.range.0 < 1 { 0 } else { w.range.0 - 1 };
    let to = if w.range.1 < 1 { last } else { w.range.1 - 1 };
    let position = |k: i32| path.iter().position(|p| p.source == k as usize);
    let start = (from..=to).find_map(position)?;
    let end = (from..=to).rev().find_map(position)?;
    Some((start, end))
}

/// The path's length: straight segments, and over a wrap surface the helix.
pub fn path_length(path: &[CurrentPoint]) -> f64 {
    path.windows(2).map(|s| if s[0].wrap.is_some() && s[0].wrap == s[1].wrap { s[1].arc_m } else { (s[1].world - s[0].world).norm() }).sum()
}
