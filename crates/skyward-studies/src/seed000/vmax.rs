//! Level-flight maximum speed: max thrust = drag (spec §7.2 physical cross-check, §10.9 item 3).

use skyward_sim::environment::Environment;
use skyward_sim::error::SimError;
use skyward_sim::model::AircraftModel;
use skyward_sim::step::SimSettings;
use skyward_sim::trim::{trim, TrimRequest, TrimSpeed, TrimThrust};

/// The level-flight maximum speed at one altitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MaxSpeed {
    /// Altitude, m.
    pub altitude_m: f64,
    /// Mach at which steady level flight needs exactly maximum thrust.
    pub mach: f64,
    /// True airspeed, m/s.
    pub tas_m_s: f64,
}

/// Flight-path angle of a max-thrust steady trim at `mach` (positive: excess thrust).
fn excess_path_rad<M: AircraftModel>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    altitude_m: f64,
    mach: f64,
) -> Result<f64, SimError> {
    let mut req = TrimRequest::wings_level(altitude_m, TrimSpeed::Mach(mach), 0.0);
    req.thrust = TrimThrust::FixedFindPath { throttle_norm: 1.0 };
    Ok(trim(model, env, settings, &req)?.flight_path_rad)
}

/// Highest Mach in [0.5, 0.98] at which max thrust equals drag in level flight: scan down
/// from M 0.98 in 0.01 steps to the first Mach with a climb capability, then bisect to 1e-5.
///
/// # Errors
/// [`SimError::InvalidSetting`] if no Mach in the range can hold level flight.
pub fn level_max_speed<M: AircraftModel>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    altitude_m: f64,
) -> Result<MaxSpeed, SimError> {
    let f = |mach: f64| excess_path_rad(model, env, settings, altitude_m, mach).unwrap_or(-1.0);
    let mut hi = 0.98;
    let mut lo = hi;
    while lo > 0.5 {
        lo -= 0.01;
        if f(lo) > 0.0 {
            break;
        }
        hi = lo;
    }
    if f(lo) <= 0.0 {
        return Err(SimError::InvalidSetting {
            field: "altitude_m",
            value: altitude_m,
            expected: "an altitude where level flight is possible at max thrust",
        });
    }
    while hi - lo > 1e-5 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let mach = 0.5 * (lo + hi);
    let a = skyward_sim::step::air_at(&env.atmosphere, altitude_m)?.speed_of_sound_m_s;
    Ok(MaxSpeed {
        altitude_m,
        mach,
        tas_m_s: mach * a,
    })
}
