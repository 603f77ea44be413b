//! Eigenvalues, labelled flight modes and mode shapes.
//!
//! The 4×4 longitudinal model (Δu, Δw, Δq, Δθ) has the short period (the
//! faster pair) and the phugoid (the slower pair); the lateral model
//! (Δv, Δp, Δr, Δφ) has the roll subsidence (the faster real root), the spiral
//! (the slower real root) and the dutch roll (the complex pair).
//!
//! A pair can split into two real roots (a heavily damped short period, a
//! phugoid at low speed, an unstable dutch roll): the labels then go by the
//! size of the roots, and the pair is reported as [`ModePair::Aperiodic`].
//! When roll and spiral merge into a complex pair (the "lateral phugoid") the
//! classical labels no longer apply and [`lateral_modes`] returns an error.

use nalgebra::{Complex, Matrix4, Vector4};
use std::f64::consts::{LN_2, PI};
use std::fmt;

use crate::layout::STATE_NAMES;
use crate::linearize::{LATERAL_STATES, LONGITUDINAL_STATES};

/// Names of the longitudinal states, in model order.
pub const LONGITUDINAL_STATE_NAMES: [&str; 4] = names(LONGITUDINAL_STATES);
/// Names of the lateral states, in model order.
pub const LATERAL_STATE_NAMES: [&str; 4] = names(LATERAL_STATES);

const fn names(states: [usize; 4]) -> [&'static str; 4] {
    [
        STATE_NAMES[states[0]],
        STATE_NAMES[states[1]],
        STATE_NAMES[states[2]],
        STATE_NAMES[states[3]],
    ]
}

/// Imaginary parts below this fraction of the largest |λ| are rounding, not
/// oscillation: such roots are treated as real.
const RELATIVE_IMAGINARY_TOLERANCE: f64 = 1e-12;

/// The classical flight modes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ModeKind {
    /// Fast longitudinal pitching mode.
    ShortPeriod,
    /// Slow longitudinal speed–height exchange.
    Phugoid,
    /// Fast lateral real root: roll-rate damping.
    RollSubsidence,
    /// Slow lateral real root: heading and bank divergence or convergence.
    Spiral,
    /// Lateral yawing–rolling oscillation.
    DutchRoll,
}

/// How fast the amplitude of a mode changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AmplitudeTime {
    /// Stable (Re λ < 0): time for the amplitude to halve, ln2/|Re λ|, s.
    Half(f64),
    /// Unstable (Re λ > 0): time for the amplitude to double, ln2/Re λ, s.
    Double(f64),
    /// Neutrally stable (Re λ = 0).
    Neutral,
}

/// An eigenvector normalised so that its largest component has magnitude 1
/// and phase 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeShape {
    /// The normalised eigenvector, in model state order (SI units per state).
    pub vector: Vector4<Complex<f64>>,
    /// |component|, –, relative to the largest.
    pub magnitude: [f64; 4],
    /// arg(component), degrees, in (−180, 180], relative to the largest.
    pub phase_deg: [f64; 4],
}

/// One mode: one real root, or one complex-conjugate pair (described by the
/// root with positive imaginary part).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    /// Which mode.
    pub kind: ModeKind,
    /// The eigenvalue λ, 1/s (for a pair, the one with Im λ > 0).
    pub eigenvalue: Complex<f64>,
    /// Undamped natural frequency ωn = |λ|, rad/s.
    pub natural_frequency: f64,
    /// Damping ratio ζ = −Re λ / |λ|, –. For a real root, +1 (stable) or −1
    /// (unstable); 0 for λ = 0.
    pub damping_ratio: f64,
    /// Period of the oscillation 2π/Im λ, s; `None` for a real root.
    pub period: Option<f64>,
    /// Time to half or double amplitude.
    pub amplitude_time: AmplitudeTime,
    /// Mode shape (eigenvector).
    pub shape: ModeShape,
}

impl Mode {
    /// True for a complex pair.
    pub fn is_oscillatory(&self) -> bool {
        self.period.is_some()
    }

    /// Its eigenvalue's figures.
    pub fn root(&self) -> Root {
        Root {
            eigenvalue: self.eigenvalue,
            natural_frequency: self.natural_frequency,
            damping_ratio: self.damping_ratio,
            period: self.period,
            amplitude_time: self.amplitude_time,
        }
    }
}

/// A mode that is normally one complex pair, but may have split into two real
/// roots.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ModePair {
    /// The normal case: one complex-conjugate pair.
    Oscillatory(Mode),
    /// The pair has split into two real roots, larger |λ| first.
    Aperiodic([Mode; 2]),
}

impl ModePair {
    /// The mode (oscillatory) or both real modes (aperiodic).
    pub fn modes(&self) -> &[Mode] {
        match self {
            ModePair::Oscillatory(mode) => core::slice::from_ref(mode),
            ModePair::Aperiodic(modes) => modes,
        }
    }

    /// The oscillatory mode, if the pair has not split.
    pub fn oscillatory(&self) -> Option<&Mode> {
        match self {
            ModePair::Oscillatory(mode) => Some(mode),
            ModePair::Aperiodic(_) => None,
        }
    }
}

/// The longitudinal modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LongitudinalModes {
    /// The faster pair of roots.
    pub short_period: ModePair,
    /// The slower pair of roots.
    pub phugoid: ModePair,
}

/// The lateral-directional modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralModes {
    /// The faster real root.
    pub roll_subsidence: Mode,
    /// The slower real root.
    pub spiral: Mode,
    /// The complex pair (or, if it has split, the two middle real roots).
    pub dutch_roll: ModePair,
}

/// Why the roots could not be labelled.
#[derive(Clone, Debug, PartialEq)]
pub enum ModesError {
    /// The matrix has a NaN or infinite entry.
    NotFinite,
    /// One complex pair lies between two stable real roots in magnitude, so
    /// neither "short period = faster pair" nor "phugoid = slower pair"
    /// decides (with a divergent real root the real roots are the split short
    /// period).
    AmbiguousLongitudinal {
        /// The four eigenvalues.
        eigenvalues: [Complex<f64>; 4],
    },
    /// Lateral roots form two complex pairs: roll and spiral have coupled into
    /// an oscillation, and the classical labels do not apply.
    CoupledRollSpiral {
        /// The four eigenvalues.
        eigenvalues: [Complex<f64>; 4],
    },
    /// The roots fit none of the recognised patterns (not expected for a
    /// real matrix; reported rather than panicking).
    Unclassifiable {
        /// The four eigenvalues.
        eigenvalues: [Complex<f64>; 4],
    },
}

impl fmt::Display for ModesError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModesError::NotFinite => write!(f, "the system matrix has a NaN or infinite entry"),
            ModesError::AmbiguousLongitudinal { eigenvalues } => write!(
                f,
                "longitudinal roots {eigenvalues:?}: the complex pair lies between the real roots, so short period and phugoid cannot be told apart"
            ),
            ModesError::CoupledRollSpiral { eigenvalues } => write!(
                f,
                "lateral roots {eigenvalues:?} form two complex pairs: roll and spiral have coupled into an oscillation"
            ),
            ModesError::Unclassifiable { eigenvalues } => {
                write!(f, "lateral roots {eigenvalues:?} cannot be labelled")
            }
        }
    }
}

impl std::error::Error for ModesError {}

/// The four eigenvalues of `a` (balanced Hessenberg QR, falling back to a
/// Schur decomposition should it not converge, and to NaN should neither).
/// Complex roots come in exact conjugate pairs; roots whose imaginary part
/// is rounding are made real.
///
/// A matrix with a NaN or infinite entry gives four NaN roots (the
/// decomposition would otherwise drop the NaN or never converge);
/// [`longitudinal_modes`] and [`lateral_modes`] report it as
/// [`ModesError::NotFinite`].
pub fn eigenvalues(a: &Matrix4<f64>) -> [Complex<f64>; 4] {
    if !is_finite(a) {
        return [Complex::new(f64::NAN, f64::NAN); 4];
    }
    let roots = crate::eigenvalues::eigenvalues_4x4(a).unwrap_or_else(|| schur_eigenvalues(a));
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

/// The eigenvalues from nalgebra's Schur decomposition, with an iteration
/// limit (its `complex_eigenvalues` has none and cycles forever on some
/// matrices with roots ±λ); NaN if that does not converge either.
fn schur_eigenvalues(a: &Matrix4<f64>) -> [Complex<f64>; 4] {
    match nalgebra::linalg::Schur::try_new(*a, f64::EPSILON, 10_000) {
        Some(schur) => {
            let roots = schur.complex_eigenvalues();
            core::array::from_fn(|i| roots[i])
        }
        None => [Complex::new(f64::NAN, f64::NAN); 4],
    }
}

/// The eigenvector of `a` for eigenvalue `lambda`, normalised so that its
/// largest component is 1 at phase 0.
///
/// For a simple eigenvalue, M = A − λI has rank 3, and since
/// `M · adj(M) = det(M) I = 0` every column of the adjugate lies in its null
/// space. The column with the largest norm is taken: it is the one least
/// spoiled by rounding in λ. Sixteen cofactors from twelve 2×2 minors, no
/// iteration, in real arithmetic for a real λ (a quarter of the work of the
/// complex products); only a repeated eigenvalue falls back to an SVD.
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
    // Cofactors are cubes of the entries: keep those within range.
    let scaled;
    let (a, lambda) = match cofactor_scale(a, lambda) {
        Some(factor) => {
            scaled = a * factor;
            (&scaled, lambda * factor)
        }
        None => (a, lambda),
    };
    let raw = if lambda.im == 0.0 {
        let d = core::array::from_fn(|i| a[(i, i)] - lambda.re);
        largest_column(real_adjugate_columns(a, d)).map(|x| Complex::new(x, 0.0))
    } else {
        let d = core::array::from_fn(|i| Complex::new(a[(i, i)], 0.0) - lambda);
        largest_column(complex_adjugate_columns(a, d))
    };
    // A repeated eigenvalue leaves M with rank 2 or less and the adjugate
    // (nearly) zero; the null space is then taken from the SVD instead.
    let scale = shifted_norm(a, lambda).max(f64::MIN_POSITIVE);
    let raw_norm = raw.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
    if raw_norm > 1e-12 * scale.powi(3) {
        normalised_shape(raw, lambda.im == 0.0)
    } else {
        normalised_shape(smallest_singular_vector(a, lambda), false)
    }
}

/// A power of two that brings the largest of |A| and |λ| near 1 when it is
/// so large or small that the cubes in the cofactors would overflow or
/// underflow (an eigenvector of A for λ is one of cA for cλ); `None` for
/// the usual, moderate case.
fn cofactor_scale(a: &Matrix4<f64>, lambda: Complex<f64>) -> Option<f64> {
    let largest = a
        .iter()
        .fold(lambda.re.abs().max(lambda.im.abs()), |m, x| m.max(x.abs()));
    // The norm of a cofactor column squares the cubes: sixth powers of
    // entries up to 1e40 stay far inside the exponent range.
    if largest == 0.0 || (1e-40..=1e40).contains(&largest) {
        return None;
    }
    // 2^−e with e the exponent of `largest`, clamped to stay normal.
    let e = (((largest.to_bits() >> 52) & 0x7ff) as i64 - 1023).clamp(-1000, 1000);
    Some(f64::from_bits(((1023 - e) as u64) << 52))
}

/// ‖A − λI‖ (Frobenius), without forming the complex matrix.
fn shifted_norm(a: &Matrix4<f64>, lambda: Complex<f64>) -> f64 {
    let mut sum = 0.0;
    for j in 0..4 {
        for i in 0..4 {
            sum += if i == j {
                (Complex::new(a[(i, i)], 0.0) - lambda).norm_sqr()
            } else {
                a[(i, j)] * a[(i, j)]
            };
        }
    }
    sum.sqrt()
}

/// The right singular vector of A − λI for its smallest singular value.
fn smallest_singular_vector(a: &Matrix4<f64>, lambda: Complex<f64>) -> [Complex<f64>; 4] {
    let mut shifted: Matrix4<Complex<f64>> = a.map(|entry| Complex::new(entry, 0.0));
    for i in 0..4 {
        shifted[(i, i)] -= lambda;
    }
    let svd = shifted.svd(false, true);
    let smallest = svd.singular_values.imin();
    // Rows of Vᴴ are the conjugated right singular vectors.
    let v_t = svd.v_t.unwrap_or_else(Matrix4::identity);
    core::array::from_fn(|i| v_t[(smallest, i)].conj())
}

/// The shape of eigenvector `raw`: divided by its largest component (which
/// becomes exactly 1), with magnitudes and phases. For a `real` vector the
/// phases are 0° or 180° without an `atan2`.
fn normalised_shape(raw: [Complex<f64>; 4], real: bool) -> ModeShape {
    let largest = (0..4).fold(0, |best, i| {
        if raw[i].norm_sqr() > raw[best].norm_sqr() {
            i
        } else {
            best
        }
    });
    let inverse = raw[largest].inv();
    let vector: [Complex<f64>; 4] = core::array::from_fn(|i| {
        if i == largest {
            Complex::new(1.0, 0.0)
        } else if real {
            Complex::new(raw[i].re / raw[largest].re, 0.0)
        } else {
            raw[i] * inverse
        }
    });
    ModeShape {
        vector: Vector4::from(vector),
        // No overflow to fear: every component is at most 1 in magnitude.
        magnitude: core::array::from_fn(|i| vector[i].norm_sqr().sqrt()),
        phase_deg: core::array::from_fn(|i| {
            if i == largest {
                0.0
            } else if real {
                if vector[i].re < 0.0 {
                    180.0
                } else {
                    0.0
                }
            } else {
                vector[i].arg().to_degrees()
            }
        }),
    }
}

/// The column of adj(A − λI) with the largest norm.
fn largest_column<T: Entry>(columns: [[T; 4]; 4]) -> [T; 4] {
    let norm = |column: &[T; 4]| column.iter().map(|&x| x.magnitude_squared()).sum::<f64>();
    let mut best = columns[0];
    let mut best_norm = norm(&best);
    for column in &columns[1..] {
        let column_norm = norm(column);
        if column_norm > best_norm {
            best_norm = column_norm;
            best = *column;
        }
    }
    best
}

/// An entry of A − λI: real (λ real) or complex.
trait Entry: Copy {
    /// |x|².
    fn magnitude_squared(self) -> f64;
}

impl Entry for f64 {
    fn magnitude_squared(self) -> f64 {
        self * self
    }
}

impl Entry for Complex<f64> {
    fn magnitude_squared(self) -> f64 {
        self.norm_sqr()
    }
}

/// Defines `$name`, the adjugate below for entries of type `$entry`: one
/// body for the real and the complex λ (a generic function would need
/// `f64: Mul<T>` bounds, which stop `f64 * f64` from resolving).
macro_rules! shifted_adjugate_columns {
    ($name:ident, $entry:ty) => {
        /// The four columns of adj(A − λI), column j the cofactors of row j, given
        /// the diagonal `d` of A − λI.
        ///
        /// The sixteen 3×3 cofactors are expanded along the twelve 2×2 minors of
        /// rows (0, 1) and rows (2, 3) (Laplace), each minor computed once; and
        /// since A is real, only the diagonal of A − λI is complex, so a product
        /// with an off-diagonal entry is a real scaling (two multiplications, not a
        /// complex product's four and two additions), and two of the minors are
        /// real. For a real λ the entries are `f64` and all of it is real.
        fn $name(a: &Matrix4<f64>, d: [$entry; 4]) -> [[$entry; 4]; 4] {
            let r = |i: usize, j: usize| a[(i, j)];
            let [d0, d1, d2, d3] = d;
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
                [
                    d1 * c23 - r(1, 2) * c13 + r(1, 3) * c12,
                    -(r(1, 0) * c23 - r(1, 2) * c03 + r(1, 3) * c02),
                    r(1, 0) * c13 - d1 * c03 + r(1, 3) * c01,
                    -(r(1, 0) * c12 - d1 * c02 + r(1, 2) * c01),
                ],
                [
                    -(r(0, 1) * c23 - r(0, 2) * c13 + r(0, 3) * c12),
                    d0 * c23 - r(0, 2) * c03 + r(0, 3) * c02,
                    -(d0 * c13 - r(0, 1) * c03 + r(0, 3) * c01),
                    d0 * c12 - r(0, 1) * c02 + r(0, 2) * c01,
                ],
                [
                    r(3, 1) * s23 - r(3, 2) * s13 + d3 * s12,
                    -(r(3, 0) * s23 - r(3, 2) * s03 + d3 * s02),
                    r(3, 0) * s13 - r(3, 1) * s03 + d3 * s01,
                    -(r(3, 0) * s12 - r(3, 1) * s02 + r(3, 2) * s01),
                ],
                [
                    -(r(2, 1) * s23 - d2 * s13 + r(2, 3) * s12),
                    r(2, 0) * s23 - d2 * s03 + r(2, 3) * s02,
                    -(r(2, 0) * s13 - r(2, 1) * s03 + r(2, 3) * s01),
                    r(2, 0) * s12 - r(2, 1) * s02 + d2 * s01,
                ],
            ]
        }
    };
}

shifted_adjugate_columns!(real_adjugate_columns, f64);
shifted_adjugate_columns!(complex_adjugate_columns, Complex<f64>);

fn is_finite(a: &Matrix4<f64>) -> bool {
    a.iter().all(|entry| entry.is_finite())
}

/// What an eigenvalue alone says of its motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// λ, 1/s.
    pub eigenvalue: Complex<f64>,
    /// ωn = |λ|, rad/s.
    pub natural_frequency: f64,
    /// ζ = −Re λ / |λ|, –; 0 for λ = 0.
    pub damping_ratio: f64,
    /// 2π/|Im λ|, s; `None` for a real root.
    pub period: Option<f64>,
    /// Time to half or double amplitude.
    pub amplitude_time: AmplitudeTime,
}

impl Root {
    /// The figures of `lambda`.
    pub fn of(lambda: Complex<f64>) -> Root {
        let natural_frequency = lambda.norm();
        let damping_ratio = if natural_frequency > 0.0 {
            -lambda.re / natural_frequency
        } else {
            0.0
        };
        let amplitude_time = if lambda.re < 0.0 {
            AmplitudeTime::Half(LN_2 / -lambda.re)
        } else if lambda.re > 0.0 {
            AmplitudeTime::Double(LN_2 / lambda.re)
        } else {
            AmplitudeTime::Neutral
        };
        Root {
            eigenvalue: lambda,
            natural_frequency,
            damping_ratio,
            period: (lambda.im != 0.0).then(|| 2.0 * PI / lambda.im.abs()),
            amplitude_time,
        }
    }
}

/// Frequency, damping, period, amplitude time and shape of the mode with
/// eigenvalue `lambda` of `a`.
pub fn describe_mode(kind: ModeKind, a: &Matrix4<f64>, lambda: Complex<f64>) -> Mode {
    let root = Root::of(lambda);
    Mode {
        kind,
        eigenvalue: lambda,
        natural_frequency: root.natural_frequency,
        damping_ratio: root.damping_ratio,
        period: root.period,
        amplitude_time: root.amplitude_time,
        shape: mode_shape(a, lambda),
    }
}

/// Up to four roots, in a fixed array (no allocation per call).
struct Roots {
    roots: [Complex<f64>; 4],
    len: usize,
}

impl Roots {
    fn as_slice(&self) -> &[Complex<f64>] {
        &self.roots[..self.len]
    }
}

/// The roots split into complex pairs (one root each, Im > 0) and real roots,
/// each list sorted by |λ|, largest first (a stable sort: equal sizes keep
/// their order).
fn pairs_and_reals(roots: &[Complex<f64>; 4]) -> (Roots, Roots) {
    let size = roots.map(|root| root.norm());
    let select = |keep: fn(&Complex<f64>) -> bool| {
        let mut order = [0usize; 4];
        let mut len = 0;
        for (i, root) in roots.iter().enumerate() {
            if keep(root) {
                order[len] = i;
                len += 1;
            }
        }
        order[..len].sort_by(|&a, &b| size[b].total_cmp(&size[a]));
        Roots {
            roots: core::array::from_fn(|k| roots[order[k]]),
            len,
        }
    };
    (select(|root| root.im > 0.0), select(|root| root.im == 0.0))
}

fn aperiodic(
    kind: ModeKind,
    a: &Matrix4<f64>,
    larger: Complex<f64>,
    smaller: Complex<f64>,
) -> ModePair {
    ModePair::Aperiodic([
        describe_mode(kind, a, larger),
        describe_mode(kind, a, smaller),
    ])
}

/// Labelled longitudinal modes of `a` (x = Δu, Δw, Δq, Δθ).
pub fn longitudinal_modes(a: &Matrix4<f64>) -> Result<LongitudinalModes, ModesError> {
    if !is_finite(a) {
        return Err(ModesError::NotFinite);
    }
    let roots = eigenvalues(a);
    let (pairs, reals) = pairs_and_reals(&roots);
    let oscillatory = |kind, lambda| ModePair::Oscillatory(describe_mode(kind, a, lambda));
    use ModeKind::{Phugoid, ShortPeriod};
    let (short_period, phugoid) = match (pairs.as_slice(), reals.as_slice()) {
        ([fast, slow], []) => (oscillatory(ShortPeriod, *fast), oscillatory(Phugoid, *slow)),
        ([pair], [r1, r2]) if pair.norm() >= r1.norm() => (
            oscillatory(ShortPeriod, *pair),
            aperiodic(Phugoid, a, *r1, *r2),
        ),
        ([pair], [r1, r2]) if pair.norm() <= r2.norm() => (
            aperiodic(ShortPeriod, a, *r1, *r2),
            oscillatory(Phugoid, *pair),
        ),
        // A divergent real root with the pair between the real roots: the
        // short period split by static instability (M_α > 0, as the F-16 at
        // its aft centres of mass), one root divergent; the slower pair is
        // then the phugoid.
        ([pair], [r1, r2]) if r1.re > 0.0 || r2.re > 0.0 => (
            aperiodic(ShortPeriod, a, *r1, *r2),
            oscillatory(Phugoid, *pair),
        ),
        ([], [r1, r2, r3, r4]) => (
            aperiodic(ShortPeriod, a, *r1, *r2),
            aperiodic(Phugoid, a, *r3, *r4),
        ),
        _ => return Err(ModesError::AmbiguousLongitudinal { eigenvalues: roots }),
    };
    Ok(LongitudinalModes {
        short_period,
        phugoid,
    })
}

/// Labelled lateral-directional modes of `a` (x = Δv, Δp, Δr, Δφ).
pub fn lateral_modes(a: &Matrix4<f64>) -> Result<LateralModes, ModesError> {
    if !is_finite(a) {
        return Err(ModesError::NotFinite);
    }
    let roots = eigenvalues(a);
    let (pairs, reals) = pairs_and_reals(&roots);
    use ModeKind::{DutchRoll, RollSubsidence, Spiral};
    match (pairs.as_slice(), reals.as_slice()) {
        ([pair], [roll, spiral]) => Ok(LateralModes {
            roll_subsidence: describe_mode(RollSubsidence, a, *roll),
            spiral: describe_mode(Spiral, a, *spiral),
            dutch_roll: ModePair::Oscillatory(describe_mode(DutchRoll, a, *pair)),
        }),
        ([], [roll, dutch_1, dutch_2, spiral]) => Ok(LateralModes {
            roll_subsidence: describe_mode(RollSubsidence, a, *roll),
            spiral: describe_mode(Spiral, a, *spiral),
            dutch_roll: aperiodic(DutchRoll, a, *dutch_1, *dutch_2),
        }),
        ([_, _], []) => Err(ModesError::CoupledRollSpiral { eigenvalues: roots }),
        _ => Err(ModesError::Unclassifiable { eigenvalues: roots }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_adjugate_of_a_minus_lambda_times_it_is_its_determinant() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut uniform = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..200 {
            let a = Matrix4::from_fn(|_, _| uniform());
            let lambda = Complex::new(uniform(), uniform());
            let m = a.map(|entry| Complex::new(entry, 0.0)) - Matrix4::identity() * lambda;
            let d = core::array::from_fn(|i| Complex::new(a[(i, i)], 0.0) - lambda);
            let columns = complex_adjugate_columns(&a, d).map(Vector4::from);
            let adjugate = Matrix4::from_columns(&columns);
            let det = m.determinant();
            let product = m * adjugate;
            let expected = Matrix4::<Complex<f64>>::identity() * det;
            assert!(
                (product - expected).norm() <= 1e-13,
                "{m}: M adj(M) = {product}, det = {det}"
            );
            // And on the other side: adj(M) M = det(M) I.
            assert!((adjugate * m - expected).norm() <= 1e-13);
        }
    }
}
