//! Statics against independent methods: generalized forces by virtual work
//! with finite differences of positions and orientations; joint reactions by
//! hand for single-joint cases.

use legforce::geometry::statics::{active_points, generalized_forces, gravity, joint_reactions, Load};
use legforce::geometry::{forward_kinematics, LegPosture, Workspace};
use legforce::model::{Model, SegmentLengths, Side, N_COORD};
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};

fn pelvis() -> Isometry3<f64> {
    // Any pelvis pose: here tilted back 10 degrees about +Z as in the seat.
    Isometry3::from_parts(Vector3::new(0.1, 0.9, 0.0).into(), UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 10f64.to_radians()))
}

#[test]
fn generalized_forces_equal_virtual_work_by_finite_differences() {
    let model = Model::embedded().scaled(&SegmentLengths { hip_to_hip_m: 0.172, femur_m: 0.48, leg_m: 0.417 }, Some(90.0)).unwrap();
    let mut ws = Workspace::new(&model);
    let postures = [[60.0, -5.0, 3.0, -40.0, 10.0, 4.0], [95.0, 8.0, -12.0, -100.0, -20.0, -9.0], [30.0, -15.0, 15.0, -10.0, 25.0, 12.0]];
    for side in Side::BOTH {
        let calcn = model.body_id(&format!("calcn{}", side.suffix())).unwrap();
        let tibia = model.body_id(&format!("tibia{}", side.suffix())).unwrap();
        let loads = vec![
            Load { body: calcn, point_m: Vector3::new(0.12, -0.01, 0.0), force_n: Vector3::new(-600.0, 350.0, 40.0), moment_nm: Vector3::new(3.0, -2.0, 33.6) },
            Load { body: tibia, point_m: Vector3::new(0.02, -0.2, 0.01), force_n: Vector3::new(10.0, -50.0, 5.0), moment_nm: Vector3::new(0.0, 1.0, 0.0) },
        ];
        for deg in postures {
            let q = LegPosture::from_degrees(deg);
            forward_kinematics(&model, &mut ws, side, &q, &pelvis());
            let analytic = generalized_forces(&model, &ws, side, &loads, true);
            let h = 1e-6;
            for k in 0..N_COORD {
                let (mut qp, mut qm) = (q, q);
                qp.0[k] += h;
                qm.0[k] -= h;
                let mut ws_p = Workspace::new(&model);
                let mut ws_m = Workspace::new(&model);
                forward_kinematics(&model, &mut ws_p, side, &qp, &pelvis());
                forward_kinematics(&model, &mut ws_m, side, &qm, &pelvis());
                let mut work = 0.0;
                for l in &loads {
                    let (fp, fm) = (ws_p.frames[l.body.0 as usize], ws_m.frames[l.body.0 as usize]);
                    let dp = (fp * Point3::from(l.point_m) - fm * Point3::from(l.point_m)) / (2.0 * h);
                    let dr = (fp.rotation * fm.rotation.inverse()).scaled_axis() / (2.0 * h);
                    work += l.force_n.dot(&dp) + l.moment_nm.dot(&dr);
                }
                for &b in &model.leg(side).bodies {
                    let body = model.body(b);
                    let dp = (ws_p.frames[b.0 as usize] * Point3::from(body.com_m) - ws_m.frames[b.0 as usize] * Point3::from(body.com_m)) / (2.0 * h);
                    work += (gravity() * body.mass_kg).dot(&dp);
                }
                assert!((analytic[k] - work).abs() < 1e-6 * (1.0 + work.abs()), "{side:?} {deg:?} coordinate {k}: {} vs {work}", analytic[k]);
            }
        }
    }
}

#[test]
fn without_muscles_the_joints_carry_the_loads_and_the_weight() {
    let model = Model::embedded();
    let mut ws = Workspace::new(&model);
    let side = Side::Right;
    let q = LegPosture::from_degrees([70.0, -5.0, 0.0, -60.0, 5.0, 0.0]);
    forward_kinematics(&model, &mut ws, side, &q, &Isometry3::identity());
    let calcn = model.body_id("calcn_r").unwrap();
    let f = Vector3::new(-500.0, 300.0, 0.0);
    let loads = vec![Load { body: calcn, point_m: Vector3::new(0.12, -0.01, 0.0), force_n: f, moment_nm: Vector3::zeros() }];
    let zero = vec![0.0; 35];
    let (total, muscle) = joint_reactions(&model, &ws, side, &q, &loads, true, &zero);
    let mass = |names: &[&str]| names.iter().map(|n| model.body(model.body_id(n).unwrap()).mass_kg).sum::<f64>();
    let foot = mass(&["talus_r", "calcn_r", "toes_r"]);
    let shank = foot + mass(&["tibia_r"]);
    let leg = shank + mass(&["femur_r"]);
    assert!((total.ankle + f + gravity() * foot).norm() < 1e-9);
    assert!((total.knee + f + gravity() * shank).norm() < 1e-9);
    assert!((total.hip + f + gravity() * leg).norm() < 1e-9);
    assert_eq!(muscle.hip, Vector3::zeros());
}

#[test]
fn a_one_joint_muscle_loads_only_the_joint_it_crosses() {
    let model = Model::embedded();
    let mut ws = Workspace::new(&model);
    let side = Side::Right;
    let q = LegPosture::from_degrees([70.0, -5.0, 0.0, -60.0, 5.0, 0.0]);
    forward_kinematics(&model, &mut ws, side, &q, &Isometry3::identity());
    let soleus = model.muscle_index(side, "Soleus").unwrap();
    let row = model.leg(side).muscles.iter().position(|&m| m == soleus).unwrap();
    let mut forces = vec![0.0; 35];
    forces[row] = 1000.0;
    let (_, muscle) = joint_reactions(&model, &ws, side, &q, &[], false, &forces);
    let pts = active_points(&model, &ws, &model.muscles[soleus].elements[0], &q);
    assert_eq!(pts.len(), 2);
    // Soleus runs tibia -> calcaneus: it pulls the foot towards its tibial origin.
    let pull = (pts[0].1 - pts[1].1).normalize() * 1000.0;
    assert!((muscle.ankle + pull).norm() < 1e-9);
    assert!(muscle.knee.norm() < 1e-12 && muscle.hip.norm() < 1e-12);
}

/// Body `b` is in the distal subtree of coordinate `k` (the model's structure, read directly).
fn distal(model: &Model, b: legforce::model::BodyId, k: usize) -> bool {
    model.coordinate_mask[b.0 as usize] & (1 << k) != 0
}

#[test]
fn a_muscle_of_several_elements_pulls_with_each_elements_share_of_its_force() {
    let model = Model::embedded();
    let mut ws = Workspace::new(&model);
    let side = Side::Left;
    let q = LegPosture::from_degrees([80.0, -8.0, 5.0, -70.0, 10.0, 3.0]);
    forward_kinematics(&model, &mut ws, side, &q, &Isometry3::identity());
    let mut checked = 0;
    for (row, &mi) in model.leg(side).muscles.iter().enumerate() {
        let elements = &model.muscles[mi].elements;
        if elements.len() < 2 {
            continue;
        }
        let f = 1000.0;
        let mut forces = vec![0.0; 35];
        forces[row] = f;
        let (total, muscle) = joint_reactions(&model, &ws, side, &q, &[], false, &forces);
        // With no loads and no weight the joints carry the muscle alone.
        assert_eq!((total.hip, total.knee, total.ankle), (muscle.hip, muscle.knee, muscle.ankle));
        // By hand: each element, with its share of f, pulls the distal subtree at every
        // segment that leaves it, towards the proximal attachment.
        for (k, got) in [(0, muscle.hip), (3, muscle.knee), (4, muscle.ankle)] {
            let mut on_distal = Vector3::zeros();
            for e in elements {
                let pts = active_points(&model, &ws, e, &q);
                for w in pts.windows(2) {
                    let ((ba, pa), (bb, pb)) = (w[0], w[1]);
                    match (distal(&model, ba, k), distal(&model, bb, k)) {
                        (true, false) => on_distal += (pb - pa).normalize() * (e.share * f),
                        (false, true) => on_distal += (pa - pb).normalize() * (e.share * f),
                        _ => {}
                    }
                }
            }
            // The joint's force on the distal subtree balances the muscle's pull.
            assert!((got + on_distal).norm() < 1e-9 * f, "{} coordinate {k}: {got:?} vs {:?}", model.muscle_names[row], -on_distal);
        }
        assert!((elements.iter().map(|e| e.share).sum::<f64>() - 1.0).abs() < 1e-12);
        checked += 1;
    }
    // Gastrocnemius (medial and lateral heads) and iliopsoas (iliacus and psoas).
    assert_eq!(checked, 2, "the study's model has two muscles of two elements per leg");
}

#[test]
fn joint_reactions_superpose_and_do_not_depend_on_the_direction_of_a_path() {
    let model = Model::embedded();
    let mut reversed = model.clone();
    for m in &mut reversed.muscles {
        for e in &mut m.elements {
            e.path.reverse();
        }
    }
    let side = Side::Right;
    let q = LegPosture::from_degrees([70.0, -5.0, 3.0, -60.0, 5.0, 2.0]);
    let calcn = model.body_id("calcn_r").unwrap();
    let loads = vec![Load { body: calcn, point_m: Vector3::new(0.12, -0.01, 0.0), force_n: Vector3::new(-500.0, 300.0, 20.0), moment_nm: Vector3::zeros() }];
    // Every muscle pulling, 100 to 3500 N.
    let forces: Vec<f64> = (0..35).map(|i| 100.0 + 100.0 * i as f64).collect();
    let zero = vec![0.0; 35];
    let mut ws = Workspace::new(&model);
    forward_kinematics(&model, &mut ws, side, &q, &pelvis());
    let (all, muscle) = joint_reactions(&model, &ws, side, &q, &loads, true, &forces);
    let (passive, none) = joint_reactions(&model, &ws, side, &q, &loads, true, &zero);
    let (alone, alone_muscle) = joint_reactions(&model, &ws, side, &q, &[], false, &forces);
    let mut ws_r = Workspace::new(&reversed);
    forward_kinematics(&reversed, &mut ws_r, side, &q, &pelvis());
    let (all_r, muscle_r) = joint_reactions(&reversed, &ws_r, side, &q, &loads, true, &forces);
    let pairs = |a: &legforce::geometry::statics::JointReactions| [a.hip, a.knee, a.ankle];
    for j in 0..3 {
        // Statics is linear: loads and weight, plus the muscles alone.
        assert!((pairs(&all)[j] - (pairs(&passive)[j] + pairs(&alone)[j])).norm() < 1e-9 * 3500.0, "joint {j}");
        assert_eq!(pairs(&none)[j], Vector3::zeros());
        assert!((pairs(&alone)[j] - pairs(&alone_muscle)[j]).norm() < 1e-9 * 3500.0, "joint {j}: no loads, the muscles alone");
        assert!((pairs(&muscle)[j] - pairs(&alone_muscle)[j]).norm() < 1e-9 * 3500.0);
        // A path is a line of pulls: walked backwards it pulls the same.
        assert!((pairs(&all)[j] - pairs(&all_r)[j]).norm() < 1e-9 * 3500.0, "joint {j} reversed paths");
        assert!((pairs(&muscle)[j] - pairs(&muscle_r)[j]).norm() < 1e-9 * 3500.0, "joint {j} reversed paths, muscle part");
        assert!(pairs(&muscle)[j].norm() > 100.0, "joint {j}: the muscles load it");
    }
}
