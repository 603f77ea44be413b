//! Hand-written reference for the composed DAVE-ML vehicles of the NESC
//! brick and cannonball (`brick_force_moment`, `cannonball_force_moment`),
//! from the facts of `tests/data/nesc/cases.toml` (`[vehicle.brick]`,
//! `[vehicle.cannonball]`, from NASA/TM-2015-218675's DAVE-ML files), never
//! from the generated code or the DAVE-ML files:
//!
//! - drag against the air-relative velocity, F = −q̄ S CD v_a/|v_a|; no lift,
//!   no side force;
//! - rate damping about the centre of mass (it is at the moment reference
//!   centre): L = q̄ S b Clp p b/(2V), M = q̄ S c Cmq q c/(2V),
//!   N = q̄ S b Cnr r b/(2V) (the cross terms Clr, Cnp are zero);
//!
//! with q̄ = ρ V²/2, V = |v_a|. The air data are the kernels' `x`: (u_a, v_a,
//! w_a, p, q, r, h, ρ, a). Valid for V above the brick file's airspeed floor
//! (0.5 ft/s), which the tests stay above.

use flightgen::aircraft::english_units::METRES_PER_FOOT as FT;
use toml::Table;

/// A NESC body's aerodynamic facts, SI.
#[derive(Clone, Copy, Debug)]
pub struct NescBody {
    /// Reference area S, m².
    pub area: f64,
    /// Span b, m (0 for the cannonball, which has no moments).
    pub span: f64,
    /// Chord c, m (0 likewise).
    pub chord: f64,
}

fn number(table: &Table, key: &str) -> f64 {
    let value = table
        .get(key)
        .unwrap_or_else(|| panic!("cases.toml: no `{key}`"));
    value
        .as_float()
        .or_else(|| value.as_integer().map(|i| i as f64))
        .unwrap_or_else(|| panic!("cases.toml: `{key}` is not a number"))
}

fn vehicle(name: &str) -> Table {
    let cases = crate::nesc_scenarios::cases();
    cases["vehicle"][name]
        .as_table()
        .unwrap_or_else(|| panic!("cases.toml: no [vehicle.{name}]"))
        .clone()
}

/// `[vehicle.brick]`.
pub fn brick() -> NescBody {
    let t = vehicle("brick");
    NescBody {
        area: number(&t, "reference_area_ft2") * FT * FT,
        span: number(&t, "reference_span_ft") * FT,
        chord: number(&t, "reference_chord_ft") * FT,
    }
}

/// `[vehicle.brick]`'s damping (Clp, Cmq, Cnr), per radian.
pub fn brick_damping() -> [f64; 3] {
    let t = vehicle("brick");
    [number(&t, "clp"), number(&t, "cmq"), number(&t, "cnr")]
}

/// `[vehicle.cannonball]`: its area, and its drag coefficient.
pub fn cannonball() -> (NescBody, f64) {
    let t = vehicle("cannonball");
    let body = NescBody {
        area: number(&t, "reference_area_ft2") * FT * FT,
        span: 0.0,
        chord: 0.0,
    };
    (body, number(&t, "cd"))
}

/// Body-axis force (N) and moment (N·m) of `body` with drag coefficient
/// `cd` and damping `[clp, cmq, cnr]` at the air data `x`.
pub fn force_moment(body: &NescBody, cd: f64, damping: [f64; 3], x: &[f64; 9]) -> [f64; 6] {
    let (u, v, w) = (x[0], x[1], x[2]);
    let (p, q, r, density) = (x[3], x[4], x[5], x[7]);
    let speed = (u * u + v * v + w * w).sqrt();
    let qbar_s = 0.5 * density * speed * speed * body.area;
    let [clp, cmq, cnr] = damping;
    let (b, c) = (body.span, body.chord);
    [
        -qbar_s * cd * u / speed,
        -qbar_s * cd * v / speed,
        -qbar_s * cd * w / speed,
        qbar_s * b * clp * p * b / (2.0 * speed),
        qbar_s * c * cmq * q * c / (2.0 * speed),
        qbar_s * b * cnr * r * b / (2.0 * speed),
    ]
}
