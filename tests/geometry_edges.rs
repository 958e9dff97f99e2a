//! The edges of the geometry's inputs, where a comparison or a tolerance decides:
//! postures at the model's coordinate ranges (OpenSim's, as written in the .osim), and
//! conditional path points at the ends of their ranges (OpenSim's
//! `ConditionalPathPoint::isActive`, 1e-5 rad either side); and two properties of the
//! moment arms that the OpenSim comparison cannot see: a path walked backwards (a moving
//! point first) has the same lengths and moment arms, and a muscle's moment arm about a
//! joint it does not cross is exactly zero (the recruitment drops a coordinate that no
//! muscle crosses by `== 0.0`). Found by mutation testing (docs/mutants.md).

use legforce::geometry::muscles::{is_active, CONDITION_TOLERANCE_RAD};
use legforce::geometry::{muscle_geometry, LegPosture, Workspace};
use legforce::model::{CoordinateId, Model, ModelError, PointKind, Side, LEG_COORDINATES, N_COORD};
use nalgebra::Vector3;

fn range(model: &Model, side: Side, k: usize) -> (f64, f64) {
    model.coordinate_range_rad(CoordinateId { side, index: k })
}

/// The middle of every coordinate's range: a posture every check must accept.
fn middle(model: &Model, side: Side) -> [f64; N_COORD] {
    std::array::from_fn(|k| {
        let (lo, hi) = range(model, side, k);
        0.5 * (lo + hi)
    })
}

fn field_of(r: Result<(), ModelError>) -> Option<String> {
    match r {
        Ok(()) => None,
        Err(ModelError::Invalid { field, .. }) => Some(field),
        Err(e) => panic!("unexpected error {e}"),
    }
}

#[test]
fn a_posture_is_accepted_up_to_each_range_end_as_written_in_degrees_and_rejected_beyond_it() {
    let model = Model::embedded();
    for side in Side::BOTH {
        let mid = middle(&model, side);
        assert_eq!(field_of(LegPosture(mid).validate(&model, side, "p.")), None);
        for k in 0..N_COORD {
            let (lo, hi) = range(&model, side, k);
            let at = |deg: f64| {
                let mut q = mid;
                q[k] = deg.to_radians();
                field_of(LegPosture(q).validate(&model, side, "p."))
            };
            let field = Some(format!("p.{}", LEG_COORDINATES[k]));
            for (end, outward) in [(lo.to_degrees(), -1.0), (hi.to_degrees(), 1.0)] {
                // The .osim's ranges are radians to 8 digits (-2.0943951 for -120 deg): a
                // user writes the end in degrees, up to 7.3e-7 deg beyond it; accepted.
                assert_eq!(at(end), None, "{side:?} {}: the range end {end} deg", LEG_COORDINATES[k]);
                assert_eq!(at(end + outward * 7.3e-7), None, "{side:?} {}: {end} deg as written", LEG_COORDINATES[k]);
                // A thousandth of a degree beyond is outside the model, and says which field.
                assert_eq!(at(end + outward * 1e-3), field, "{side:?} {}: 1e-3 deg beyond {end}", LEG_COORDINATES[k]);
            }
        }
        let mut q = mid;
        q[3] = f64::NAN;
        assert_eq!(field_of(LegPosture(q).validate(&model, side, "p.")), Some("p.knee_angle".into()));
    }
}

#[test]
fn a_conditional_point_is_on_the_path_within_opensims_tolerance_of_its_range() {
    let (lo, hi) = (-1.2, -0.3);
    let kind = PointKind::Conditional { location_m: Vector3::zeros(), coordinate: CoordinateId { side: Side::Right, index: 3 }, range_rad: (lo, hi) };
    let active = |v: f64| {
        let mut q = [0.0; N_COORD];
        q[3] = v;
        is_active(&kind, &LegPosture(q))
    };
    let tol = CONDITION_TOLERANCE_RAD;
    assert_eq!(tol, 1e-5, "OpenSim's isActive tolerance");
    for (v, expected) in [(0.5 * (lo + hi), true), (lo, true), (hi, true), (lo - 0.5 * tol, true), (hi + 0.5 * tol, true), (lo - 2.0 * tol, false), (hi + 2.0 * tol, false), (0.0, false)] {
        assert_eq!(active(v), expected, "knee at {v} rad, range [{lo}, {hi}]");
    }
}

/// Seated postures away from every conditional point's switch (the kink of L).
const POSTURES_DEG: [[f64; N_COORD]; 3] = [[70.0, -5.0, 3.0, -60.0, 5.0, 2.0], [95.0, 8.0, -12.0, -100.0, -20.0, -9.0], [35.0, -12.0, 10.0, -20.0, 20.0, 8.0]];

#[test]
fn a_path_walked_backwards_has_the_same_lengths_and_moment_arms() {
    let model = Model::embedded();
    let mut reversed = model.clone();
    let mut moving_first = 0;
    for m in &mut reversed.muscles {
        for e in &mut m.elements {
            e.path.reverse();
            moving_first += matches!(e.path[0].kind, PointKind::Moving { .. }) as usize;
        }
    }
    // The study's model has moving insertions (the knee extensors on the tibia):
    // reversed, they come first, the case a model from import-osim may have.
    assert!(moving_first > 0);
    let (mut ws, mut ws_r) = (Workspace::new(&model), Workspace::new(&reversed));
    for side in Side::BOTH {
        for deg in POSTURES_DEG {
            let q = LegPosture::from_degrees(deg);
            let g = muscle_geometry(&model, &mut ws, side, &q);
            let (lengths, arms) = (g.lengths.to_vec(), g.moment_arms.clone());
            let r = muscle_geometry(&reversed, &mut ws_r, side, &q);
            for i in 0..lengths.len() {
                // Sums of the same segments in the other order: rounding only.
                assert!((lengths[i] - r.lengths[i]).abs() < 1e-14, "{side:?} {deg:?} muscle {i}: length {} vs {}", lengths[i], r.lengths[i]);
                for k in 0..N_COORD {
                    let (a, b) = (arms[(i, k)], r.moment_arms[(i, k)]);
                    assert!((a - b).abs() < 1e-14, "{side:?} {deg:?} muscle {i} coordinate {k}: moment arm {a} vs {b} reversed");
                }
            }
        }
    }
}

#[test]
fn a_muscle_has_an_exact_zero_moment_arm_about_a_joint_it_does_not_cross() {
    let model = Model::embedded();
    let mut ws = Workspace::new(&model);
    let mut zeros = 0;
    for side in Side::BOTH {
        // Crossing read from the model's structure alone: coordinate k moves some of the
        // bodies the muscle's path points sit on and not others.
        let crosses = |mi: usize, k: usize| {
            model.muscles[mi].elements.iter().any(|e| {
                let moved: Vec<bool> = e.path.iter().map(|p| model.coordinate_mask[p.body.0 as usize] & (1 << k) != 0).collect();
                moved.iter().any(|&m| m) && moved.iter().any(|&m| !m)
            })
        };
        for deg in POSTURES_DEG {
            let g = muscle_geometry(&model, &mut ws, side, &LegPosture::from_degrees(deg));
            for (row, &mi) in model.leg(side).muscles.iter().enumerate() {
                for k in 0..N_COORD {
                    if !crosses(mi, k) {
                        assert_eq!(g.moment_arms[(row, k)], 0.0, "{side:?} {deg:?} {}: coordinate {k} not crossed", model.muscle_names[row]);
                        zeros += 1;
                    }
                }
            }
        }
    }
    // Soleus and the other ankle muscles do not cross the hip or the knee, the hip
    // muscles not the ankle: many of the 35 x 6 entries.
    assert!(zeros > 2 * 3 * 35, "{zeros} exact zeros");
}
