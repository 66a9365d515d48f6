//! # skyward-core
//!
//! Shared mathematics for every Skyward system: unit conversions at the boundary
//! ([`units`]), reference frames and rotations ([`frames`], [`rotation`]), attitude
//! quaternions ([`quaternion`]), fixed-step integrators ([`integrator`]) and lookup tables
//! ([`table`]). Everything inside is SI (m, kg, s, N, rad); frames follow spec nav4d-707 §2
//! (NED earth axes, body axes x forward / y right / z down, 3-2-1 Euler angles).
//!
//! | module | concept | spec / seed |
//! |---|---|---|
//! | [`units`] | unit constants and conversions for the edges | §2.1 |
//! | [`frames`] | frame markers `Ned`, `Body`, `Wind`, `Stability`, `Ecef`, `Eci`; `Rotation<From, To>` | §2.2 |
//! | [`rotation`] | DCMs, `EulerAngles`, α/β from body velocity | §2.3, §2.4, §3.2, eq 2-14 |
//! | [`quaternion`] | attitude quaternion, kinematics, exact constant-rate step | §3.6 (alternative to §3.7) |
//! | [`integrator`] | `FixedStep` trait: Euler, AB2 (seed eq A-1-1), RK4 | §3.9 |
//! | [`table`] | 1-D/2-D/3-D linear tables with explicit out-of-range policy | §4.7 |
//! | [`solve`] | bounded Newton (FD Jacobian, line search), bisection, Brent minimiser | — |
//! | [`reference`](mod@reference) | published reference tables (`data/validation/*.csv`) read by header | — |
//! | [`fastmath`] | `atan`/`atan2`, `sin_cos` and `asin` kernels without a libm call on the hot path (fdlibm polynomials, ≤ 1–2 ulp vs std) | — |
//! | [`error`] | `TableError`, `SolveError`, `ReferenceError`, `CoreError` | — |
//!
//! ```
//! use skyward_core::integrator::{FixedStep, Integrator, IntegratorKind};
//! use skyward_core::quaternion::{dcm_from_quat, quat_from_euler, quat_step_exact};
//! use skyward_core::rotation::{dcm_body_from_ned, EulerAngles};
//! use skyward_core::table::{OutOfRange, Table1D};
//! use skyward_core::units::{ft_to_m, kt_to_m_s};
//! use nalgebra::Vector3;
//!
//! assert!((ft_to_m(1000.0) - 304.8).abs() < 1e-12);
//! assert!((kt_to_m_s(1.0) - 1852.0 / 3600.0).abs() < 1e-15);
//!
//! // Heading east (ψ = 90°): north is along −y body (off the left wing).
//! let east = EulerAngles::new(0.0, 0.0, std::f64::consts::FRAC_PI_2);
//! let north_body = dcm_body_from_ned(&east) * Vector3::new(1.0, 0.0, 0.0);
//! assert!((north_body - Vector3::new(0.0, -1.0, 0.0)).norm() < 1e-15);
//!
//! // Yaw at 0.1 rad/s for 10 s from north: ψ = 1 rad.
//! let mut q = quat_from_euler(&EulerAngles::default());
//! for _ in 0..150 {
//!     q = quat_step_exact(&q, &Vector3::new(0.0, 0.0, 0.1), 1.0 / 15.0);
//! }
//! assert!((skyward_core::quaternion::euler_from_quat(&q).yaw_rad - 1.0).abs() < 1e-12);
//! assert!((dcm_from_quat(&q) - dcm_body_from_ned(&EulerAngles::new(0.0, 0.0, 1.0))).norm() < 1e-12);
//!
//! // ẋ = −x with the default integrator (RK4).
//! let mut rk4 = Integrator::<f64>::new(IntegratorKind::default());
//! let x1 = rk4.step(|_t, x| Ok::<_, std::convert::Infallible>(-x), 0.0, &1.0, 0.1).unwrap();
//! assert!((x1 - (-0.1f64).exp()).abs() < 1e-6);
//!
//! // Tables never extrapolate silently.
//! let cl = Table1D::new(vec![0.0, 0.2], vec![0.2, 1.4], OutOfRange::Error).unwrap();
//! assert!((cl.eval(0.1).unwrap() - 0.8).abs() < 1e-15);
//! assert!(cl.eval(0.3).is_err());
//! ```
#![warn(missing_docs)]

pub mod error;
pub mod fastmath;
pub mod frames;
pub mod integrator;
pub mod quaternion;
pub mod reference;
pub mod rotation;
pub mod solve;
pub mod table;
pub mod units;

pub use error::{CoreError, ReferenceError, SolveError, TableError};
