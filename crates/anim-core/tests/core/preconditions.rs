//! The preconditions that doc comments state are checked: each fires, with its message, where the doc
//! says it does (debug builds for `debug_assert!`s, always for `assert!`s). Native only: a panic in wasm
//! aborts the test runner.
#![cfg(not(target_arch = "wasm32"))]

use anim_core::euler::EulerOrder;
use anim_core::{DQuat, quat};

#[test]
#[cfg(debug_assertions)]
#[should_panic(expected = "rotation_angle_between: a and b must be non-zero quaternions")]
fn rotation_angle_between_zero_quaternion() {
    let _ = quat::rotation_angle_between(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), DQuat::IDENTITY);
}

#[test]
#[should_panic(expected = "EulerOrder::from_quat: axes [0, 0, 1] are not one of the 12 sequences")]
fn euler_order_from_quat_with_repeated_axes() {
    let _ = EulerOrder { axes: [0, 0, 1], intrinsic: true }.from_quat(DQuat::IDENTITY);
}

#[test]
#[should_panic(expected = "EulerOrder::to_quat: axes [3, 1, 0] are not one of the 12 sequences")]
fn euler_order_to_quat_with_an_axis_out_of_range() {
    let _ = EulerOrder { axes: [3, 1, 0], intrinsic: false }.to_quat(0.1, 0.2, 0.3);
}

#[test]
fn euler_order_new_refuses_what_the_fields_allow() {
    assert!(EulerOrder::new([0, 0, 1], true).is_none());
    assert!(EulerOrder::new([0, 1, 3], true).is_none());
    assert_eq!(EulerOrder::new([1, 0, 2], true), Some(EulerOrder::YPR));
    assert!(EulerOrder::all().iter().all(EulerOrder::is_valid));
    assert_eq!(EulerOrder::all().len(), 24);
}
