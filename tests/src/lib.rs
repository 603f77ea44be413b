//! Workspace tests: shared helpers, and the hand-written references
//! ([`reference`](mod@reference)) the generated kernels are tested against.
//!
//! The helpers take their randomness from the caller (a closure returning
//! uniform numbers in `[0, 1)`, in the tests `fastrand::Rng` with a fixed seed),
//! so that every test file names its own seed.

use std::path::{Path, PathBuf};

pub mod bad_model_files;
pub mod bad_scenario_files;
pub mod closed_loop_check;
pub mod reference;
pub mod steady_flight;

/// The repository root (integration tests run with the working directory at
/// `tests/`).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ has a parent")
        .to_path_buf()
}

pub mod daveml_check;
pub mod daveml_vehicle_reference;
pub mod earth_reference;
pub mod jsbsim_kinds;
pub mod nesc_f16_aero_reference;
pub mod nesc_f16_reference;
pub mod nesc_scenarios;
pub mod round_earth_reference;
pub mod table_samples;

/// Random vehicles, states and inputs for the rigid-body tests.
pub mod sample {
    use std::f64::consts::PI;

    /// Draws the quantities of the rigid-body tests from a source of uniform
    /// numbers in `[0, 1)`.
    pub struct Sampler<F: FnMut() -> f64> {
        uniform: F,
    }

    impl<F: FnMut() -> f64> Sampler<F> {
        /// Wraps a source of uniform numbers in `[0, 1)`.
        pub fn new(uniform: F) -> Self {
            Self { uniform }
        }

        /// Uniform in `[low, high)`.
        pub fn range(&mut self, low: f64, high: f64) -> f64 {
            low + (high - low) * (self.uniform)()
        }

        /// Log-uniform in `[low, high)`, for scales spanning decades.
        pub fn log_range(&mut self, low: f64, high: f64) -> f64 {
            (self.range(low.ln(), high.ln())).exp()
        }

        /// `±` with equal probability.
        pub fn sign(&mut self) -> f64 {
            if (self.uniform)() < 0.5 {
                -1.0
            } else {
                1.0
            }
        }

        /// A state well away from the nominal envelope: any velocity up to
        /// 300 m/s in any direction, rates up to 5 rad/s, any bank and
        /// heading (headings unwrapped, up to ±3 turns), and pitch up to ±80°,
        /// a third of the draws with |θ| between 78° and 80°, where tanθ and
        /// 1/cosθ are above 4.7.
        pub fn state(&mut self) -> [f64; 12] {
            let theta = if (self.uniform)() < 1.0 / 3.0 {
                self.sign() * self.range(78.0, 80.0).to_radians()
            } else {
                self.range(-80.0, 80.0).to_radians()
            };
            [
                self.range(-300.0, 300.0),
                self.range(-300.0, 300.0),
                self.range(-300.0, 300.0),
                self.range(-5.0, 5.0),
                self.range(-5.0, 5.0),
                self.range(-5.0, 5.0),
                self.range(-PI, PI),
                theta,
                self.range(-6.0 * PI, 6.0 * PI),
                self.range(-1e5, 1e5),
                self.range(-1e5, 1e5),
                self.range(-1.5e4, 100.0),
            ]
        }

        /// A force and moment of the size the vehicle's own weight and
        /// inertia make interesting: forces up to 5 m g, moments up to
        /// 5 rad/s² times the largest moment of inertia.
        pub fn input(&mut self, mass: f64, gravity: f64, largest_inertia: f64) -> [f64; 6] {
            let force = 5.0 * mass * gravity;
            let moment = 5.0 * largest_inertia;
            [
                self.range(-force, force),
                self.range(-force, force),
                self.range(-force, force),
                self.range(-moment, moment),
                self.range(-moment, moment),
                self.range(-moment, moment),
            ]
        }

        /// Mass, gravity, and the six inertia integrals
        /// `(Ix, Iy, Iz, Ixy, Iyz, Ixz)` of a cloud of point masses, so that
        /// every draw is a physically possible body. With `mirrored`, every
        /// point has a twin at −y, which makes `Ixy = Iyz = 0` exactly and
        /// leaves `Ixz` non-zero.
        fn point_cloud(&mut self, mirrored: bool) -> (f64, f64, [f64; 6]) {
            let total_mass = self.log_range(10.0, 1e5);
            let gravity = self.range(9.7, 9.9);
            let half_length = [
                self.range(2.0, 30.0),
                self.range(2.0, 30.0),
                self.range(0.5, 5.0),
            ];
            let points = 6;
            let mut inertia = [0.0; 6];
            let mut mass = 0.0;
            for _ in 0..points {
                let m = total_mass / points as f64 * self.range(0.5, 1.5);
                let [x, y, z] = half_length.map(|h| self.range(-h, h));
                let twins: &[f64] = if mirrored { &[y, -y] } else { &[y] };
                let m = m / twins.len() as f64;
                for &y in twins {
                    mass += m;
                    inertia[0] += m * (y * y + z * z);
                    inertia[1] += m * (z * z + x * x);
                    inertia[2] += m * (x * x + y * y);
                    inertia[3] += m * x * y;
                    inertia[4] += m * y * z;
                    inertia[5] += m * x * z;
                }
            }
            (mass, gravity, inertia)
        }

        /// Parameters `(m, g, Ix, Iy, Iz, Ixz)` of a vehicle with left/right
        /// symmetry; `Ixz` is non-zero, of either sign.
        pub fn symmetric_params(&mut self) -> [f64; 6] {
            let (m, g, [ix, iy, iz, _, _, ixz]) = self.point_cloud(true);
            [m, g, ix, iy, iz, ixz]
        }

        /// Parameters `(m, g, Ix, Iy, Iz, Ixy, Iyz, Ixz)` of a vehicle with no
        /// symmetry: all three products non-zero.
        pub fn full_tensor_params(&mut self) -> [f64; 8] {
            let (m, g, [ix, iy, iz, ixy, iyz, ixz]) = self.point_cloud(false);
            [m, g, ix, iy, iz, ixy, iyz, ixz]
        }
    }

    /// A state anywhere in (and somewhat beyond) a transport's envelope: 60 to
    /// 320 m/s, α −10°…25°, β ±20°, rates ±1.5 rad/s, any bank and heading, pitch
    /// up to ±80°, altitude −500 m to 30 km (all three atmosphere layers); and
    /// controls over their full travel.
    pub fn aircraft_point(rng: &mut fastrand::Rng) -> ([f64; 12], [f64; 4]) {
        let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
        let speed = range(60.0, 320.0);
        let alpha = range(-10.0, 25.0).to_radians();
        let beta = range(-20.0, 20.0).to_radians();
        let x = [
            speed * alpha.cos() * beta.cos(),
            speed * beta.sin(),
            speed * alpha.sin() * beta.cos(),
            range(-1.5, 1.5),
            range(-1.5, 1.5),
            range(-1.5, 1.5),
            range(-3.1, 3.1),
            range(-80.0, 80.0).to_radians(),
            range(-3.1, 3.1),
            range(-1e4, 1e4),
            range(-1e4, 1e4),
            -range(-500.0, 30_000.0),
        ];
        let u = [
            range(-0.4, 0.4),
            range(-0.3, 0.3),
            range(-0.4, 0.4),
            range(0.0, 1.0),
        ];
        (x, u)
    }

    /// The 747 with every parameter scaled by a random factor in [0.5, 1.5], and
    /// a thrust line offset and minimum-drag lift the shipped file leaves at
    /// zero, so that every term of the model is exercised.
    pub fn perturbed_aircraft(rng: &mut fastrand::Rng, base: &[f64; 44]) -> [f64; 44] {
        let mut p = *base;
        for value in p.iter_mut() {
            *value *= 0.5 + rng.f64();
        }
        p[11] = -2.0 + 4.0 * rng.f64();
        p[21] = 0.2 * rng.f64();
        p
    }
}

/// Element-wise comparison with a stated norm, and labels for the report.
pub mod compare {
    /// The comparison norm used throughout: `actual` is close to `expected`
    /// when `|actual − expected| ≤ tolerance · max(1, |expected|)`, i.e. a
    /// relative error for entries above 1 and an absolute one below.
    pub fn is_close(actual: f64, expected: f64, tolerance: f64) -> bool {
        (actual - expected).abs() <= tolerance * expected.abs().max(1.0)
    }

    /// Panics, naming the worst entry, unless every entry of `actual` is
    /// [`is_close`] to the same entry of `expected`. NaN is never close.
    pub fn assert_close(
        what: &str,
        actual: &[f64],
        expected: &[f64],
        tolerance: f64,
        label: impl Fn(usize) -> String,
    ) {
        assert_eq!(actual.len(), expected.len(), "{what}: lengths differ");
        let mut worst: Option<(usize, f64)> = None;
        for (i, (&a, &b)) in actual.iter().zip(expected).enumerate() {
            if !is_close(a, b, tolerance) {
                let excess = (a - b).abs() / b.abs().max(1.0);
                let excess = if excess.is_nan() {
                    f64::INFINITY
                } else {
                    excess
                };
                match worst {
                    Some((_, worst_excess)) if worst_excess >= excess => {}
                    _ => worst = Some((i, excess)),
                }
            }
        }
        if let Some((i, excess)) = worst {
            panic!(
                "{what}: {} is {:e}, expected {:e}; error {excess:e} > tolerance {tolerance:e} \
                 (norm |a − b| ≤ tol·max(1, |b|))",
                label(i),
                actual[i],
                expected[i]
            );
        }
    }

    /// Column j of the column-major `matrix` times `scales[j]`: a Jacobian
    /// with respect to variables measured in units of their typical
    /// magnitude, whose entries are then comparable under [`is_close`]
    /// whatever the variables' SI units.
    pub fn scale_columns(matrix: &[f64], scales: &[f64]) -> Vec<f64> {
        let nrow = matrix.len() / scales.len();
        assert_eq!(nrow * scales.len(), matrix.len(), "one scale per column");
        matrix
            .iter()
            .enumerate()
            .map(|(i, value)| value * scales[i / nrow])
            .collect()
    }

    /// Labels entry `i` of a vector with its name.
    pub fn vector_label<'a>(names: &'a [&'a str]) -> impl Fn(usize) -> String + 'a {
        move |i| format!("[{}]", names[i])
    }

    /// Labels entry `i` of a column-major matrix (nalgebra's `as_slice`) with
    /// its row and column names.
    pub fn matrix_label<'a>(
        row_names: &'a [&'a str],
        col_names: &'a [&'a str],
    ) -> impl Fn(usize) -> String + 'a {
        move |i| {
            let (row, col) = (i % row_names.len(), i / row_names.len());
            format!("[{}, {}]", row_names[row], col_names[col])
        }
    }
}

/// The state and controls a trim unknown z = (α, δe, δT) and condition
/// c = (V, h, γ) stand for (docs/conventions.md; core/src/trim.rs).
pub fn trim_point(z: &[f64; 3], c: &[f64; 3]) -> ([f64; 12], [f64; 4]) {
    let mut x = [0.0; 12];
    x[0] = c[0] * z[0].cos();
    x[2] = c[0] * z[0].sin();
    x[7] = z[0] + c[2];
    x[11] = -c[1];
    (x, [z[1], 0.0, 0.0, z[2]])
}

/// A kernel's CCS nonzeros as a dense matrix, the pattern given by the
/// generated module's `<NAME>_COLIND` and `<NAME>_ROW` constants.
pub fn dense_from_ccs<const R: usize, const C: usize>(
    colind: &'static [usize],
    row: &'static [usize],
    nonzeros: &[f64],
) -> nalgebra::SMatrix<f64, R, C> {
    let mut matrix = nalgebra::SMatrix::zeros();
    flightgen::sparse::scatter_ccs(
        &flightgen::sparse::Sparsity::new(R, C, colind, row),
        nonzeros,
        &mut matrix,
    );
    matrix
}

/// Central finite differences, for checking exact Jacobians.
pub mod finite_difference {
    /// The step for a variable of value `x` and typical magnitude `typical`:
    /// `ε^(1/3) · max(typical, |x|)` (about 6e-6 of that magnitude), the step
    /// that balances the O(h²) truncation error of a central difference
    /// against its O(ε/h) rounding error.
    pub fn step(x: f64, typical: f64) -> f64 {
        f64::EPSILON.cbrt() * x.abs().max(typical)
    }

    /// The Jacobian of `f` at `at` by central differences with [`step`],
    /// column-major (the layout of nalgebra's `as_slice`): entry
    /// `j * M + i` is `∂f_i/∂x_j`. `typical[j]` is the typical magnitude of
    /// variable j (1 for the states in SI units). The divisor is the
    /// difference of the two rounded arguments, not `2h`, so that the rounding
    /// of `x ± h` does not enter the result.
    pub fn jacobian<const N: usize, const M: usize>(
        f: impl Fn(&[f64; N]) -> [f64; M],
        at: &[f64; N],
        typical: &[f64; N],
    ) -> Vec<f64> {
        let steps = core::array::from_fn(|j| step(at[j], typical[j]));
        jacobian_with_steps(f, at, &steps)
    }

    /// [`jacobian`] with the step `steps[j]` of each variable: for a
    /// function whose curvature, or whose linear range, is set by a length
    /// far below the variable's magnitude (the atmosphere's scale height
    /// beside an ECEF position of 6·10⁶ m, a controller's limiter).
    pub fn jacobian_with_steps<const N: usize, const M: usize>(
        f: impl Fn(&[f64; N]) -> [f64; M],
        at: &[f64; N],
        steps: &[f64; N],
    ) -> Vec<f64> {
        let mut jacobian = Vec::with_capacity(N * M);
        for j in 0..N {
            let h = steps[j];
            let (mut plus, mut minus) = (*at, *at);
            plus[j] += h;
            minus[j] -= h;
            let (f_plus, f_minus) = (f(&plus), f(&minus));
            let width = plus[j] - minus[j];
            jacobian.extend((0..M).map(|i| (f_plus[i] - f_minus[i]) / width));
        }
        jacobian
    }
}

/// Text for the numeric snapshots: fixed format, one value a line, so that a
/// model change shows as a line-by-line diff.
pub mod format {
    use std::fmt::Write;

    /// A value with 13 significant digits; exact zeros as `0`.
    pub fn number(value: f64) -> String {
        if value == 0.0 {
            "0".to_owned()
        } else {
            format!("{value:+.12e}")
        }
    }

    /// `name = value`, one a line.
    pub fn vector(title: &str, names: &[&str], values: &[f64]) -> String {
        let mut text = format!("{title}\n");
        for (name, &value) in names.iter().zip(values) {
            writeln!(text, "  {name:>8} = {}", number(value)).expect("writing to a String");
        }
        text
    }

    /// The non-zero entries of a column-major matrix, column by column, as
    /// `row / column = value`; the zero entries are counted, not listed.
    pub fn matrix(title: &str, row_names: &[&str], col_names: &[&str], values: &[f64]) -> String {
        let nrow = row_names.len();
        assert_eq!(values.len(), nrow * col_names.len(), "{title}: shape");
        let zeros = values.iter().filter(|&&v| v == 0.0).count();
        let mut text = format!("{title} ({zeros} of {} entries are zero)\n", values.len());
        for (i, &value) in values.iter().enumerate() {
            if value != 0.0 {
                let (row, col) = (row_names[i % nrow], col_names[i / nrow]);
                writeln!(text, "  {row:>8} / {col:<6} = {}", number(value))
                    .expect("writing to a String");
            }
        }
        text
    }
}

pub mod f16_reference;
