//! # skyward-earth
//!
//! Earth models for rotating-earth flight dynamics (NASA NESC check-cases, spec
//! nesc-checkcases §1.2, §3): the shape ([`EarthShape`]: flat, sphere, WGS-84 ellipsoid) with
//! geodetic ↔ ECEF conversions, the earth's rotation (ECI ↔ ECEF), the local NED frame at a
//! geodetic point, and gravitation ([`Gravitation`]: uniform, point mass, J2). Rotations are
//! frame-typed with skyward-core's [`Rotation<From, To>`](skyward_core::frames::Rotation)
//! (`Rotation<Eci, Ecef>`, `Rotation<Ecef, Ned>`). SI throughout; latitudes are geodetic.
//!
//! | module | concept | spec |
//! |---|---|---|
//! | [`constants`] | WGS-84 a, f, ω_E, μ, J2; the check-cases' sphere radius | §3.1–§3.3 |
//! | [`shape`] | `EarthShape`, `Geodetic`, geodetic ↔ ECEF (Newton on the reduced latitude) | §3.1, §3.2 |
//! | [`frames`] | C_ECEF←ECI(t), C_NED←ECEF(φ, λ) | §1.2 |
//! | [`gravity`] | uniform, point-mass and J2 gravitation | §3.3 |
//! | [`model`] | `EarthModel` (shape + rotation + gravitation), `EarthPoint` | §5 |
//!
//! ```
//! use skyward_earth::{EarthModel, EarthShape, Geodetic};
//! let earth = EarthModel::WGS84_ROTATING_J2;
//! let start = Geodetic { latitude_rad: 0.0, longitude_rad: 0.0, altitude_m: 9144.0 };
//! let r = earth.shape.to_ecef(&start);
//! assert_eq!(r.x, 6_378_137.0 + 9144.0);
//! let back = earth.shape.geodetic(&r);
//! assert!((back.altitude_m - 9144.0).abs() < 1e-9);
//! // Half a day later the same inertial point is on the other side of the earth.
//! let later = earth.geodetic(&r, std::f64::consts::PI / earth.omega_rad_s);
//! assert!((later.longitude_rad.abs() - std::f64::consts::PI).abs() < 1e-9);
//! ```
#![warn(missing_docs)]

mod compensated;
pub mod constants;
pub mod error;
pub mod frames;
pub mod gravity;
pub mod model;
pub mod shape;

pub use error::EarthError;
pub use frames::LocalLevel;
pub use gravity::Gravitation;
pub use model::{EarthModel, EarthPoint};
pub use shape::{EarthShape, Geodetic, LocalPoint};
