//! When the assigned time stopped being achievable, watched over a run's history samples.
//!
//! The controller flags a cycle infeasible when the ATA lies outside [EPTA, LPTA] by any
//! amount (seed 000 §4.2.2; spec nav4d-707 §11 item 16). In the last seconds before the fix
//! the window closes onto the ATA and rounding alone puts it a few milliseconds outside
//! (test 1A's last cycle: EPTA = ATA + 0.0024 s), which is not a lost time. A run is said to
//! have *lost* the ATA only when a sample predicts a miss larger than
//! [`PREDICTED_MISS_TOLERANCE_S`] (issue 9 item 7).

use crate::seed000::closed_loop::run::HistorySample;

/// A predicted arrival miss of at most this much is on time, s. One second: the resolution
/// of the thesis' arrival errors (Table 5-3 gives whole seconds) and three navigation cycles
/// (1/3 s each); far above the millisecond rounding of a closing window, far below the tens
/// of seconds an unforecast wind costs.
pub const PREDICTED_MISS_TOLERANCE_S: f64 = 1.0;

/// Whether a predicted miss (+ late), s, is beyond [`PREDICTED_MISS_TOLERANCE_S`].
pub fn is_lost(predicted_miss_s: f64) -> bool {
    predicted_miss_s.abs() > PREDICTED_MISS_TOLERANCE_S
}

/// Running record of a run's feasibility: fed every history sample in time order, it keeps
/// the first sample at which a run that started on time lost the ATA, and the last miss.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FeasibilityWatch {
    /// Whether the first sample was already beyond the tolerance (then nothing is "lost").
    started_lost: Option<bool>,
    /// The first sample beyond the tolerance of a run that started within it.
    lost: Option<HistorySample>,
    /// Predicted miss of the last sample, s (+ late).
    last_miss_s: Option<f64>,
}

impl FeasibilityWatch {
    /// Takes the next history sample.
    pub fn observe(&mut self, h: &HistorySample) {
        let lost_now = is_lost(h.predicted_miss_s);
        match self.started_lost {
            None => self.started_lost = Some(lost_now),
            Some(false) if lost_now && self.lost.is_none() => self.lost = Some(*h),
            _ => {}
        }
        self.last_miss_s = Some(h.predicted_miss_s);
    }

    /// The first sample at which a run that started within the tolerance predicted a miss
    /// beyond it; `None` if it never did (or started beyond it: that is reported at the start).
    pub fn became_lost(&self) -> Option<&HistorySample> {
        self.lost.as_ref()
    }

    /// Predicted miss of the last sample, s (+ late); `None` before the first sample.
    pub fn last_predicted_miss_s(&self) -> Option<f64> {
        self.last_miss_s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use skyward_nav4d::arrival_window::WindowStage;
    use skyward_nav4d::profile::Segment;
    use skyward_nav4d::speed_command::CockpitSpeed;

    fn sample(t_s: f64, predicted_miss_s: f64) -> HistorySample {
        HistorySample {
            t_s,
            distance_to_go_m: 0.0,
            altitude_m: 0.0,
            tas_m_s: 0.0,
            cas_m_s: 0.0,
            mach: 0.0,
            ground_speed_m_s: 0.0,
            commanded_cockpit: CockpitSpeed::Mach(0.8),
            commanded_tas_m_s: 0.0,
            commanded_descent_rate_m_s: 0.0,
            descent_rate_m_s: 0.0,
            epta_s: 0.0,
            lpta_s: 0.0,
            epta_stage: WindowStage::Full,
            lpta_stage: WindowStage::Full,
            segment: Segment::Cruise,
            profile_altitude_m: 0.0,
            feasible: predicted_miss_s == 0.0,
            predicted_miss_s,
            throttle_norm: 0.0,
            spoiler_rad: 0.0,
        }
    }

    #[test]
    fn a_closing_window_milliseconds_off_is_on_time() {
        // Test 1A's last cycles: EPTA 2.4 ms after the ATA.
        let mut w = FeasibilityWatch::default();
        for (t, miss) in [(0.0, 0.0), (1310.0, 0.0), (1320.0, 0.0024)] {
            w.observe(&sample(t, miss));
        }
        assert!(w.became_lost().is_none());
        assert_eq!(w.last_predicted_miss_s(), Some(0.0024));
    }

    #[test]
    fn a_real_loss_is_reported_from_its_first_sample() {
        let mut w = FeasibilityWatch::default();
        for (t, miss) in [(0.0, 0.0), (300.0, 0.8), (310.0, 4.0), (320.0, 30.0)] {
            w.observe(&sample(t, miss));
        }
        assert_eq!(w.became_lost().map(|h| h.t_s), Some(310.0));
        assert_eq!(w.last_predicted_miss_s(), Some(30.0));
        // Exactly the tolerance is on time; early misses count as well as late ones.
        assert!(!is_lost(PREDICTED_MISS_TOLERANCE_S) && is_lost(-1.5));
    }

    #[test]
    fn a_run_that_starts_infeasible_never_becomes_so() {
        let mut w = FeasibilityWatch::default();
        for (t, miss) in [(0.0, 90.0), (10.0, 0.0), (20.0, 50.0)] {
            w.observe(&sample(t, miss));
        }
        assert!(w.became_lost().is_none());
    }
}
