//! The only file that names `urdf_rs`: URDF skeleton + sidecar -> [`Model`].

use super::sidecar::{Sidecar, FORMAT};
use super::*;
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};

fn err(file: &str, reason: impl Into<String>) -> ModelError {
    ModelError::Load { file: file.into(), reason: reason.into() }
}

pub fn load(dir: &Path) -> Result<Model, ModelError> {
    let read = |name: &str| {
        let p = dir.join(name);
        std::fs::read_to_string(&p).map_err(|e| err(&p.display().to_string(), e.to_string()))
    };
    from_strings(&read("model.urdf")?, &read("muscles.json")?)
}

pub fn from_strings(urdf: &str, sidecar: &str) -> Result<Model, ModelError> {
    let robot = urdf_rs::read_from_string(urdf).map_err(|e| err("model.urdf", e.to_string()))?;
    let sidecar: Sidecar = serde_json::from_str(sidecar).map_err(|e| err("muscles.json", e.to_string()))?;
    if sidecar.format != FORMAT {
        return Err(err("muscles.json", format!("format {} is not {FORMAT}", sidecar.format)));
    }
    build(&robot, &sidecar)
}

/// An OpenSim offset frame (translation, body-fixed x-y-z orientation) as a pose.
pub fn frame_pose(f: &super::sidecar::FrameSpec) -> Isometry3<f64> {
    let o = Vector3::new(f.orientation_xyz[0], f.orientation_xyz[1], f.orientation_xyz[2]);
    Isometry3::from_parts(Translation3::new(f.translation[0], f.translation[1], f.translation[2]), UnitQuaternion::from_rotation_matrix(&super::import::xyz_body_fixed(&o)))
}

fn segment_of(name: &str) -> Segment {
    if name == "pelvis" {
        Segment::Pelvis
    } else if name.starts_with("femur") {
        Segment::Femur
    } else if name.starts_with("tibia") {
        Segment::Tibia
    } else {
        Segment::Unscaled
    }
}

fn build(robot: &urdf_rs::Robot, sc: &Sidecar) -> Result<Model, ModelError> {
    let bodies: Vec<Body> = robot
        .links
        .iter()
        .map(|l| {
            let i = &l.inertial.inertia;
            let o = &l.inertial.origin;
            if o.rpy.iter().any(|a| *a != 0.0) {
                return Err(err("model.urdf", format!("link {}: rotated inertial frames are not supported", l.name)));
            }
            Ok(Body {
                name: l.name.clone(),
                mass_kg: l.inertial.mass.value,
                com_m: Vector3::new(o.xyz[0], o.xyz[1], o.xyz[2]),
                inertia: Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz),
                segment: segment_of(&l.name),
            })
        })
        .collect::<Result<_, _>>()?;
    let body_id = |name: &str| -> Result<BodyId, ModelError> {
        bodies.iter().position(|b| b.name == name).map(|i| BodyId(i as u16)).ok_or_else(|| err("model.urdf", format!("unknown link {name}")))
    };
    let mut joints = Vec::new();
    for j in &robot.joints {
        let origin = Isometry3::from_parts(
            Translation3::new(j.origin.xyz[0], j.origin.xyz[1], j.origin.xyz[2]),
            UnitQuaternion::from_rotation_matrix(&Rotation3::from_euler_angles(j.origin.rpy[0], j.origin.rpy[1], j.origin.rpy[2])),
        );
        let (axis, coordinate, range_rad) = match j.joint_type {
            urdf_rs::JointType::Fixed => (None, None, (0.0, 0.0)),
            urdf_rs::JointType::Revolute => {
                let a = Vector3::new(j.axis.xyz[0], j.axis.xyz[1], j.axis.xyz[2]);
                let c = CoordinateId::from_osim_name(&j.name).ok_or_else(|| err("model.urdf", format!("revolute joint {} is not a leg coordinate", j.name)))?;
                (Some(Unit::new_normalize(a)), Some(c), (j.limit.lower, j.limit.upper))
            }
            ref t => return Err(err("model.urdf", format!("joint {}: type {t:?} is not supported", j.name))),
        };
        joints.push(Joint { name: j.name.clone(), parent: body_id(&j.parent.link)?, child: body_id(&j.child.link)?, origin, axis, coordinate, coupled: None, range_rad, spatial: None });
    }
    for s in &sc.spatial_joints {
        let what = || format!("spatial joint {}", s.joint);
        let j = joints.iter_mut().find(|j| j.name == s.joint).ok_or_else(|| err("muscles.json", format!("{}: no URDF joint of that name", what())))?;
        if j.axis.is_some() {
            return Err(err("muscles.json", format!("{}: the URDF joint must be fixed (the sidecar carries its motion)", what())));
        }
        let coord = |name: &str| CoordinateId::from_osim_name(name).ok_or_else(|| err("muscles.json", format!("{}: {name} is not a leg coordinate", what())));
        let axes = |list: &[super::sidecar::AxisSpec]| -> Result<Vec<JointAxis>, ModelError> {
            list.iter()
                .map(|a| {
                    let v = Vector3::new(a.axis[0], a.axis[1], a.axis[2]);
                    if !(v.norm() > 0.0) {
                        return Err(err("muscles.json", format!("{}: zero axis", what())));
                    }
                    Ok(JointAxis { axis: Unit::new_normalize(v), coordinate: a.coordinate.as_deref().map(coord).transpose()?, function: a.function.clone() })
                })
                .collect()
        };
        let own = s.coordinates.iter().map(|c| Ok((coord(&c.coordinate)?, (c.range[0], c.range[1])))).collect::<Result<Vec<_>, ModelError>>()?;
        let spatial = SpatialJoint {
            parent_offset: frame_pose(&s.parent_offset),
            child_in_joint: frame_pose(&s.child_offset).inverse(),
            rotations: axes(&s.rotations)?,
            translations: axes(&s.translations)?,
            own,
        };
        let sides: Vec<Side> = spatial.axes().filter_map(|a| a.coordinate.map(|c| c.side)).collect();
        if sides.windows(2).any(|w| w[0] != w[1]) {
            return Err(err("muscles.json", format!("{}: coordinates of both legs", what())));
        }
        j.spatial = Some(spatial);
    }
    for c in &sc.coupled_translations {
        let coord = CoordinateId::from_osim_name(&c.coordinate).ok_or_else(|| err("muscles.json", format!("coupled translation: unknown coordinate {}", c.coordinate)))?;
        let j = joints.iter_mut().find(|j| j.name == c.joint).ok_or_else(|| err("muscles.json", format!("coupled translation: unknown joint {}", c.joint)))?;
        j.coupled = Some(CoupledTranslation { coordinate: coord, functions: c.functions.clone() });
    }
    let root = {
        let children: Vec<BodyId> = joints.iter().map(|j| j.child).collect();
        let roots: Vec<usize> = (0..bodies.len()).filter(|i| !children.contains(&BodyId(*i as u16))).collect();
        match roots.as_slice() {
            [r] => BodyId(*r as u16),
            _ => return Err(err("model.urdf", format!("expected one root link, found {}", roots.len()))),
        }
    };
    let legs = [leg(&joints, root, Side::Right)?, leg(&joints, root, Side::Left)?];
    let mut muscles = Vec::new();
    for m in &sc.muscles {
        let coord = |name: &str| -> Result<CoordinateId, ModelError> {
            match CoordinateId::from_osim_name(name) {
                Some(c) if c.side == m.side => Ok(c),
                _ => Err(err("muscles.json", format!("muscle {}: coordinate {name} is not a coordinate of its leg", m.name))),
            }
        };
        let mut elements = Vec::new();
        for e in &m.elements {
            let mut path = Vec::new();
            for p in &e.path {
                let body = body_id(&p.body)?;
                let v = |a: [f64; 3]| Vector3::new(a[0], a[1], a[2]);
                let kind = match (&p.location, &p.condition, &p.moving) {
                    (Some(l), None, None) => PointKind::Fixed { location_m: v(*l) },
                    (Some(l), Some(c), None) => PointKind::Conditional { location_m: v(*l), coordinate: coord(&c.coordinate)?, range_rad: (c.range[0], c.range[1]) },
                    (None, None, Some(mv)) => PointKind::Moving {
                        coordinates: [coord(&mv[0].coordinate)?, coord(&mv[1].coordinate)?, coord(&mv[2].coordinate)?],
                        functions: [mv[0].function.clone(), mv[1].function.clone(), mv[2].function.clone()],
                    },
                    _ => return Err(err("muscles.json", format!("point {}: needs a location (optionally a condition) or moving functions", p.name))),
                };
                path.push(PathPoint { body, kind });
            }
            if path.len() < 2 {
                return Err(err("muscles.json", format!("element {} has fewer than two points", e.osim)));
            }
            let wraps = e
                .wraps
                .iter()
                .map(|w| match sc.wrap_objects.iter().position(|o| o.name == w.wrap_object) {
                    Some(i) => Ok(PathWrap { wrap: i, range: (w.range[0], w.range[1]) }),
                    None => Err(err("muscles.json", format!("element {}: no wrap object {}", e.osim, w.wrap_object))),
                })
                .collect::<Result<Vec<_>, _>>()?;
            elements.push(Element { osim_name: e.osim.clone(), share: e.share, optimal_fiber_length_m: e.optimal_fiber_length_m, tendon_slack_length_m: e.tendon_slack_length_m, path, wraps });
        }
        let total: f64 = elements.iter().map(|e| e.share).sum();
        if (total - 1.0).abs() > 1e-12 {
            return Err(err("muscles.json", format!("muscle {} {}: element shares sum to {total}, not 1", m.name, m.side.name())));
        }
        muscles.push(Muscle { name: m.name.clone(), side: m.side, group: m.group, strength_n: m.strength_n, pcsa_cm2: m.pcsa_cm2, pennation_deg: m.pennation_deg, elements });
    }
    let mut legs = legs;
    for leg in legs.iter_mut() {
        leg.muscles = (0..muscles.len()).filter(|&i| muscles[i].side == leg.side).collect();
    }
    let names_r: Vec<String> = legs[0].muscles.iter().map(|&i| muscles[i].name.clone()).collect();
    let names_l: Vec<String> = legs[1].muscles.iter().map(|&i| muscles[i].name.clone()).collect();
    if names_r != names_l {
        return Err(err("muscles.json", "the two legs do not list the same muscles in the same order"));
    }
    let wraps = sc
        .wrap_objects
        .iter()
        .map(|w| {
            let what = format!("wrap object {}", w.name);
            if !(w.radius > 0.0 && w.radius.is_finite() && w.length >= 0.0 && w.length.is_finite()) {
                return Err(err("muscles.json", format!("{what}: radius must be positive and length not negative")));
            }
            Ok(WrapCylinder {
                name: w.name.clone(),
                body: body_id(&w.body)?,
                frame: frame_pose(&w.frame),
                radius_m: w.radius,
                length_m: w.length,
                quadrant: parse_quadrant(&w.quadrant).map_err(|e| err("muscles.json", format!("{what}: {e}")))?,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut model = Model {
        wraps,
        bodies,
        joints,
        muscles,
        legs,
        root,
        segments: BASELINE,
        body_mass_kg: sc.body_mass_kg,
        muscle_names: names_r,
        credit: sc.credit.clone(),
        coordinate_mask: Vec::new(),
        distal_mask: Vec::new(),
    };
    (model.coordinate_mask, model.distal_mask) = coordinate_masks(&model)?;
    Ok(model)
}

/// The joints of one leg, parents first, found by walking down from the root.
fn leg(joints: &[Joint], root: BodyId, side: Side) -> Result<Leg, ModelError> {
    let mut order = Vec::new();
    let mut bodies = Vec::new();
    let mut frontier = vec![root];
    while let Some(b) = frontier.pop() {
        for (i, j) in joints.iter().enumerate().filter(|(_, j)| j.parent == b) {
            let belongs = b != root || j.side() == Some(side);
            if belongs {
                order.push(i);
                bodies.push(j.child);
                frontier.push(j.child);
            }
        }
    }
    let mut coordinate_joints = [usize::MAX; N_COORD];
    let mut ranges_rad = [(0.0, 0.0); N_COORD];
    for &i in &order {
        if joints[i].side().is_some_and(|s| s != side) {
            return Err(err("model.urdf", format!("joint {} of the {} leg has a coordinate of the other leg", joints[i].name, side.name())));
        }
        if let Some(c) = joints[i].coordinate {
            coordinate_joints[c.index] = i;
            ranges_rad[c.index] = joints[i].range_rad;
        }
        for &(c, range) in joints[i].spatial.iter().flat_map(|s| &s.own) {
            if coordinate_joints[c.index] != usize::MAX {
                return Err(err("muscles.json", format!("{} is owned by two joints ({} and {})", c.osim_name(), joints[coordinate_joints[c.index]].name, joints[i].name)));
            }
            coordinate_joints[c.index] = i;
            ranges_rad[c.index] = range;
        }
    }
    if let Some(k) = coordinate_joints.iter().position(|&j| j == usize::MAX) {
        return Err(err("model.urdf", format!("the {} leg has no joint for {}", side.name(), LEG_COORDINATES[k])));
    }
    Ok(Leg { side, joints: order, coordinate_joints, ranges_rad, muscles: Vec::new(), bodies })
}

/// For each body, the bit sets of its leg's coordinates that move it and of
/// those whose owning joint it is distal to. A coordinate that moves a body
/// through two joints of its chain (rates that would add) is refused.
fn coordinate_masks(model: &Model) -> Result<(Vec<u8>, Vec<u8>), ModelError> {
    let mut mask = vec![0u8; model.bodies.len()];
    let mut distal = vec![0u8; model.bodies.len()];
    for leg in &model.legs {
        for &ji in &leg.joints {
            let j = &model.joints[ji];
            let (inherited, inherited_distal) = (mask[j.parent.0 as usize], distal[j.parent.0 as usize]);
            let (own, owned) = match &j.spatial {
                Some(s) => (s.mask(), s.own.iter().fold(0u8, |m, (c, _)| m | 1 << c.index)),
                None => {
                    let rotation = j.coordinate.map(|c| 1u8 << c.index).unwrap_or(0);
                    (rotation | j.coupled.as_ref().map(|c| 1u8 << c.coordinate.index).unwrap_or(0), rotation)
                }
            };
            if j.spatial.is_some() && own & inherited != 0 {
                return Err(err("muscles.json", format!("joint {}: a coordinate that already moves its parent moves it again (not supported)", j.name)));
            }
            mask[j.child.0 as usize] = inherited | own;
            distal[j.child.0 as usize] = inherited_distal | owned;
        }
    }
    Ok((mask, distal))
}
