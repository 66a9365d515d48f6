//! FILTRT, the body-rate limiter/filter (spec aml-combat §4.5).
//!
//! ```text
//! p_in  = clamp(p_req, −p_max, +p_max)                       (same for q, r)
//! p_act = p_in                                   "clamp" (off-line program; the sample)
//! p_act = p_prev + (dt/τ)·(p_in − p_prev)        "lag"   (DMS display smoothing, τ ≥ dt)
//! ```

use nalgebra::Vector3;
use skyward_aircraft::aml_fighter::{RateFilter, RateLimits};

/// FILTRT: the body rates (p, q, r), rad/s, to integrate over the next step, from the
/// required rates `required_rad_s`, the limits, and (for the lag) the rates of the previous
/// step `previous_rad_s`; `dt_s` the step, s.
#[doc(alias = "FILTRT")]
#[inline]
pub fn filter_rates(
    required_rad_s: &Vector3<f64>,
    previous_rad_s: &Vector3<f64>,
    limits: &RateLimits,
    dt_s: f64,
) -> Vector3<f64> {
    let clamped = Vector3::new(
        required_rad_s
            .x
            .clamp(-limits.p_max_rad_s, limits.p_max_rad_s),
        required_rad_s
            .y
            .clamp(-limits.q_max_rad_s, limits.q_max_rad_s),
        required_rad_s
            .z
            .clamp(-limits.r_max_rad_s, limits.r_max_rad_s),
    );
    match limits.filter {
        RateFilter::Clamp => clamped,
        RateFilter::Lag => previous_rad_s + (clamped - previous_rad_s) * (dt_s / limits.tau_s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limits(filter: RateFilter) -> RateLimits {
        RateLimits {
            p_max_rad_s: 90f64.to_radians(),
            q_max_rad_s: 25f64.to_radians(),
            r_max_rad_s: 15f64.to_radians(),
            filter,
            tau_s: 0.25,
        }
    }

    #[test]
    fn clamp_gives_the_sample_limits_90_25_15() {
        // Figure 11: the rolling attacker shows exactly P, Q, R = 90, 25, 15 deg/s.
        let req = Vector3::new(3.0, 1.0, -2.0);
        let out = filter_rates(&req, &Vector3::zeros(), &limits(RateFilter::Clamp), 0.0625);
        let deg = out.map(f64::to_degrees);
        assert!(
            (deg - Vector3::new(90.0, 25.0, -15.0)).norm() < 1e-12,
            "{deg}"
        );
        let small = Vector3::new(0.1, -0.2, 0.05);
        let same = filter_rates(
            &small,
            &Vector3::zeros(),
            &limits(RateFilter::Clamp),
            0.0625,
        );
        assert_eq!(same, small);
    }

    #[test]
    fn lag_moves_dt_over_tau_of_the_way() {
        let prev = Vector3::new(0.2, 0.0, 0.0);
        let req = Vector3::new(0.6, 0.0, 0.0);
        let out = filter_rates(&req, &prev, &limits(RateFilter::Lag), 0.0625);
        // 0.2 + 0.25·(0.6 − 0.2) = 0.3.
        assert!((out.x - 0.3).abs() < 1e-15);
    }
}
