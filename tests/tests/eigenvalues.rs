//! The 4×4 eigenvalues and mode shapes of `flightgen::modes` against
//! nalgebra's Schur decomposition (`Schur::try_new`), on 10,000
//! random matrices, and against known roots on constructed ones (repeated,
//! defective, zero, badly scaled).
//!
//! Tolerances come from perturbation theory, with ε = 2⁻⁵² and ‖A‖ the
//! Frobenius norm. Both solvers are backward stable (each root is an exact
//! root of A + E with ‖E‖ ≈ ε‖A‖), so a simple root λ with condition number
//! κ = 1/|yᴴx| (x, y its unit right and left eigenvectors) moves by at most
//! about κ‖E‖ in each: the two must agree to c·ε·κ·‖A‖. Near a double root κ
//! grows without bound while the true sensitivity saturates at √(ε)·‖A‖
//! (a 2×2 Jordan block perturbed by E moves by √‖E‖), so the tolerance is
//! c·min(ε·κ, √ε)·‖A‖. κ is computed independently of the library, from
//! nalgebra's SVD of A − λI at nalgebra's root.

use flightgen::aircraft::{shipped, Aircraft};
use flightgen::linearize::{linearize, Axes};
use flightgen::modes::{eigenvalues, mode_shape};
use flightgen::trim::{trim, TrimRequest};
use nalgebra::linalg::Schur;
use nalgebra::{Complex, Matrix4};

const EPS: f64 = f64::EPSILON;

/// The constant c of the tolerances above. Over the 10,000 matrices the
/// worst |Δλ| measured was 0.34 of its tolerance (graded matrices) and the
/// worst mode-shape residual 0.13 (both printed with `--nocapture`).
const C: f64 = 64.0;

/// Uniform numbers in [−0.5, 0.5), seeded (xorshift64).
fn uniform(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

/// 1/|yᴴx| for the unit right and left singular vectors of A − λI belonging
/// to its smallest singular value (the eigenvectors, for an eigenvalue λ).
fn condition_number(a: &Matrix4<f64>, lambda: Complex<f64>) -> f64 {
    let mut m = a.map(|x| Complex::new(x, 0.0));
    for i in 0..4 {
        m[(i, i)] -= lambda;
    }
    let svd = m.svd(true, true);
    let k = svd.singular_values.imin();
    let (u, v_t) = (svd.u.unwrap(), svd.v_t.unwrap());
    let dot: Complex<f64> = (0..4).map(|i| u[(i, k)].conj() * v_t[(k, i)].conj()).sum();
    1.0 / dot.norm()
}

/// The worst |Δλ| / tolerance over the best matching of `ours` to `theirs`
/// (all 24 pairings tried), with per-root tolerances `tolerance`.
fn worst_matched_ratio(
    ours: &[Complex<f64>; 4],
    theirs: &[Complex<f64>; 4],
    tolerance: &[f64; 4],
) -> f64 {
    let mut best = f64::INFINITY;
    let mut order = [0, 1, 2, 3];
    permutations(&mut order, 0, &mut |p| {
        let worst = (0..4)
            .map(|i| (ours[p[i]] - theirs[i]).norm() / tolerance[i])
            .fold(0.0, f64::max);
        best = best.min(worst);
    });
    best
}

fn permutations(order: &mut [usize; 4], k: usize, visit: &mut impl FnMut(&[usize; 4])) {
    if k == 4 {
        visit(order);
        return;
    }
    for i in k..4 {
        order.swap(k, i);
        permutations(order, k + 1, visit);
        order.swap(k, i);
    }
}

/// nalgebra's roots of `a`: from the Schur decomposition of `a`, or, where
/// nalgebra's QR does not converge in 10,000 iterations (it cycles on some
/// matrices with roots ±λ, which is why `complex_eigenvalues` itself, with no
/// iteration limit, cannot be called on random input), of the similar
/// matrices Aᵀ and JAJ (J the reversal permutation), which take other paths.
fn schur_roots(a: &Matrix4<f64>) -> [Complex<f64>; 4] {
    let reversal = Matrix4::from_fn(|i, j| if i + j == 3 { 1.0 } else { 0.0 });
    [*a, a.transpose(), reversal * a * reversal]
        .into_iter()
        .find_map(|m| Schur::try_new(m, EPS, 10_000))
        .map(|schur| {
            let roots = schur.complex_eigenvalues();
            core::array::from_fn(|i| roots[i])
        })
        .unwrap_or_else(|| panic!("nalgebra's Schur decomposition does not converge on {a}"))
}

/// Our roots against nalgebra's: the worst ratio to c·min(ε·κ, √ε)·‖A‖.
fn eigenvalue_ratio(a: &Matrix4<f64>) -> f64 {
    let ours = eigenvalues(a);
    let theirs = schur_roots(a);
    let norm = a.norm().max(f64::MIN_POSITIVE);
    let tolerance = theirs.map(|lambda| {
        let kappa = condition_number(a, lambda);
        C * (EPS * kappa).min(EPS.sqrt()) * norm
    });
    worst_matched_ratio(&ours, &theirs, &tolerance)
}

/// ‖(A − λI)v‖ / (‖A‖‖v‖) for the mode shape v of λ, and the tolerance it
/// is held to: c·ε when λ is well separated from the other roots; the
/// adjugate's columns are cofactors, products of the other three singular
/// values of A − λI, so rounding in them costs a factor ‖A‖/gap when a
/// second root is within `gap` of λ (near a repeated root the library takes
/// an SVD instead, no worse than √ε).
fn shape_residual(a: &Matrix4<f64>, roots: &[Complex<f64>; 4], k: usize) -> (f64, f64) {
    let lambda = roots[k];
    let v = mode_shape(a, lambda).vector;
    let mut m = a.map(|x| Complex::new(x, 0.0));
    for i in 0..4 {
        m[(i, i)] -= lambda;
    }
    let norm = a.norm().max(f64::MIN_POSITIVE);
    let residual = (m * v).norm() / (norm * v.norm());
    let gap = (0..4)
        .filter(|&j| j != k)
        .map(|j| (roots[j] - lambda).norm())
        .fold(f64::INFINITY, f64::min);
    let tolerance = C * EPS * (norm / gap.max(EPS.sqrt() * norm)).max(1.0);
    (residual, tolerance)
}

/// The 747's stability-axis longitudinal and lateral A at 236 m/s, 12,192 m.
fn b747_blocks() -> (Matrix4<f64>, Matrix4<f64>) {
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747").unwrap();
    let request = TrimRequest {
        speed: 236.0,
        altitude: 12_192.0,
        gamma: 0.0,
    };
    let point = trim(&aircraft, &request).unwrap();
    let model = linearize(&aircraft, &point, Axes::Stability);
    (model.longitudinal().a, model.lateral().a)
}

/// The 10,000 matrices: 2,000 uniform, 2,000 graded over six decades, 1,000
/// scaled by 10^±8, 10^±30, 10^±55 or 10^±100, and 2,500 each of the 747's
/// longitudinal and lateral blocks with every entry perturbed by up to ±20 %
/// (which sometimes splits a pair into reals) and zeros kept.
fn random_matrices() -> Vec<(&'static str, Matrix4<f64>)> {
    let mut u = uniform(0x2545_f491_4f6c_dd1d);
    let (longitudinal, lateral) = b747_blocks();
    let mut matrices = Vec::with_capacity(10_000);
    for _ in 0..2_000 {
        matrices.push(("uniform", Matrix4::from_fn(|_, _| 2.0 * u())));
    }
    for case in 0..2_000 {
        let decades = case % 7 - 3;
        let a =
            Matrix4::from_fn(|i, j| u() * 10f64.powi(if (i + j) % 2 == 0 { decades } else { 0 }));
        matrices.push(("graded", a));
    }
    let scales = [1e-100, 1e-55, 1e-30, 1e-8, 1e8, 1e30, 1e55, 1e100];
    for case in 0..1_000 {
        let a = Matrix4::from_fn(|_, _| u()) * scales[case % scales.len()];
        matrices.push(("scaled", a));
    }
    for (name, base) in [("747 longitudinal", longitudinal), ("747 lateral", lateral)] {
        for _ in 0..2_500 {
            matrices.push((name, base.map(|x| x * (1.0 + 0.4 * u()))));
        }
    }
    matrices
}

#[test]
fn eigenvalues_match_a_schur_decomposition_on_10000_random_matrices() {
    let mut worst: Vec<(&str, f64)> = Vec::new();
    for (kind, a) in random_matrices() {
        let ratio = eigenvalue_ratio(&a);
        assert!(
            ratio <= 1.0,
            "{kind} {a}: {:?} against Schur {:?}",
            eigenvalues(&a),
            schur_roots(&a)
        );
        match worst.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, w)) => *w = w.max(ratio),
            None => worst.push((kind, ratio)),
        }
    }
    println!("worst |Δλ| / (c·min(ε·κ, √ε)·‖A‖), c = {C}: {worst:?}");
}

#[test]
fn complex_roots_come_in_exact_conjugate_pairs() {
    for (kind, a) in random_matrices() {
        let roots = eigenvalues(&a);
        for root in roots.iter().filter(|r| r.im != 0.0) {
            assert!(roots.contains(&root.conj()), "{kind}: {roots:?}");
        }
    }
}

#[test]
fn mode_shapes_are_null_vectors_of_a_minus_lambda_on_10000_random_matrices() {
    let mut worst: f64 = 0.0;
    for (kind, a) in random_matrices() {
        let roots = eigenvalues(&a);
        for k in (0..4).filter(|&k| roots[k].im >= 0.0) {
            let (residual, tolerance) = shape_residual(&a, &roots, k);
            assert!(
                residual <= tolerance,
                "{kind} {a}: λ = {}: residual {residual:e} > {tolerance:e}",
                roots[k]
            );
            worst = worst.max(residual / tolerance);
        }
    }
    println!("worst residual / tolerance: {worst}");
}

/// A fixed, moderately conditioned change of basis and its condition number.
fn basis() -> (Matrix4<f64>, Matrix4<f64>, f64) {
    let t = Matrix4::new(
        1.0, 2.0, 0.0, 1.0, //
        0.0, 1.0, 3.0, 0.0, //
        1.0, 0.0, 1.0, 2.0, //
        0.0, 1.0, 0.0, 1.0,
    );
    let singular = t.singular_values();
    let condition = singular.max() / singular.min();
    (t, t.try_inverse().unwrap(), condition)
}

/// The worst |Δλ| of `roots` against `expected`, best matching.
fn worst_error(roots: &[Complex<f64>; 4], expected: &[Complex<f64>; 4]) -> f64 {
    worst_matched_ratio(roots, expected, &[1.0; 4])
}

fn real_roots(values: [f64; 4]) -> [Complex<f64>; 4] {
    values.map(|x| Complex::new(x, 0.0))
}

#[test]
fn a_repeated_but_not_defective_root_is_as_accurate_as_a_simple_one() {
    // T diag(−1, −1, −0.5, 2) T⁻¹: a semisimple double root is perturbed to
    // first order like a simple one, by at most cond(T)·‖E‖.
    let (t, t_inverse, condition) = basis();
    let d = Matrix4::from_diagonal(&nalgebra::Vector4::new(-1.0, -1.0, -0.5, 2.0));
    let a = t * d * t_inverse;
    let error = worst_error(&eigenvalues(&a), &real_roots([-1.0, -1.0, -0.5, 2.0]));
    assert!(error <= C * EPS * condition * a.norm(), "{error:e}");
}

#[test]
fn a_defective_double_root_is_within_the_square_root_of_epsilon() {
    // A 2×2 Jordan block: E moves the double root by about √(cond(T)·‖E‖·‖A‖),
    // so √ε accuracy is all any backward-stable method can give; the mean of
    // the pair is a well-conditioned function of A and is held to ε.
    let (t, t_inverse, condition) = basis();
    let j = Matrix4::new(
        -0.3, 1.0, 0.0, 0.0, //
        0.0, -0.3, 0.0, 0.0, //
        0.0, 0.0, -2.0, 0.0, //
        0.0, 0.0, 0.0, 0.7,
    );
    let a = t * j * t_inverse;
    let roots = eigenvalues(&a);
    let error = worst_error(&roots, &real_roots([-0.3, -0.3, -2.0, 0.7]));
    assert!(
        error <= C * (EPS * condition).sqrt() * a.norm(),
        "{roots:?}"
    );
    let mut pair: Vec<_> = roots.iter().filter(|r| (r.re + 0.3).abs() < 1e-3).collect();
    assert_eq!(pair.len(), 2, "{roots:?}");
    let mean = (pair.pop().unwrap() + pair.pop().unwrap()) / 2.0;
    assert!((mean - Complex::new(-0.3, 0.0)).norm() <= C * EPS * condition * condition * a.norm());
}

#[test]
fn a_four_fold_jordan_block_is_within_the_fourth_root_of_epsilon() {
    // λ = −0.5 four times, one Jordan block: a perturbation E spreads the
    // root on a circle of radius ‖E‖^(1/4), 1.2e-4 for ‖E‖ = ε.
    let (t, t_inverse, condition) = basis();
    let j = Matrix4::new(
        -0.5, 1.0, 0.0, 0.0, //
        0.0, -0.5, 1.0, 0.0, //
        0.0, 0.0, -0.5, 1.0, //
        0.0, 0.0, 0.0, -0.5,
    );
    let a = t * j * t_inverse;
    let roots = eigenvalues(&a);
    let error = worst_error(&roots, &real_roots([-0.5; 4]));
    assert!(
        error <= 16.0 * (EPS * condition).powf(0.25) * a.norm(),
        "{roots:?}"
    );
    // Also the Jordan block as it stands (already Hessenberg, nothing to balance).
    let roots = eigenvalues(&j);
    assert!(
        worst_error(&roots, &real_roots([-0.5; 4])) <= 16.0 * EPS.powf(0.25),
        "{roots:?}"
    );
}

#[test]
fn zero_scalar_and_diagonal_matrices_give_their_roots_exactly() {
    assert_eq!(eigenvalues(&Matrix4::zeros()), real_roots([0.0; 4]));
    assert_eq!(
        eigenvalues(&(Matrix4::identity() * 3.0)),
        real_roots([3.0; 4])
    );
    let diagonal = [1e-10, -1e10, 3.0, -7e-3];
    let roots = eigenvalues(&Matrix4::from_diagonal(&nalgebra::Vector4::from(diagonal)));
    assert_eq!(worst_error(&roots, &real_roots(diagonal)), 0.0, "{roots:?}");
}

#[test]
fn badly_scaled_similar_matrices_keep_the_roots_of_the_balanced_one() {
    // D A D⁻¹ with D over nine decades has A's roots; balancing (exact powers
    // of two) undoes D, so they come out as accurately as A's own: to
    // c·ε·κ·‖A‖ with A's κ and norm, where an unbalanced solver answers to
    // ε‖DAD⁻¹‖, up to 1e9 times worse.
    let (longitudinal, lateral) = b747_blocks();
    let d = nalgebra::Vector4::new(1.0, 1e6, 1e-3, 1e-3);
    for a in [longitudinal, lateral] {
        let scaled = Matrix4::from_fn(|i, j| a[(i, j)] * d[i] / d[j]);
        let reference = schur_roots(&a);
        let tolerance = reference.map(|lambda| C * EPS * condition_number(&a, lambda) * a.norm());
        let ratio = worst_matched_ratio(&eigenvalues(&scaled), &reference, &tolerance);
        assert!(
            ratio <= 1.0,
            "{scaled}: {:?} against {reference:?}",
            eigenvalues(&scaled)
        );
    }
}

#[test]
fn a_companion_matrix_with_roots_over_three_decades() {
    // (s − 1)(s − 10)(s − 100)(s − 1000): coefficients up to 1.1e6, entries
    // that balancing must even out; each root to 1e-12 relative.
    let c = [1e6, -1_111_000.0, 112_110.0, -1_111.0];
    let mut a = Matrix4::zeros();
    for i in 0..3 {
        a[(i + 1, i)] = 1.0;
    }
    for i in 0..4 {
        a[(i, 3)] = -c[i];
    }
    let roots = eigenvalues(&a);
    for expected in [1.0, 10.0, 100.0, 1000.0] {
        let nearest = roots
            .iter()
            .map(|r| (r - expected).norm())
            .fold(f64::INFINITY, f64::min);
        assert!(nearest <= 1e-12 * expected, "{roots:?}");
    }
}

#[test]
fn infinite_entries_give_nan_roots_and_shapes() {
    let mut a = Matrix4::<f64>::identity();
    a[(0, 3)] = f64::INFINITY;
    assert!(eigenvalues(&a)
        .iter()
        .all(|r| r.re.is_nan() && r.im.is_nan()));
    assert!(mode_shape(&a, Complex::new(1.0, 0.0))
        .magnitude
        .iter()
        .all(|m| m.is_nan()));
}

#[test]
fn entries_over_the_whole_exponent_range_never_panic() {
    // Each entry 0 or ±10^k with k uniform in [−300, 300]: balancing, the
    // prescale and the scaled Householder norms are what keep these finite.
    // No reference can be trusted here (nalgebra overflows first), so only
    // the contract is checked: no panic, every root finite (the QR converges
    // on all of them: no NaN from the fallback), complex roots in exact
    // conjugate pairs.
    let mut u = uniform(0x5851_f42d_4c95_7f2d);
    for _ in 0..2_000 {
        let a = Matrix4::from_fn(|_, _| {
            let (sign, exponent) = (u(), 600.0 * u());
            if sign.abs() < 0.1 {
                0.0
            } else {
                10f64.powf(exponent).copysign(sign)
            }
        });
        let roots = eigenvalues(&a);
        for root in &roots {
            assert!(
                !root.re.is_infinite() && !root.im.is_infinite(),
                "{a}: {roots:?}"
            );
            if root.im != 0.0 && !root.im.is_nan() {
                assert!(roots.contains(&root.conj()), "{a}: {roots:?}");
            }
            let _ = mode_shape(&a, *root);
        }
    }
}
