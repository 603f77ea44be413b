//! The solver and mode shapes of commit f78bb5a (before issue 28's items
//! 2–3), copied verbatim from `core/src/eigenvalues.rs` and
//! `core/src/modes.rs` (`eigenvalues`, `mode_shape`), so that the bench
//! times the old and the new path interleaved on the same samples.

// Eigenvalues of a real 4×4 matrix: balancing, reduction to Hessenberg form
// and the Francis double-shift QR iteration (the EISPACK `balanc`, `elmhes`
// and `hqr` algorithms), on stack arrays.
//
// A general-purpose Schur decomposition costs about 1.5 µs on a 4×4; this
// costs a fraction of that, which matters when modes are computed at
// thousands of flight conditions. Balancing first matters for flight
// dynamics: the entries of a longitudinal A span six decades (Xu ~ 1e-3 1/s
// next to u0 ~ 1e2 m/s), and balancing by exact powers of two evens them out
// without rounding.

// The algorithms index rows and columns by number, as they are published.
#![allow(clippy::needless_range_loop)]

use flightgen::modes::ModeShape;
use nalgebra::{Complex, Matrix4, Vector4};

const RELATIVE_IMAGINARY_TOLERANCE: f64 = 1e-12;

const N: usize = 4;
type Square = [[f64; N]; N];

/// The eigenvalues of `a`, complex pairs as exact conjugates; `None` if the
/// QR iteration did not converge (the caller falls back to a Schur
/// decomposition).
fn eigenvalues_4x4(a: &Matrix4<f64>) -> Option<[Complex<f64>; N]> {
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

/// The four eigenvalues of `a` (balanced Hessenberg QR, falling back to a
/// Schur decomposition should it not converge). Complex roots come in
/// exact conjugate pairs; roots whose imaginary part is rounding are made real.
///
/// A matrix with a NaN or infinite entry gives four NaN roots (the
/// decomposition would otherwise drop the NaN or never converge);
/// [`longitudinal_modes`] and [`lateral_modes`] report it as
/// [`ModesError::NotFinite`].
pub fn eigenvalues(a: &Matrix4<f64>) -> [Complex<f64>; 4] {
    if !is_finite(a) {
        return [Complex::new(f64::NAN, f64::NAN); 4];
    }
    let roots =
        eigenvalues_4x4(a).unwrap_or_else(|| core::array::from_fn(|i| a.complex_eigenvalues()[i]));
    let scale = roots.iter().map(|root| root.norm()).fold(0.0, f64::max);
    core::array::from_fn(|i| {
        let root = roots[i];
        if root.im.abs() <= RELATIVE_IMAGINARY_TOLERANCE * scale {
            Complex::new(root.re, 0.0)
        } else {
            root
        }
    })
}

/// The eigenvector of `a` for eigenvalue `lambda`, normalised so that its
/// largest component is 1 at phase 0.
///
/// For a simple eigenvalue, M = A − λI has rank 3, and since
/// `M · adj(M) = det(M) I = 0` every column of the adjugate lies in its null
/// space. The column with the largest norm is taken: it is the one least
/// spoiled by rounding in λ. Sixteen cofactors from twelve 2×2 minors, no
/// iteration; only a repeated eigenvalue falls back to an SVD.
///
/// A non-finite `a` or `lambda` gives a shape of NaNs.
pub fn mode_shape(a: &Matrix4<f64>, lambda: Complex<f64>) -> ModeShape {
    if !is_finite(a) || !lambda.re.is_finite() || !lambda.im.is_finite() {
        let nan = Complex::new(f64::NAN, f64::NAN);
        return ModeShape {
            vector: Vector4::from_element(nan),
            magnitude: [f64::NAN; 4],
            phase_deg: [f64::NAN; 4],
        };
    }
    let mut shifted: Matrix4<Complex<f64>> = a.map(|entry| Complex::new(entry, 0.0));
    for i in 0..4 {
        shifted[(i, i)] -= lambda;
    }
    let mut raw = largest_adjugate_column(a, lambda);
    // A repeated eigenvalue leaves M with rank 2 or less and the adjugate
    // (nearly) zero; the null space is then taken from the SVD instead.
    let scale = shifted.norm().max(f64::MIN_POSITIVE);
    let adjugate_is_usable = raw.norm() > 1e-12 * scale.powi(3);
    if !adjugate_is_usable {
        let svd = shifted.svd(false, true);
        let smallest = svd.singular_values.imin();
        // Rows of Vᴴ are the conjugated right singular vectors.
        let v_t = svd.v_t.unwrap_or_else(Matrix4::identity);
        raw = v_t.row(smallest).transpose().map(|c| c.conj());
    }
    let largest = (0..4).fold(0, |best, i| {
        if raw[i].norm_sqr() > raw[best].norm_sqr() {
            i
        } else {
            best
        }
    });
    let vector = raw / raw[largest];
    ModeShape {
        vector,
        magnitude: core::array::from_fn(|i| vector[i].norm()),
        phase_deg: core::array::from_fn(|i| {
            if i == largest {
                0.0
            } else {
                vector[i].arg().to_degrees()
            }
        }),
    }
}

/// The column of adj(A − λI) with the largest norm. Column j of the
/// adjugate holds the cofactors of row j of A − λI.
fn largest_adjugate_column(a: &Matrix4<f64>, lambda: Complex<f64>) -> Vector4<Complex<f64>> {
    let columns = shifted_adjugate_columns(a, lambda);
    let mut best = columns[0];
    let mut best_norm = best.norm_squared();
    for column in &columns[1..] {
        let norm = column.norm_squared();
        if norm > best_norm {
            best_norm = norm;
            best = *column;
        }
    }
    best
}

/// The four columns of adj(A − λI), column j the cofactors of row j.
///
/// The sixteen 3×3 cofactors are expanded along the twelve 2×2 minors of
/// rows (0, 1) and rows (2, 3) (Laplace), each minor computed once; and
/// since A is real, only the diagonal of A − λI is complex, so a product
/// with an off-diagonal entry is a real scaling (two multiplications, not a
/// complex product's four and two additions), and two of the minors are real.
fn shifted_adjugate_columns(a: &Matrix4<f64>, lambda: Complex<f64>) -> [Vector4<Complex<f64>>; 4] {
    let r = |i: usize, j: usize| a[(i, j)];
    let d = |i: usize| Complex::new(a[(i, i)], 0.0) - lambda;
    let (d0, d1, d2, d3) = (d(0), d(1), d(2), d(3));
    // s_ab: rows (0, 1), columns (a, b): m_0a m_1b − m_1a m_0b.
    let s01 = d0 * d1 - r(1, 0) * r(0, 1);
    let s02 = d0 * r(1, 2) - r(1, 0) * r(0, 2);
    let s03 = d0 * r(1, 3) - r(1, 0) * r(0, 3);
    let s12 = r(0, 1) * r(1, 2) - d1 * r(0, 2);
    let s13 = r(0, 1) * r(1, 3) - d1 * r(0, 3);
    let s23 = r(0, 2) * r(1, 3) - r(1, 2) * r(0, 3);
    // c_ab: rows (2, 3), columns (a, b): m_2a m_3b − m_3a m_2b.
    let c01 = r(2, 0) * r(3, 1) - r(3, 0) * r(2, 1);
    let c02 = r(2, 0) * r(3, 2) - r(3, 0) * d2;
    let c03 = r(2, 0) * d3 - r(3, 0) * r(2, 3);
    let c12 = r(2, 1) * r(3, 2) - r(3, 1) * d2;
    let c13 = r(2, 1) * d3 - r(3, 1) * r(2, 3);
    let c23 = d2 * d3 - r(3, 2) * r(2, 3);
    // Cofactors of rows 0 and 1 from the minors of rows (2, 3), of rows 2
    // and 3 from those of rows (0, 1).
    [
        Vector4::new(
            d1 * c23 - r(1, 2) * c13 + r(1, 3) * c12,
            -(r(1, 0) * c23 - r(1, 2) * c03 + r(1, 3) * c02),
            r(1, 0) * c13 - d1 * c03 + r(1, 3) * c01,
            -(r(1, 0) * c12 - d1 * c02 + r(1, 2) * c01),
        ),
        Vector4::new(
            -(r(0, 1) * c23 - r(0, 2) * c13 + r(0, 3) * c12),
            d0 * c23 - r(0, 2) * c03 + r(0, 3) * c02,
            -(d0 * c13 - r(0, 1) * c03 + r(0, 3) * c01),
            d0 * c12 - r(0, 1) * c02 + r(0, 2) * c01,
        ),
        Vector4::new(
            r(3, 1) * s23 - r(3, 2) * s13 + d3 * s12,
            -(r(3, 0) * s23 - r(3, 2) * s03 + d3 * s02),
            r(3, 0) * s13 - r(3, 1) * s03 + d3 * s01,
            -(r(3, 0) * s12 - r(3, 1) * s02 + r(3, 2) * s01),
        ),
        Vector4::new(
            -(r(2, 1) * s23 - d2 * s13 + r(2, 3) * s12),
            r(2, 0) * s23 - d2 * s03 + r(2, 3) * s02,
            -(r(2, 0) * s13 - r(2, 1) * s03 + r(2, 3) * s01),
            r(2, 0) * s12 - r(2, 1) * s02 + d2 * s01,
        ),
    ]
}

fn is_finite(a: &Matrix4<f64>) -> bool {
    a.iter().all(|entry| entry.is_finite())
}
