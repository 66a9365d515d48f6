//! Minimum and maximum TAS lines stored on board (routine MIMAS).
//!
//! Seed 000 §4.2, Figure 4-4 heavy lines; spec nav4d-707 §7.2 (decoded listing words are the
//! reference, spec errata). All values SI: speeds m/s, slopes (m/s) per m = 1/s.

#[cfg(test)]
use skyward_core::units::{M_PER_FT, M_S_PER_KT};

/// Linearised minimum/maximum TAS against altitude, as coded in MIMAS: one type for the
/// aircraft file's `[envelope]` and the controller, defined in skyward-atmos (below both).
///
/// `V_min(h) = V_min,0 + k_min·h` (all h);
/// `V_max(h) = V_max,bp + k_below·(h − h_bp)` for h < h_bp, `V_max,bp + k_above·(h − h_bp)` above.
#[doc(alias = "MIMAS")]
pub use skyward_atmos::SpeedLimits;

#[cfg(test)]
mod tests {
    use super::*;

    fn ft_s(v_m_s: f64) -> f64 {
        v_m_s / M_PER_FT
    }

    #[test]
    fn decoded_words_at_chosen_points() {
        let l = SpeedLimits::SEED000_LISTING;
        let h = |ft: f64| ft * M_PER_FT;
        assert!((ft_s(l.min_tas_m_s(0.0)) - 261.94).abs() < 1e-9);
        assert!((ft_s(l.min_tas_m_s(h(25_000.0))) - 492.58).abs() < 0.01);
        assert!((ft_s(l.max_tas_m_s(h(25_000.0))) - 874.19).abs() < 1e-9);
        // Continuity at the breakpoint (spec §10.9 item 1).
        let below = l.max_tas_m_s(h(25_000.0) - 1e-9);
        assert!((below - l.max_tas_m_s(h(25_000.0))).abs() < 1e-9);
        // 10,000 ft: 874.19 − 0.008932·1.68781·15,000 ft/s.
        let expect = 874.19 - 0.008932 * (M_S_PER_KT / M_PER_FT) * 15_000.0;
        assert!((ft_s(l.max_tas_m_s(h(10_000.0))) - expect).abs() < 1e-9);
        // Rounded table of §7.2 within 1 kt.
        let kt = |v: f64| v / M_S_PER_KT;
        assert!((kt(l.max_tas_m_s(h(35_000.0))) - 493.0).abs() < 1.0);
        assert!((kt(l.min_tas_m_s(h(10_000.0))) - 210.0).abs() < 1.0);
    }
}
