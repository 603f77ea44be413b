//! Eigenvalues of a real 4×4 matrix: balancing, reduction to Hessenberg form
//! and the Francis double-shift QR iteration (after the EISPACK `balanc`,
//! `elmhes` and `hqr` algorithms), specialised to 4×4 on stack arrays.
//!
//! A general-purpose Schur decomposition costs about 1.5 µs on a 4×4; this
//! costs a fraction of that, which matters when modes are computed at
//! thousands of flight conditions. Balancing first matters for flight
//! dynamics: the entries of a longitudinal A span six decades (Xu ~ 1e-3 1/s
//! next to u0 ~ 1e2 m/s), and balancing by exact powers of two evens them out
//! without rounding.
//!
//! What the 4×4 specialisation changes against the textbook `hqr` (each is
//! a cost of generality a 4×4 does not need; the iteration is the same
//! backward-stable one, so real, complex, repeated and defective roots come
//! out as accurately as from any QR):
//!
//! - balancing takes each power of two from the exponents of the row and
//!   column norms in one step, instead of doubling in a loop;
//! - the QR sweep is instantiated for each active window a 4×4 can have
//!   (rows 0–3, 0–2 and 1–3), so its loops have constant bounds and unroll;
//! - the sweep starts at the top of the window instead of searching for two
//!   small consecutive subdiagonal entries (that search pays off on large
//!   matrices; on a window of at most 4 rows it costs a division and more
//!   than it saves);
//! - the Householder vectors are formed from the unscaled (p, q, r) when
//!   p² + q² + r² is safely inside the exponent range, which takes three
//!   divisions out of each step's dependency chain; only extreme values take
//!   the scaled, overflow-proof form.

// The algorithms index rows and columns by number, as they are published.
#![allow(clippy::needless_range_loop)]

use nalgebra::{Complex, Matrix4};

const N: usize = 4;
type Square = [[f64; N]; N];

/// Iterations allowed per deflation before giving up (EISPACK allows 30 per
/// eigenvalue; the exceptional shifts come at 10, 20 and 40).
const MAX_ITERATIONS: u32 = 60;

/// Balancing passes at most (each accepted scaling cuts the off-diagonal
/// norm by 5 %, so this is never reached but by pathological input, and
/// balancing is an accuracy aid, not needed for correctness).
const MAX_BALANCING_PASSES: usize = 16;

/// The eigenvalues of `a`, complex pairs as exact conjugates; `None` if the
/// QR iteration did not converge (the caller falls back to a Schur
/// decomposition). A non-finite `a` gives NaN roots or `None`, never a hang:
/// every loop is bounded.
pub(crate) fn eigenvalues_4x4(a: &Matrix4<f64>) -> Option<[Complex<f64>; N]> {
    let mut m: Square = core::array::from_fn(|i| core::array::from_fn(|j| a[(i, j)]));
    eigenvalues_of_rows(&mut m)
}

/// [`eigenvalues_4x4`] of a row-major copy, which it overwrites.
pub(crate) fn eigenvalues_of_rows(m: &mut Square) -> Option<[Complex<f64>; N]> {
    let exponent = prescale(m);
    balance(m);
    reduce_to_hessenberg(m);
    let roots = hessenberg_qr(m)?;
    if exponent == 0 {
        return Some(roots);
    }
    let factor = power_of_two(exponent);
    Some(roots.map(|root| root * factor))
}

/// Largest entries outside this range are scaled into it first.
const SAFE_ENTRIES: core::ops::RangeInclusive<f64> = 1e-100..=1e100;

/// Scales a matrix whose largest entry is extreme by a power of two that
/// makes it about 1, so that no product in the iteration overflows or
/// underflows; returns the exponent to scale the roots back by (0 when the
/// matrix was left alone, the usual case).
fn prescale(a: &mut Square) -> i32 {
    let largest = a.iter().flatten().fold(0.0, |m: f64, x| m.max(x.abs()));
    if SAFE_ENTRIES.contains(&largest) || largest == 0.0 || !largest.is_finite() {
        return 0;
    }
    let e = exponent(largest).clamp(-1022, 1022);
    let inverse = power_of_two(-e);
    for x in a.iter_mut().flatten() {
        *x *= inverse;
    }
    e
}

/// The unbiased binary exponent of a positive finite `x` (−1023 for
/// subnormals, which only makes their scaling a little less even).
fn exponent(x: f64) -> i32 {
    ((x.to_bits() >> 52) & 0x7ff) as i32 - 1023
}

/// 2^k for |k| ≤ 1022, exactly.
fn power_of_two(k: i32) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// Scales rows and columns by powers of two until their norms are comparable
/// (a similarity transform, so the eigenvalues are unchanged, exactly).
///
/// Row i is divided and column i multiplied by f = 2^k, with k half the
/// difference of the exponents of the row's and the column's off-diagonal
/// 1-norms, so that both become about √(row·column); the scaling is kept only
/// if it cuts their sum by 5 % (EISPACK's test).
fn balance(a: &mut Square) {
    for _ in 0..MAX_BALANCING_PASSES {
        let mut changed = false;
        for i in 0..N {
            let (mut column, mut row) = (0.0, 0.0);
            for j in 0..N {
                if j != i {
                    column += a[j][i].abs();
                    row += a[i][j].abs();
                }
            }
            // Also rejects NaN and infinite sums: those are not balanced.
            if !(column > 0.0 && row > 0.0 && (column + row).is_finite()) {
                continue;
            }
            let k = ((exponent(row) - exponent(column)) / 2).clamp(-1022, 1022);
            if k == 0 {
                continue;
            }
            let (factor, inverse) = (power_of_two(k), power_of_two(-k));
            if column * factor + row * inverse < 0.95 * (column + row) {
                changed = true;
                for j in 0..N {
                    a[i][j] *= inverse;
                    a[j][i] *= factor;
                }
            }
        }
        if !changed {
            break;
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

/// The sum of the magnitudes of the Hessenberg entries, the scale of the
/// deflation test when two neighbouring diagonal entries are both zero.
fn hessenberg_norm(a: &Square) -> f64 {
    let mut norm = 0.0;
    for (i, row) in a.iter().enumerate() {
        for value in &row[i.saturating_sub(1)..] {
            norm += value.abs();
        }
    }
    norm
}

/// The first row l ≤ n of the unreduced block ending at row n: the lowest
/// subdiagonal entry negligible against its diagonal neighbours is set to
/// zero and splits the matrix there.
fn split_row(a: &mut Square, n: usize, norm: f64) -> usize {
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
    l
}

/// The roots of the trailing 2×2 block [[y, ·], [·, x]] whose off-diagonal
/// product is w, each shifted back by `shift`: a real pair, or a complex pair
/// as exact conjugates (lower imaginary part first).
fn two_by_two_roots(x: f64, y: f64, w: f64, shift: f64) -> [Complex<f64>; 2] {
    let p = 0.5 * (y - x);
    let q = p * p + w;
    let z = q.abs().sqrt();
    let x = x + shift;
    if q >= 0.0 {
        // The larger root from the sum of like signs, the smaller from the
        // product of the roots, so neither cancels.
        let z = p + z.copysign(p);
        let upper = x + z;
        let lower = if z != 0.0 { x - w / z } else { upper };
        [Complex::new(upper, 0.0), Complex::new(lower, 0.0)]
    } else {
        [Complex::new(x + p, -z), Complex::new(x + p, z)]
    }
}

/// Francis double-shift QR on an upper Hessenberg matrix, deflating one real
/// root or one 2×2 block at a time from the bottom.
fn hessenberg_qr(a: &mut Square) -> Option<[Complex<f64>; N]> {
    let mut roots = [Complex::new(0.0, 0.0); N];
    let norm = hessenberg_norm(a);
    let mut shift_total = 0.0;
    // One past the last row still to deflate.
    let mut end = N;
    while end > 0 {
        let n = end - 1;
        let mut iterations = 0;
        loop {
            let l = split_row(a, n, norm);
            let mut x = a[n][n];
            if l == n {
                roots[n] = Complex::new(x + shift_total, 0.0);
                end -= 1;
                break;
            }
            let mut y = a[n - 1][n - 1];
            let mut w = a[n][n - 1] * a[n - 1][n];
            if l == n - 1 {
                [roots[n - 1], roots[n]] = two_by_two_roots(x, y, w, shift_total);
                end -= 2;
                break;
            }
            if iterations == MAX_ITERATIONS {
                return None;
            }
            if iterations == 10 || iterations == 20 || iterations == 40 {
                // Exceptional shift, to break a cycle.
                shift_total += x;
                for i in 0..=n {
                    a[i][i] -= x;
                }
                let s = a[n][n - 1].abs() + a[n - 1][n - 2].abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            if iterations == 0 && l == 0 && n == N - 1 {
                // The first sweep on the whole matrix: shifts from a
                // quadratic factor of its characteristic polynomial.
                if let Some(shifts) = polynomial_shifts(a, x, y, w) {
                    (x, y, w) = shifts;
                }
            }
            iterations += 1;
            // The active window l..=n has 3 or 4 rows: one of these three.
            match (l, n) {
                (0, 3) => double_shift_sweep::<0, 3>(a, x, y, w),
                (0, 2) => double_shift_sweep::<0, 2>(a, x, y, w),
                (1, 3) => double_shift_sweep::<1, 3>(a, x, y, w),
                _ => return None,
            }
        }
    }
    Some(roots)
}

/// Bairstow iterations at most for the first shifts (from the Francis
/// shifts, it converges quadratically; three or four suffice).
const BAIRSTOW_ITERATIONS: usize = 6;

/// Coefficients [c0, c1, c2, c3] of det(sI − A) = s⁴ + c3 s³ + c2 s² + c1 s + c0
/// (sums of principal minors; the Laplace expansion of the determinant
/// along rows (0, 1) and (2, 3)).
fn characteristic_polynomial(a: &Square) -> [f64; 4] {
    let minor =
        |r0: usize, r1: usize, i: usize, j: usize| a[r0][i] * a[r1][j] - a[r1][i] * a[r0][j];
    let s = |i, j| minor(0, 1, i, j);
    let c = |i, j| minor(2, 3, i, j);
    let determinant = s(0, 1) * c(2, 3) - s(0, 2) * c(1, 3) + s(0, 3) * c(1, 2) + s(1, 2) * c(0, 3)
        - s(1, 3) * c(0, 2)
        + s(2, 3) * c(0, 1);
    // The principal 3×3 minor without row and column k.
    let principal_3x3 = |k: usize| {
        let [i, j, l] = match k {
            0 => [1, 2, 3],
            1 => [0, 2, 3],
            2 => [0, 1, 3],
            _ => [0, 1, 2],
        };
        a[i][i] * minor(j, l, j, l) - a[i][j] * minor(j, l, i, l) + a[i][l] * minor(j, l, i, j)
    };
    let mut pairs = 0.0;
    for i in 0..N {
        for j in i + 1..N {
            pairs += minor(i, j, i, j);
        }
    }
    let trace = a[0][0] + a[1][1] + a[2][2] + a[3][3];
    let triples = principal_3x3(0) + principal_3x3(1) + principal_3x3(2) + principal_3x3(3);
    [determinant, -triples, pairs, -trace]
}

/// Shifts (x, y, w) in the form of a trailing 2×2 block (x + y the sum of the
/// two shifts, xy − w their product) from a quadratic factor s² − r s − t
/// of the characteristic polynomial, found by Bairstow's method started from
/// the Francis shifts (x, y, w) of the matrix's own trailing block.
///
/// A sweep with shifts at two eigenvalues deflates them in one or two
/// sweeps, where the Francis shifts take four or five on a 747's blocks;
/// a Bairstow step is a few multiplications and one division, against a
/// sweep's three square roots and chains of divisions. The shifts only steer
/// the iteration: the eigenvalues still come out of the QR sweeps, so a
/// poor factor (clustered roots, an inaccurate polynomial) costs sweeps, not
/// accuracy. `None` if the iteration does not settle.
fn polynomial_shifts(a: &Square, x: f64, y: f64, w: f64) -> Option<(f64, f64, f64)> {
    let [c0, c1, c2, c3] = characteristic_polynomial(a);
    let (mut r, mut t) = (x + y, w - x * y);
    for _ in 0..BAIRSTOW_ITERATIONS {
        // Synthetic division by s² − r s − t: quotient b4..b2, remainder
        // b1 (s − r) + b0; then the same for the derivatives (d).
        let b3 = c3 + r;
        let b2 = c2 + r * b3 + t;
        let b1 = c1 + r * b2 + t * b3;
        let b0 = c0 + r * b1 + t * b2;
        let d3 = b3 + r;
        let d2 = b2 + r * d3 + t;
        let d1 = b1 + r * d2 + t * d3;
        let determinant = d2 * d2 - d3 * d1;
        let dr = (b0 * d3 - b1 * d2) / determinant;
        let dt = (b1 * d1 - b0 * d2) / determinant;
        if !(dr.is_finite() && dt.is_finite()) {
            return None;
        }
        r += dr;
        t += dt;
        if dr.abs() <= 1e-14 * r.abs() && dt.abs() <= 1e-14 * t.abs() {
            break;
        }
    }
    let half = 0.5 * r;
    Some((half, half, half * half + t))
}

/// p² + q² + r² within this range has no overflow or underflow to fear, so
/// its square root needs no prescaling.
const SAFE_SQUARES: core::ops::RangeInclusive<f64> = 1e-280..=1e280;

/// The signed norm s = sign(p)·‖(p, q, r)‖ of a Householder step; zero when
/// the vector is zero (the step is then skipped).
fn signed_norm(p: f64, q: f64, r: f64) -> f64 {
    let squares = p * p + q * q + r * r;
    if SAFE_SQUARES.contains(&squares) {
        return squares.sqrt().copysign(p);
    }
    // Extreme or zero magnitudes: scale first, as EISPACK always does.
    let scale = p.abs() + q.abs() + r.abs();
    if scale == 0.0 || !scale.is_finite() {
        return if scale == 0.0 { 0.0 } else { f64::NAN };
    }
    let (p, q, r) = (p / scale, q / scale, r / scale);
    ((p * p + q * q + r * r).sqrt() * scale).copysign(p)
}

/// One implicit double-shift QR sweep over rows and columns L..=M (the active
/// window), with the shifts given by its trailing 2×2 block (x, y on its
/// diagonal, w the product of its off-diagonal entries), starting the bulge
/// at row L.
fn double_shift_sweep<const L: usize, const M: usize>(a: &mut Square, x: f64, y: f64, w: f64) {
    // The first column of (H − σ₁)(H − σ₂), divided by a[L+1][L].
    let z = a[L][L];
    let (r0, s0) = (x - z, y - z);
    let mut p = (r0 * s0 - w) / a[L + 1][L] + a[L][L + 1];
    let mut q = a[L + 1][L + 1] - z - r0 - s0;
    let mut r = a[L + 2][L + 1];
    for i in L + 3..=M {
        a[i][i - 2] = 0.0;
        a[i][i - 3] = 0.0;
    }
    a[L + 2][L] = 0.0;
    for k in L..M {
        let last_step = k == M - 1;
        if k != L {
            p = a[k][k - 1];
            q = a[k + 1][k - 1];
            r = if last_step { 0.0 } else { a[k + 2][k - 1] };
        }
        let s = signed_norm(p, q, r);
        if s == 0.0 || s.is_nan() {
            continue;
        }
        if k != L {
            a[k][k - 1] = -s;
        }
        p += s;
        let (hx, hy, hz) = (p / s, q / s, r / s);
        let (hq, hr) = (q / p, r / p);
        // Rows k..k+2 from the left, over the window's columns.
        for j in k..=M {
            let mut t = a[k][j] + hq * a[k + 1][j];
            if !last_step {
                t += hr * a[k + 2][j];
                a[k + 2][j] -= t * hz;
            }
            a[k + 1][j] -= t * hy;
            a[k][j] -= t * hx;
        }
        // Columns k..k+2 from the right, over the rows the bulge reaches.
        let last_row = if k + 3 < M { k + 3 } else { M };
        for i in L..=last_row {
            let row = &mut a[i];
            let mut t = hx * row[k] + hy * row[k + 1];
            if !last_step {
                t += hz * row[k + 2];
                row[k + 2] -= t * hr;
            }
            row[k + 1] -= t * hq;
            row[k] -= t;
        }
    }
}

pub(crate) mod lanes;

#[cfg(test)]
mod tests;
