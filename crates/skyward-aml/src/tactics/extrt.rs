//! Extrapolation of the opponent (EXTRT, spec aml-combat §4.4) and the time-stamped history
//! of its positions it samples.

use super::energy::G_SEED002_M_S2;
use crate::geometry::{Kinematics, PathAngles};
use nalgebra::{Matrix3, Vector3};
use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};

/// The opponent's positions, one per integration step, in a ring buffer allocated once.
///
/// Look-ups at times between stored steps interpolate linearly (spec §4.4); before the
/// oldest sample the history back-fills with a straight line along the newest velocity
/// (spec §4.4 start-up `[DESIGN PROPOSAL]`: `P0 − kΔT v0`).
#[derive(Debug, Clone, PartialEq)]
pub struct OpponentHistory {
    times_s: Vec<f64>,
    positions_ned_m: Vec<Vector3<f64>>,
    /// Index of the oldest sample.
    start: usize,
    len: usize,
    newest_velocity_ned_m_s: Vector3<f64>,
}

impl OpponentHistory {
    /// A history holding up to `capacity` samples (≥ 2); with one sample per step of `dt`,
    /// `capacity > 2·ΔT_max/dt + 2` keeps every look-up inside the stored span.
    pub fn with_capacity(capacity: usize) -> Self {
        let capacity = capacity.max(2);
        Self {
            times_s: vec![0.0; capacity],
            positions_ned_m: vec![Vector3::zeros(); capacity],
            start: 0,
            len: 0,
            newest_velocity_ned_m_s: Vector3::zeros(),
        }
    }

    /// The capacity for spacing up to `max_spacing_s` at step `dt_s`.
    pub fn capacity_for(max_spacing_s: f64, dt_s: f64) -> usize {
        // Bounded by the validated ranges (ΔT ≤ 36 s, dt ≥ 1e-3 s): the cast cannot overflow.
        (2.0 * max_spacing_s / dt_s).ceil() as usize + 4
    }

    /// Forget every sample (a new engagement).
    pub fn clear(&mut self) {
        self.start = 0;
        self.len = 0;
    }

    /// Number of stored samples.
    pub fn len(&self) -> usize {
        self.len
    }

    /// `true` when nothing is stored.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Store the opponent's position at `t_s` (times must increase) and remember its velocity
    /// for the start-up back-fill. Overwrites the oldest sample when full.
    pub fn push(&mut self, t_s: f64, position_ned_m: Vector3<f64>, velocity_ned_m_s: Vector3<f64>) {
        let cap = self.times_s.len();
        let idx = (self.start + self.len) % cap;
        self.times_s[idx] = t_s;
        self.positions_ned_m[idx] = position_ned_m;
        if self.len < cap {
            self.len += 1;
        } else {
            self.start = (self.start + 1) % cap;
        }
        self.newest_velocity_ned_m_s = velocity_ned_m_s;
    }

    fn get(&self, k: usize) -> (f64, Vector3<f64>) {
        let i = (self.start + k) % self.times_s.len();
        (self.times_s[i], self.positions_ned_m[i])
    }

    /// The position at `t_s`: interpolated between stored samples, the newest one after the
    /// newest time, and back-filled along the newest velocity before the oldest; `None` when
    /// empty.
    pub fn position_at(&self, t_s: f64) -> Option<Vector3<f64>> {
        if self.len == 0 {
            return None;
        }
        let (t_new, p_new) = self.get(self.len - 1);
        if t_s >= t_new {
            return Some(p_new);
        }
        let (t_old, p_old) = self.get(0);
        if t_s <= t_old {
            return Some(p_old - (t_old - t_s) * self.newest_velocity_ned_m_s);
        }
        // Binary search for the last sample with time ≤ t_s.
        let (mut lo, mut hi) = (0, self.len - 1);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if self.get(mid).0 <= t_s {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (ta, pa) = self.get(lo);
        let (tb, pb) = self.get(hi);
        let f = (t_s - ta) / (tb - ta);
        Some(pa + f * (pb - pa))
    }
}

/// The opponent's extrapolated state at `t + T_p` (EXTRT output).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extrapolated {
    /// Position, velocity and the attitude EXTRT assigns (x_b along the velocity, wings
    /// perpendicular to the plane of the path, canopy toward its concave side).
    pub kinematics: Kinematics,
    /// `true` when the samples were (nearly) collinear or unaccelerated and the observed
    /// roll angle was kept.
    pub straight: bool,
}

/// EXTRT: quadratic fit per axis through `P0` (now), `P−1`, `P−2` (spacing `spacing_s`),
/// evaluated `horizon_s` ahead (spec §4.4):
///
/// ```text
/// a = (P0 − 2P−1 + P−2)/(2ΔT²),  b = (3P0 − 4P−1 + P−2)/(2ΔT),  P(τ) = aτ² + bτ + P0,  V(τ) = 2aτ + b
/// x̂ = unit(V),  n̂ = unit(a − (a·x̂)x̂),  ẑ_b = −n̂,  ŷ_b = ẑ_b × x̂
/// ```
///
/// Collinear samples (`|u × v| < 1e-6·|u||v|`, `u = P0 − P−2`, `v = P0 − P−1`) or a normal
/// acceleration below 0.05 g keep `observed_roll_rad` (spec §4.4 `[DESIGN PROPOSAL]`).
#[doc(alias = "EXTRT")]
pub fn extrapolate(
    p0: &Vector3<f64>,
    pm1: &Vector3<f64>,
    pm2: &Vector3<f64>,
    spacing_s: f64,
    horizon_s: f64,
    observed_roll_rad: f64,
) -> Extrapolated {
    let dt = spacing_s;
    let a = (p0 - 2.0 * pm1 + pm2) / (2.0 * dt * dt);
    let b = (3.0 * p0 - 4.0 * pm1 + pm2) / (2.0 * dt);
    let tau = horizon_s;
    let position = a * (tau * tau) + b * tau + p0;
    let velocity = 2.0 * tau * a + b;
    let v = velocity.norm();
    let u1 = p0 - pm2;
    let u2 = p0 - pm1;
    let collinear = u1.cross(&u2).norm() < 1e-6 * u1.norm() * u2.norm();
    let x = if v > 0.0 { velocity / v } else { Vector3::x() };
    let a_perp = a - a.dot(&x) * x;
    // The fit's acceleration is 2a.
    let straight = collinear || 2.0 * a_perp.norm() < 0.05 * G_SEED002_M_S2;
    let dcm = if straight {
        let path = PathAngles::of_velocity(&velocity, 0.0);
        dcm_body_from_ned(&EulerAngles::new(
            observed_roll_rad,
            path.path_rad,
            path.heading_rad,
        ))
    } else {
        let n = a_perp / a_perp.norm();
        let z = -n;
        let y = z.cross(&x);
        Matrix3::from_rows(&[x.transpose(), y.transpose(), z.transpose()])
    };
    Extrapolated {
        kinematics: Kinematics {
            position_ned_m: position,
            velocity_ned_m_s: velocity,
            dcm_body_from_ned: dcm,
        },
        straight,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_quadratic_path_exactly_and_stays_in_its_plane() {
        let acc = Vector3::new(3.0, -20.0, 6.0);
        let v0 = Vector3::new(200.0, 50.0, -10.0);
        let p = |t: f64| Vector3::new(100.0, -40.0, -3000.0) + v0 * t + 0.5 * acc * t * t;
        let e = extrapolate(&p(0.0), &p(-3.0), &p(-6.0), 3.0, 3.0, 0.0);
        assert!((e.kinematics.position_ned_m - p(3.0)).norm() < 1e-9);
        assert!((e.kinematics.velocity_ned_m_s - (v0 + acc * 3.0)).norm() < 1e-9);
        let normal = (p(0.0) - p(-6.0)).cross(&(p(0.0) - p(-3.0)));
        assert!((e.kinematics.position_ned_m - p(0.0)).dot(&normal).abs() < 1e-6 * normal.norm());
        assert!(!e.straight);
        // Attitude: orthonormal, nose along V, canopy (−z_b) toward the acceleration side.
        let c = e.kinematics.dcm_body_from_ned;
        assert!((c * c.transpose() - Matrix3::identity()).norm() < 1e-12);
        assert!((c.determinant() - 1.0).abs() < 1e-12);
        assert!(((c * e.kinematics.velocity_ned_m_s).normalize() - Vector3::x()).norm() < 1e-12);
        assert!((c * acc).z < 0.0);
    }

    #[test]
    fn straight_samples_keep_the_observed_roll() {
        let v = Vector3::new(0.0, 250.0, 0.0);
        let p = |t: f64| v * t;
        let e = extrapolate(&p(0.0), &p(-2.0), &p(-4.0), 2.0, 3.0, 0.5);
        assert!(e.straight);
        let eu =
            skyward_core::rotation::euler_from_dcm_body_from_ned(&e.kinematics.dcm_body_from_ned);
        assert!((eu.roll_rad - 0.5).abs() < 1e-12);
        assert!((eu.yaw_rad - core::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!((e.kinematics.position_ned_m - v * 3.0).norm() < 1e-9);
    }

    #[test]
    fn history_interpolates_wraps_and_back_fills() {
        let mut h = OpponentHistory::with_capacity(5);
        let v = Vector3::new(10.0, 0.0, 0.0);
        for k in 0..8 {
            let t = f64::from(k) * 0.5;
            h.push(t, v * t, v);
        }
        assert_eq!(h.len(), 5);
        // Stored t = 1.5 … 3.5; interpolation and back-fill both follow x = 10 t.
        for t in [3.5, 3.2, 2.0, 1.5, 1.0, -1.0] {
            assert!((h.position_at(t).unwrap() - v * t).norm() < 1e-12, "{t}");
        }
        assert_eq!(h.position_at(9.0).unwrap(), v * 3.5);
        assert_eq!(OpponentHistory::capacity_for(3.6, 1.0 / 32.0), 235);
    }
}
