//! The f32 batch paths against the f64 teaching functions.

use crate::common::*;
use anim_core::{DQuat, batch, interp, matrix, quat};

fn flat(qs: &[DQuat]) -> Vec<f32> {
    qs.iter().flat_map(|q| quat::to_wxyz(*q).map(|c| c as f32)).collect()
}

fn unflat(v: &[f32]) -> Vec<DQuat> {
    v.chunks_exact(4).map(|c| quat::from_wxyz([c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64])).collect()
}

tests! {
    fn batch_slerp_tail_after_the_blocks_and_blocks_equal_single_calls() {
        // Counts that leave 1 to 7 quaternions after the blocks of eight, exact blocks, and fewer than one block.
        let mut rng = Rng::new(202);
        for n in [1usize, 2, 3, 7, 15, 16, 17, 31, 33, 4003] {
            let a: Vec<DQuat> = (0..n).map(|_| rng.unit_quat()).collect();
            let mut b: Vec<DQuat> = (0..n).map(|_| rng.unit_quat()).collect();
            // An antipodal pair in the tail: the flip must happen there too.
            b[n - 1] = -a[n - 1];
            let (fa, fb) = (flat(&a), flat(&b));
            let ts: Vec<f32> = (0..n).map(|_| rng.next() as f32).collect();
            let mut out = vec![0.0f32; 4 * n];
            batch::slerp_each(&fa, &fb, &ts, &mut out).unwrap();
            for i in 0..n {
                let mut one = [0.0f32; 4];
                batch::slerp_each(&fa[4 * i..4 * i + 4], &fb[4 * i..4 * i + 4], &ts[i..=i], &mut one).unwrap();
                assert_eq!(&out[4 * i..4 * i + 4], &one, "n = {n}, i = {i}: a block differs from a single call");
                let expected = interp::slerp_shortest(unflat(&fa)[i].normalize(), unflat(&fb)[i].normalize(), ts[i] as f64);
                close_q(unflat(&one)[0], expected, 2e-6);
            }
        }
    }

    fn first_non_finite_finds_nan_and_infinities_in_blocks_and_tail_and_passes_extremes() {
        let mut d = vec![0.5f32; 37];
        d[3] = f32::MAX;
        d[4] = -f32::MAX;
        d[5] = f32::MIN_POSITIVE / 2.0; // subnormal
        d[6] = -0.0;
        assert_eq!(batch::first_non_finite(&d), None);
        assert_eq!(batch::first_non_finite(&[]), None);
        for (i, bad) in [(0, f32::NAN), (15, f32::INFINITY), (16, f32::NEG_INFINITY), (31, f32::NAN), (32, f32::INFINITY), (36, f32::NAN)] {
            let mut e = d.clone();
            e[i] = bad;
            assert_eq!(batch::first_non_finite(&e), Some(i), "{bad} at {i}");
        }
        let mut e = d.clone();
        e[20] = f32::NAN;
        e[33] = f32::NAN;
        assert_eq!(batch::first_non_finite(&e), Some(20), "the first of two");
    }

    fn batch_slerp_matches_f64_slerp_shortest() {
        let mut rng = Rng::new(200);
        let n = 4000;
        let a: Vec<DQuat> = (0..n).map(|_| rng.unit_quat()).collect();
        let mut b: Vec<DQuat> = (0..n).map(|_| rng.unit_quat()).collect();
        // Edge cases: equal, antipodal, near-parallel.
        b[0] = a[0];
        b[1] = -a[1];
        b[2] = (a[2] + DQuat::from_xyzw(1e-4, 0.0, 0.0, 0.0)).normalize();
        let ts: Vec<f32> = (0..n).map(|_| rng.next() as f32).collect();
        let (fa, fb) = (flat(&a), flat(&b));
        let mut out = vec![0.0f32; 4 * n];
        batch::slerp_each(&fa, &fb, &ts, &mut out).unwrap();
        // Compare with the f64 slerp of the f32-rounded inputs.
        let (ra, rb) = (unflat(&fa), unflat(&fb));
        for (i, q) in unflat(&out).iter().enumerate() {
            let expected = interp::slerp_shortest(ra[i].normalize(), rb[i].normalize(), ts[i] as f64);
            close_q(*q, expected, 2e-6);
            close(q.length(), 1.0, 2e-6);
        }
        let mut out1 = vec![0.0f32; 4 * n];
        batch::slerp(&fa, &fb, 0.25, &mut out1).unwrap();
        for (i, q) in unflat(&out1).iter().enumerate() {
            close_q(*q, interp::slerp_shortest(ra[i].normalize(), rb[i].normalize(), 0.25), 2e-6);
        }
    }

    fn batch_nlerp_mul_and_matrices() {
        let mut rng = Rng::new(201);
        let n = 1000;
        let a: Vec<DQuat> = (0..n).map(|_| rng.unit_quat()).collect();
        let b: Vec<DQuat> = (0..n).map(|_| rng.unit_quat()).collect();
        let (fa, fb) = (flat(&a), flat(&b));
        let mut out = vec![0.0f32; 4 * n];
        batch::nlerp(&fa, &fb, 0.3, &mut out).unwrap();
        for (i, q) in unflat(&out).iter().enumerate() {
            let bb = if a[i].dot(b[i]) < 0.0 { -b[i] } else { b[i] };
            close_q(*q, interp::nlerp(a[i], bb, 0.3), 1e-6);
        }
        batch::mul(&fa, &fb, &mut out).unwrap();
        for (i, q) in unflat(&out).iter().enumerate() {
            close_q(*q, quat::mul(a[i], b[i]), 1e-6);
        }
        let mut m = vec![0.0f32; 9 * n];
        batch::quat_to_mat3(&fa, &mut m).unwrap();
        for i in 0..n {
            let r = matrix::quat_to_mat3(a[i]);
            for row in 0..3 {
                for col in 0..3 {
                    close(m[9 * i + 3 * row + col] as f64, r.col(col)[row], 1e-6);
                }
            }
        }
    }

    fn batch_length_mismatch_is_an_error() {
        let a = vec![1.0f32, 0.0, 0.0, 0.0];
        let mut out = vec![0.0f32; 4];
        assert!(batch::slerp(&a, &a[..3], 0.5, &mut out).is_err());
        assert!(batch::slerp(&a, &a, 0.5, &mut out[..3]).is_err());
        assert!(batch::slerp_each(&a, &a, &[0.1, 0.2], &mut out).is_err());
        assert!(batch::mul(&a[..2], &a[..2], &mut out[..2]).is_err());
        assert!(batch::quat_to_mat3(&a, &mut out).is_err());
        assert!(batch::slerp(&[], &[], 0.5, &mut []).is_ok());
    }
}
