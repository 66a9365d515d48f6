//! Integration tests of skyward-core: identities (proptest) and convergence orders.

use std::convert::Infallible;

use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};
use proptest::prelude::*;
use skyward_core::integrator::{AdamsBashforth2, Euler, FixedStep, OdeState, RungeKutta4};
use skyward_core::quaternion::{
    dcm_from_quat, euler_from_quat, quat_derivative, quat_from_dcm, quat_from_euler,
    quat_step_exact, renormalize,
};
use skyward_core::rotation::{
    dcm_body_from_ned, dcm_body_from_stability, dcm_body_from_wind, euler_from_dcm_body_from_ned,
    EulerAngles,
};
use skyward_core::table::{OutOfRange, Table1D, Table2D, Table3D};
use skyward_core::TableError;

const PI: f64 = std::f64::consts::PI;
/// Pitch limit for round trips: 89° keeps away from gimbal lock.
const PITCH_MAX: f64 = 89.0 * PI / 180.0;

fn assert_orthonormal(c: &Matrix3<f64>) {
    let err = (c.transpose() * c - Matrix3::identity()).abs().max();
    assert!(err < 1e-12, "RᵀR − I = {err:e}");
    assert!(
        (c.determinant() - 1.0).abs() < 1e-12,
        "det = {}",
        c.determinant()
    );
}

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

fn same_attitude(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> f64 {
    (a.quaternion() - b.quaternion())
        .norm()
        .min((a.quaternion() + b.quaternion()).norm())
}

fn euler_strategy() -> impl Strategy<Value = EulerAngles> {
    (-PI..PI, -PITCH_MAX..PITCH_MAX, -PI..PI).prop_map(|(r, p, y)| EulerAngles::new(r, p, y))
}

proptest! {
    #[test]
    fn dcms_are_orthonormal(e in euler_strategy(), alpha in -PI..PI, beta in -1.5f64..1.5) {
        assert_orthonormal(&dcm_body_from_ned(&e));
        assert_orthonormal(&dcm_body_from_wind(alpha, beta));
        assert_orthonormal(&dcm_body_from_stability(alpha));
        assert_orthonormal(&dcm_from_quat(&quat_from_euler(&e)));
    }

    #[test]
    fn euler_dcm_round_trip(e in euler_strategy()) {
        let back = euler_from_dcm_body_from_ned(&dcm_body_from_ned(&e));
        prop_assert!(angle_diff(back.roll_rad, e.roll_rad) < 1e-9);
        prop_assert!((back.pitch_rad - e.pitch_rad).abs() < 1e-9);
        prop_assert!(angle_diff(back.yaw_rad, e.yaw_rad) < 1e-9);
    }

    #[test]
    fn euler_quaternion_dcm_round_trips(e in euler_strategy()) {
        let q = quat_from_euler(&e);
        let c = dcm_body_from_ned(&e);
        prop_assert!((dcm_from_quat(&q) - c).abs().max() < 1e-12);
        prop_assert!(same_attitude(&quat_from_dcm(&c), &q) < 1e-12);
        let back = euler_from_quat(&q);
        prop_assert!(angle_diff(back.roll_rad, e.roll_rad) < 1e-9);
        prop_assert!((back.pitch_rad - e.pitch_rad).abs() < 1e-9);
        prop_assert!(angle_diff(back.yaw_rad, e.yaw_rad) < 1e-9);
        // Convention: v_body = q⁻¹ · v_ned = C · v_ned.
        let v = Vector3::new(1.0, -2.0, 0.5);
        prop_assert!((q.inverse() * v - c * v).norm() < 1e-12);
    }

    #[test]
    fn exact_step_matches_rk4_kinematics(
        e in euler_strategy(),
        p in -2.0f64..2.0, q in -2.0f64..2.0, r in -2.0f64..2.0,
    ) {
        // 1 s at constant rates: one exact step vs 1000 RK4 steps of q̇ = ½ q ⊗ (0, ω).
        let w = Vector3::new(p, q, r);
        let q0 = quat_from_euler(&e);
        let exact = quat_step_exact(&q0, &w, 1.0);
        let mut x: Quaternion<f64> = *q0.quaternion();
        for n in 0..1000 {
            x = RungeKutta4
                .step(|_, x| Ok::<_, Infallible>(quat_derivative(x, &w)), n as f64 * 1e-3, &x, 1e-3)
                .unwrap();
        }
        prop_assert!((exact.quaternion() - x).norm() < 1e-12);
        // Many small exact steps give the same as one big one (rates constant).
        let mut qs = q0;
        for _ in 0..100 {
            qs = quat_step_exact(&qs, &w, 0.01);
        }
        prop_assert!(same_attitude(&qs, &exact) < 1e-13);
    }

    #[test]
    fn table2d_exact_at_nodes_and_linear_between(
        vals in proptest::collection::vec(-1e3f64..1e3, 12),
        fx in 0.0f64..1.0, fy in 0.0f64..1.0,
    ) {
        let x = vec![0.0, 1.0, 2.5];
        let y = vec![-1.0, 0.0, 0.5, 3.0];
        let t = Table2D::new(x.clone(), y.clone(), vals.clone(), OutOfRange::Error).unwrap();
        for (i, &a) in x.iter().enumerate() {
            for (j, &b) in y.iter().enumerate() {
                prop_assert_eq!(t.eval(a, b).unwrap(), vals[i * 4 + j]);
            }
        }
        // Along an x grid line the table is linear in y between nodes.
        let yq = 0.5 + fy * 2.5;
        let lin = vals[4 + 2] + (yq - 0.5) / 2.5 * (vals[4 + 3] - vals[4 + 2]);
        prop_assert!((t.eval(1.0, yq).unwrap() - lin).abs() < 1e-9);
        let v = t.eval(fx * 2.5, yq).unwrap();
        let lo = vals.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = vals.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        prop_assert!(v >= lo - 1e-9 && v <= hi + 1e-9);
    }
}

#[test]
fn quat_step_exact_norm_drift_over_a_million_steps() {
    // quat_step_exact applies a first-order (sqrt-free) norm correction every step.
    let mut q = quat_from_euler(&EulerAngles::new(0.2, -0.3, 1.0));
    let w = Vector3::new(0.3, -0.2, 0.5);
    for _ in 0..1_000_000 {
        q = quat_step_exact(&q, &w, 1.0 / 15.0);
    }
    let drift = (q.quaternion().norm() - 1.0).abs();
    println!("norm drift after 1e6 steps: {drift:e}");
    assert!(drift < 1e-14, "drift {drift:e}");
    let q = renormalize(q.quaternion()).unwrap();
    assert!((q.quaternion().norm() - 1.0).abs() < 1e-15);
}

/// Global error at t = `t_end` of x' = −x + sin t, x(0) = 1 (exact: x = 1.5 e^{−t} + (sin t − cos t)/2).
fn global_error<I: FixedStep<f64>>(mut integrator: I, t_end: f64, steps: usize) -> f64 {
    let dt = t_end / steps as f64;
    let f = |t: f64, x: &f64| Ok::<_, Infallible>(-x + t.sin());
    let mut x = 1.0;
    for n in 0..steps {
        x = integrator.step(f, n as f64 * dt, &x, dt).unwrap();
    }
    let exact = 1.5 * (-t_end).exp() + (t_end.sin() - t_end.cos()) / 2.0;
    (x - exact).abs()
}

/// log2 of the error ratio when halving the step (≈ the order of the method).
fn observed_order<I: FixedStep<f64> + Clone>(integrator: I, t_end: f64, steps: usize) -> f64 {
    let e1 = global_error(integrator.clone(), t_end, steps);
    let e2 = global_error(integrator, t_end, 2 * steps);
    (e1 / e2).log2()
}

#[test]
fn euler_is_first_order() {
    let order = observed_order(Euler, 2.0, 200);
    assert!((0.9..1.1).contains(&order), "order {order}");
}

#[test]
fn ab2_is_second_order() {
    let order = observed_order(AdamsBashforth2::<f64>::new(), 2.0, 200);
    assert!((1.9..2.1).contains(&order), "order {order}");
}

#[test]
fn rk4_is_fourth_order() {
    // t_end = 5 s: at 2 s the leading error coefficient nearly cancels (observed 3.3).
    let order = observed_order(RungeKutta4, 5.0, 20);
    assert!((3.8..4.2).contains(&order), "order {order}");
}

#[test]
fn rk4_harmonic_oscillator_vector_state() {
    // x'' = −x as a 2-vector; after 2π the state returns to (1, 0), error ∝ dt⁴.
    let f = |_t: f64, x: &SVector<f64, 2>| Ok::<_, Infallible>(SVector::<f64, 2>::new(x[1], -x[0]));
    let err = |steps: usize| {
        let dt = 2.0 * PI / steps as f64;
        let mut x = SVector::<f64, 2>::new(1.0, 0.0);
        for n in 0..steps {
            x = RungeKutta4.step(f, n as f64 * dt, &x, dt).unwrap();
        }
        (x - SVector::<f64, 2>::new(1.0, 0.0)).norm()
    };
    let order = (err(50) / err(100)).log2();
    assert!((3.8..4.2).contains(&order), "order {order}");
    assert_eq!(1.0f64.add_scaled(&2.0, 0.5), 2.0);
}

#[test]
fn tables_policy_and_validation() {
    let clamp = Table1D::new(vec![1.0, 2.0], vec![5.0, 7.0], OutOfRange::Clamp).unwrap();
    let error = Table1D::new(vec![1.0, 2.0], vec![5.0, 7.0], OutOfRange::Error).unwrap();
    assert_eq!(clamp.eval(0.0).unwrap(), 5.0);
    assert_eq!(clamp.eval(9.0).unwrap(), 7.0);
    assert_eq!(error.eval(1.5).unwrap(), 6.0);
    assert_eq!(
        error.eval(0.0),
        Err(TableError::OutOfRange {
            axis: 0,
            value: 0.0,
            min: 1.0,
            max: 2.0
        })
    );
    assert!(matches!(
        Table3D::new(
            vec![0.0, 1.0],
            vec![0.0, 0.0],
            vec![0.0, 1.0],
            vec![0.0; 8],
            OutOfRange::Clamp
        ),
        Err(TableError::AxisNotIncreasing {
            axis: 1,
            index: 1,
            ..
        })
    ));
    assert_eq!(
        Table3D::new(
            vec![0.0, 1.0],
            vec![0.0, 1.0],
            vec![0.0, 1.0],
            vec![0.0; 7],
            OutOfRange::Clamp
        ),
        Err(TableError::SizeMismatch {
            expected: 8,
            found: 7
        })
    );
    let msg = error.eval(3.0).unwrap_err().to_string();
    assert!(msg.contains("outside the table range"), "{msg}");
}
