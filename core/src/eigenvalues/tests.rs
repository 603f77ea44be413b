//! The 4×4 eigensolver against nalgebra's Schur decomposition and known roots.

use super::*;

fn sorted(mut roots: Vec<Complex<f64>>) -> Vec<Complex<f64>> {
    roots.sort_by(|a, b| (a.re, a.im).partial_cmp(&(b.re, b.im)).unwrap());
    roots
}

fn assert_same_spectrum(a: &Matrix4<f64>) {
    let ours = sorted(eigenvalues_4x4(a).expect("converges").to_vec());
    let schur = sorted(a.complex_eigenvalues().as_slice().to_vec());
    let scale = schur.iter().map(|z| z.norm()).fold(1e-300, f64::max);
    for (x, y) in ours.iter().zip(&schur) {
        assert!(
            (x - y).norm() <= 1e-10 * scale,
            "{a}: {ours:?} vs Schur {schur:?}"
        );
    }
}

#[test]
fn agrees_with_a_schur_decomposition_on_random_matrices() {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for case in 0..2000 {
        // Entries over several decades, as in flight-dynamics matrices.
        let decades = case % 7 - 3;
        let a = Matrix4::from_fn(|i, j| {
            uniform() * 10f64.powi(if (i + j) % 2 == 0 { decades } else { 0 })
        });
        assert_same_spectrum(&a);
    }
}

#[test]
fn finds_known_roots_of_structured_matrices() {
    // Block diagonal: a complex pair −0.37 ± 0.89i and reals −0.56, −0.0073,
    // hidden by a similarity transform.
    let d = Matrix4::new(
        -0.37, 0.89, 0.0, 0.0, //
        -0.89, -0.37, 0.0, 0.0, //
        0.0, 0.0, -0.56, 0.0, //
        0.0, 0.0, 0.0, -0.0073,
    );
    let t = Matrix4::new(
        1.0, 2.0, 0.0, 1.0, //
        0.0, 1.0, 3.0, 0.0, //
        1.0, 0.0, 1.0, 2.0, //
        0.0, 1.0, 0.0, 1.0,
    );
    let a = t * d * t.try_inverse().unwrap();
    let roots = sorted(eigenvalues_4x4(&a).unwrap().to_vec());
    let expected = sorted(vec![
        Complex::new(-0.37, -0.89),
        Complex::new(-0.37, 0.89),
        Complex::new(-0.56, 0.0),
        Complex::new(-0.0073, 0.0),
    ]);
    for (x, y) in roots.iter().zip(&expected) {
        assert!((x - y).norm() <= 1e-12, "{roots:?}");
    }
    // Already triangular, zero, and the identity.
    assert_same_spectrum(&Matrix4::new(
        1.0, 2.0, 3.0, 4.0, 0.0, 5.0, 6.0, 7.0, 0.0, 0.0, 8.0, 9.0, 0.0, 0.0, 0.0, 10.0,
    ));
    assert_same_spectrum(&Matrix4::zeros());
    assert_same_spectrum(&Matrix4::identity());
}

#[test]
fn the_characteristic_polynomial_vanishes_at_the_schur_roots() {
    let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
    let mut uniform = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for _ in 0..500 {
        let a = Matrix4::from_fn(|_, _| uniform());
        let rows: Square = core::array::from_fn(|i| core::array::from_fn(|j| a[(i, j)]));
        let [c0, c1, c2, c3] = characteristic_polynomial(&rows);
        // nalgebra's own QR has no iteration limit in complex_eigenvalues.
        let Some(schur) = nalgebra::linalg::Schur::try_new(a, f64::EPSILON, 10_000) else {
            continue;
        };
        for s in schur.complex_eigenvalues().iter() {
            let p = (((s + c3) * s + c2) * s + c1) * s + c0;
            // Each term is at most about ‖A‖⁴ ≤ 16 here; rounding is ~ε of that.
            assert!(p.norm() <= 1e-13, "{a}: p({s}) = {p}");
        }
    }
}
