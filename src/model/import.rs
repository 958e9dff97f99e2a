//! `legforce import-osim`: an OpenSim model plus the study's muscle map
//! become the project's model directory (model.urdf, muscles.json, NOTICE).

use super::function::Function;
use super::osim::{Coupler, OffsetFrame, OsimError, OsimJoint, OsimModel, OsimPointKind, TransformAxis};
use super::sidecar::*;
use super::{Group, Side};
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use serde::Deserialize;
use std::path::Path;
use thiserror::Error;

#[derive(Debug, Error)]
pub enum ImportError {
    #[error(transparent)]
    Osim(#[from] OsimError),
    #[error("map {field}: {reason}")]
    Map { field: String, reason: String },
    #[error("{element}: {reason}")]
    Unsupported { element: String, reason: String },
    #[error("{path}: {reason}")]
    Io { path: String, reason: String },
}

fn unsupported(element: impl Into<String>, reason: impl Into<String>) -> ImportError {
    ImportError::Unsupported { element: element.into(), reason: reason.into() }
}

/// The map file (`musculoskeletal/map.json`): which OpenSim elements form the study's muscles.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MuscleMap {
    pub about: String,
    pub sides: SideSuffixes,
    pub root_body: String,
    pub leg_bodies: Vec<String>,
    pub leg_coordinates: Vec<String>,
    pub fixed_joints: Vec<String>,
    pub excluded_elements: Vec<String>,
    /// Leg coordinates the model locks but the study's leg moves: imported free (and noted).
    #[serde(default)]
    pub unlocked_coordinates: Vec<String>,
    /// A generic map: every muscle of the leg (a path on the root and leg bodies
    /// only), each its own name, with the model's own strength; `muscles` stays empty.
    #[serde(default)]
    pub all_muscles: bool,
    pub muscles: Vec<MapMuscle>,
}

/// PCSA of a generic map's muscle: its maximum isometric force over this
/// specific tension, 60 N/cm^2 (the value Rajagopal et al. 2016 used).
pub const SPECIFIC_TENSION_N_PER_CM2: f64 = 60.0;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideSuffixes {
    pub right: String,
    pub left: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapMuscle {
    pub name: String,
    #[serde(rename = "strength_N")]
    pub strength_n: f64,
    pub pcsa_cm2: f64,
    pub pennation_deg: f64,
    pub group: Option<Group>,
    pub elements: Vec<MapElement>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapElement {
    pub osim: String,
    /// Delp's original strength of this element, N: the split of a multi-element muscle.
    #[serde(rename = "delp_strength_N", default)]
    pub delp_strength_n: Option<f64>,
}

/// The imported model, ready to write.
pub struct Imported {
    pub urdf: String,
    pub sidecar: Sidecar,
    pub notice: String,
    /// What the import decided that the model left open (e.g. a locked
    /// coordinate held at its value); also in the NOTICE.
    pub notes: Vec<String>,
}

/// The OpenSim model the committed `musculoskeletal/delp1990` comes from.
const GAIT2392: &str = "3DGaitModel2392";

/// The credit of an imported model other than gait2392: its own name, file,
/// hash and `<credits>`.
fn credit_for(osim: &OsimModel, source: &Source, generic: bool) -> String {
    if osim.name == GAIT2392 {
        return CC_BY_CREDIT.to_string();
    }
    let name = if osim.name.is_empty() { "(unnamed)" } else { &osim.name };
    if generic {
        return format!(
            "Musculoskeletal model derived from the OpenSim model {name} (file {}, SHA-256 {}); its authors' credits and licence are those of the source model (its <credits>, quoted in the NOTICE). Changes: converted to URDF plus a JSON sidecar by legforce import-osim with a generic muscle map (SHA-256 {}): every muscle of each leg under its own name, with the model's own maximum isometric force and pennation, PCSA = force / {SPECIFIC_TENSION_N_PER_CM2} N/cm^2. Muscle geometry as in the source model.",
            source.osim_model, source.osim_sha256, source.map_sha256
        );
    }
    format!(
        "Musculoskeletal model derived from the OpenSim model {} (file {}, SHA-256 {}); its authors' credits and licence are those of the source model (its <credits>, quoted in the NOTICE). Changes: converted to URDF plus a JSON sidecar by legforce import-osim; muscle strengths replaced by Delp (1990) values (dissertation Table A1) through the muscle map (SHA-256 {}); 35 muscles per leg kept. Muscle geometry as in the source model; Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M. (1990) for the strengths.",
        name,
        source.osim_model,
        source.osim_sha256,
        source.map_sha256
    )
}

/// A URDF robot name from the model's name: letters, digits and `_`.
fn robot_name(osim: &OsimModel) -> String {
    if osim.name == GAIT2392 {
        return "delp1990_gait2392_legs".into();
    }
    let n: String = osim.name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect();
    format!("{}_legs", if n.is_empty() { "imported" } else { &n })
}

pub const CC_BY_CREDIT: &str = "Musculoskeletal model derived from the OpenSim gait2392 model (opensim-models, Models/Gait2392_Simbody), \
licensed under the Creative Commons Attribution 3.0 license (CC BY 3.0, http://creativecommons.org/licenses/by/3.0/). \
Original creation: Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M. (1990), An interactive graphics-based model \
of the lower extremity to study orthopaedic surgical procedures, IEEE Trans. Biomed. Eng. 37:757-767; OpenSim gait2392 model \
authors Thelen D.G., Seth A., Anderson F.C., Delp S.L. Changes: converted to URDF plus a JSON sidecar by legforce import-osim; \
muscle strengths replaced by Delp (1990) values (dissertation Table A1); 35 muscles per leg kept.";

/// Largest map file read (1 MiB; musculoskeletal/map.json is 9 KB).
pub const MAP_MAX_BYTES: usize = 1024 * 1024;

pub fn import_files(osim_path: &Path, map_path: &Path) -> Result<Imported, ImportError> {
    let io = |p: &Path| {
        let p = p.to_path_buf();
        move |e: std::io::Error| ImportError::Io { path: p.display().to_string(), reason: e.to_string() }
    };
    // At most one byte over the ceilings is read: OsimModel::parse refuses a
    // document over OSIM_MAX_BYTES, and the map has its own ceiling.
    let bounded = |p: &Path, max: usize| -> Result<Vec<u8>, ImportError> {
        use std::io::Read;
        let mut v = Vec::new();
        std::fs::File::open(p).and_then(|f| f.take(max as u64 + 1).read_to_end(&mut v)).map_err(io(p))?;
        Ok(v)
    };
    let osim_text = bounded(osim_path, super::osim::OSIM_MAX_BYTES)?;
    let map_text = bounded(map_path, MAP_MAX_BYTES)?;
    if map_text.len() > MAP_MAX_BYTES {
        return Err(ImportError::Map { field: "(file)".into(), reason: format!("larger than the ceiling of {MAP_MAX_BYTES} bytes") });
    }
    let osim = OsimModel::parse(&String::from_utf8_lossy(&osim_text))?;
    let map: MuscleMap = serde_json::from_slice(&map_text).map_err(|e| ImportError::Map { field: "(file)".into(), reason: e.to_string() })?;
    let source = Source {
        osim_model: osim_path.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default(),
        osim_sha256: crate::util::sha256_hex(&osim_text),
        map_sha256: crate::util::sha256_hex(&map_text),
        generator: "legforce import-osim".into(),
    };
    import(&osim, &map, source)
}

pub fn import(osim: &OsimModel, map: &MuscleMap, source: Source) -> Result<Imported, ImportError> {
    let mut robot = urdf_rs::Robot { name: robot_name(osim), version: None, links: vec![], joints: vec![], materials: vec![] };
    let root = osim.body(&map.root_body).ok_or_else(|| ImportError::Map { field: "root_body".into(), reason: format!("no body {}", map.root_body) })?;
    robot.links.push(link(&root.name, root.mass_kg, &root.com_m, &root.inertia));
    let mut coupled = Vec::new();
    let mut notes = Vec::new();
    // What the imported legs use: their joints' coordinates and their bodies
    // (plus, below, the bodies and coordinates of the imported muscle paths).
    let mut used_coordinates: Vec<String> = Vec::new();
    let mut used_bodies: Vec<String> = vec![root.name.clone()];
    let mut spatial = Vec::new();
    // Couplers that drive a coordinate from a leg coordinate are imposed through
    // the chain rule (the dependent coordinate's functions composed with the
    // coupler's); any other constraint on the legs is refused below, among them a
    // coupler that would drive one of the leg's own degrees of freedom.
    let leg_coordinate = |name: &str| Side::BOTH.iter().any(|&s| map.leg_coordinates.iter().any(|c| format!("{c}{}", suffix(map, s)) == name));
    let couplers: Vec<&Coupler> =
        osim.constraints.iter().filter_map(|c| c.coupler.as_ref()).filter(|c| leg_coordinate(&c.independent) && !leg_coordinate(&c.dependent)).collect();
    for side in Side::BOTH {
        let sfx = suffix(map, side);
        for body in &map.leg_bodies {
            let name = format!("{body}{sfx}");
            let joint = osim.joint_to_checked(&name)?.ok_or_else(|| ImportError::Map { field: "leg_bodies".into(), reason: format!("no joint leads to body {name}") })?;
            let fixed = map.fixed_joints.iter().any(|f| format!("{f}{sfx}") == joint.name);
            for c in joint.coordinates.iter().filter(|c| c.locked) {
                if !fixed && map.unlocked_coordinates.iter().any(|u| format!("{u}{sfx}") == c.name) {
                    notes.push(format!(
                        "coordinate {} is locked in the model (at {} rad); the map unlocks it (unlocked_coordinates): the study's leg moves it",
                        c.name, c.default_rad
                    ));
                } else if fixed {
                    notes.push(format!(
                        "coordinate {} is locked in the model: held at its value {} rad (joint {} imported as fixed there)",
                        c.name, c.default_rad, joint.name
                    ));
                } else {
                    return Err(unsupported(
                        format!("coordinate {} (joint {})", c.name, joint.name),
                        format!(
                            "is locked in the model (held at {} rad), but the imported leg moves it (one of the map's leg_coordinates, a degree of freedom of the study's leg): unlock it in the model to import it",
                            c.default_rad
                        ),
                    ));
                }
            }
            used_coordinates.extend(joint.coordinates.iter().map(|c| c.name.clone()));
            used_bodies.push(name.clone());
            if !fixed && needs_spatial(joint, &couplers) {
                spatial.push(convert_spatial(osim, joint, &couplers, &leg_coordinate, &mut robot)?);
            } else {
                convert_joint(osim, joint, fixed, &mut robot, &mut coupled)?;
            }
        }
    }
    let mut muscles = Vec::new();
    let generic = if map.all_muscles { generic_muscles(osim, map, &mut notes)? } else { Vec::new() };
    if map.all_muscles != map.muscles.is_empty() {
        return Err(ImportError::Map { field: "muscles".into(), reason: "a map lists its muscles or sets all_muscles, not both (nor neither)".into() });
    }
    for side in Side::BOTH {
        for m in map.muscles.iter().chain(&generic) {
            let spec = convert_muscle(osim, map, m, side)?;
            for e in &spec.elements {
                for p in &e.path {
                    used_bodies.push(p.body.clone());
                    used_coordinates.extend(p.condition.iter().map(|c| c.coordinate.clone()));
                    used_coordinates.extend(p.moving.iter().flatten().map(|a| a.coordinate.clone()));
                }
            }
            muscles.push(spec);
        }
    }
    let mut wrap_objects: Vec<WrapSpec> = Vec::new();
    for w in muscles.iter().flat_map(|m| &m.elements).flat_map(|e| &e.wraps) {
        if wrap_objects.iter().any(|o| o.name == w.wrap_object) {
            continue;
        }
        let o = osim.wrap_object(&w.wrap_object).expect("checked by convert_muscle");
        if !robot.links.iter().any(|l| l.name == o.body) {
            return Err(unsupported(format!("wrap object {}", o.name), format!("is fixed in body {}, which the imported legs do not hold", o.body)));
        }
        used_bodies.push(o.body.clone());
        let frame = frame_spec(&OffsetFrame { body: o.body.clone(), translation_m: o.translation_m, orientation_xyz_rad: o.orientation_xyz_rad });
        wrap_objects.push(WrapSpec { name: o.name.clone(), body: o.body.clone(), frame, radius: o.radius_m, length: o.length_m, quadrant: o.quadrant.clone() });
    }
    for c in osim.constraints.iter().filter(|c| !c.coupler.as_ref().is_some_and(|k| couplers.iter().any(|u| std::ptr::eq(*u, k)))) {
        let touches: Vec<&str> = c
            .coordinates
            .iter()
            .filter(|x| match x.strip_prefix("body:") {
                Some(b) => used_bodies.iter().any(|u| u == b),
                None => used_coordinates.contains(x),
            })
            .map(|x| x.trim_start_matches("body:"))
            .collect();
        if !touches.is_empty() {
            return Err(unsupported(
                format!("{} {}", c.kind, c.name),
                format!(
                    "constrains {} of the imported legs; legforce cannot impose constraints (the coordinates would move independently, not as the model couples them)",
                    touches.join(", ")
                ),
            ));
        }
    }
    let baseline = measure_baseline(osim, map)?;
    let credit = credit_for(osim, &source, map.all_muscles);
    let sidecar = Sidecar {
        format: FORMAT.into(),
        credit: credit.clone(),
        source,
        units: "SI: metres, radians, newtons, kilograms; frames and coordinate signs as OpenSim gait2392".into(),
        body_mass_kg: osim.total_mass_kg(),
        baseline,
        coupled_translations: coupled,
        spatial_joints: spatial,
        wrap_objects,
        muscles,
    };
    let body = urdf_rs::write_to_string(&robot).map_err(|e| unsupported("urdf", e.to_string()))?;
    let urdf = format!("<!-- {} -->\n{}\n", credit.replace("--", "-"), body.trim_end());
    let title = if osim.name == GAIT2392 {
        "legforce musculoskeletal model: musculoskeletal/delp1990".to_string()
    } else {
        format!("legforce musculoskeletal model imported from the OpenSim model {} ({})", osim.name, sidecar.source.osim_model)
    };
    let held = if notes.is_empty() { String::new() } else { format!("\nImport notes:\n{}\n", notes.iter().map(|n| format!("- {n}\n")).collect::<String>()) };
    let notice = format!(
        "{title}\n\n{credit}\n{held}\nCredits of the source model ({}):\n{}\n",
        sidecar.source.osim_model, osim.credits
    );
    Ok(Imported { urdf, sidecar, notice, notes })
}

impl Imported {
    pub fn write(&self, dir: &Path) -> Result<(), ImportError> {
        let io = |e: std::io::Error| ImportError::Io { path: dir.display().to_string(), reason: e.to_string() };
        std::fs::create_dir_all(dir).map_err(io)?;
        let json = serde_json::to_string_pretty(&self.sidecar).map_err(|e| unsupported("sidecar", e.to_string()))? + "\n";
        // Write to temporary names first so a failure never leaves a half-written model.
        for (name, text) in [("model.urdf", &self.urdf), ("muscles.json", &json), ("NOTICE", &self.notice)] {
            let tmp = dir.join(format!(".{name}.tmp"));
            std::fs::write(&tmp, text).map_err(io)?;
            std::fs::rename(&tmp, dir.join(name)).map_err(io)?;
        }
        Ok(())
    }
}

fn suffix(map: &MuscleMap, side: Side) -> &str {
    match side {
        Side::Right => &map.sides.right,
        Side::Left => &map.sides.left,
    }
}

fn link(name: &str, mass: f64, com: &Vector3<f64>, i: &nalgebra::Matrix3<f64>) -> urdf_rs::Link {
    urdf_rs::Link {
        name: name.into(),
        inertial: urdf_rs::Inertial {
            origin: urdf_rs::Pose { xyz: urdf_rs::Vec3([com.x, com.y, com.z]), rpy: urdf_rs::Vec3([0.0; 3]) },
            mass: urdf_rs::Mass { value: mass },
            inertia: urdf_rs::Inertia { ixx: i[(0, 0)], ixy: i[(0, 1)], ixz: i[(0, 2)], iyy: i[(1, 1)], iyz: i[(1, 2)], izz: i[(2, 2)] },
        },
        visual: vec![],
        collision: vec![],
    }
}

/// OpenSim orientation (body-fixed X-Y-Z) as a rotation.
pub fn xyz_body_fixed(o: &Vector3<f64>) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::x_axis(), o.x)
        * Rotation3::from_axis_angle(&Vector3::y_axis(), o.y)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), o.z)
}

fn pose(iso: &Isometry3<f64>) -> urdf_rs::Pose {
    let t = iso.translation.vector;
    let (r, p, y) = iso.rotation.euler_angles();
    urdf_rs::Pose { xyz: urdf_rs::Vec3([t.x, t.y, t.z]), rpy: urdf_rs::Vec3([r, p, y]) }
}

fn is_zero_constant(f: &Function) -> bool {
    f.is_constant() && f.value(0.0) == 0.0
}

/// One OpenSim CustomJoint becomes a chain of URDF joints: one revolute per
/// rotation (body-fixed order, through massless links), the translation in
/// the first joint's origin (its coordinate dependence in the sidecar).
fn convert_joint(
    osim: &OsimModel,
    j: &OsimJoint,
    fixed: bool,
    robot: &mut urdf_rs::Robot,
    coupled: &mut Vec<CoupledSpec>,
) -> Result<(), ImportError> {
    let el = format!("joint {}", j.name);
    let child_offset = j.child.translation_m != Vector3::zeros() || j.child.orientation_xyz_rad != Vector3::zeros();
    if child_offset && !fixed {
        return Err(unsupported(&el, "a child offset frame other than the body frame cannot be expressed in URDF"));
    }
    let child = osim.body(&j.child.body).ok_or_else(|| unsupported(&el, format!("child body {} missing", j.child.body)))?;
    // Translation: constant part and at most one coordinate-dependent set (the knee).
    let canonical = [Vector3::x(), Vector3::y(), Vector3::z()];
    let rotations: Vec<_> = j.rotations.iter().filter(|r| !is_zero_constant(&r.function)).collect();
    // A joint imported as revolute has its origin at coordinate 0 (the loader adds
    // t(q) - t(0) for a coupled translation), so its translations are evaluated at 0,
    // never at OpenSim's <default_value>; a joint imported as fixed holds its default.
    let held = fixed || rotations.is_empty();
    let at = |coord: Option<&str>| if held { default_of(j, coord) } else { 0.0 };
    let mut t0 = Vector3::zeros();
    let mut moving_coord: Option<String> = None;
    for (k, ta) in j.translations.iter().enumerate() {
        t0 += ta.axis * ta.function.value(at(ta.coordinate.as_deref()));
        if !ta.function.is_constant() {
            if (ta.axis - canonical[k]).norm() > 0.0 {
                return Err(unsupported(&el, "coordinate-dependent translations must be along the frame's x, y, z"));
            }
            match &moving_coord {
                Some(c) if Some(c) != ta.coordinate.as_ref() => return Err(unsupported(&el, "translations depend on more than one coordinate")),
                _ => moving_coord = ta.coordinate.clone(),
            }
        }
    }
    let offset = Isometry3::from_parts(Translation3::from(j.parent.translation_m), UnitQuaternion::from_rotation_matrix(&xyz_body_fixed(&j.parent.orientation_xyz_rad)));
    let mut origin = offset * Translation3::from(t0);
    let first_joint_name;
    if held {
        for r in &rotations {
            let q = r.function.value(default_of(j, r.coordinate.as_deref()));
            origin *= UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(r.axis), q);
        }
        if moving_coord.is_some() {
            return Err(unsupported(&el, "a fixed joint cannot have coordinate-dependent translations"));
        }
        if child_offset {
            origin *= super::urdf::frame_pose(&frame_spec(&j.child)).inverse();
        }
        first_joint_name = j.name.clone();
        robot.joints.push(urdf_joint(&j.name, urdf_rs::JointType::Fixed, pose(&origin), &j.parent.body, &child.name, None));
    } else {
        let mut parent = j.parent.body.clone();
        first_joint_name = rotations[0].coordinate.clone().unwrap_or_default();
        for (k, r) in rotations.iter().enumerate() {
            let coord_name = r.coordinate.as_ref().ok_or_else(|| unsupported(&el, "a constant non-zero rotation is not supported"))?;
            match &r.function {
                Function::Linear { slope, intercept } if *slope == 1.0 && *intercept == 0.0 => {}
                _ => return Err(unsupported(&el, format!("rotation about {coord_name} must be the identity function of the coordinate"))),
            }
            let coord = j.coordinates.iter().find(|c| &c.name == coord_name).ok_or_else(|| unsupported(&el, format!("coordinate {coord_name} not in joint")))?;
            let last = k + 1 == rotations.len();
            let child_link = if last { child.name.clone() } else { format!("{}_frame{}", j.name, k + 1) };
            if !last {
                robot.links.push(link(&child_link, 0.0, &Vector3::zeros(), &nalgebra::Matrix3::zeros()));
            }
            let origin_k = pose(&if k == 0 { origin } else { Isometry3::identity() });
            let limit = urdf_rs::JointLimit { lower: coord.range_rad.0, upper: coord.range_rad.1, ..Default::default() };
            let mut uj = urdf_joint(coord_name, urdf_rs::JointType::Revolute, origin_k, &parent, &child_link, Some(limit));
            uj.axis = urdf_rs::Axis { xyz: urdf_rs::Vec3([r.axis.x, r.axis.y, r.axis.z]) };
            robot.joints.push(uj);
            parent = child_link;
        }
    }
    robot.links.push(link(&child.name, child.mass_kg, &child.com_m, &child.inertia));
    if let Some(c) = moving_coord {
        let f = |k: usize| j.translations[k].function.clone();
        coupled.push(CoupledSpec { joint: first_joint_name, coordinate: c, functions: [f(0), f(1), f(2)] });
    }
    Ok(())
}

fn urdf_joint(name: &str, joint_type: urdf_rs::JointType, origin: urdf_rs::Pose, parent: &str, child: &str, limit: Option<urdf_rs::JointLimit>) -> urdf_rs::Joint {
    urdf_rs::Joint {
        name: name.into(),
        joint_type,
        origin,
        parent: urdf_rs::LinkName { link: parent.into() },
        child: urdf_rs::LinkName { link: child.into() },
        axis: urdf_rs::Axis::default(),
        limit: limit.unwrap_or_default(),
        calibration: None,
        dynamics: None,
        mimic: None,
        safety_controller: None,
    }
}

fn default_of(j: &OsimJoint, coord: Option<&str>) -> f64 {
    coord.and_then(|c| j.coordinates.iter().find(|x| x.name == c)).map(|c| c.default_rad).unwrap_or(0.0)
}

/// A joint the revolute URDF chain cannot carry exactly: another joint type, a
/// child offset frame, a rotation that is not the identity of its coordinate, or
/// a coordinate a coupler drives.
fn needs_spatial(j: &OsimJoint, couplers: &[&Coupler]) -> bool {
    let offset = j.child.translation_m != Vector3::zeros() || j.child.orientation_xyz_rad != Vector3::zeros();
    let identity = |f: &Function| matches!(f, Function::Linear { slope, intercept } if *slope == 1.0 && *intercept == 0.0);
    let rotations = j.rotations.iter().filter(|r| !is_zero_constant(&r.function));
    let odd_rotation = rotations.clone().any(|r| r.coordinate.is_none() || !identity(&r.function));
    let shared = {
        let names: Vec<_> = rotations.filter_map(|r| r.coordinate.as_ref()).collect();
        names.iter().enumerate().any(|(i, n)| names[..i].contains(n))
    };
    let driven = j.coordinates.iter().any(|c| couplers.iter().any(|k| k.dependent == c.name));
    j.kind != "CustomJoint" || offset || odd_rotation || shared || driven
}

fn frame_spec(f: &OffsetFrame) -> FrameSpec {
    let a = |v: &Vector3<f64>| [v.x, v.y, v.z];
    FrameSpec { translation: a(&f.translation_m), orientation_xyz: a(&f.orientation_xyz_rad) }
}

/// A joint in OpenSim's own terms (the sidecar's `spatial_joints`); the URDF gets a
/// fixed joint of the same name posed at coordinate 0.
fn convert_spatial(osim: &OsimModel, j: &OsimJoint, couplers: &[&Coupler], leg_coordinate: &dyn Fn(&str) -> bool, robot: &mut urdf_rs::Robot) -> Result<SpatialSpec, ImportError> {
    let el = format!("joint {}", j.name);
    let child = osim.body(&j.child.body).ok_or_else(|| unsupported(&el, format!("child body {} missing", j.child.body)))?;
    let axis = |ta: &TransformAxis| -> Result<Option<AxisSpec>, ImportError> {
        if is_zero_constant(&ta.function) {
            return Ok(None);
        }
        let a = [ta.axis.x, ta.axis.y, ta.axis.z];
        let Some(name) = ta.coordinate.as_ref().filter(|_| !ta.function.is_constant()) else {
            return Ok(Some(AxisSpec { axis: a, coordinate: None, function: Function::Constant { value: ta.function.value(0.0) } }));
        };
        if leg_coordinate(name) {
            return Ok(Some(AxisSpec { axis: a, coordinate: Some(name.clone()), function: ta.function.clone() }));
        }
        match couplers.iter().find(|k| &k.dependent == name) {
            Some(k) => Ok(Some(AxisSpec {
                axis: a,
                coordinate: Some(k.independent.clone()),
                function: Function::Composed { outer: Box::new(ta.function.clone()), inner: Box::new(k.function.clone()) },
            })),
            None => Err(unsupported(&el, format!("coordinate {name} is neither a leg coordinate of the map nor driven from one by a CoordinateCouplerConstraint"))),
        }
    };
    let mut rotations = Vec::new();
    for r in &j.rotations {
        rotations.extend(axis(r)?);
    }
    let mut translations = Vec::new();
    for t in &j.translations {
        translations.extend(axis(t)?);
    }
    let coordinates = j.coordinates.iter().filter(|c| leg_coordinate(&c.name)).map(|c| RangeSpec { coordinate: c.name.clone(), range: [c.range_rad.0, c.range_rad.1] }).collect();
    let spec = SpatialSpec { joint: j.name.clone(), parent_offset: frame_spec(&j.parent), child_offset: frame_spec(&j.child), rotations, translations, coordinates };
    // The pose at coordinate 0, for URDF viewers; legforce moves the joint from the sidecar.
    let frame = |f: &FrameSpec| super::urdf::frame_pose(f);
    let axes = |list: &[AxisSpec]| -> Vec<super::JointAxis> {
        list.iter()
            .map(|a| super::JointAxis { axis: nalgebra::Unit::new_normalize(Vector3::from(a.axis)), coordinate: None, function: Function::Constant { value: a.function.value(0.0) } })
            .collect()
    };
    let at_zero = super::SpatialJoint { parent_offset: frame(&spec.parent_offset), child_in_joint: frame(&spec.child_offset).inverse(), rotations: axes(&spec.rotations), translations: axes(&spec.translations), own: vec![] };
    let origin = at_zero.parent_offset * at_zero.motion(&[0.0; super::N_COORD]) * at_zero.child_in_joint;
    robot.joints.push(urdf_joint(&j.name, urdf_rs::JointType::Fixed, pose(&origin), &j.parent.body, &child.name, None));
    robot.links.push(link(&child.name, child.mass_kg, &child.com_m, &child.inertia));
    Ok(spec)
}

/// A generic map's muscles: every muscle of the right leg that the left has too
/// and whose path lies on the root and leg bodies, under its own name.
fn generic_muscles(osim: &OsimModel, map: &MuscleMap, notes: &mut Vec<String>) -> Result<Vec<MapMuscle>, ImportError> {
    let (r, l) = (&map.sides.right, &map.sides.left);
    let on_leg = |m: &super::osim::OsimMuscle, sfx: &str| m.path.iter().all(|p| p.body == map.root_body || map.leg_bodies.iter().any(|b| format!("{b}{sfx}") == p.body));
    let mut out = Vec::new();
    let names = osim.muscles.iter().map(|m| &m.name).chain(osim.unsupported_muscles.iter().map(|u| &u.name));
    for name in names {
        let Some(base) = name.strip_suffix(r.as_str()) else { continue };
        if map.excluded_elements.iter().any(|e| e == base) {
            continue;
        }
        let (right, left) = (osim.muscle_checked(name)?, osim.muscle_checked(&format!("{base}{l}"))?);
        let (Some(right), Some(left)) = (right, left) else {
            notes.push(format!("muscle {name} left out: the other leg has no {base}{l}"));
            continue;
        };
        if !on_leg(right, r) || !on_leg(left, l) {
            notes.push(format!("muscle {base} left out: its path leaves the root and leg bodies"));
            continue;
        }
        let strength_n = right.max_isometric_force_n;
        if strength_n != left.max_isometric_force_n {
            return Err(unsupported(format!("muscle {base}"), format!("the legs' maximum isometric forces differ ({} and {} N): one muscle name cannot carry both", strength_n, left.max_isometric_force_n)));
        }
        out.push(MapMuscle {
            name: base.to_string(),
            strength_n,
            pcsa_cm2: strength_n / SPECIFIC_TENSION_N_PER_CM2,
            pennation_deg: right.pennation_rad.unwrap_or(0.0).to_degrees(),
            group: None,
            elements: vec![MapElement { osim: base.to_string(), delp_strength_n: None }],
        });
    }
    if out.is_empty() {
        return Err(ImportError::Map { field: "all_muscles".into(), reason: format!("the model has no muscle of both legs (suffixes {r} and {l})") });
    }
    Ok(out)
}

fn convert_muscle(osim: &OsimModel, map: &MuscleMap, m: &MapMuscle, side: Side) -> Result<MuscleSpec, ImportError> {
    let field = format!("muscles.{}", m.name);
    if !(m.strength_n > 0.0 && m.strength_n.is_finite()) {
        return Err(ImportError::Map { field: format!("{field}.strength_N"), reason: "must be a positive number".into() });
    }
    if m.elements.is_empty() {
        return Err(ImportError::Map { field: format!("{field}.elements"), reason: "no OpenSim element".into() });
    }
    let delp_total: f64 = m.elements.iter().map(|e| e.delp_strength_n.unwrap_or(0.0)).sum();
    if m.elements.len() > 1 && m.elements.iter().any(|e| e.delp_strength_n.is_none_or(|s| s <= 0.0)) {
        return Err(ImportError::Map { field: format!("{field}.elements"), reason: "a muscle of several elements needs delp_strength_N > 0 on each".into() });
    }
    let sfx = suffix(map, side);
    let mut elements = Vec::new();
    for e in &m.elements {
        if map.excluded_elements.contains(&e.osim) {
            return Err(ImportError::Map { field: format!("{field}.elements"), reason: format!("{} is listed as excluded", e.osim) });
        }
        let name = format!("{}{sfx}", e.osim);
        let om = osim.muscle_checked(&name)?.ok_or_else(|| ImportError::Map { field: format!("{field}.elements"), reason: format!("no OpenSim muscle {name}") })?;
        let share = if m.elements.len() == 1 { 1.0 } else { e.delp_strength_n.unwrap() / delp_total };
        let path = om
            .path
            .iter()
            .map(|p| {
                let arr = |v: &Vector3<f64>| [v.x, v.y, v.z];
                match &p.kind {
                    OsimPointKind::Fixed { location_m } => PointSpec { name: p.name.clone(), body: p.body.clone(), location: Some(arr(location_m)), condition: None, moving: None },
                    OsimPointKind::Conditional { location_m, coordinate, range_rad } => PointSpec {
                        name: p.name.clone(),
                        body: p.body.clone(),
                        location: Some(arr(location_m)),
                        condition: Some(ConditionSpec { coordinate: coordinate.clone(), range: [range_rad.0, range_rad.1] }),
                        moving: None,
                    },
                    OsimPointKind::Moving { x, y, z } => {
                        let ax = |a: &(String, Function)| MovingAxisSpec { coordinate: a.0.clone(), function: a.1.clone() };
                        PointSpec { name: p.name.clone(), body: p.body.clone(), location: None, condition: None, moving: Some([ax(x), ax(y), ax(z)]) }
                    }
                }
            })
            .collect();
        let mut wraps = Vec::new();
        for w in &om.wraps {
            let what = format!("muscle {name}: wrap object {}", w.wrap_object);
            let o = osim.wrap_object(&w.wrap_object).ok_or_else(|| unsupported(&what, "is not in any body's WrapObjectSet"))?;
            if o.kind != "WrapCylinder" {
                return Err(unsupported(&what, format!("is a {}; legforce implements OpenSim's WrapCylinder only (WrapEllipsoid, WrapSphere and WrapTorus are not)", o.kind)));
            }
            super::parse_quadrant(&o.quadrant).map_err(|e| unsupported(&what, e))?;
            // OpenSim skips an inactive wrap object.
            if o.active {
                wraps.push(PathWrapSpec { wrap_object: o.name.clone(), range: [w.range.0, w.range.1] });
            }
        }
        elements.push(ElementSpec { osim: name, share, optimal_fiber_length_m: om.optimal_fiber_length_m, tendon_slack_length_m: om.tendon_slack_length_m, path, wraps });
    }
    Ok(MuscleSpec { name: m.name.clone(), side, group: m.group, strength_n: m.strength_n, pcsa_cm2: m.pcsa_cm2, pennation_deg: m.pennation_deg, elements })
}

/// Baseline segment lengths as the .osim defines them (right leg, default pose).
fn measure_baseline(osim: &OsimModel, map: &MuscleMap) -> Result<BaselineLengths, ImportError> {
    let (r, l) = (&map.sides.right, &map.sides.left);
    let hip = |s: &str| osim.joint_to(&format!("femur{s}")).map(|j| j.parent.translation_m);
    let (hr, hl) = (hip(r), hip(l));
    let knee = osim.joint_to(&format!("tibia{r}"));
    let ankle = osim.joint_to(&format!("talus{r}"));
    match (hr, hl, knee, ankle) {
        (Some(hr), Some(hl), Some(knee), Some(ankle)) => {
            let t: Vector3<f64> = knee.translations.iter().map(|ta| ta.axis * ta.function.value(0.0)).sum();
            Ok(BaselineLengths { hip_to_hip_m: (hr - hl).norm(), femur_m: (knee.parent.translation_m + t).norm(), leg_m: ankle.parent.translation_m.norm() })
        }
        _ => Err(unsupported("model", "hip, knee and ankle joints are needed to measure the segments")),
    }
}
