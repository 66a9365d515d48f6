//! A small synthetic aircraft for the tactics tests (parabolic polar, spec §10 proposal form),
//! and helpers for the printed sample numbers.

use skyward_aml::tactics::fircon::{placeholder_envelopes, Weapon, WEAPON_COUNT};
use skyward_aml::tactics::thrtl::Throttle;
use skyward_aml::tactics::{AircraftLimits, FlightCondition, TacticalAircraft};
use skyward_core::units::{lbf_to_n, M2_PER_FT2};

/// Feet to metres.
pub fn ft(x: f64) -> f64 {
    x * skyward_core::units::M_PER_FT
}

/// Degrees to radians.
pub fn deg(x: f64) -> f64 {
    x.to_radians()
}

/// A parabolic-polar twin jet: `C_D = 0.02 + 0.12 C_L²`, C_Lmax 1.3, S = 530 ft², n_struct 7.33,
/// thrust idle −600 lbf / mil 20,000 lbf / AB 32,000 lbf (no Mach or altitude lapse), dive
/// recovery 40° (none above the table ceiling), minimum Mach 0.2.
pub struct TestJet {
    pub weapons: [Weapon; WEAPON_COUNT],
    /// When set, n_max is this constant (to pin the sample's 6.0284).
    pub n_max_override: Option<f64>,
}

impl Default for TestJet {
    fn default() -> Self {
        Self {
            weapons: placeholder_envelopes(),
            n_max_override: None,
        }
    }
}

impl TestJet {
    pub const WING_AREA_M2: f64 = 530.0 * M2_PER_FT2;
    const CL_MAX: f64 = 1.3;
}

impl TacticalAircraft for TestJet {
    type Error = std::convert::Infallible;

    fn limits(&self, c: &FlightCondition) -> Result<AircraftLimits, Self::Error> {
        let aero = Self::CL_MAX * c.qbar_pa * Self::WING_AREA_M2 / c.weight_n;
        let n_max = self.n_max_override.unwrap_or(aero.min(7.33));
        // Sustained: T_ab = D at n  ⇒  C_L² = (T/(q̄S) − C_D0)/k.
        let qs = c.qbar_pa * Self::WING_AREA_M2;
        let cl2 = ((lbf_to_n(32_000.0) / qs - 0.02) / 0.12).max(0.0);
        let n_sustained = (cl2.sqrt() * qs / c.weight_n).min(n_max);
        Ok(AircraftLimits {
            n_max,
            n_sustained,
            dive_recovery_rad: Some(40f64.to_radians()),
            mach_min: 0.2,
        })
    }

    fn thrust_n(&self, _c: &FlightCondition, throttle: Throttle) -> Result<f64, Self::Error> {
        Ok(lbf_to_n(match throttle {
            Throttle::Idle => -600.0,
            Throttle::Military => 20_000.0,
            Throttle::Afterburner => 32_000.0,
        }))
    }

    fn drag_n(&self, c: &FlightCondition, n: f64, _throttle: Throttle) -> Result<f64, Self::Error> {
        let qs = c.qbar_pa * Self::WING_AREA_M2;
        let cl = (n.abs() * c.weight_n / qs).min(Self::CL_MAX);
        Ok((0.02 + 0.12 * cl * cl) * qs)
    }

    fn weapons(&self) -> &[Weapon; WEAPON_COUNT] {
        &self.weapons
    }
}
