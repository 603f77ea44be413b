//! Eigenvalues of a real 4×4 matrix: balancing, reduction to Hessenberg form
//! and the Francis double-shift QR iteration (the EISPACK `balanc`, `elmhes`
//! and `hqr` algorithms), on stack arrays.
//!
//! A general-purpose Schur decomposition costs about 1.5 µs on a 4×4; this
//! costs a fraction of that, which matters when modes are computed at
//! thousands of flight conditions. Balancing first matters for flight
//! dynamics: the entries of a longitudinal A span six decades (Xu ~ 1e-3 1/s
//! next to u0 ~ 1e2 m/s), and balancing by exact powers of two evens them out
//! without rounding.

// The algorithms index rows and columns by number, as they are published.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Complex, Matrix4};

const N: usize = 4;
type Square = [[f64; N]; N];

/// The eigenvalues of `a`, complex pairs as exact conjugates; `None` if the
/// QR iteration did not converge (the caller falls back to a Schur
/// decomposition).
pub(crate) fn eigenvalues_4x4(a: &Matrix4<f64>) -> Option<[Complex<f64>; N]> {
    let mut m: Square = core::array::from_fn(|i| core::array::from_fn(|j| a[(i, j)]));
    balance(&mut m);
    reduce_to_hessenberg(&mut m);
    hessenberg_qr(&mut m)
}

/// Scales rows and columns by powers of two until their norms are comparable
/// (a similarity transform, so the eigenvalues are unchanged, exactly).
fn balance(a: &mut Square) {
    const RADIX: f64 = 2.0;
    let mut converged = false;
    while !converged {
        converged = true;
        for i in 0..N {
            let (mut column, mut row) = (0.0, 0.0);
            for j in (0..N).filter(|&j| j != i) {
                column += a[j][i].abs();
                row += a[i][j].abs();
            }
            if column == 0.0 || row == 0.0 {
                continue;
            }
            let sum = column + row;
            let mut factor = 1.0;
            let mut scaled_column = column;
            while scaled_column < row / RADIX {
                factor *= RADIX;
                scaled_column *= RADIX * RADIX;
            }
            while scaled_column > row * RADIX {
                factor /= RADIX;
                scaled_column /= RADIX * RADIX;
            }
            if (scaled_column + row) / factor < 0.95 * sum {
                converged = false;
                for j in 0..N {
                    a[i][j] /= factor;
                    a[j][i] *= factor;
                }
            }
        }
    }
}

/// Gaussian elimination with pivoting to upper Hessenberg form (a similarity
/// transform); the entries below the subdiagonal are left exactly zero.
fn reduce_to_hessenberg(a: &mut Square) {
    for m in 1..N - 1 {
        let mut pivot: f64 = 0.0;
        let mut pivot_row = m;
        for j in m..N {
            if a[j][m - 1].abs() > pivot.abs() {
                pivot = a[j][m - 1];
                pivot_row = j;
            }
        }
        if pivot_row != m {
            a.swap(pivot_row, m);
            for row in a.iter_mut() {
                row.swap(pivot_row, m);
            }
        }
        if pivot == 0.0 {
            continue;
        }
        for i in m + 1..N {
            let y = a[i][m - 1] / pivot;
            if y == 0.0 {
                continue;
            }
            a[i][m - 1] = 0.0;
            for j in m..N {
                a[i][j] -= y * a[m][j];
            }
            for row in a.iter_mut() {
                row[m] += y * row[i];
            }
        }
    }
}

/// Francis double-shift QR on an upper Hessenberg matrix, deflating one real
/// root or one 2×2 block at a time from the bottom.
fn hessenberg_qr(a: &mut Square) -> Option<[Complex<f64>; N]> {
    let mut roots = [Complex::new(0.0, 0.0); N];
    let mut norm = 0.0;
    for (i, row) in a.iter().enumerate() {
        for value in &row[i.saturating_sub(1)..] {
            norm += value.abs();
        }
    }
    let mut shift_total = 0.0;
    let mut nn = N as isize - 1;
    while nn >= 0 {
        let n = nn as usize;
        let mut iterations = 0;
        loop {
            // The lowest negligible subdiagonal entry splits off a block l..=n.
            let mut l = n;
            while l >= 1 {
                let mut s = a[l - 1][l - 1].abs() + a[l][l].abs();
                if s == 0.0 {
                    s = norm;
                }
                if a[l][l - 1].abs() + s == s {
                    a[l][l - 1] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = a[n][n];
            if l == n {
                roots[n] = Complex::new(x + shift_total, 0.0);
                nn -= 1;
                break;
            }
            let mut y = a[n - 1][n - 1];
            let mut w = a[n][n - 1] * a[n - 1][n];
            if l == n - 1 {
                let p = 0.5 * (y - x);
                let q = p * p + w;
                let z = q.abs().sqrt();
                x += shift_total;
                if q >= 0.0 {
                    let z = p + z.copysign(p);
                    let upper = x + z;
                    let lower = if z != 0.0 { x - w / z } else { upper };
                    roots[n - 1] = Complex::new(upper, 0.0);
                    roots[n] = Complex::new(lower, 0.0);
                } else {
                    roots[n - 1] = Complex::new(x + p, -z);
                    roots[n] = Complex::new(x + p, z);
                }
                nn -= 2;
                break;
            }
            if iterations == 60 {
                return None;
            }
            if iterations == 10 || iterations == 20 || iterations == 40 {
                // Exceptional shift, to break a cycle.
                shift_total += x;
                for (i, row) in a.iter_mut().enumerate().take(n + 1) {
                    row[i] -= x;
                }
                let s = a[n][n - 1].abs() + a[n - 1][n - 2].abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            iterations += 1;
            double_shift_step(a, l, n, x, y, w);
        }
    }
    Some(roots)
}

/// One implicit double-shift QR sweep over rows and columns l..=n, with the
/// shifts given by the trailing 2×2 block (x, y on its diagonal, w the
/// product of its off-diagonal entries).
fn double_shift_step(a: &mut Square, l: usize, n: usize, x: f64, y: f64, w: f64) {
    // Look for two consecutive small subdiagonal entries to start at.
    let mut m = n - 2;
    let (mut p, mut q, mut r);
    loop {
        let z = a[m][m];
        let r0 = x - z;
        let s0 = y - z;
        p = (r0 * s0 - w) / a[m + 1][m] + a[m][m + 1];
        q = a[m + 1][m + 1] - z - r0 - s0;
        r = a[m + 2][m + 1];
        let s = p.abs() + q.abs() + r.abs();
        p /= s;
        q /= s;
        r /= s;
        if m == l {
            break;
        }
        let u = a[m][m - 1].abs() * (q.abs() + r.abs());
        let v = p.abs() * (a[m - 1][m - 1].abs() + z.abs() + a[m + 1][m + 1].abs());
        if u + v == v {
            break;
        }
        m -= 1;
    }
    for i in m + 2..=n {
        a[i][i - 2] = 0.0;
        if i != m + 2 {
            a[i][i - 3] = 0.0;
        }
    }
    for k in m..n {
        let mut scale = 1.0;
        if k != m {
            p = a[k][k - 1];
            q = a[k + 1][k - 1];
            r = if k != n - 1 { a[k + 2][k - 1] } else { 0.0 };
            scale = p.abs() + q.abs() + r.abs();
            if scale != 0.0 {
                p /= scale;
                q /= scale;
                r /= scale;
            }
        }
        let s = (p * p + q * q + r * r).sqrt().copysign(p);
        if s == 0.0 {
            continue;
        }
        if k == m {
            if l != m {
                a[k][k - 1] = -a[k][k - 1];
            }
        } else {
            a[k][k - 1] = -s * scale;
        }
        p += s;
        let (hx, hy, hz) = (p / s, q / s, r / s);
        let (hq, hr) = (q / p, r / p);
        for j in k..=n {
            let mut t = a[k][j] + hq * a[k + 1][j];
            if k != n - 1 {
                t += hr * a[k + 2][j];
                a[k + 2][j] -= t * hz;
            }
            a[k + 1][j] -= t * hy;
            a[k][j] -= t * hx;
        }
        let last = n.min(k + 3);
        for row in a.iter_mut().take(last + 1).skip(l) {
            let mut t = hx * row[k] + hy * row[k + 1];
            if k != n - 1 {
                t += hz * row[k + 2];
                row[k + 2] -= t * hr;
            }
            row[k + 1] -= t * hq;
            row[k] -= t;
        }
    }
}

#[cfg(test)]
mod tests {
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
}
