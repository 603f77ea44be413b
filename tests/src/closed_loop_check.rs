//! A closed loop's linearization (`flightgen::simulate::linearize_closed_loop`)
//! against central differences of the run's own rates
//! (`flightgen::simulate::closed_loop_rates`): the chain of exact Jacobians
//! must be the derivative of what the run integrates.

use flightgen::simulate::{closed_loop_rates, linearize_closed_loop, ClosedLoop, Scenario};

use crate::compare::{assert_close, matrix_label, scale_columns};
use crate::earth_reference::sample::STATE_SCALES;

/// Central differences match the exact Jacobian to this, relative to each
/// entry times its column's typical size (the round-Earth kernels' own
/// difference tolerance, tests/tests/earth_kernels.rs).
pub const DIFFERENCE_TOLERANCE: f64 = 1e-6;

/// Typical size of each state of `closed_loop`, by which its column is
/// compared: per metre of position, else as for the Earth's kernels; 1 for
/// the vehicle's own states and the cross-track integral (m).
fn typical(closed_loop: &ClosedLoop) -> Vec<f64> {
    (0..closed_loop.states.len())
        .map(|i| match i {
            0..=2 => 1.0,
            _ => STATE_SCALES.get(i).copied().unwrap_or(1.0),
        })
        .collect()
}

/// The difference step of state `j`: `cbrt(ε)` times its typical size,
/// but 0.06 m of position, 6·10⁻⁶ m/s of velocity and 2·10⁻⁷ of
/// quaternion. A law's linear range in position can be short (the NESC
/// altitude hold sets 0.23 rad of elevator per metre, so its limits come
/// within 2 m), and the rounding of an ECEF position (10⁻⁹ m) moves that
/// elevator by 2·10⁻¹⁰ rad: at 0.06 m the one is far away and the other
/// below 10⁻⁷ per metre in the rates. The NESC laws' sideslip and attitude
/// gains (660 rad of aileron per radian of sideslip or heading) curve the
/// rates within 10⁻⁵ rad of either: their central differences err by
/// 1.3·10⁻⁵ (relative) at a quaternion step of 6·10⁻⁶, 6·10⁻⁸ at 2·10⁻⁷,
/// and by 2.5·10⁻⁶ at a velocity step of 6·10⁻⁴ m/s (3.5·10⁻⁶ rad of
/// sideslip).
fn step(j: usize, typical: f64) -> f64 {
    f64::EPSILON.cbrt()
        * match j {
            0..=2 => 1e4,
            3..=5 => 1.0,
            6..=9 => 0.03,
            _ => typical,
        }
}

/// `A + B K` of `scenario`'s closed loop against central differences of its
/// rates at the trim; the loop, for further checks.
pub fn assert_matches_differences(scenario: &Scenario) -> ClosedLoop {
    let closed_loop = linearize_closed_loop(scenario).expect("the closed loop");
    let (x, scales) = (&closed_loop.state, typical(&closed_loop));
    let mut states = Vec::new();
    let mut widths = Vec::new();
    for j in 0..x.len() {
        let h = step(j, scales[j]);
        let (mut plus, mut minus) = (x.clone(), x.clone());
        plus[j] += h;
        minus[j] -= h;
        widths.push(plus[j] - minus[j]);
        states.extend([plus, minus]);
    }
    let rates = closed_loop_rates(scenario, &states).expect("the rates");
    let differences: Vec<f64> = (0..x.len())
        .flat_map(|j| {
            let (plus, minus, width) = (&rates[2 * j], &rates[2 * j + 1], widths[j]);
            plus.iter().zip(minus).map(move |(p, m)| (p - m) / width)
        })
        .collect();
    let exact = &closed_loop.a + &closed_loop.b * &closed_loop.k;
    let names = closed_loop.states.clone();
    assert_close(
        &format!("{}: A + B K", scenario.name),
        &scale_columns(exact.as_slice(), &scales),
        &scale_columns(&differences, &scales),
        DIFFERENCE_TOLERANCE,
        matrix_label(&names, &names),
    );
    closed_loop
}
