//! The vectors of tests/vectors/vectors.json (computed in plain Python, independently of anim-core; the
//! TypeScript tests read the same file through the JS API).

use crate::common::*;
use anim_core::{DMat3, DQuat, euler, interp, matrix, quat};
use serde_json::Value;

fn vectors() -> Value {
    serde_json::from_str(include_str!("../../../../tests/vectors/vectors.json")).expect("vectors.json parses")
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array().expect("array").iter().map(|x| x.as_f64().expect("number")).collect()
}

fn q(v: &Value) -> DQuat {
    let n = nums(v);
    quat::from_wxyz([n[0], n[1], n[2], n[3]])
}

fn m(v: &Value) -> DMat3 {
    let n = nums(v);
    DMat3::from_cols_array(&[n[0], n[3], n[6], n[1], n[4], n[7], n[2], n[5], n[8]])
}

tests! {
    fn vectors_slide15_exercises() {
        let v = vectors();
        let named = |k: &Value| q(&v["named"][k.as_str().unwrap()]);
        for e in v["slide15_exercises"].as_array().unwrap() {
            let a = named(&e["a"]);
            match e["op"].as_str().unwrap() {
                "add" => close_q(quat::add(a, named(&e["b"])), q(&e["expected"]), 1e-15),
                "sub" => close_q(quat::sub(a, named(&e["b"])), q(&e["expected"]), 1e-15),
                "mul" => close_q(quat::mul(a, named(&e["b"])), q(&e["expected"]), 1e-15),
                "conj" => close_q(quat::conj(a), q(&e["expected"]), 0.0),
                "norm" => close(quat::norm(a), e["expected"].as_f64().unwrap(), 1e-15),
                "inv" => close_q(quat::inverse(a).unwrap(), q(&e["expected"]), 1e-15),
                op => panic!("unknown op {op}"),
            }
        }
    }

    fn vectors_slide9_and_slide18_and_slide12() {
        let v = vectors();
        let s9 = &v["slide9"];
        let avg = (m(&s9["ry"]) + m(&s9["rz"])) * 0.5;
        close_m(&avg, &m(&s9["average"]), 0.0);
        close(avg.determinant(), s9["determinant"].as_f64().unwrap(), 1e-16);
        close_q(interp::slerp(DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 1.0 / 3.0), q(&v["slide18"]["slerp_third"]), 1e-15);
        close_q(interp::lerp(DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 1.0 / 3.0), q(&v["slide18"]["lerp_third"]), 2e-16);
        let g = &v["slide12_gimbal"];
        let d = std::f64::consts::PI / 180.0;
        same_rotation(euler::ypr_to_quat(90.0 * d, -90.0 * d, -90.0 * d), q(&g["end"]), 1e-15);
        same_rotation(euler::ypr_to_quat(45.0 * d, -45.0 * d, -45.0 * d), q(&g["euler_mid"]), 1e-15);
        same_rotation(interp::slerp_shortest(DQuat::IDENTITY, q(&g["end"]), 0.5), q(&g["slerp_mid"]), 1e-15);
    }

    fn vectors_ypr_quaternions_and_matrices() {
        let v = vectors();
        for e in v["ypr"].as_array().unwrap() {
            let a = nums(&e["ypr"]);
            same_rotation(euler::ypr_to_quat(a[0], a[1], a[2]), q(&e["quat"]), 1e-15);
            close_m(&euler::ypr_to_mat3(a[0], a[1], a[2]), &m(&e["mat"]), 1e-15);
            same_rotation(matrix::mat3_to_quat(&m(&e["mat"])).unwrap().0, q(&e["quat"]), 1e-14);
        }
    }

    fn vectors_slerp_slide_formula() {
        let v = vectors();
        for e in v["slerp"].as_array().unwrap() {
            let t = e["t"].as_f64().unwrap();
            // The slide's formula with arccos in Python loses digits near φ = 0 and π; 1e-12 covers it.
            close_q(interp::slerp(q(&e["a"]), q(&e["b"]), t), q(&e["slide_formula"]), 1e-12);
        }
    }
}
