//! Level-flight maximum speed: max thrust = drag (spec §7.2 physical cross-check, §10.9 item 3).

use skyward_core::solve::bisect::bisect;
use skyward_core::solve::BoundSide;
use skyward_sim::environment::Environment;
use skyward_sim::error::SimError;
use skyward_sim::models::jet_transport::TransportModel;
use skyward_sim::step::SimSettings;
use skyward_sim::trim::{trim, LimitedControl, TrimControl, TrimRequest, TrimSpeed, TrimThrust};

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
///
/// A trim that fails with γ held at its lower limit is the "cannot hold level flight / no
/// excess thrust" answer (−1). Any other trim failure becomes [`SimError::MaxSpeedTrim`]
/// (the weight or altitude is outside what the model can trim); every other error (atmosphere,
/// settings, solver) is returned as it is.
fn excess_path_rad<M: TransportModel>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    altitude_m: f64,
    mach: f64,
) -> Result<f64, SimError> {
    let mut req = TrimRequest::wings_level(altitude_m, TrimSpeed::Mach(mach), 0.0);
    req.thrust = TrimThrust::FixedFindPath { throttle_norm: 1.0 };
    match trim(model, env, settings, &req) {
        Ok(t) => Ok(t.flight_path_rad),
        Err(SimError::Trim(f)) => match f.limited_control {
            Some(LimitedControl {
                control: TrimControl::FlightPath,
                side: BoundSide::Lower,
                ..
            }) => Ok(-1.0),
            _ => Err(SimError::MaxSpeedTrim {
                altitude_m,
                mass_kg: model.mass_kg(),
                mach,
                source: f,
            }),
        },
        Err(e) => Err(e),
    }
}

/// Highest Mach in [0.5, 0.98] at which max thrust equals drag in level flight: scan down
/// from M 0.98 in 0.01 steps to the first Mach with a climb capability, then bisect
/// ([`skyward_core::solve::bisect`]) to a bracket of 1e-5.
///
/// # Errors
/// [`SimError::InvalidSetting`] (`altitude_m`) if no Mach in the range can hold level flight;
/// [`SimError::MaxSpeedTrim`] if the max-thrust trim fails for another reason than a lack of
/// thrust (e.g. a weight so low that max thrust climbs beyond the trim's γ range, or so high
/// that the elevator cannot hold the α); [`SimError::Solve`] if there is excess thrust at
/// M 0.98 too (V_max above the range); atmosphere and other errors as they come.
pub fn level_max_speed<M: TransportModel>(
    model: &M,
    env: &Environment,
    settings: &SimSettings,
    altitude_m: f64,
) -> Result<MaxSpeed, SimError> {
    let f = |mach: f64| excess_path_rad(model, env, settings, altitude_m, mach);
    let mut hi = 0.98;
    let mut lo = hi;
    while lo > 0.5 {
        lo -= 0.01;
        if f(lo)? > 0.0 {
            break;
        }
        hi = lo;
    }
    if f(lo)? <= 0.0 {
        return Err(SimError::InvalidSetting {
            field: "altitude_m",
            value: altitude_m,
            expected: "an altitude where level flight is possible at max thrust",
        });
    }
    let mach = bisect(lo, hi, 1e-5, f)?.x;
    let a = skyward_sim::step::air_at(&env.atmosphere, altitude_m)?.speed_of_sound_m_s;
    Ok(MaxSpeed {
        altitude_m,
        mach,
        tas_m_s: mach * a,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_core::units::ft_to_m;
    use skyward_sim::models::jet_transport::JetTransportSim;

    fn vmax(weight_lb: f64, altitude_m: f64) -> Result<MaxSpeed, SimError> {
        let ac = JetTransportSim::b707_320b()
            .unwrap()
            .with_weight_lb(weight_lb);
        level_max_speed(
            &ac,
            &Environment::seed000(),
            &SimSettings::seed000(),
            altitude_m,
        )
    }

    #[test]
    fn atmosphere_error_propagates_as_itself() {
        // 150 km is beyond every atmosphere model: the error is the atmosphere's, not
        // "no excess thrust" blamed on the altitude as a setting.
        let e = vmax(225_000.0, 150_000.0).unwrap_err();
        assert!(matches!(e, SimError::Atmosphere { .. }), "{e}");
    }

    #[test]
    fn too_light_is_a_trim_failure_not_the_altitude() {
        // Issue 9 item 12: at 1,000 lb max thrust climbs beyond the trim's γ range (0.5 rad)
        // below M 0.90; that is the weight's fault, reported with the Mach and the control.
        let e = vmax(1_000.0, ft_to_m(35_000.0)).unwrap_err();
        let SimError::MaxSpeedTrim {
            mass_kg,
            mach,
            ref source,
            ..
        } = e
        else {
            panic!("{e}")
        };
        assert!((mass_kg - skyward_core::units::lb_to_kg(1_000.0)).abs() < 1e-9);
        assert!((0.80..0.95).contains(&mach), "{mach}");
        let l = source.limited_control.unwrap();
        assert_eq!(
            (l.control, l.side),
            (TrimControl::FlightPath, BoundSide::Upper)
        );
        assert!(e.to_string().contains("weight"), "{e}");
    }
}
