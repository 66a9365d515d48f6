//! Minimum and maximum TAS lines linear in altitude: the speed envelope an aircraft file gives
//! (`[envelope]`) and the one the navigation logic stores on board (seed 000 listing routine
//! MIMAS; spec nav4d-707 §7.2 and Errata: decoded listing words are the reference). It lives
//! here, below both the aircraft data models and the pure 4-D controller, so that one type
//! serves both without the controller depending on the aircraft crate.

use skyward_core::units::{M_PER_FT as FT, M_S_PER_KT};

/// (m/s) per m for one kt per ft.
const KT_PER_FT: f64 = M_S_PER_KT / FT;

/// MIMAS lines, SI. `V_min(h) = vmin_sl + vmin_slope·h`;
/// `V_max(h) = vmax_break + slope_below·(h − h_break)` below `h_break`, `slope_above·(…)` above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedLimits {
    /// V_min at sea level, TAS m/s (listing word 261.94 ft/s = 155.19 kt).
    pub vmin_sl_m_s: f64,
    /// V_min slope, (m/s TAS) per m of altitude (0.005466 kt/ft).
    pub vmin_slope_per_s: f64,
    /// Break altitude of V_max, m (25,000 ft).
    pub vmax_break_altitude_m: f64,
    /// V_max at the break, TAS m/s (874.19 ft/s = 517.94 kt).
    pub vmax_break_m_s: f64,
    /// V_max slope below the break, (m/s) per m (+0.008932 kt/ft).
    pub vmax_slope_below_per_s: f64,
    /// V_max slope above the break, (m/s) per m (−0.002399 kt/ft; spec §11 item 1).
    pub vmax_slope_above_per_s: f64,
}

impl SpeedLimits {
    /// The MIMAS lines as the navigation program FOURD stores them (listing words rounded as
    /// spec §7.2 quotes them: 261.94 ft/s, 0.005466 kt/ft, 874.19 ft/s at 25,000 ft,
    /// +0.008932 / −0.002399 kt/ft). Used by a controller that is not given an aircraft.
    pub const SEED000_LISTING: SpeedLimits = SpeedLimits {
        vmin_sl_m_s: 261.94 * FT,
        vmin_slope_per_s: 0.005466 * KT_PER_FT,
        vmax_break_altitude_m: 25_000.0 * FT,
        vmax_break_m_s: 874.19 * FT,
        vmax_slope_below_per_s: 0.008932 * KT_PER_FT,
        vmax_slope_above_per_s: -0.002399 * KT_PER_FT,
    };

    /// Minimum TAS, m/s, at altitude `altitude_m` (m). Listing MIMAS, spec §7.2.
    #[doc(alias = "MIMAS")]
    #[inline]
    pub fn min_tas_m_s(&self, altitude_m: f64) -> f64 {
        self.vmin_sl_m_s + self.vmin_slope_per_s * altitude_m
    }

    /// Maximum TAS, m/s, at altitude `altitude_m` (m). Listing MIMAS, spec §7.2; continuous at
    /// the break.
    #[doc(alias = "MIMAS")]
    #[inline]
    pub fn max_tas_m_s(&self, altitude_m: f64) -> f64 {
        let dh_m = altitude_m - self.vmax_break_altitude_m;
        let slope = if dh_m < 0.0 {
            self.vmax_slope_below_per_s
        } else {
            self.vmax_slope_above_per_s
        };
        self.vmax_break_m_s + slope * dh_m
    }
}
