//! The MPC problem of one control period: single shooting over a 2-s
//! horizon on the generated `aircraft_rk4_step` kernel, its exact gradient
//! by one backward sweep of `aircraft_rk4_step_vjp` (docs/mpc.md).
//!
//! Decision variables: the elevator δe (rad) and throttle δT (–) of each of
//! the [`STEPS`] steps, `w = (δe_0, δT_0, δe_1, δT_1, …)`; aileron and
//! rudder stay at their trim values. The cost, in units of each quantity's
//! scale (module constants):
//!
//! ```text
//! J(w) = Σ_{k=1..N} [ w_θ e_θ(x_k)² + w_q e_q(x_k)² + w_V e_V(x_k)² ]
//!      + Σ_{k=0..N−1} Σ_i [ w_Δ (Δ_ik / r_i h)² + ρ max(0, |Δ_ik| / (r_i h) − 1)² ]
//! ```
//!
//! with `Δ_ik = w_ik − w_i(k−1)` (for k = 0 the control applied in the last
//! period) and `r_i` the rate limit. Position limits are box constraints on
//! every `w`; the rate limit of the first move (the one applied) is a box
//! constraint too, intersected with the position box; the rate limits of
//! the later, predicted moves are the exterior penalty ρ above.

use flightgen::generated::aircraft_rk4_step::aircraft_rk4_step;
use flightgen::generated::aircraft_rk4_step_vjp::aircraft_rk4_step_vjp;
use flightgen::layout::{control_index, state_index, AIRCRAFT_PARAM_LEN, CONTROL_LEN, STATE_LEN};

/// Steps of the horizon.
pub const STEPS: usize = 20;
/// The step h of the prediction and the control period, s (horizon 2 s).
pub const STEP_S: f64 = 0.1;
/// Inputs optimized per step: elevator, throttle.
pub const INPUTS: usize = 2;
/// Length of the decision vector.
pub const VARIABLES: usize = STEPS * INPUTS;
/// The pitch-attitude error counted as 1, rad (1°).
pub const THETA_SCALE_RAD: f64 = 0.017_453_292_519_943_295;
/// The pitch-rate error counted as 1, rad/s (1°/s).
pub const Q_SCALE_RAD_S: f64 = 0.017_453_292_519_943_295;
/// The airspeed error counted as 1, m/s.
pub const SPEED_SCALE_M_S: f64 = 1.0;

/// Weights of the cost (module docs), dimensionless.
#[derive(Clone, Copy, Debug)]
pub struct Weights {
    /// On the pitch-attitude error, per [`THETA_SCALE_RAD`].
    pub theta: f64,
    /// On the pitch rate, per [`Q_SCALE_RAD_S`].
    pub q: f64,
    /// On the airspeed error, per [`SPEED_SCALE_M_S`].
    pub speed: f64,
    /// On each move, in units of its rate limit times h.
    pub moves: f64,
    /// ρ, on the excess of a predicted move over its rate limit.
    pub rate_penalty: f64,
}

impl Default for Weights {
    fn default() -> Self {
        Self {
            theta: 1.0,
            q: 0.1,
            speed: 0.02,
            moves: 0.01,
            rate_penalty: 100.0,
        }
    }
}

/// Position and rate limits of the two optimized controls.
#[derive(Clone, Copy, Debug)]
pub struct Limits {
    /// Lowest elevator (rad) and throttle (–), `[elevator, throttle]`.
    pub low: [f64; INPUTS],
    /// Highest elevator (rad) and throttle (–).
    pub high: [f64; INPUTS],
    /// Fastest elevator motion (rad/s) and throttle motion (1/s).
    pub rate: [f64; INPUTS],
}

/// Everything one solve depends on.
pub struct Problem<'a> {
    pub params: &'a [f64; AIRCRAFT_PARAM_LEN],
    /// The measured state at the start of the period.
    pub x0: [f64; STATE_LEN],
    /// The controls held by the model (aileron and rudder are taken from here).
    pub held: [f64; CONTROL_LEN],
    /// (δe, δT) applied in the last period.
    pub previous: [f64; INPUTS],
    /// Commanded pitch attitude, rad.
    pub theta_ref: f64,
    /// Commanded airspeed, m/s.
    pub speed_ref: f64,
    pub weights: Weights,
    pub limits: Limits,
}

const OPTIMIZED: [usize; INPUTS] = [control_index::ELEVATOR, control_index::THROTTLE];

impl Problem<'_> {
    /// The full control vector of step k.
    fn controls(&self, w: &[f64], k: usize) -> [f64; CONTROL_LEN] {
        let mut u = self.held;
        for (i, &c) in OPTIMIZED.iter().enumerate() {
            u[c] = w[k * INPUTS + i];
        }
        u
    }

    /// x_0 … x_N under the controls w.
    fn rollout(&self, w: &[f64]) -> [[f64; STATE_LEN]; STEPS + 1] {
        let mut states = [self.x0; STEPS + 1];
        for k in 0..STEPS {
            let (before, after) = states.split_at_mut(k + 1);
            aircraft_rk4_step(
                &before[k],
                &self.controls(w, k),
                self.params,
                &[STEP_S],
                &mut after[0],
            );
        }
        states
    }

    /// The scaled errors (θ, q, V) of a state and their gradients over x.
    fn errors(&self, x: &[f64; STATE_LEN]) -> [(f64, f64, [f64; STATE_LEN]); 3] {
        use state_index::{Q, THETA, U, V, W};
        let mut theta = [0.0; STATE_LEN];
        theta[THETA] = 1.0 / THETA_SCALE_RAD;
        let mut q = [0.0; STATE_LEN];
        q[Q] = 1.0 / Q_SCALE_RAD_S;
        let speed = (x[U] * x[U] + x[V] * x[V] + x[W] * x[W]).sqrt();
        let mut dspeed = [0.0; STATE_LEN];
        for i in [U, V, W] {
            dspeed[i] = x[i] / speed / SPEED_SCALE_M_S;
        }
        let w = &self.weights;
        [
            (
                w.theta,
                (x[THETA] - self.theta_ref) / THETA_SCALE_RAD,
                theta,
            ),
            (w.q, x[Q] / Q_SCALE_RAD_S, q),
            (w.speed, (speed - self.speed_ref) / SPEED_SCALE_M_S, dspeed),
        ]
    }

    fn stage_cost(&self, x: &[f64; STATE_LEN]) -> f64 {
        self.errors(x)
            .iter()
            .map(|(weight, e, _)| weight * e * e)
            .sum()
    }

    fn stage_gradient(&self, x: &[f64; STATE_LEN]) -> [f64; STATE_LEN] {
        let mut g = [0.0; STATE_LEN];
        for (weight, e, de) in self.errors(x) {
            for (g, de) in g.iter_mut().zip(de) {
                *g += 2.0 * weight * e * de;
            }
        }
        g
    }

    /// Move k of input i over its rate limit times h, and the control before it.
    fn scaled_move(&self, w: &[f64], k: usize, i: usize) -> f64 {
        let before = if k == 0 {
            self.previous[i]
        } else {
            w[(k - 1) * INPUTS + i]
        };
        (w[k * INPUTS + i] - before) / (self.limits.rate[i] * STEP_S)
    }

    /// The moves' cost and its derivative with respect to the scaled move.
    fn move_cost(&self, m: f64) -> (f64, f64) {
        let excess = (m.abs() - 1.0).max(0.0);
        let (w, rho) = (self.weights.moves, self.weights.rate_penalty);
        (
            w * m * m + rho * excess * excess,
            2.0 * w * m + 2.0 * rho * excess * m.signum(),
        )
    }

    /// J(w) (module docs).
    pub fn cost(&self, w: &[f64]) -> f64 {
        let states = self.rollout(w);
        let tracking: f64 = states[1..].iter().map(|x| self.stage_cost(x)).sum();
        let moves: f64 = (0..STEPS)
            .flat_map(|k| (0..INPUTS).map(move |i| (k, i)))
            .map(|(k, i)| self.move_cost(self.scaled_move(w, k, i)).0)
            .sum();
        tracking + moves
    }

    /// ∇J(w): the rollout, then λ_N = ∇ℓ(x_N) and, backwards,
    /// ∂J/∂u_k = (∂x_{k+1}/∂u_k)ᵀλ_{k+1}, λ_k = ∇ℓ(x_k) + (∂x_{k+1}/∂x_k)ᵀλ_{k+1}:
    /// one `aircraft_rk4_step_vjp` per step, no Jacobian formed.
    pub fn gradient(&self, w: &[f64], gradient: &mut [f64]) {
        let states = self.rollout(w);
        let mut lam = self.stage_gradient(&states[STEPS]);
        for k in (0..STEPS).rev() {
            let (mut vjp_x, mut vjp_u) = ([0.0; STATE_LEN], [0.0; CONTROL_LEN]);
            aircraft_rk4_step_vjp(
                &states[k],
                &self.controls(w, k),
                self.params,
                &[STEP_S],
                &lam,
                &mut vjp_x,
                &mut vjp_u,
            );
            for (i, &c) in OPTIMIZED.iter().enumerate() {
                gradient[k * INPUTS + i] = vjp_u[c];
            }
            lam = if k > 0 {
                self.stage_gradient(&states[k])
            } else {
                [0.0; STATE_LEN]
            };
            for (l, v) in lam.iter_mut().zip(vjp_x) {
                *l += v;
            }
        }
        self.add_move_gradient(w, gradient);
    }

    fn add_move_gradient(&self, w: &[f64], gradient: &mut [f64]) {
        for k in 0..STEPS {
            for i in 0..INPUTS {
                let scale = 1.0 / (self.limits.rate[i] * STEP_S);
                let d = self.move_cost(self.scaled_move(w, k, i)).1 * scale;
                gradient[k * INPUTS + i] += d;
                if k > 0 {
                    gradient[(k - 1) * INPUTS + i] -= d;
                }
            }
        }
    }

    /// The box constraints: every position limit, and for the first move
    /// its rate limit as well.
    pub fn bounds(&self) -> ([f64; VARIABLES], [f64; VARIABLES]) {
        let (mut low, mut high) = ([0.0; VARIABLES], [0.0; VARIABLES]);
        for k in 0..STEPS {
            for i in 0..INPUTS {
                low[k * INPUTS + i] = self.limits.low[i];
                high[k * INPUTS + i] = self.limits.high[i];
            }
        }
        for i in 0..INPUTS {
            let reach = self.limits.rate[i] * STEP_S;
            low[i] = low[i].max(self.previous[i] - reach);
            high[i] = high[i].min(self.previous[i] + reach);
        }
        (low, high)
    }
}
