//! Minimum and maximum TAS lines stored on board (routine MIMAS).
//!
//! Seed 000 §4.2, Figure 4-4 heavy lines; spec nav4d-707 §7.2 (decoded listing words are the
//! reference, spec errata). All values SI: speeds m/s, slopes (m/s) per m = 1/s.

use serde::{Deserialize, Serialize};
use skyward_core::units::{M_PER_FT, M_S_PER_KT};

/// Converts a slope in kt per ft to (m/s) per m.
pub(crate) fn kt_per_ft_to_per_s(kt_per_ft: f64) -> f64 {
    kt_per_ft * M_S_PER_KT / M_PER_FT
}

/// Linearised minimum/maximum TAS against altitude, as coded in MIMAS.
///
/// `V_min(h) = V_min,0 + k_min·h` (all h);
/// `V_max(h) = V_max,bp + k_below·(h − h_bp)` for h < h_bp, `V_max,bp + k_above·(h − h_bp)` above.
#[doc(alias = "MIMAS")]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedLimits {
    /// V_min at sea level, m/s (decoded word 261.94 ft/s = 155.19 kt).
    pub vmin_sl_m_s: f64,
    /// Slope of V_min, (m/s)/m (decoded 0.005466 kt/ft).
    pub vmin_slope_per_s: f64,
    /// Breakpoint altitude of V_max, m (25,000 ft).
    pub vmax_breakpoint_m: f64,
    /// V_max at the breakpoint, m/s (decoded word 874.19 ft/s = 517.94 kt).
    pub vmax_at_breakpoint_m_s: f64,
    /// Slope of V_max below the breakpoint, (m/s)/m (decoded +0.008932 kt/ft).
    pub vmax_slope_below_per_s: f64,
    /// Slope of V_max above the breakpoint, (m/s)/m (decoded −0.002399 kt/ft; spec §11 item 1).
    pub vmax_slope_above_per_s: f64,
}

impl Default for SpeedLimits {
    /// The decoded listing words (spec errata §7.2).
    fn default() -> Self {
        Self {
            vmin_sl_m_s: 261.94 * M_PER_FT,
            vmin_slope_per_s: kt_per_ft_to_per_s(0.005466),
            vmax_breakpoint_m: 25_000.0 * M_PER_FT,
            vmax_at_breakpoint_m_s: 874.19 * M_PER_FT,
            vmax_slope_below_per_s: kt_per_ft_to_per_s(0.008932),
            vmax_slope_above_per_s: kt_per_ft_to_per_s(-0.002399),
        }
    }
}

impl SpeedLimits {
    /// Minimum TAS the navigation logic plans with at `altitude_m`, m/s (spec §7.2).
    pub fn vmin_m_s(&self, altitude_m: f64) -> f64 {
        self.vmin_sl_m_s + self.vmin_slope_per_s * altitude_m
    }

    /// Maximum TAS the navigation logic plans with at `altitude_m`, m/s (spec §7.2).
    pub fn vmax_m_s(&self, altitude_m: f64) -> f64 {
        let dh = altitude_m - self.vmax_breakpoint_m;
        let slope = if dh < 0.0 {
            self.vmax_slope_below_per_s
        } else {
            self.vmax_slope_above_per_s
        };
        self.vmax_at_breakpoint_m_s + slope * dh
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ft_s(v_m_s: f64) -> f64 {
        v_m_s / M_PER_FT
    }

    #[test]
    fn decoded_words_at_chosen_points() {
        let l = SpeedLimits::default();
        let h = |ft: f64| ft * M_PER_FT;
        assert!((ft_s(l.vmin_m_s(0.0)) - 261.94).abs() < 1e-9);
        assert!((ft_s(l.vmin_m_s(h(25_000.0))) - 492.58).abs() < 0.01);
        assert!((ft_s(l.vmax_m_s(h(25_000.0))) - 874.19).abs() < 1e-9);
        // Continuity at the breakpoint (spec §10.9 item 1).
        let below = l.vmax_m_s(h(25_000.0) - 1e-9);
        assert!((below - l.vmax_m_s(h(25_000.0))).abs() < 1e-9);
        // 10,000 ft: 874.19 − 0.008932·1.68781·15,000 ft/s.
        let expect = 874.19 - 0.008932 * (M_S_PER_KT / M_PER_FT) * 15_000.0;
        assert!((ft_s(l.vmax_m_s(h(10_000.0))) - expect).abs() < 1e-9);
        // Rounded table of §7.2 within 1 kt.
        let kt = |v: f64| v / M_S_PER_KT;
        assert!((kt(l.vmax_m_s(h(35_000.0))) - 493.0).abs() < 1.0);
        assert!((kt(l.vmin_m_s(h(10_000.0))) - 210.0).abs() < 1.0);
    }
}
