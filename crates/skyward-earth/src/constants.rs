//! Earth constants (SI), as the NESC check-case reference data reproduce them
//! (spec nesc-checkcases §3; WGS-84, NIMA TR8350.2).

/// WGS-84 semi-major axis a, m (20,925,646.3255 ft).
pub const WGS84_A_M: f64 = 6_378_137.0;
/// WGS-84 flattening f = 1/298.257223563.
pub const WGS84_F: f64 = 1.0 / 298.257_223_563;
/// WGS-84 (and NESC) earth rotation rate ω_E, rad/s (0.004178074132 deg/s; spec §3.1: the
/// reference data use this value, not simupy-flight's 7.2921130e-5).
pub const OMEGA_EARTH_RAD_S: f64 = 7.292_115e-5;
/// Gravitational parameter μ = GM, m³/s² (1.407644176e16 ft³/s² with the exact foot).
pub const MU_EARTH_M3_S2: f64 = 3.986_004_418e14;
/// Second zonal harmonic J2 (spec §3.3).
pub const J2_EARTH: f64 = 1.082_629_82e-3;
/// Radius of the spherical earth of the check-cases 4 and 5, m (the WGS-84 mean radius;
/// 20,902,254.5305 ft; spec §3.2).
#[allow(clippy::excessive_precision)]
pub const SPHERE_RADIUS_M: f64 = 6_371_007.180_9;
/// Metres per international foot (re-exported for tests and callers of this crate).
pub const M_PER_FT: f64 = skyward_core::units::M_PER_FT;
