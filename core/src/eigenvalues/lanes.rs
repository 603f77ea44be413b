//! The eigenvalues and mode shapes of N 4×4 matrices at once, in the
//! structure-of-arrays layout of the batched kernels (entry (i, j) of lane k
//! at `a[4 * i + j][k]`), for the sweep's batches of lanes.
//!
//! Each lane is exactly what the scalar [`crate::modes::eigenvalues`] and
//! [`crate::modes::mode_shape`] give for its matrix, bit for bit, because
//! each lane runs them: the QR iteration deflates after a different number of
//! sweeps on each lane, and lockstep lanes would have to follow the slowest
//! one's window sizes with masks. What this layer already saves the caller
//! is the gather of each lane's matrix from the batched kernels' output; a
//! lockstep version of the branch-free stages (prescale, balancing, Hessenberg
//! reduction, the Bairstow shifts) can replace its insides without changing
//! its signature or its results. Not yet called by `sweep.rs`.

// Provided for the sweep (its owner wires it in); until then only the tests
// call it.
#![allow(dead_code)]

use crate::modes::{eigenvalues, mode_shape, ModeShape};
use nalgebra::{Complex, Matrix4};

/// Lane `k` of `a` as a matrix.
fn lane<const L: usize>(a: &[[f64; L]; 16], k: usize) -> Matrix4<f64> {
    Matrix4::from_fn(|i, j| a[4 * i + j][k])
}

/// The four eigenvalues of each lane, `roots[i][k]` the i-th of lane k, as
/// [`crate::modes::eigenvalues`] orders and cleans them (NaN for a lane with
/// a non-finite entry).
pub(crate) fn eigenvalues_lanes<const L: usize>(a: &[[f64; L]; 16]) -> [[Complex<f64>; L]; 4] {
    let mut roots = [[Complex::new(0.0, 0.0); L]; 4];
    for k in 0..L {
        for (i, root) in eigenvalues(&lane(a, k)).into_iter().enumerate() {
            roots[i][k] = root;
        }
    }
    roots
}

/// The mode shape of each lane for its eigenvalue `lambda[k]`, as
/// [`crate::modes::mode_shape`] gives it.
pub(crate) fn mode_shapes_lanes<const L: usize>(
    a: &[[f64; L]; 16],
    lambda: &[Complex<f64>; L],
) -> [ModeShape; L] {
    core::array::from_fn(|k| mode_shape(&lane(a, k), lambda[k]))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 10,000 lanes in batches of 4: random, graded and structured matrices
    /// (repeated, defective, real roots, zero, NaN), each lane against the
    /// scalar functions to 1e-12 relative (they are in fact identical).
    #[test]
    fn every_lane_equals_the_scalar_eigenvalues_and_shapes() {
        let mut seed = 0x0123_4567_89ab_cdef_u64;
        let mut uniform = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let structured = [
            Matrix4::zeros(),
            Matrix4::identity() * -2.0,
            Matrix4::new(
                -0.5, 1.0, 0.0, 0.0, 0.0, -0.5, 1.0, 0.0, 0.0, 0.0, -0.5, 1.0, 0.0, 0.0, 0.0, -0.5,
            ),
            Matrix4::from_diagonal(&nalgebra::Vector4::new(-3.0, -1.0, -1.0, 0.2)),
            Matrix4::from_element(f64::NAN),
        ];
        let close = |x: Complex<f64>, y: Complex<f64>| {
            (x.re.is_nan() && y.re.is_nan()) || (x - y).norm() <= 1e-12 * y.norm().max(1e-300)
        };
        for batch in 0..2_500 {
            let matrices: [Matrix4<f64>; 4] = core::array::from_fn(|k| match (batch + k) % 10 {
                0 => structured[(batch / 10 + k) % structured.len()],
                1..=3 => Matrix4::from_fn(|i, j| uniform() * 10f64.powi((i as i32 - j as i32) * 2)),
                _ => Matrix4::from_fn(|_, _| uniform()),
            });
            let soa: [[f64; 4]; 16] = core::array::from_fn(|e| matrices.map(|m| m[(e / 4, e % 4)]));
            let roots = eigenvalues_lanes(&soa);
            let first: [Complex<f64>; 4] = core::array::from_fn(|k| roots[0][k]);
            let shapes = mode_shapes_lanes(&soa, &first);
            for (k, m) in matrices.iter().enumerate() {
                let scalar = eigenvalues(m);
                for i in 0..4 {
                    assert!(close(roots[i][k], scalar[i]), "{m}: lane {k}");
                }
                let shape = mode_shape(m, scalar[0]);
                for i in 0..4 {
                    assert!(close(shapes[k].vector[i], shape.vector[i]), "{m}: lane {k}");
                }
            }
        }
    }
}
