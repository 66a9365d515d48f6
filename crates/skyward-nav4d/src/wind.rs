//! Forecast wind for the wind-aware EPTA/LPTA mode.
//!
//! Seed 000 §4.2.5, spec nav4d-707 §8.9: the thesis flew in zero wind; the issue asks the
//! controller to compute EPTA/LPTA "on ground speed from the forecast". A forecast is either
//! none (thesis behaviour exactly), a constant along-track component, or a layered profile of
//! horizontal wind (speed and direction *from*), interpolated linearly in altitude and held
//! constant beyond the end layers. Angles are radians clockwise from true north; the track is
//! the direction of travel. Along-track component: `+` tailwind, `−` headwind.

use crate::error::NavError;
use serde::{Deserialize, Serialize};

/// One forecast layer: horizontal wind at an altitude.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindLayer {
    /// Layer altitude, m.
    pub altitude_m: f64,
    /// Wind speed, m/s (≥ 0).
    pub speed_m_s: f64,
    /// Direction the wind blows from, rad clockwise from north (meteorological convention).
    pub from_rad: f64,
}

/// Forecast wind against altitude, layers strictly increasing in altitude.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindProfile {
    layers: Vec<WindLayer>,
}

impl WindProfile {
    /// Builds a profile; layers must be finite, speed ≥ 0, altitudes strictly increasing.
    pub fn new(layers: Vec<WindLayer>) -> Result<Self, NavError> {
        let bad = |index, field, value, expected| NavError::InvalidWind {
            index,
            field,
            value,
            expected,
        };
        for (i, l) in layers.iter().enumerate() {
            if !l.altitude_m.is_finite() {
                return Err(bad(i, "altitude_m", l.altitude_m, "finite"));
            }
            if !(l.speed_m_s.is_finite() && l.speed_m_s >= 0.0) {
                return Err(bad(i, "speed_m_s", l.speed_m_s, "finite, >= 0"));
            }
            if !l.from_rad.is_finite() {
                return Err(bad(i, "from_rad", l.from_rad, "finite"));
            }
            if i > 0 && l.altitude_m <= layers[i - 1].altitude_m {
                return Err(bad(
                    i,
                    "altitude_m",
                    l.altitude_m,
                    "strictly above the previous layer",
                ));
            }
        }
        if layers.is_empty() {
            return Err(bad(0, "layers", 0.0, "at least one layer"));
        }
        Ok(Self { layers })
    }

    /// The layers, lowest first.
    pub fn layers(&self) -> &[WindLayer] {
        &self.layers
    }

    /// Wind velocity (east, north) toward which the air moves, m/s, at `altitude_m`.
    pub fn velocity_en_m_s(&self, altitude_m: f64) -> (f64, f64) {
        let comp = |l: &WindLayer| {
            (
                -l.speed_m_s * l.from_rad.sin(),
                -l.speed_m_s * l.from_rad.cos(),
            )
        };
        let first = &self.layers[0];
        let last = &self.layers[self.layers.len() - 1];
        if altitude_m <= first.altitude_m {
            return comp(first);
        }
        if altitude_m >= last.altitude_m {
            return comp(last);
        }
        let i = self.layers.partition_point(|l| l.altitude_m <= altitude_m);
        let (lo, hi) = (&self.layers[i - 1], &self.layers[i]);
        let f = (altitude_m - lo.altitude_m) / (hi.altitude_m - lo.altitude_m);
        let (a, b) = (comp(lo), comp(hi));
        (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
    }

    /// Along-track component for travel along `track_rad`, m/s (+ tailwind).
    pub fn along_track_m_s(&self, altitude_m: f64, track_rad: f64) -> f64 {
        let (e, n) = self.velocity_en_m_s(altitude_m);
        e * track_rad.sin() + n * track_rad.cos()
    }
}

/// The controller's wind forecast.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum WindForecast {
    /// No wind: TAS stands for ground speed (thesis behaviour, spec §8.4/§8.5).
    #[default]
    None,
    /// Constant along-track component, m/s (+ tailwind), at every altitude.
    AlongTrack {
        /// Along-track component, m/s.
        speed_m_s: f64,
    },
    /// Layered horizontal wind; the along-track component follows the current track.
    Layers(WindProfile),
}

impl WindForecast {
    /// Along-track component at `altitude_m` for travel along `track_rad`, m/s (+ tailwind).
    pub fn along_track_m_s(&self, altitude_m: f64, track_rad: f64) -> f64 {
        match self {
            WindForecast::None => 0.0,
            WindForecast::AlongTrack { speed_m_s } => *speed_m_s,
            WindForecast::Layers(p) => p.along_track_m_s(altitude_m, track_rad),
        }
    }

    /// Mean along-track component between two altitudes (altitude-weighted, 8 intervals), m/s.
    ///
    /// Used for the descent ramp, whose time the listing also takes from an altitude-weighted
    /// mean speed (eq 4-6/4-7).
    pub fn mean_along_track_m_s(&self, h1_m: f64, h2_m: f64, track_rad: f64) -> f64 {
        match self {
            WindForecast::None => 0.0,
            WindForecast::AlongTrack { speed_m_s } => *speed_m_s,
            WindForecast::Layers(_) => {
                const N: usize = 8;
                let mut sum = 0.0;
                for k in 0..=N {
                    let w = if k == 0 || k == N { 0.5 } else { 1.0 };
                    let h = h1_m + (h2_m - h1_m) * k as f64 / N as f64;
                    sum += w * self.along_track_m_s(h, track_rad);
                }
                sum / N as f64
            }
        }
    }

    /// Checks the forecast (finite constant; profiles are checked when built).
    pub fn validate(&self) -> Result<(), NavError> {
        match self {
            WindForecast::AlongTrack { speed_m_s } if !speed_m_s.is_finite() => {
                Err(NavError::InvalidWind {
                    index: 0,
                    field: "speed_m_s",
                    value: *speed_m_s,
                    expected: "finite",
                })
            }
            WindForecast::Layers(p) => WindProfile::new(p.layers.clone()).map(|_| ()),
            _ => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn headwind_when_wind_from_the_track() {
        let p = WindProfile::new(vec![WindLayer {
            altitude_m: 0.0,
            speed_m_s: 20.0,
            from_rad: PI / 2.0,
        }])
        .unwrap();
        // Flying east (track 90°) into a wind from the east: −20 m/s.
        assert!((p.along_track_m_s(1000.0, PI / 2.0) + 20.0).abs() < 1e-12);
        // Flying west: +20 m/s tailwind; flying north: 0.
        assert!((p.along_track_m_s(1000.0, -PI / 2.0) - 20.0).abs() < 1e-12);
        assert!(p.along_track_m_s(1000.0, 0.0).abs() < 1e-12);
    }

    #[test]
    fn interpolates_between_layers_and_holds_beyond() {
        let p = WindProfile::new(vec![
            WindLayer {
                altitude_m: 0.0,
                speed_m_s: 0.0,
                from_rad: 0.0,
            },
            WindLayer {
                altitude_m: 10_000.0,
                speed_m_s: 40.0,
                from_rad: 0.0,
            },
        ])
        .unwrap();
        // Track south (π) with wind from north: tailwind.
        assert!((p.along_track_m_s(5_000.0, PI) - 20.0).abs() < 1e-9);
        assert!((p.along_track_m_s(20_000.0, PI) - 40.0).abs() < 1e-9);
        let f = WindForecast::Layers(p);
        assert!((f.mean_along_track_m_s(0.0, 10_000.0, PI) - 20.0).abs() < 1e-9);
    }

    #[test]
    fn rejects_unordered_layers() {
        let l = WindLayer {
            altitude_m: 100.0,
            speed_m_s: 1.0,
            from_rad: 0.0,
        };
        assert!(WindProfile::new(vec![l, l]).is_err());
        assert!(WindProfile::new(vec![]).is_err());
    }
}
