//! The committed model is the importer's output from the OpenSim file.
//!
//! When `../shared/opensim/gait2392_thelen2003muscle.osim` is present (it is
//! never committed), re-import it and require the committed files to be
//! byte-identical. Without it, the test says so and checks what it can.

use legforce::model::import::import_files;
use legforce::model::{Model, Side};
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// gait2392 from ../shared. CI has ../shared beside the repository: there a missing
/// model fails the test; elsewhere the test says it skips `what` and passes.
fn shared_osim(what: &str) -> Option<std::path::PathBuf> {
    let osim = root().join("../shared/opensim/gait2392_thelen2003muscle.osim");
    if osim.exists() {
        return Some(osim);
    }
    assert!(std::env::var_os("CI").is_none(), "{} is missing in CI (CI=true): {what} cannot run", osim.display());
    eprintln!("skipping {what}: {} is not present (outside CI)", osim.display());
    None
}

#[test]
fn committed_model_is_the_importers_output() {
    let Some(osim) = shared_osim("the drift check") else { return };
    let imported = import_files(&osim, &root().join("musculoskeletal/map.json")).unwrap();
    let dir = root().join("musculoskeletal/delp1990");
    let json = serde_json::to_string_pretty(&imported.sidecar).unwrap() + "\n";
    for (file, fresh) in [("model.urdf", &imported.urdf), ("muscles.json", &json), ("NOTICE", &imported.notice)] {
        let committed = std::fs::read_to_string(dir.join(file)).unwrap();
        if let Some((n, (a, b))) = committed.lines().zip(fresh.lines()).enumerate().find(|(_, (a, b))| a != b) {
            panic!("{file} drifted at line {}: committed {a:?}, importer {b:?}; rerun `legforce import-osim`", n + 1);
        }
        assert_eq!(committed.len(), fresh.len(), "{file} drifted in length; rerun `legforce import-osim`");
    }
}

#[test]
fn model_loads_from_the_committed_urdf_through_urdf_rs() {
    let robot = urdf_rs::read_file(root().join("musculoskeletal/delp1990/model.urdf")).unwrap();
    // pelvis + 2 x (femur, tibia, talus, calcn, toes) + 2 x 2 massless hip links
    assert_eq!(robot.links.len(), 15);
    let revolute = robot.joints.iter().filter(|j| j.joint_type == urdf_rs::JointType::Revolute).count();
    assert_eq!(revolute, 12, "six revolute coordinates per leg");
    let fixed: Vec<&str> = robot.joints.iter().filter(|j| j.joint_type == urdf_rs::JointType::Fixed).map(|j| j.name.as_str()).collect();
    assert_eq!(fixed, ["mtp_r", "mtp_l"]);
    let m = Model::load(&root().join("musculoskeletal/delp1990")).unwrap();
    assert_eq!(m.muscle_names.len(), 35);
    for side in Side::BOTH {
        assert_eq!(m.leg(side).muscles.len(), 35);
    }
}

#[test]
fn strengths_are_table_a1_and_split_in_delps_proportions() {
    let m = Model::embedded();
    let get = |n: &str| &m.muscles[m.muscle_index(Side::Right, n).unwrap()];
    assert_eq!(get("Soleus").strength_n, 2830.0);
    let g = get("Gastrocnemius");
    assert_eq!(g.strength_n, 1605.0);
    assert_eq!(g.elements.len(), 2);
    assert!((g.elements[0].share - 1113.0 / 1601.0).abs() < 1e-15);
    let i = get("Iliopsoas");
    assert_eq!(i.elements.iter().map(|e| e.osim_name.as_str()).collect::<Vec<_>>(), ["iliacus_r", "psoas_r"]);
    assert!((i.elements[1].share - 371.0 / 800.0).abs() < 1e-15);
    let total: f64 = m.leg(Side::Right).muscles.iter().map(|&k| m.muscles[k].strength_n).sum();
    assert_eq!(total, 21623.0, "sum of Table A1 strengths");
    for excluded in ["add_brev", "pect", "quad_fem", "gem", "per_long", "per_tert"] {
        assert!(m.muscles.iter().all(|mu| mu.elements.iter().all(|e| !e.osim_name.starts_with(excluded))));
    }
}

#[test]
fn notice_carries_the_cc_by_credit() {
    let notice = std::fs::read_to_string(root().join("musculoskeletal/delp1990/NOTICE")).unwrap();
    for needle in ["Creative Commons Attribution 3.0", "Delp S.L., Loan J.P., Hoy M.G., Zajac F.E., Topp E.L., Rosen J.M.", "Thelen", "Seth", "Anderson"] {
        assert!(notice.contains(needle), "NOTICE lacks {needle}");
    }
}

/// OpenSim's `<default_value>` is where a coordinate starts, not where the joint is:
/// a knee that starts bent must import to the same model (issue 16: the importer used
/// to evaluate the knee translation at the default while the loader takes it at 0,
/// up to 16 mm of length error on a tutorial model with non-zero defaults).
#[test]
fn a_non_zero_default_value_does_not_move_the_imported_joints() {
    let Some(osim) = shared_osim("the default_value check") else { return };
    let text = std::fs::read_to_string(&osim).unwrap();
    let mut bent = String::with_capacity(text.len());
    let mut changed = 0;
    let mut in_coordinate: Option<&str> = None;
    for line in text.lines() {
        if let Some(name) = ["knee_angle_r", "knee_angle_l", "hip_flexion_r", "ankle_angle_r"].iter().find(|n| line.contains(&format!("<Coordinate name=\"{n}\">"))) {
            in_coordinate = Some(name);
        }
        if in_coordinate.is_some() && line.contains("<default_value>0</default_value>") {
            bent.push_str(&line.replace("<default_value>0</default_value>", "<default_value>-0.7</default_value>"));
            changed += 1;
            in_coordinate = None;
        } else {
            bent.push_str(line);
        }
        bent.push('\n');
    }
    assert_eq!(changed, 4, "the four coordinates' defaults were found");
    let dir = std::env::temp_dir().join(format!("legforce-default-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bent_path = dir.join("bent.osim");
    std::fs::write(&bent_path, bent).unwrap();
    let map = root().join("musculoskeletal/map.json");
    let plain = import_files(&osim, &map).unwrap();
    let moved = import_files(&bent_path, &map).unwrap();
    assert_eq!(plain.urdf, moved.urdf, "the joint origins must not depend on <default_value>");
    // the sidecar names its source file and hash, which differ; everything else must not
    let without_source = |v: &legforce::model::sidecar::Sidecar| {
        let mut j = serde_json::to_value(v).unwrap();
        j.as_object_mut().unwrap().remove("source");
        j
    };
    assert_eq!(without_source(&plain.sidecar), without_source(&moved.sidecar));
    std::fs::remove_dir_all(&dir).ok();
}

/// A public model from ../shared/opensim/models (skip outside CI when absent).
fn shared_model(file: &str, what: &str) -> Option<std::path::PathBuf> {
    let p = root().join("../shared/opensim/models").join(file);
    if p.exists() {
        return Some(p);
    }
    assert!(std::env::var_os("CI").is_none(), "{} is missing in CI (CI=true): {what} cannot run", p.display());
    eprintln!("skipping {what}: {} is not present (outside CI)", p.display());
    None
}

fn import_text(text: &str, tag: &str) -> Result<legforce::model::import::Imported, String> {
    let dir = std::env::temp_dir().join(format!("legforce-import-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{tag}.osim"));
    std::fs::write(&p, text).unwrap();
    let r = import_files(&p, &root().join("musculoskeletal/map.json")).map_err(|e| e.to_string());
    std::fs::remove_dir_all(&dir).ok();
    r
}

/// `text` with `<locked>true</locked>` set to false inside the named coordinates.
fn unlock(text: &str, coords: &[&str]) -> String {
    let mut out = String::with_capacity(text.len());
    let mut inside = false;
    for line in text.lines() {
        if coords.iter().any(|c| line.contains(&format!("<Coordinate name=\"{c}\">"))) {
            inside = true;
        }
        if inside && line.contains("<locked>true</locked>") {
            out.push_str(&line.replace("<locked>true</locked>", "<locked>false</locked>"));
            inside = false;
        } else {
            out.push_str(line);
        }
        out.push('\n');
    }
    out
}

/// Issue 16: Hamner2010's locked subtalar was moved anyway (10 mm). A locked
/// coordinate the leg moves is refused naming it; a locked coordinate of a
/// joint imported as fixed (mtp) is held at its value, and the import says so.
#[test]
fn locked_coordinates_are_refused_or_held_and_said() {
    let Some(p) = shared_model("FullBodyModel_Hamner2010_v2_0.osim", "the locked-coordinate check") else { return };
    let map = root().join("musculoskeletal/map.json");
    let e = import_files(&p, &map).err().expect("a locked subtalar is refused").to_string();
    assert!(e.contains("coordinate subtalar_angle_r (joint subtalar_r)") && e.contains("is locked in the model"), "{e}");
    let text = std::fs::read_to_string(&p).unwrap();
    let imported = import_text(&unlock(&text, &["subtalar_angle_r", "subtalar_angle_l"]), "hamner").unwrap();
    for side in ["r", "l"] {
        let note = format!("coordinate mtp_angle_{side} is locked in the model: held at its value 0 rad (joint mtp_{side} imported as fixed there)");
        assert!(imported.notes.contains(&note), "{:?}", imported.notes);
        assert!(imported.notice.contains(&note));
    }
}

/// A CoordinateCouplerConstraint on the legs' coordinates is refused naming
/// it; one on coordinates the legs do not use (the back) is no reason to refuse.
#[test]
fn coordinate_couplers_on_the_legs_are_refused_by_name() {
    let Some(osim) = shared_osim("the coupler check") else { return };
    let text = std::fs::read_to_string(&osim).unwrap();
    let coupler = |name: &str, indep: &str, dep: &str| {
        format!(
            "<ConstraintSet name=\"constraintset\"><objects><CoordinateCouplerConstraint name=\"{name}\"><isEnforced>true</isEnforced>\
<coupled_coordinates_function><LinearFunction><coefficients> 1 0</coefficients></LinearFunction></coupled_coordinates_function>\
<independent_coordinate_names>{indep}</independent_coordinate_names><dependent_coordinate_name>{dep}</dependent_coordinate_name>\
</CoordinateCouplerConstraint></objects><groups /></ConstraintSet>"
        )
    };
    let set = "<ConstraintSet name=\"constraintset\">\n\t\t\t<objects />\n\t\t\t<groups />\n\t\t</ConstraintSet>";
    assert!(text.contains(set));
    let e = import_text(&text.replace(set, &coupler("knee_coupler", "hip_flexion_r", "knee_angle_r")), "coupled").err().unwrap();
    assert!(e.contains("CoordinateCouplerConstraint knee_coupler") && e.contains("knee_angle_r"), "{e}");
    let plain = import_files(&osim, &root().join("musculoskeletal/map.json")).unwrap();
    let back = import_text(&text.replace(set, &coupler("back_coupler", "lumbar_extension", "lumbar_bending")), "back").unwrap();
    assert_eq!(back.urdf, plain.urdf);
}

/// Only what the map imports is checked: a non-CustomJoint elsewhere (a welded
/// hand) and a wrap the model does not define on a muscle the map leaves out
/// (add_brev) change nothing; the same wrap on a mapped muscle (glut_med1) is
/// refused naming both.
#[test]
fn only_the_imported_joints_and_muscles_are_checked() {
    let Some(osim) = shared_osim("the lazy checks") else { return };
    let text = std::fs::read_to_string(&osim).unwrap();
    let plain = import_files(&osim, &root().join("musculoskeletal/map.json")).unwrap();
    let weld = "<WeldJoint name=\"hand_weld\"><socket_parent_frame>torso_offset</socket_parent_frame><socket_child_frame>hand_offset</socket_child_frame></WeldJoint>";
    let with_weld = text.replacen("<JointSet name=\"jointset\">\n\t\t\t<objects>", &format!("<JointSet name=\"jointset\">\n\t\t\t<objects>{weld}"), 1);
    assert_ne!(with_weld, text);
    assert_eq!(import_text(&with_weld, "weld").unwrap().urdf, plain.urdf);
    let wrap = "<PathWrapSet><objects><PathWrap name=\"w\"><wrap_object>femur_cyl</wrap_object></PathWrap></objects><groups /></PathWrapSet>";
    let wrapped = |muscle: &str| {
        let at = text.find(&format!("name=\"{muscle}\">")).unwrap();
        let w = at + text[at..].find("<PathWrapSet>").unwrap();
        let end = w + text[w..].find("</PathWrapSet>").unwrap() + "</PathWrapSet>".len();
        format!("{}{wrap}{}", &text[..w], &text[end..])
    };
    assert_eq!(import_text(&wrapped("add_brev_r"), "wrap_unmapped").unwrap().urdf, plain.urdf);
    let e = import_text(&wrapped("glut_med1_r"), "wrap_mapped").err().unwrap();
    assert!(e.contains("muscle glut_med1_r: wrap object femur_cyl") && e.contains("is not in any body's WrapObjectSet"), "{e}");
}

/// OpenSim 3.x files get the way to convert them, not "body ground: missing
/// <inertia>"; OpenSim's `::`-qualified tags (ToyLanding's
/// HuntCrossleyForce::ContactParametersSet) parse, so its refusal is about its
/// model (a locked hip), not the XML.
#[test]
fn opensim_3_files_and_qualified_tags() {
    let Some(old) = shared_model("gait2392_opensim3x_format.osim", "the 3.x check") else { return };
    let e = import_files(&old, &root().join("musculoskeletal/map.json")).err().unwrap().to_string();
    assert!(e.contains("an OpenSim 3.x document (OpenSimDocument Version 30000)") && e.contains("printToXML"), "{e}");
    let Some(toy) = shared_model("ToyLandingModel.osim", "the :: check") else { return };
    let m = legforce::model::osim::OsimModel::from_file(&toy).unwrap();
    assert_eq!(m.name, "ToyLandingModel");
    let e = import_files(&toy, &root().join("musculoskeletal/map.json")).err().unwrap().to_string();
    assert!(e.contains("hip_flexion_l") && e.contains("locked"), "{e}");
}

/// The imported model's NOTICE and URDF name it and its source (issue 16:
/// every import called itself delp1990/gait2392).
#[test]
fn an_imported_model_carries_its_own_name_and_source() {
    let Some(p) = shared_model("subject01.osim", "the NOTICE check") else { return };
    let imported = import_files(&p, &root().join("musculoskeletal/map.json")).unwrap();
    let sha = legforce::util::sha256_hex(&std::fs::read(&p).unwrap());
    assert!(imported.notice.starts_with("legforce musculoskeletal model imported from the OpenSim model subject01 (subject01.osim)"), "{}", &imported.notice[..200]);
    for text in [&imported.notice, &imported.urdf, &imported.sidecar.credit] {
        assert!(text.contains("OpenSim model subject01 (file subject01.osim, SHA-256 ") && text.contains(&sha));
        assert!(!text.contains("Gait2392_Simbody"), "names gait2392's source");
    }
    assert!(imported.urdf.contains("<robot name=\"subject01_legs\""));
}
