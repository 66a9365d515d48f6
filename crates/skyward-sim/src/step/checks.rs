//! Stage 7 of the step: the state after integration, checked and tidied — the quaternion
//! renormalised (once per step), every component finite, altitude above the ground, α within
//! the model's range. Non-finite values are reported as [`Stage::Integrate`] (the stage that
//! produced them); ground contact and α have their own [`SimError`] variants.

use nalgebra::Vector3;

use crate::error::{finite, SimError, Stage};
use crate::state::AircraftState;

/// Stage 7 for the rigid-body state at `t_s` (the step's end).
///
/// # Errors
/// A degenerate quaternion or a non-finite component ([`SimError::NonFinite`]), ground contact
/// ([`SimError::GroundContact`]), α outside the range ([`SimError::AlphaOutOfRange`]).
#[inline(always)]
pub(crate) fn check_six_dof_state(
    alpha: &AlphaCheck,
    t1: f64,
    next: AircraftState,
) -> Result<AircraftState, SimError> {
    let next = renormalized_and_finite(t1, next.renormalized(), |x| {
        [
            ("position_ned_m", &x.position_ned_m),
            ("velocity_body_m_s", &x.velocity_body_m_s),
            ("omega_body_rad_s", &x.omega_body_rad_s),
        ]
    })?;
    if next.altitude_m() <= 0.0 {
        return Err(SimError::GroundContact {
            t_s: t1,
            altitude_m: next.altitude_m(),
        });
    }
    if !alpha.clearly_inside(&next.velocity_body_m_s) {
        let (min_rad, max_rad) = alpha.range_rad;
        let a = next.velocity_body_m_s.z.atan2(next.velocity_body_m_s.x);
        if !(min_rad..=max_rad).contains(&a) {
            return Err(SimError::AlphaOutOfRange {
                t_s: t1,
                alpha_rad: a,
                min_rad,
                max_rad,
            });
        }
    }
    Ok(next)
}

/// The stage-7 checks every rigid-body state shares (flat and rotating earth): the state
/// renormalised (`None`: a degenerate quaternion), then its three vector parts finite, named
/// as `parts` gives them.
///
/// # Errors
/// [`SimError::NonFinite`] for the attitude or the first non-finite part.
#[inline(always)]
pub(crate) fn renormalized_and_finite<S>(
    t1: f64,
    renormalized: Option<S>,
    parts: impl Fn(&S) -> [(&'static str, &Vector3<f64>); 3],
) -> Result<S, SimError> {
    // (A `match`, not `ok_or`: the error value is built, and dropped, only on failure.)
    let Some(next) = renormalized else {
        return Err(SimError::NonFinite {
            stage: Stage::Integrate,
            field: "attitude",
            value: f64::NAN,
            t_s: t1,
        });
    };
    for (field, v) in parts(&next) {
        finite(Stage::Integrate, field, v.sum(), t1)?;
    }
    Ok(next)
}

/// The α-range check of stage 7 without `atan2` in the common case: for u > 0,
/// α = atan2(w, u) lies in [min, max] when w/u lies in [tan min, tan max]; the tangents are
/// taken once and shrunk by a relative 1e-9 (far above their rounding), so a state that passes
/// [`AlphaCheck::clearly_inside`] is inside the range for certain. Anything else falls back to
/// the exact `atan2` comparison, so the outcome is that of the exact check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AlphaCheck {
    /// The range the tangents belong to, rad.
    range_rad: (f64, f64),
    /// Shrunk tan(min), tan(max); NaN (never inside) when the range is not within ±90°.
    tan_lo: f64,
    tan_hi: f64,
}

impl AlphaCheck {
    const MARGIN: f64 = 1e-9;

    pub(crate) fn new(min_rad: f64, max_rad: f64) -> Self {
        let half_pi = core::f64::consts::FRAC_PI_2;
        let usable = min_rad > -half_pi + 1e-6 && max_rad < half_pi - 1e-6 && min_rad <= max_rad;
        let (tan_lo, tan_hi) = if usable {
            let (lo, hi) = (min_rad.tan(), max_rad.tan());
            (
                lo + Self::MARGIN * (1.0 + lo.abs()),
                hi - Self::MARGIN * (1.0 + hi.abs()),
            )
        } else {
            (f64::NAN, f64::NAN)
        };
        Self {
            range_rad: (min_rad, max_rad),
            tan_lo,
            tan_hi,
        }
    }

    /// `true` only if atan2(w, u) is certainly within the range (NaN velocity → `false`).
    #[inline]
    pub(crate) fn clearly_inside(&self, velocity_body_m_s: &Vector3<f64>) -> bool {
        let (u, w) = (velocity_body_m_s.x, velocity_body_m_s.z);
        u > 0.0 && w >= u * self.tan_lo && w <= u * self.tan_hi
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn alpha_check_fast_path_never_accepts_outside_and_accepts_inside() {
        let (min, max) = (-10f64.to_radians(), 18f64.to_radians());
        let c = AlphaCheck::new(min, max);
        let mut inside_fast = 0;
        for i in 0..=20_000 {
            let alpha = -1.2 + 2.4 * i as f64 / 20_000.0;
            for (u_scale, v) in [(1.0, 0.0), (250.0, 3.0), (1e-3, 0.0)] {
                let vel = Vector3::new(u_scale * alpha.cos(), v, u_scale * alpha.sin());
                let exact = (min..=max).contains(&vel.z.atan2(vel.x));
                if c.clearly_inside(&vel) {
                    assert!(exact, "fast path accepted α = {alpha}");
                    inside_fast += 1;
                }
            }
        }
        assert!(inside_fast > 3 * 4_000);
        // Exactly at the edges the fast path declines and the exact check decides.
        assert!(!c.clearly_inside(&Vector3::new(max.cos(), 0.0, max.sin())));
        assert!(!c.clearly_inside(&Vector3::new(f64::NAN, 0.0, 0.0)));
        assert!(!AlphaCheck::new(-2.0, 2.0).clearly_inside(&Vector3::new(1.0, 0.0, 0.0)));
    }
}
