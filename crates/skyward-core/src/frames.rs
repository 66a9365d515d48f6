//! Reference frames (spec nav4d-707 §2.2) and a frame-typed rotation.
//!
//! * [`Ned`] — flat-earth vehicle/earth axes: x north, y east, z down (the seed's "vehicle
//!   axes"; the seed's map axes with X east/Y north are a display convention handled by writers).
//! * [`Body`] — origin at the CG, x forward along the fuselage reference line, y right wing,
//!   z down; x–z is the plane of symmetry.
//! * [`Wind`] — x along the air-relative velocity, z in the plane of symmetry (down),
//!   obtained from body by (−β about z, then α about y) reversed; see
//!   [`crate::rotation::dcm_body_from_wind`].
//! * [`Stability`] — body rotated by α about y (x along the velocity projected on the plane
//!   of symmetry).
//! * [`Ecef`] — Earth-centred, Earth-fixed: origin at the Earth's centre, z along the spin
//!   axis (north), x through latitude 0°, longitude 0° (NESC check-cases, spec §1.2). On a
//!   rotating earth, [`Ned`] is the local north-east-down frame at a geodetic point.
//! * [`Eci`] — Earth-centred inertial: axes coincide with [`Ecef`] at t = 0, not rotating.
//!
//! [`Rotation<From, To>`] wraps a DCM that maps `From` components into `To` components so
//! that mismatched frames fail to compile: `Rotation<Ned, Body> * Rotation<Wind, Ned>` is a
//! `Rotation<Wind, Body>`, while `Rotation<Ned, Body> * Rotation<Ned, Body>` is rejected.

use core::marker::PhantomData;
use core::ops::Mul;

use nalgebra::{Matrix3, Vector3};

use crate::rotation::{
    dcm_body_from_ned, dcm_body_from_stability, dcm_body_from_wind, EulerAngles,
};

/// North-east-down flat-earth frame (spec nav4d-707 §2.2 "vehicle axes").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ned {}
/// Body frame: x forward (FRL), y right wing, z down.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {}
/// Wind frame: x along the air-relative velocity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wind {}
/// Stability frame: body rotated by α about body y.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stability {}
/// Earth-centred, Earth-fixed frame (x through 0° N 0° E, z to the north pole).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ecef {}
/// Earth-centred inertial frame (axes = [`Ecef`] at t = 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Eci {}

/// A rotation that maps vector components in frame `From` to components in frame `To`
/// (`v_to = dcm · v_from`, a dimensionless orthonormal 3×3 matrix).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rotation<From, To> {
    dcm: Matrix3<f64>,
    frames: PhantomData<fn(From) -> To>,
}

impl<From, To> Rotation<From, To> {
    /// Wraps a DCM `dcm_to_from_from`; the caller guarantees it is orthonormal (det +1).
    pub const fn from_dcm_unchecked(dcm: Matrix3<f64>) -> Self {
        Self {
            dcm,
            frames: PhantomData,
        }
    }

    /// The identity rotation (frames aligned).
    pub fn identity() -> Self {
        Self::from_dcm_unchecked(Matrix3::identity())
    }

    /// The underlying DCM, `To` from `From`.
    pub const fn dcm(&self) -> &Matrix3<f64> {
        &self.dcm
    }

    /// Components in `To` of a vector given by its components in `From` (any unit).
    #[inline]
    pub fn transform(&self, v_from: &Vector3<f64>) -> Vector3<f64> {
        self.dcm * v_from
    }

    /// The inverse rotation (`From` from `To`), the transpose.
    pub fn inverse(&self) -> Rotation<To, From> {
        Rotation::from_dcm_unchecked(self.dcm.transpose())
    }
}

impl Rotation<Ned, Body> {
    /// Body-from-NED rotation for 3-2-1 Euler angles (see [`dcm_body_from_ned`]).
    pub fn from_euler(euler: &EulerAngles) -> Self {
        Self::from_dcm_unchecked(dcm_body_from_ned(euler))
    }
}

impl Rotation<Wind, Body> {
    /// Body-from-wind rotation for α, β in radians (see [`dcm_body_from_wind`]).
    pub fn from_aero_angles(alpha_rad: f64, beta_rad: f64) -> Self {
        Self::from_dcm_unchecked(dcm_body_from_wind(alpha_rad, beta_rad))
    }
}

impl Rotation<Stability, Body> {
    /// Body-from-stability rotation for α in radians (see [`dcm_body_from_stability`]).
    pub fn from_alpha(alpha_rad: f64) -> Self {
        Self::from_dcm_unchecked(dcm_body_from_stability(alpha_rad))
    }
}

/// Composition: `(C from B) * (B from A) = (C from A)`.
impl<A, B, C> Mul<Rotation<A, B>> for Rotation<B, C> {
    type Output = Rotation<A, C>;
    fn mul(self, rhs: Rotation<A, B>) -> Rotation<A, C> {
        Rotation::from_dcm_unchecked(self.dcm * rhs.dcm)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn composition_and_inverse() {
        let body_from_ned = Rotation::<Ned, Body>::from_euler(&EulerAngles::new(0.1, 0.2, 0.3));
        let body_from_wind = Rotation::<Wind, Body>::from_aero_angles(0.05, 0.01);
        let ned_from_wind: Rotation<Wind, Ned> = body_from_ned.inverse() * body_from_wind;
        let v_wind = Vector3::new(250.0, 0.0, 0.0);
        let direct = body_from_ned
            .inverse()
            .transform(&body_from_wind.transform(&v_wind));
        assert!((ned_from_wind.transform(&v_wind) - direct).norm() < 1e-12);
        let id: Rotation<Ned, Ned> = body_from_ned.inverse() * body_from_ned;
        assert!((id.dcm() - Matrix3::identity()).abs().max() < 1e-15);
    }
}
