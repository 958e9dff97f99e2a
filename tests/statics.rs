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
