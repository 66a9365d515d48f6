//! The engagement summary: what `combat run --json` prints and what a Monte Carlo batch
//! summarises (issue 11 item 4): duration, closest approach, and per aircraft the offensive
//! and weapon times (MEINTL, spec §4.10) and the final altitude and Mach.

use serde::{Deserialize, Serialize};

/// One aircraft's outcome. Times s, altitude ft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SideSummary {
    /// Accumulated offensive time (|deviation| < 60° and |angle off| < 60°), s.
    pub offensive_time_s: f64,
    /// Accumulated time inside each weapon's envelope (W1, W2, W3), s.
    pub weapon_time_s: [f64; 3],
    /// First time inside any weapon envelope, s from the start (`None`: never).
    pub first_weapon_time_s: Option<f64>,
    /// Altitude at the end, ft.
    pub final_altitude_ft: f64,
    /// Mach at the end.
    pub final_mach: f64,
}

/// The summary of one engagement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EngagementSummary {
    /// Simulated duration, s (t_end − t_start for a completed run).
    pub duration_s: f64,
    /// Integration steps flown.
    pub steps: u64,
    /// Smallest range between the aircraft at a step, ft.
    pub min_range_ft: f64,
    /// Time of the smallest range, s.
    pub min_range_time_s: f64,
    /// Decisions taken (both aircraft).
    pub decisions: u64,
    /// The attacker.
    pub attacker: SideSummary,
    /// The target.
    pub target: SideSummary,
}

/// The summary fields a batch takes statistics of, in order: `(name, value)`; the names are
/// the JSON paths (`attacker.weapon_time_s[0]`) with their units.
pub fn statistic_fields(s: &EngagementSummary) -> [(&'static str, f64); 14] {
    let side = |x: &SideSummary| {
        [
            x.offensive_time_s,
            x.weapon_time_s[0],
            x.weapon_time_s[1],
            x.weapon_time_s[2],
            x.final_altitude_ft,
            x.final_mach,
        ]
    };
    let [a0, a1, a2, a3, a4, a5] = side(&s.attacker);
    let [t0, t1, t2, t3, t4, t5] = side(&s.target);
    [
        ("duration_s", s.duration_s),
        ("min_range_ft", s.min_range_ft),
        ("attacker.offensive_time_s", a0),
        ("attacker.weapon_time_s[0]", a1),
        ("attacker.weapon_time_s[1]", a2),
        ("attacker.weapon_time_s[2]", a3),
        ("attacker.final_altitude_ft", a4),
        ("attacker.final_mach", a5),
        ("target.offensive_time_s", t0),
        ("target.weapon_time_s[0]", t1),
        ("target.weapon_time_s[1]", t2),
        ("target.weapon_time_s[2]", t3),
        ("target.final_altitude_ft", t4),
        ("target.final_mach", t5),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistic_fields_follow_the_json_names() {
        let side = |k: f64| SideSummary {
            offensive_time_s: k,
            weapon_time_s: [k + 1.0, k + 2.0, k + 3.0],
            first_weapon_time_s: None,
            final_altitude_ft: k + 4.0,
            final_mach: k + 5.0,
        };
        let s = EngagementSummary {
            duration_s: 120.0,
            steps: 1920,
            min_range_ft: 800.0,
            min_range_time_s: 30.0,
            decisions: 240,
            attacker: side(10.0),
            target: side(20.0),
        };
        let f = statistic_fields(&s);
        assert_eq!(f[0], ("duration_s", 120.0));
        assert_eq!(f[4], ("attacker.weapon_time_s[1]", 12.0));
        assert_eq!(f[13], ("target.final_mach", 25.0));
        let json = serde_json::to_value(&s).unwrap();
        assert_eq!(json["attacker"]["weapon_time_s"][1], 12.0);
        assert_eq!(json["target"]["final_mach"], 25.0);
    }
}
