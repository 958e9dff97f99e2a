//! Scratch space for the geometry algorithms, sized once from the model.

use crate::model::{Model, N_COORD};
use nalgebra::{DMatrix, Isometry3, Point3, Vector3};

/// A rigid body's velocity per unit coordinate rate: a point p moves at
/// `omega × (p - centre) + translation` (world frame, per radian).
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct BodyRate {
    pub omega: Vector3<f64>,
    pub centre: Point3<f64>,
    pub translation: Vector3<f64>,
}

impl BodyRate {
    pub fn at(&self, p: &Point3<f64>) -> Vector3<f64> {
        self.omega.cross(&(p - self.centre)) + self.translation
    }
}

/// Per-call buffers. Create one per thread with [`Workspace::new`].
#[derive(Clone, Debug)]
pub struct Workspace {
    /// World pose of every body (body frame -> world).
    pub frames: Vec<Isometry3<f64>>,
    /// Per leg coordinate: world rotation axis (unit) of its joint.
    pub axes: [Vector3<f64>; N_COORD],
    /// Per leg coordinate: a world point on that axis (the joint centre).
    pub centres: [Point3<f64>; N_COORD],
    /// Per leg coordinate: world velocity of the joint centres it translates
    /// (the knee's coupled translation), m/rad; zero elsewhere.
    pub translation_rates: [Vector3<f64>; N_COORD],
    /// Per body, per leg coordinate: how the body moves per unit rate of the
    /// coordinate (zero where it does not). Bodies a coupler drives (the patella)
    /// move differently from the chain below the joint that owns the coordinate.
    pub rates: Vec<[BodyRate; N_COORD]>,
    /// Side the kinematic quantities above belong to.
    pub side: Option<crate::model::Side>,
    pub(crate) path: Vec<super::muscles::CurrentPoint>,
    pub(crate) point_rates: Vec<[Vector3<f64>; N_COORD]>,
    /// Muscle lengths of the last `muscle_geometry` call, m (Table A1 order).
    pub lengths: Vec<f64>,
    /// Moment arms of the last call, n_muscles x 6, m (OpenSim signs, r = -dL/dq).
    pub moment_arms: DMatrix<f64>,
}

impl Workspace {
    pub fn new(model: &Model) -> Workspace {
        let n_points = model
            .muscles
            .iter()
            .flat_map(|m| m.elements.iter().map(|e| e.path.len()))
            .max()
            .unwrap_or(0);
        let n_wraps = model.muscles.iter().flat_map(|m| m.elements.iter().map(|e| e.wraps.len())).max().unwrap_or(0);
        let n = model.muscle_names.len();
        Workspace {
            frames: vec![Isometry3::identity(); model.bodies.len()],
            axes: [Vector3::zeros(); N_COORD],
            centres: [Point3::origin(); N_COORD],
            translation_rates: [Vector3::zeros(); N_COORD],
            rates: vec![[BodyRate::default(); N_COORD]; model.bodies.len()],
            side: None,
            // Each wrap adds two tangent points.
            path: Vec::with_capacity(n_points + 2 * n_wraps),
            point_rates: Vec::with_capacity(n_points + 2 * n_wraps),
            lengths: vec![0.0; n],
            moment_arms: DMatrix::zeros(n, N_COORD),
        }
    }
}
