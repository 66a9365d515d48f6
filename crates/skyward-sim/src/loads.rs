//! Stage 4 of the step: forces and moments on the aircraft in body axes ([`BodyLoads`]), with
//! the propulsion's share as a vector ([`Thrust`]) so that a vectored nozzle fits.

use nalgebra::Vector3;

use crate::airflow::Airflow;

/// Propulsive force and moment about the CG, body axes (thrust vectoring: any direction).
///
/// An absent component is −0.0, not +0.0: −0.0 is the identity of IEEE addition
/// (`x + (−0.0) == x` for every `x`, also `x = −0.0`), so adding the thrust of an engine along
/// body x to the aerodynamic loads gives exactly the loads of the scalar form
/// (`T` added to the x force only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thrust {
    /// Thrust force, body axes, N.
    pub force_body_n: Vector3<f64>,
    /// Thrust moment about the CG (roll, pitch, yaw), body axes, N·m.
    pub moment_body_n_m: Vector3<f64>,
}

impl Thrust {
    /// No thrust.
    pub const NONE: Self = Self {
        force_body_n: Vector3::new(-0.0, -0.0, -0.0),
        moment_body_n_m: Vector3::new(-0.0, -0.0, -0.0),
    };

    /// Thrust `thrust_n` (N) along body +x through the CG (seed 000 §2: the 707's engines).
    #[inline(always)]
    pub fn along_body_x(thrust_n: f64) -> Self {
        Self {
            force_body_n: Vector3::new(thrust_n, -0.0, -0.0),
            ..Self::NONE
        }
    }
}

impl Default for Thrust {
    fn default() -> Self {
        Self::NONE
    }
}

/// Forces and moments on the aircraft, body axes, at the CG (spec §3.3, eq 2-14).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyLoads {
    /// Total force (aero rotated wind→body plus thrust), body axes, N. Gravity excluded.
    pub force_body_n: Vector3<f64>,
    /// Total moment about the CG (roll, pitch, yaw), body axes, N·m.
    pub moment_body_n_m: Vector3<f64>,
    /// Thrust force (included in `force_body_n`), body axes, N.
    pub thrust_force_body_n: Vector3<f64>,
    /// Lift, wind axes (⟂ velocity, up in the symmetry plane), N.
    pub lift_n: f64,
    /// Drag, wind axes (along −x_wind), N.
    pub drag_n: f64,
    /// Side force, wind axes (+y_wind), N.
    pub side_n: f64,
}

impl BodyLoads {
    /// Body-axis loads from wind-axis aero forces (eq 2-14), aerodynamic body moments and
    /// the thrust vector.
    ///
    /// Wind force vector (−D, Y, −L) rotated to body by `dcm_body_from_wind(α, β)`
    /// (skyward-core) plus the thrust force; aero moment plus thrust moment (spec §3.3,
    /// listing WTOB). The sines and cosines are the flow's own (`flow.sin_alpha` …), not
    /// recomputed from the angles.
    #[inline]
    pub fn from_wind_forces(
        flow: &Airflow,
        lift_n: f64,
        drag_n: f64,
        side_n: f64,
        aero_moment_body_n_m: Vector3<f64>,
        thrust: &Thrust,
    ) -> Self {
        let (sa, ca) = (flow.sin_alpha, flow.cos_alpha);
        let (sb, cb) = (flow.sin_beta, flow.cos_beta);
        let t = &thrust.force_body_n;
        // Columns of dcm_body_from_wind applied to (−D, Y, −L), written out (eq 2-14), plus
        // the thrust. Grouped so that the drag, the last force known in a simulation step,
        // enters last: `(L·sin α + T_x − Y·cos α·sin β) − D·(cos α·cos β)`, ….
        let fx = (lift_n * sa + t.x - side_n * (ca * sb)) - drag_n * (ca * cb);
        let fy = (side_n * cb + t.y) - drag_n * sb;
        let fz = ((-(lift_n * ca) - side_n * (sa * sb)) + t.z) - drag_n * (sa * cb);
        Self {
            force_body_n: Vector3::new(fx, fy, fz),
            moment_body_n_m: aero_moment_body_n_m + thrust.moment_body_n_m,
            thrust_force_body_n: *t,
            lift_n,
            drag_n,
            side_n,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thrust_vector_adds_to_the_body_force_and_moment() {
        let mut flow = Airflow::default();
        flow.set_angles(0.1, 0.02);
        let aero_moment = Vector3::new(1.0e3, -2.0e4, 5.0e2);
        let along_x = BodyLoads::from_wind_forces(
            &flow,
            6.0e5,
            3.0e4,
            1.0e3,
            aero_moment,
            &Thrust::along_body_x(8.0e4),
        );
        // Thrust along x is the scalar form exactly: the x force changes by T, nothing else.
        let none =
            BodyLoads::from_wind_forces(&flow, 6.0e5, 3.0e4, 1.0e3, aero_moment, &Thrust::NONE);
        assert!((along_x.force_body_n.x - none.force_body_n.x - 8.0e4).abs() < 1e-9);
        assert_eq!(along_x.force_body_n.y, none.force_body_n.y);
        assert_eq!(along_x.force_body_n.z, none.force_body_n.z);
        assert_eq!(along_x.moment_body_n_m, aero_moment);
        // A nozzle deflected 10° nose-down 4 m behind the CG: force (T cos δ, 0, T sin δ) and
        // the pitch moment −x·F_z = 4 m · T sin δ (nose up), added to the aero loads.
        let (t, d, arm_m) = (8.0e4, 10f64.to_radians(), -4.0);
        let force = Vector3::new(t * d.cos(), 0.0, t * d.sin());
        let r = Vector3::new(arm_m, 0.0, 0.0);
        let vectored = Thrust {
            force_body_n: force,
            moment_body_n_m: r.cross(&force),
        };
        let v = BodyLoads::from_wind_forces(&flow, 6.0e5, 3.0e4, 1.0e3, aero_moment, &vectored);
        assert!((v.force_body_n - none.force_body_n - force).norm() < 1e-9);
        assert!((v.moment_body_n_m.y - aero_moment.y - 4.0 * t * d.sin()).abs() < 1e-9);
        assert_eq!(v.thrust_force_body_n, force);
    }
}
