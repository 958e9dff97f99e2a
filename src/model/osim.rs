//! Reading an OpenSim 4 `.osim` document: the only file that knows OpenSim's XML.
//!
//! It extracts what the leg model needs (bodies, CustomJoints with their
//! SpatialTransform, muscle geometry paths, coordinate couplers) into plain
//! structs. What it cannot represent exactly (other joint types, wrap
//! objects, unknown function types) is kept as the reason, naming the
//! element, and refused only when the importer uses that joint or muscle: a
//! model's arms or unmapped muscles are no reason to refuse its legs.
//! OpenSim 3.x documents (`Version` below 40000) are refused with the way to
//! convert them; OpenSim's `::`-qualified tag names (e.g.
//! `HuntCrossleyForce::ContactParametersSet`) are read.

use super::function::{Function, PiecewiseLinear, SimmSpline};
use nalgebra::{Matrix3, Vector3};
use roxmltree::{Document, Node};
use thiserror::Error;

#[derive(Debug, Error)]
pub enum OsimError {
    #[error("cannot read {path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("not an OpenSim XML document: {0}")]
    Xml(String),
    #[error("{element}: {reason}")]
    Invalid { element: String, reason: String },
    /// A document of another OpenSim format version.
    #[error("{0}")]
    Version(String),
}

/// Largest `.osim` document read (32 MiB; the public models are under 1 MB).
pub const OSIM_MAX_BYTES: usize = 32 * 1024 * 1024;
/// Most XML nodes (elements, text, comments...) in one document (the public models: about 15 000).
pub const OSIM_MAX_NODES: u32 = 1_000_000;
/// Deepest element nesting (the public models: 11 to 14). Bounds the recursion
/// over nested functions (`MultiplierFunction`) too.
pub const OSIM_MAX_DEPTH: usize = 64;

fn invalid(element: impl Into<String>, reason: impl Into<String>) -> OsimError {
    OsimError::Invalid { element: element.into(), reason: reason.into() }
}

#[derive(Clone, Debug)]
pub struct OsimBody {
    pub name: String,
    pub mass_kg: f64,
    /// Centre of mass in the body frame, m.
    pub com_m: Vector3<f64>,
    /// Inertia about the centre of mass, body axes, kg m^2.
    pub inertia: Matrix3<f64>,
}

#[derive(Clone, Debug)]
pub struct OsimCoordinate {
    pub name: String,
    pub range_rad: (f64, f64),
    pub default_rad: f64,
    /// `<locked>true</locked>`: OpenSim holds the coordinate at its value.
    pub locked: bool,
}

/// A `CoordinateCouplerConstraint` (or another constraint) and the
/// coordinates it ties together.
#[derive(Clone, Debug)]
pub struct OsimConstraint {
    pub kind: String,
    pub name: String,
    pub coordinates: Vec<String>,
    /// A CoordinateCouplerConstraint of one independent coordinate: what it imposes.
    pub coupler: Option<Coupler>,
}

/// `dependent = scale_factor * function(independent)`, as OpenSim's
/// CoordinateCouplerConstraint holds it.
#[derive(Clone, Debug)]
pub struct Coupler {
    pub independent: String,
    pub dependent: String,
    /// The coupler function with its scale factor applied.
    pub function: Function,
}

/// A joint or muscle the reader cannot represent: why, kept until used.
#[derive(Clone, Debug)]
pub struct Unsupported {
    pub name: String,
    /// For a joint: its child body.
    pub child_body: String,
    pub reason: String,
}

/// One of the six TransformAxis of a SpatialTransform.
#[derive(Clone, Debug)]
pub struct TransformAxis {
    /// Unit axis. Rotation axes are successive body-fixed axes; translation axes are in the parent offset frame.
    pub axis: Vector3<f64>,
    /// The coordinate the function takes (None for a constant).
    pub coordinate: Option<String>,
    pub function: Function,
}

#[derive(Clone, Debug)]
pub struct OffsetFrame {
    pub body: String,
    pub translation_m: Vector3<f64>,
    /// OpenSim body-fixed X-Y-Z rotation sequence, rad.
    pub orientation_xyz_rad: Vector3<f64>,
}

#[derive(Clone, Debug)]
pub struct OsimJoint {
    pub name: String,
    /// OpenSim's joint type (`CustomJoint`, `PinJoint`, `WeldJoint`).
    pub kind: String,
    pub parent: OffsetFrame,
    pub child: OffsetFrame,
    pub coordinates: Vec<OsimCoordinate>,
    pub rotations: [TransformAxis; 3],
    pub translations: [TransformAxis; 3],
}

#[derive(Clone, Debug)]
pub enum OsimPointKind {
    Fixed { location_m: Vector3<f64> },
    Conditional { location_m: Vector3<f64>, coordinate: String, range_rad: (f64, f64) },
    Moving { x: (String, Function), y: (String, Function), z: (String, Function) },
}

#[derive(Clone, Debug)]
pub struct OsimPathPoint {
    pub name: String,
    pub body: String,
    pub kind: OsimPointKind,
}

#[derive(Clone, Debug)]
pub struct OsimMuscle {
    pub name: String,
    pub max_isometric_force_n: f64,
    /// Hill-model optimal fibre length and tendon slack length, m (absent in path-only actuators).
    pub optimal_fiber_length_m: Option<f64>,
    pub tendon_slack_length_m: Option<f64>,
    /// Pennation angle at optimal fibre length, rad (Hill-type muscles).
    pub pennation_rad: Option<f64>,
    pub path: Vec<OsimPathPoint>,
    /// The path's PathWraps, in order.
    pub wraps: Vec<OsimPathWrap>,
}

#[derive(Clone, Debug)]
pub struct OsimPathWrap {
    pub wrap_object: String,
    /// OpenSim's 1-based first and last path points (-1: the path's ends).
    pub range: (i32, i32),
}

/// A wrap object of a body's WrapObjectSet. Only WrapCylinder's dimensions are read;
/// another type keeps its kind, refused by name where a path uses it.
#[derive(Clone, Debug)]
pub struct OsimWrapObject {
    pub name: String,
    pub kind: String,
    pub body: String,
    pub active: bool,
    pub translation_m: Vector3<f64>,
    pub orientation_xyz_rad: Vector3<f64>,
    pub quadrant: String,
    pub radius_m: f64,
    pub length_m: f64,
}

#[derive(Clone, Debug)]
pub struct OsimModel {
    pub name: String,
    pub credits: String,
    pub gravity: Vector3<f64>,
    pub bodies: Vec<OsimBody>,
    pub joints: Vec<OsimJoint>,
    pub muscles: Vec<OsimMuscle>,
    /// Joints that are not CustomJoints or that use what cannot be imported.
    pub unsupported_joints: Vec<Unsupported>,
    /// Muscles whose path cannot be imported (wrap objects, point types).
    pub unsupported_muscles: Vec<Unsupported>,
    /// Enabled constraints of the ConstraintSet.
    pub constraints: Vec<OsimConstraint>,
    pub wrap_objects: Vec<OsimWrapObject>,
}

/// OpenSim tag names may hold `::` (`HuntCrossleyForce::ContactParameters`),
/// which XML reads as a namespace prefix: rewritten to `__` inside tag names
/// only (text and attribute values are left alone).
fn unqualify_tags(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.contains("::") {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find('<') {
        out.push_str(&rest[..=i]);
        rest = &rest[i + 1..];
        let skip = usize::from(rest.starts_with('/'));
        let end = skip + rest[skip..].find(|c: char| c.is_whitespace() || c == '>' || c == '/').unwrap_or(rest.len() - skip);
        out.push_str(&rest[..end].replace("::", "__"));
        rest = &rest[end..];
    }
    out.push_str(rest);
    std::borrow::Cow::Owned(out)
}

impl OsimModel {
    pub fn from_file(path: &std::path::Path) -> Result<Self, OsimError> {
        use std::io::Read;
        let io = |source| OsimError::Io { path: path.display().to_string(), source };
        let mut text = String::new();
        std::fs::File::open(path)
            .map_err(io)?
            .take(OSIM_MAX_BYTES as u64 + 1)
            .read_to_string(&mut text)
            .map_err(io)?;
        Self::parse(&text)
    }

    /// Parse a document within the budgets: at most [`OSIM_MAX_BYTES`],
    /// [`OSIM_MAX_NODES`] nodes and [`OSIM_MAX_DEPTH`] levels of elements
    /// (checked before the model is read from the tree).
    pub fn parse(text: &str) -> Result<Self, OsimError> {
        if text.len() > OSIM_MAX_BYTES {
            return Err(OsimError::Xml(format!("the document is larger than the ceiling of {OSIM_MAX_BYTES} bytes")));
        }
        let opts = roxmltree::ParsingOptions { nodes_limit: OSIM_MAX_NODES, ..Default::default() };
        let text = unqualify_tags(text);
        let doc = Document::parse_with_options(&text, opts).map_err(|e| match e {
            roxmltree::Error::NodesLimitReached => {
                OsimError::Xml(format!("more than the ceiling of {OSIM_MAX_NODES} XML nodes"))
            }
            e => OsimError::Xml(e.to_string()),
        })?;
        check_depth(&doc)?;
        if let Some(v) = doc.descendants().find(|n| n.has_tag_name("OpenSimDocument")).and_then(|d| d.attribute("Version")) {
            match v.trim().parse::<u32>() {
                Ok(n) if n < 40000 => {
                    return Err(OsimError::Version(format!(
                        "an OpenSim 3.x document (OpenSimDocument Version {n}); legforce reads the OpenSim 4 format: convert it with OpenSim 4 (Python: opensim.Model(path).printToXML(out))"
                    )))
                }
                _ => {}
            }
        }
        let model = doc
            .descendants()
            .find(|n| n.has_tag_name("Model"))
            .ok_or_else(|| OsimError::Xml("no <Model> element".into()))?;
        let name = model.attribute("name").unwrap_or("").to_string();
        let credits = child_text(model, "credits").unwrap_or_default();
        let gravity = match child(model, "gravity") {
            Some(g) => vec3(g, "Model/gravity")?,
            None => Vector3::new(0.0, -9.80665, 0.0),
        };
        let bodies = set_objects(model, "BodySet")
            .filter(|n| n.has_tag_name("Body"))
            .map(parse_body)
            .collect::<Result<Vec<_>, _>>()?;
        let mut wrap_objects = Vec::new();
        for b in set_objects(model, "BodySet").filter(|n| n.has_tag_name("Body")).chain(child(model, "Ground")) {
            for w in set_objects(b, "WrapObjectSet") {
                wrap_objects.push(parse_wrap_object(w, b.attribute("name").unwrap_or("ground"))?);
            }
        }
        let mut joints = Vec::new();
        let mut unsupported_joints = Vec::new();
        for j in set_objects(model, "JointSet") {
            let jname = j.attribute("name").unwrap_or("?").to_string();
            let parsed = match j.tag_name().name() {
                "CustomJoint" => parse_custom_joint(j),
                "PinJoint" | "WeldJoint" => parse_fixed_axis_joint(j),
                other => Err(invalid(format!("joint {jname}"), format!("{other} is not supported (CustomJoint, PinJoint and WeldJoint are)"))),
            };
            match parsed {
                Ok(pj) => joints.push(pj),
                Err(e) => {
                    let child_body = parse_offset_frame(j, "socket_child_frame", &jname).map(|f| f.body).unwrap_or_default();
                    unsupported_joints.push(Unsupported { name: jname, child_body, reason: e.to_string() });
                }
            }
        }
        let mut muscles = Vec::new();
        let mut unsupported_muscles = Vec::new();
        for f in set_objects(model, "ForceSet") {
            if let Some(path) = child(f, "GeometryPath") {
                match parse_muscle(f, path) {
                    Ok(m) => muscles.push(m),
                    Err(e) => unsupported_muscles.push(Unsupported {
                        name: f.attribute("name").unwrap_or("?").to_string(),
                        child_body: String::new(),
                        reason: e.to_string(),
                    }),
                }
            }
        }
        let mut constraints = Vec::new();
        for c in set_objects(model, "ConstraintSet") {
            let enforced = child_text(c, "isEnforced").is_none_or(|e| e != "false") && child_text(c, "isDisabled").is_none_or(|d| d != "true");
            if !enforced {
                continue;
            }
            let mut coordinates: Vec<String> = Vec::new();
            for tag in ["independent_coordinate_names", "dependent_coordinate_name", "coordinate_names"] {
                coordinates.extend(child_text(c, tag).unwrap_or_default().split_whitespace().map(String::from));
            }
            let bodies: Vec<String> = ["socket_body_1", "socket_body_2", "socket_body", "socket_frame_1", "socket_frame_2"]
                .iter()
                .filter_map(|t| child_text(c, t))
                .map(|b| body_of_socket(&b))
                .collect();
            coordinates.extend(bodies.into_iter().map(|b| format!("body:{b}")));
            let cname = c.attribute("name").unwrap_or("?").to_string();
            let coupler = if c.has_tag_name("CoordinateCouplerConstraint") { parse_coupler(c, &cname)? } else { None };
            constraints.push(OsimConstraint { kind: c.tag_name().name().to_string(), name: cname, coordinates, coupler });
        }
        Ok(OsimModel { name, credits, gravity, bodies, joints, muscles, unsupported_joints, unsupported_muscles, constraints, wrap_objects })
    }

    pub fn wrap_object(&self, name: &str) -> Option<&OsimWrapObject> {
        self.wrap_objects.iter().find(|w| w.name == name)
    }

    pub fn body(&self, name: &str) -> Option<&OsimBody> {
        self.bodies.iter().find(|b| b.name == name)
    }

    pub fn muscle(&self, name: &str) -> Option<&OsimMuscle> {
        self.muscles.iter().find(|m| m.name == name)
    }

    /// The muscle `name`, or why it cannot be imported.
    pub fn muscle_checked(&self, name: &str) -> Result<Option<&OsimMuscle>, OsimError> {
        match self.unsupported_muscles.iter().find(|u| u.name == name) {
            Some(u) => Err(invalid(format!("muscle {name}"), u.reason.clone())),
            None => Ok(self.muscle(name)),
        }
    }

    /// The joint whose child frame is fixed in body `child`.
    pub fn joint_to(&self, child: &str) -> Option<&OsimJoint> {
        self.joints.iter().find(|j| j.child.body == child)
    }

    /// The joint to body `child`, or why it cannot be imported.
    pub fn joint_to_checked(&self, child: &str) -> Result<Option<&OsimJoint>, OsimError> {
        match self.unsupported_joints.iter().find(|u| u.child_body == child) {
            Some(u) => Err(invalid(format!("joint {} (to body {child})", u.name), u.reason.clone())),
            None => Ok(self.joint_to(child)),
        }
    }

    pub fn total_mass_kg(&self) -> f64 {
        self.bodies.iter().map(|b| b.mass_kg).sum()
    }
}

/// Element nesting within [`OSIM_MAX_DEPTH`]: one pass in document order
/// (a parent comes before its children).
fn check_depth(doc: &Document) -> Result<(), OsimError> {
    let mut depth = vec![0u32; doc.descendants().count()];
    for n in doc.descendants() {
        let d = n.parent().map_or(0, |p| depth[p.id().get_usize()] + 1);
        depth[n.id().get_usize()] = d;
        if d as usize > OSIM_MAX_DEPTH {
            let pos = doc.text_pos_at(n.range().start);
            return Err(OsimError::Xml(format!(
                "elements nested more than {OSIM_MAX_DEPTH} deep (the ceiling) at line {}",
                pos.row
            )));
        }
    }
    Ok(())
}

fn child<'a, 'i>(n: Node<'a, 'i>, tag: &str) -> Option<Node<'a, 'i>> {
    n.children().find(|c| c.has_tag_name(tag))
}

fn child_text(n: Node, tag: &str) -> Option<String> {
    child(n, tag).map(|c| c.text().unwrap_or("").trim().to_string())
}

fn set_objects<'a, 'i>(model: Node<'a, 'i>, set: &str) -> impl Iterator<Item = Node<'a, 'i>> {
    child(model, set)
        .and_then(|s| child(s, "objects"))
        .into_iter()
        .flat_map(|o| o.children().filter(|c| c.is_element()))
}

fn numbers(n: Node, what: &str) -> Result<Vec<f64>, OsimError> {
    let text = n.text().unwrap_or("");
    text.split_whitespace()
        .map(|t| t.parse::<f64>().map_err(|_| invalid(what, format!("'{t}' is not a number"))))
        .collect()
}

fn required<'a, 'i>(n: Node<'a, 'i>, tag: &str, owner: &str) -> Result<Node<'a, 'i>, OsimError> {
    child(n, tag).ok_or_else(|| invalid(owner, format!("missing <{tag}>")))
}

fn scalar(n: Node, tag: &str, owner: &str) -> Result<f64, OsimError> {
    let v = numbers(required(n, tag, owner)?, &format!("{owner}/{tag}"))?;
    match v.as_slice() {
        [x] if x.is_finite() => Ok(*x),
        _ => Err(invalid(format!("{owner}/{tag}"), "expected one finite number")),
    }
}

fn vec3(n: Node, what: &str) -> Result<Vector3<f64>, OsimError> {
    let v = numbers(n, what)?;
    match v.as_slice() {
        [x, y, z] if v.iter().all(|a| a.is_finite()) => Ok(Vector3::new(*x, *y, *z)),
        _ => Err(invalid(what, format!("expected three finite numbers, got {:?}", v))),
    }
}

/// `/bodyset/femur_r` -> `femur_r`; `ground` stays.
fn body_of_socket(path: &str) -> String {
    path.rsplit('/').next().unwrap_or(path).to_string()
}

fn parse_wrap_object(w: Node, body: &str) -> Result<OsimWrapObject, OsimError> {
    let name = w.attribute("name").unwrap_or("").to_string();
    let kind = w.tag_name().name().to_string();
    let owner = format!("wrap object {name}");
    let cylinder = kind == "WrapCylinder";
    let v3 = |tag: &str| child(w, tag).map(|n| vec3(n, &format!("{owner}/{tag}"))).transpose().map(|v| v.unwrap_or_else(Vector3::zeros));
    let dimension = |tag: &str| -> Result<f64, OsimError> {
        let v = scalar(w, tag, &owner)?;
        if v < 0.0 {
            return Err(invalid(format!("{owner}/{tag}"), "cannot be negative"));
        }
        Ok(v)
    };
    Ok(OsimWrapObject {
        body: body.to_string(),
        active: child_text(w, "active").is_none_or(|a| a != "false"),
        translation_m: v3("translation")?,
        orientation_xyz_rad: v3("xyz_body_rotation")?,
        quadrant: child_text(w, "quadrant").unwrap_or_else(|| "all".into()),
        radius_m: if cylinder { dimension("radius")? } else { 0.0 },
        length_m: if cylinder { dimension("length")? } else { 0.0 },
        name,
        kind,
    })
}

fn parse_body(b: Node) -> Result<OsimBody, OsimError> {
    let name = b.attribute("name").unwrap_or("").to_string();
    let owner = format!("body {name}");
    let mass_kg = scalar(b, "mass", &owner)?;
    let com_m = vec3(required(b, "mass_center", &owner)?, &format!("{owner}/mass_center"))?;
    let i = numbers(required(b, "inertia", &owner)?, &format!("{owner}/inertia"))?;
    if i.len() != 6 {
        return Err(invalid(format!("{owner}/inertia"), "expected [Ixx Iyy Izz Ixy Ixz Iyz]"));
    }
    let inertia = Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2]);
    Ok(OsimBody { name, mass_kg, com_m, inertia })
}

fn parse_function(holder: Node, owner: &str) -> Result<Function, OsimError> {
    let f = holder
        .children()
        .find(|c| c.is_element() && !matches!(c.tag_name().name(), "coordinates" | "axis"))
        .ok_or_else(|| invalid(owner, "missing function"))?;
    match f.tag_name().name() {
        "Constant" => Ok(Function::Constant { value: scalar(f, "value", owner)? }),
        "LinearFunction" => {
            let c = numbers(required(f, "coefficients", owner)?, owner)?;
            match c.as_slice() {
                [slope, intercept] => Ok(Function::Linear { slope: *slope, intercept: *intercept }),
                _ => Err(invalid(owner, "LinearFunction needs two coefficients")),
            }
        }
        // OpenSim 4.6 registers NaturalCubicSpline as an alias of SimmSpline: it loads
        // as a SimmSpline, with SimmSpline's coefficients (measured in
        // tests/opensim_functions.rs).
        kind @ ("SimmSpline" | "NaturalCubicSpline" | "PiecewiseLinearFunction") => {
            let x = numbers(required(f, "x", owner)?, owner)?;
            let y = numbers(required(f, "y", owner)?, owner)?;
            let function = if kind == "PiecewiseLinearFunction" { PiecewiseLinear::new(x, y).map(Function::PiecewiseLinear) } else { SimmSpline::new(x, y).map(Function::SimmSpline) };
            function.map_err(|e| invalid(owner, e))
        }
        "PolynomialFunction" => {
            let coefficients = numbers(required(f, "coefficients", owner)?, owner)?;
            if coefficients.is_empty() || coefficients.iter().any(|c| !c.is_finite()) {
                return Err(invalid(owner, "PolynomialFunction needs at least one finite coefficient"));
            }
            Ok(Function::Polynomial { coefficients })
        }
        "MultiplierFunction" => {
            let factor = scalar(f, "scale", owner)?;
            let inner = required(f, "function", owner)?;
            Ok(parse_function(inner, owner)?.scaled(factor))
        }
        other => Err(invalid(owner, format!("function type {other} is not supported"))),
    }
}

fn parse_offset_frame(joint: Node, socket: &str, owner: &str) -> Result<OffsetFrame, OsimError> {
    let frame_name = child_text(joint, socket).ok_or_else(|| invalid(owner, format!("missing <{socket}>")))?;
    let frames = child(joint, "frames");
    let frame = frames.and_then(|fs| {
        fs.children().find(|f| f.has_tag_name("PhysicalOffsetFrame") && f.attribute("name") == Some(frame_name.as_str()))
    });
    match frame {
        Some(f) => {
            let what = format!("{owner}/{frame_name}");
            Ok(OffsetFrame {
                body: body_of_socket(&child_text(f, "socket_parent").unwrap_or_default()),
                translation_m: vec3(required(f, "translation", &what)?, &what)?,
                orientation_xyz_rad: vec3(required(f, "orientation", &what)?, &what)?,
            })
        }
        // A socket straight to a body: the body frame itself.
        None => Ok(OffsetFrame {
            body: body_of_socket(&frame_name),
            translation_m: Vector3::zeros(),
            orientation_xyz_rad: Vector3::zeros(),
        }),
    }
}

fn parse_coordinates(j: Node) -> Result<Vec<OsimCoordinate>, OsimError> {
    let mut coordinates = Vec::new();
    if let Some(cs) = child(j, "coordinates") {
        for c in cs.children().filter(|c| c.has_tag_name("Coordinate")) {
            let cname = c.attribute("name").unwrap_or("").to_string();
            let what = format!("coordinate {cname}");
            let r = numbers(required(c, "range", &what)?, &what)?;
            if r.len() != 2 || r[0] > r[1] {
                return Err(invalid(what, "range must be two numbers, min <= max"));
            }
            let default_rad = child(c, "default_value").map(|d| numbers(d, &what)).transpose()?.and_then(|v| v.first().copied()).unwrap_or(0.0);
            let locked = child_text(c, "locked").is_some_and(|l| l == "true");
            coordinates.push(OsimCoordinate { name: cname, range_rad: (r[0], r[1]), default_rad, locked });
        }
    }
    Ok(coordinates)
}

/// A PinJoint (rotation about the joint frame's z) or WeldJoint (none) as the
/// SpatialTransform a CustomJoint would give it.
fn parse_fixed_axis_joint(j: Node) -> Result<OsimJoint, OsimError> {
    let name = j.attribute("name").unwrap_or("").to_string();
    let owner = format!("joint {name}");
    let kind = j.tag_name().name().to_string();
    let parent = parse_offset_frame(j, "socket_parent_frame", &owner)?;
    let child_frame = parse_offset_frame(j, "socket_child_frame", &owner)?;
    let coordinates = parse_coordinates(j)?;
    let expected = if kind == "PinJoint" { 1 } else { 0 };
    if coordinates.len() != expected {
        return Err(invalid(&owner, format!("a {kind} has {expected} coordinate(s), found {}", coordinates.len())));
    }
    let zero = |axis: Vector3<f64>| TransformAxis { axis, coordinate: None, function: Function::Constant { value: 0.0 } };
    let first = match coordinates.first() {
        Some(c) => TransformAxis { axis: Vector3::z(), coordinate: Some(c.name.clone()), function: Function::Linear { slope: 1.0, intercept: 0.0 } },
        None => zero(Vector3::z()),
    };
    Ok(OsimJoint {
        name,
        kind,
        parent,
        child: child_frame,
        coordinates,
        rotations: [first, zero(Vector3::x()), zero(Vector3::y())],
        translations: [zero(Vector3::x()), zero(Vector3::y()), zero(Vector3::z())],
    })
}

fn parse_coupler(c: Node, name: &str) -> Result<Option<Coupler>, OsimError> {
    let owner = format!("CoordinateCouplerConstraint {name}");
    let independent: Vec<String> = child_text(c, "independent_coordinate_names").unwrap_or_default().split_whitespace().map(String::from).collect();
    let (Some(dependent), [independent]) = (child_text(c, "dependent_coordinate_name"), independent.as_slice()) else {
        // Several independent coordinates: kept as a plain constraint, refused where it matters.
        return Ok(None);
    };
    let function = parse_function(required(c, "coupled_coordinates_function", &owner)?, &owner)?;
    let scale = child(c, "scale_factor").map(|_| scalar(c, "scale_factor", &owner)).transpose()?.unwrap_or(1.0);
    Ok(Some(Coupler { independent: independent.clone(), dependent, function: function.scaled(scale) }))
}

fn parse_custom_joint(j: Node) -> Result<OsimJoint, OsimError> {
    let name = j.attribute("name").unwrap_or("").to_string();
    let owner = format!("joint {name}");
    let parent = parse_offset_frame(j, "socket_parent_frame", &owner)?;
    let child_frame = parse_offset_frame(j, "socket_child_frame", &owner)?;
    let coordinates = parse_coordinates(j)?;
    let st = required(j, "SpatialTransform", &owner)?;
    let mut axes = Vec::new();
    for (i, tname) in ["rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"].iter().enumerate() {
        let ta = st
            .children()
            .find(|c| c.has_tag_name("TransformAxis") && c.attribute("name") == Some(tname))
            .ok_or_else(|| invalid(&owner, format!("missing TransformAxis {tname}")))?;
        let what = format!("{owner}/{tname}");
        let axis = vec3(required(ta, "axis", &what)?, &what)?;
        let norm = axis.norm();
        let function = parse_function(ta, &what)?;
        if norm == 0.0 && !(function.is_constant() && function.value(0.0) == 0.0) {
            return Err(invalid(what, "zero axis"));
        }
        let coords: Vec<String> = child_text(ta, "coordinates").unwrap_or_default().split_whitespace().map(String::from).collect();
        if coords.len() > 1 {
            return Err(invalid(&what, "functions of several coordinates are not supported"));
        }
        let coordinate = coords.into_iter().next();
        if coordinate.is_none() && !function.is_constant() {
            return Err(invalid(&what, "a non-constant function needs a coordinate"));
        }
        let _ = i;
        axes.push(TransformAxis { axis: if norm > 0.0 { axis / norm } else { axis }, coordinate, function });
    }
    let mut it = axes.into_iter();
    let mut next = || it.next().unwrap();
    let rotations = [next(), next(), next()];
    let translations = [next(), next(), next()];
    Ok(OsimJoint { name, kind: "CustomJoint".into(), parent, child: child_frame, coordinates, rotations, translations })
}

fn parse_muscle(m: Node, path: Node) -> Result<OsimMuscle, OsimError> {
    let name = m.attribute("name").unwrap_or("").to_string();
    let owner = format!("muscle {name}");
    let mut wraps = Vec::new();
    for w in child(path, "PathWrapSet").and_then(|s| child(s, "objects")).into_iter().flat_map(|o| o.children().filter(|c| c.is_element())) {
        let what = format!("{owner}/{}", w.attribute("name").unwrap_or("PathWrap"));
        if !w.has_tag_name("PathWrap") {
            return Err(invalid(&what, format!("{} is not supported", w.tag_name().name())));
        }
        let wrap_object = child_text(w, "wrap_object").filter(|n| !n.is_empty()).ok_or_else(|| invalid(&what, "missing <wrap_object>"))?;
        let range = match child(w, "range").map(|r| numbers(r, &what)).transpose()?.as_deref() {
            None => (-1, -1),
            Some([a, b]) if a.fract() == 0.0 && b.fract() == 0.0 && a.abs() < 1e6 && b.abs() < 1e6 => (*a as i32, *b as i32),
            Some(_) => return Err(invalid(&what, "range must be two whole numbers")),
        };
        wraps.push(OsimPathWrap { wrap_object, range });
    }
    let max_isometric_force_n = child(m, "max_isometric_force").map(|_| scalar(m, "max_isometric_force", &owner)).transpose()?.unwrap_or(0.0);
    let length = |tag: &str| child(m, tag).map(|_| scalar(m, tag, &owner)).transpose();
    let (optimal_fiber_length_m, tendon_slack_length_m) = (length("optimal_fiber_length")?, length("tendon_slack_length")?);
    let pennation_rad = length("pennation_angle_at_optimal")?;
    let points = required(path, "PathPointSet", &owner).and_then(|s| required(s, "objects", &owner))?;
    let mut out = Vec::new();
    for p in points.children().filter(|c| c.is_element()) {
        let pname = p.attribute("name").unwrap_or("").to_string();
        let what = format!("{owner}/{pname}");
        let body = body_of_socket(&child_text(p, "socket_parent_frame").ok_or_else(|| invalid(&what, "missing socket_parent_frame"))?);
        let kind = match p.tag_name().name() {
            "PathPoint" => OsimPointKind::Fixed { location_m: vec3(required(p, "location", &what)?, &what)? },
            "ConditionalPathPoint" => {
                let r = numbers(required(p, "range", &what)?, &what)?;
                if r.len() != 2 {
                    return Err(invalid(&what, "range must have two numbers"));
                }
                OsimPointKind::Conditional {
                    location_m: vec3(required(p, "location", &what)?, &what)?,
                    coordinate: body_of_socket(&child_text(p, "socket_coordinate").unwrap_or_default()),
                    range_rad: (r[0], r[1]),
                }
            }
            "MovingPathPoint" => {
                let axis = |a: &str| -> Result<(String, Function), OsimError> {
                    let coord = body_of_socket(&child_text(p, &format!("socket_{a}_coordinate")).unwrap_or_default());
                    let holder = required(p, &format!("{a}_location"), &what)?;
                    Ok((coord, parse_function(holder, &format!("{what}/{a}_location"))?))
                };
                OsimPointKind::Moving { x: axis("x")?, y: axis("y")?, z: axis("z")? }
            }
            other => return Err(invalid(&what, format!("{other} is not supported"))),
        };
        out.push(OsimPathPoint { name: pname, body, kind });
    }
    Ok(OsimMuscle { name, max_isometric_force_n, optimal_fiber_length_m, tendon_slack_length_m, pennation_rad, path: out, wraps })
}

#[cfg(test)]
mod budget_tests {
    use super::*;

    #[test]
    fn a_document_nested_too_deep_is_refused_without_recursion() {
        let n = 200_000;
        let text = format!("<Model>{}{}</Model>", "<a>".repeat(n), "</a>".repeat(n));
        match OsimModel::parse(&text) {
            Err(OsimError::Xml(m)) => assert!(m.contains("nested more than 64 deep"), "{m}"),
            other => panic!("{:?}", other.map(|m| m.name)),
        }
        // Nested MultiplierFunctions within the depth still parse (bounded recursion).
        let ok = format!("<Model>{}</Model>", "<a>".repeat(60) + &"</a>".repeat(60));
        assert!(OsimModel::parse(&ok).is_ok());
    }

    #[test]
    fn node_count_and_size_have_ceilings() {
        let text = format!("<Model>{}</Model>", "<a/>".repeat(OSIM_MAX_NODES as usize));
        match OsimModel::parse(&text) {
            Err(OsimError::Xml(m)) => assert!(m.contains("ceiling of 1000000 XML nodes"), "{m}"),
            other => panic!("{:?}", other.map(|m| m.name)),
        }
        let big = format!("<Model>{}</Model>", " ".repeat(OSIM_MAX_BYTES));
        match OsimModel::parse(&big) {
            Err(OsimError::Xml(m)) => assert!(m.contains("ceiling of 33554432 bytes"), "{m}"),
            other => panic!("{:?}", other.map(|m| m.name)),
        }
    }
}
