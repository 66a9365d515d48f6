//! Relative geometry of two aircraft (RELGN, spec aml-combat §4.17) and the derived angles
//! the printout and the state questions use (LOS, angle off, deviation angle).

use super::frames::angle_between_rad;
use nalgebra::{Matrix3, Vector3};
use skyward_core::fastmath;

/// What RELGN needs of one aircraft: position and inertial velocity in NED, and the body
/// attitude as the DCM `v_body = C · v_ned` (RELGN's `CRGR`/`DRGR`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Kinematics {
    /// Position in the NED earth frame, m.
    pub position_ned_m: Vector3<f64>,
    /// Inertial velocity in NED, m/s.
    pub velocity_ned_m_s: Vector3<f64>,
    /// Body-from-NED DCM.
    pub dcm_body_from_ned: Matrix3<f64>,
}

/// One aircraft's view of the other (the attacker's or the target's column of Figure 12).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SideGeometry {
    /// The other aircraft's position relative to this one, in this one's body axes, m
    /// (`XTINA…` for aircraft 1, `XAINI…` for aircraft 2).
    pub other_in_body_m: Vector3<f64>,
    /// Elevation of the line of sight in body axes η = asin(−z/R), rad (+ up).
    pub elevation_rad: f64,
    /// Azimuth of the line of sight in body axes ξ = atan2(y, x), rad (+ right).
    pub azimuth_rad: f64,
    /// Nose-referenced line-of-sight angle μ = acos(x/R), rad in [0, π] (printed "LINE OF
    /// SIGHT ANGLE (LOS)"; `[INFERRED FROM SAMPLE]`, spec §4.17).
    pub los_rad: f64,
    /// Velocity-referenced deviation angle λ between own velocity and the line to the other,
    /// rad in [0, π] (code's "LOS angle" `FLOSS`, printed "DEVIATION ANGLE").
    pub deviation_rad: f64,
    /// Deviation-angle rate λ̇ = (λ − λ_old)/ΔT, rad/s (`DLOSS`); 0 without a previous value.
    pub deviation_rate_rad_s: f64,
    /// Angle off AO = π − μ_other: the angle between the OTHER aircraft's body x-axis and the
    /// line from this aircraft to it, rad in [0, π] (printed "ANGLE OFF").
    pub angle_off_rad: f64,
}

/// Relative geometry of aircraft 1 (`first`) and aircraft 2 (`second`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RelativeGeometry {
    /// Range R = |p2 − p1|, m (`RANGE`).
    pub range_m: f64,
    /// Range rate Ṙ = r·(v2 − v1)/R, m/s, positive opening (`RRATE`).
    pub range_rate_m_s: f64,
    /// Aircraft 1's view of aircraft 2.
    pub first: SideGeometry,
    /// Aircraft 2's view of aircraft 1.
    pub second: SideGeometry,
}

/// Deviation angles from `interval_s` earlier, for the rates λ̇ (RELGN inputs `λ1,−1`, `λ2,−1`,
/// `ΔT`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PreviousDeviation {
    /// Aircraft 1's deviation angle at `t − ΔT`, rad.
    pub first_rad: f64,
    /// Aircraft 2's deviation angle at `t − ΔT`, rad.
    pub second_rad: f64,
    /// ΔT, s (the integration step for the current geometry, the prediction time inside a
    /// trial evaluation; spec §4.17 `[DESIGN PROPOSAL]`).
    pub interval_s: f64,
}

/// RELGN: range, range rate, line-of-sight angles in both body frames, deviation angles and
/// their rates, and the angles off (spec §4.17):
///
/// ```text
/// r = p2 − p1, R = |r|, Ṙ = r·(v2 − v1)/R
/// x12 = C·r, x21 = −D·r;  η = asin(−z/R), ξ = atan2(y, x), μ = acos(x/R)
/// λ1 = angle(v1, r), λ2 = angle(v2, −r), λ̇ = (λ − λ_old)/ΔT;  AO_1 = π − μ_2, AO_2 = π − μ_1
/// ```
///
/// At zero range all angles are 0 (the geometry is undefined; no NaN is produced).
#[doc(alias = "RELGN")]
pub fn relative_geometry(
    first: &Kinematics,
    second: &Kinematics,
    previous: Option<&PreviousDeviation>,
) -> RelativeGeometry {
    let r = second.position_ned_m - first.position_ned_m;
    let range_m = r.norm();
    if range_m == 0.0 {
        return RelativeGeometry::default();
    }
    let range_rate_m_s = r.dot(&(second.velocity_ned_m_s - first.velocity_ned_m_s)) / range_m;
    let x12 = first.dcm_body_from_ned * r;
    let x21 = -(second.dcm_body_from_ned * r);
    let dev1 = angle_between_rad(&first.velocity_ned_m_s, &r);
    let dev2 = angle_between_rad(&second.velocity_ned_m_s, &(-r));
    let (rate1, rate2) = match previous {
        Some(p) if p.interval_s > 0.0 => (
            (dev1 - p.first_rad) / p.interval_s,
            (dev2 - p.second_rad) / p.interval_s,
        ),
        _ => (0.0, 0.0),
    };
    let mut a = side(&x12, range_m, dev1, rate1);
    let mut b = side(&x21, range_m, dev2, rate2);
    a.angle_off_rad = core::f64::consts::PI - b.los_rad;
    b.angle_off_rad = core::f64::consts::PI - a.los_rad;
    RelativeGeometry {
        range_m,
        range_rate_m_s,
        first: a,
        second: b,
    }
}

/// The angles of one side from the other aircraft's body-axis position.
fn side(
    other_in_body_m: &Vector3<f64>,
    range_m: f64,
    deviation_rad: f64,
    rate: f64,
) -> SideGeometry {
    let u = other_in_body_m / range_m;
    SideGeometry {
        other_in_body_m: *other_in_body_m,
        elevation_rad: fastmath::asin((-u.z).clamp(-1.0, 1.0)),
        azimuth_rad: fastmath::atan2(u.y, u.x),
        los_rad: u.x.clamp(-1.0, 1.0).acos(),
        deviation_rad,
        deviation_rate_rad_s: rate,
        angle_off_rad: 0.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};

    #[test]
    fn tail_chase_geometry() {
        // Aircraft 2 is 1000 m due north of aircraft 1, both flying north, 2 slower.
        let a = Kinematics {
            position_ned_m: Vector3::zeros(),
            velocity_ned_m_s: Vector3::new(250.0, 0.0, 0.0),
            dcm_body_from_ned: Matrix3::identity(),
        };
        let b = Kinematics {
            position_ned_m: Vector3::new(1000.0, 0.0, 0.0),
            velocity_ned_m_s: Vector3::new(200.0, 0.0, 0.0),
            dcm_body_from_ned: Matrix3::identity(),
        };
        let g = relative_geometry(&a, &b, None);
        assert_eq!(g.range_m, 1000.0);
        assert_eq!(g.range_rate_m_s, -50.0);
        assert_eq!(g.first.los_rad, 0.0);
        assert_eq!(g.first.deviation_rad, 0.0);
        assert!((g.second.los_rad - core::f64::consts::PI).abs() < 1e-15);
        // 1 sees 2's tail (AO_1 = 0); for 2, 1's nose points away from the line 2 → 1
        // (AO_2 = 180°).
        assert!(g.first.angle_off_rad.abs() < 1e-15);
        assert!((g.second.angle_off_rad - core::f64::consts::PI).abs() < 1e-15);
        assert!((g.second.deviation_rad - core::f64::consts::PI).abs() < 1e-15);
    }

    #[test]
    fn los_is_acos_of_cos_azimuth_cos_elevation() {
        let a = Kinematics {
            position_ned_m: Vector3::new(10.0, -20.0, -3000.0),
            velocity_ned_m_s: Vector3::new(100.0, 150.0, 20.0),
            dcm_body_from_ned: dcm_body_from_ned(&EulerAngles::new(0.4, -0.2, 1.1)),
        };
        let b = Kinematics {
            position_ned_m: Vector3::new(-700.0, 400.0, -3500.0),
            velocity_ned_m_s: Vector3::new(-50.0, 180.0, 0.0),
            dcm_body_from_ned: dcm_body_from_ned(&EulerAngles::new(-1.0, 0.3, -2.0)),
        };
        let g = relative_geometry(&a, &b, None);
        for s in [g.first, g.second] {
            let mu = (s.azimuth_rad.cos() * s.elevation_rad.cos()).acos();
            assert!((mu - s.los_rad).abs() < 1e-12);
        }
        assert!((g.first.angle_off_rad + g.second.los_rad - core::f64::consts::PI).abs() < 1e-15);
    }
}
