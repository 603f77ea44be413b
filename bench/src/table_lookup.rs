//! The table lookup: the F-16's DLDA(α, β), 12 × 7, value and both slopes,
//! at random points (inside the grid and beyond its edges, never on purpose
//! at a breakpoint). Three implementations side by side, interleaved: the
//! generated kernel `table_dlda`, a hand-written bilinear lookup of the same
//! table (the generated module's own `const` data), and CasADi's own C for
//! the same function (its `casadi_interpn` and Jacobian wrappers).

use crate::harness::{self, Candidate, Plan};
use crate::repeat::with_spread;
use flightgen::generated::table_dlda as k;
use serde_json::{json, Value};
use std::hint::black_box;
use std::time::Instant;

/// Random points per round.
const POINTS: usize = 4096;
/// Agreement required before timing: `|a − b| ≤ TOL·max(1, |b|)`. The
/// hand-written lookup rounds differently from CasADi's (lerps instead of
/// weighted corners, multiplication by 1/h instead of division by h).
const TOL: f64 = 1e-12;

/// A direct hand-written uniform-grid bilinear lookup with both slopes.
#[inline(always)]
fn hand_written(alpha: f64, beta: f64) -> [f64; 3] {
    use k::tables::dlda::{GRID_0 as A, GRID_1 as B, VALUES as V};
    const NA: usize = A.len();
    const NB: usize = B.len();
    let inv_ha = (NA - 1) as f64 / (A[NA - 1] - A[0]);
    let inv_hb = (NB - 1) as f64 / (B[NB - 1] - B[0]);
    let sa = (alpha - A[0]) * inv_ha;
    let sb = (beta - B[0]) * inv_hb;
    // `as usize` saturates (NaN → 0); the end cells extrapolate.
    let ia = (sa.floor().max(0.0) as usize).min(NA - 2);
    let ib = (sb.floor().max(0.0) as usize).min(NB - 2);
    let (fa, fb) = (sa - ia as f64, sb - ib as f64);
    let base = ia + NA * ib;
    let (v00, v10, v01, v11) = (V[base], V[base + 1], V[base + NA], V[base + NA + 1]);
    let (low_d, high_d) = (v10 - v00, v11 - v01);
    let low = v00 + fa * low_d;
    let high = v01 + fa * high_d;
    [
        low + fb * (high - low),
        (low_d + fb * (high_d - low_d)) * inv_ha,
        (high - low) * inv_hb,
    ]
}

fn points() -> Vec<[f64; 2]> {
    let mut rng = fastrand::Rng::with_seed(1_216);
    (0..POINTS)
        .map(|_| [-15.0 + 65.0 * rng.f64(), -35.0 + 70.0 * rng.f64()])
        .collect()
}

fn agree(label: &str, a: &[f64; 3], b: &[f64; 3], point: &[f64; 2]) {
    for (x, y) in a.iter().zip(b) {
        assert!(
            (x - y).abs() <= TOL * y.abs().max(1.0),
            "{label} disagrees with the generated lookup at {point:?}: {a:?} vs {b:?}"
        );
    }
}

/// Times the three lookups; the report's `table_lookup` entry.
pub fn time(plan: Plan) -> Value {
    let points = points();
    let generated = |p: &[f64; 2]| {
        let mut y = [0.0; 3];
        k::table_dlda(p, &mut y);
        y
    };
    for p in &points {
        agree(
            "the hand-written lookup",
            &hand_written(p[0], p[1]),
            &generated(p),
            p,
        );
    }
    let mut candidates = vec![
        Candidate {
            label: "generated",
            run: Box::new(|calls| {
                let mut sum = 0.0;
                for i in 0..calls {
                    let y = generated(black_box(&points[i % POINTS]));
                    sum += y[0] + y[1] + y[2];
                }
                black_box(sum);
            }),
        },
        Candidate {
            label: "hand_written",
            run: Box::new(|calls| {
                let mut sum = 0.0;
                for i in 0..calls {
                    let p = black_box(&points[i % POINTS]);
                    let y = hand_written(p[0], p[1]);
                    sum += y[0] + y[1] + y[2];
                }
                black_box(sum);
            }),
        },
    ];
    #[cfg(casadi_c)]
    {
        let function = crate::casadi_c::lookup("table_dlda").expect("CasADi C for table_dlda");
        let mut workspace = crate::casadi_c::Workspace::new();
        function.check(1, 1, &workspace);
        for p in &points {
            let mut y = [0.0; 3];
            function.call(&[&p[..]], &mut [&mut y[..]], &mut workspace);
            // CasADi's C is CasADi's arithmetic, as the generated lookup is.
            agree("CasADi's C", &y, &generated(p), p);
        }
        let points = &points;
        candidates.push(Candidate {
            label: "casadi_c",
            run: Box::new(move |calls| {
                let mut sum = 0.0;
                let mut y = [0.0; 3];
                for i in 0..calls {
                    let p = black_box(&points[i % POINTS]);
                    function.call(&[&p[..]], &mut [&mut y[..]], &mut workspace);
                    sum += y[0] + y[1] + y[2];
                }
                black_box(sum);
            }),
        });
    }
    let labels: Vec<&str> = candidates.iter().map(|c| c.label).collect();
    let ns = harness::measure(plan, &mut candidates);
    let figure = |label: &str| labels.iter().position(|l| *l == label).map(|i| ns[i]);
    let generated_ns = figure("generated").expect("timed");
    // The ratios: the median over many short rounds of the ratio within a
    // round, each round timing every candidate back to back on the same
    // points. On a shared machine a round is rarely disturbed for one
    // candidate only, so this is steadier than a ratio of medians.
    let (ratios, short_ns) = round_ratios(plan, &mut candidates);
    let position = |label: &str| labels.iter().position(|l| *l == label);
    let ratio = |label: &str| position(label).map(|i| ratios[i]);
    let short = |label: &str| position(label).map(|i| short_ns[i]);
    json!({
        "table": "dlda (F-16 DLDA(α, β), 12 × 7), value and both slopes",
        "points": POINTS,
        "ns": {
            "generated": generated_ns,
            "hand_written": figure("hand_written"),
            "casadi_c": figure("casadi_c"),
        },
        "ns_short_rounds": {
            "generated": short("generated"),
            "hand_written": short("hand_written"),
            "casadi_c": short("casadi_c"),
        },
        // Medians of per-round ratios (`round_ratios`).
        "generated_over_hand_written": ratio("hand_written"),
        "generated_over_casadi_c": ratio("casadi_c"),
    })
}

/// Short rounds: the median over rounds of (time of candidate 0) / (time of
/// candidate i), and the median ns per call of each.
fn round_ratios(plan: Plan, candidates: &mut [Candidate<'_>]) -> (Vec<f64>, Vec<f64>) {
    let rounds = if plan.rounds > 5 { 401 } else { 41 };
    let calls = 2 * POINTS;
    let mut ratios = vec![Vec::with_capacity(rounds); candidates.len()];
    let mut per_call = vec![Vec::with_capacity(rounds); candidates.len()];
    let mut times = vec![0.0; candidates.len()];
    for round in 0..rounds {
        for k in 0..candidates.len() {
            let index = (k + round) % candidates.len();
            let start = Instant::now();
            (candidates[index].run)(calls);
            times[index] = start.elapsed().as_nanos() as f64;
        }
        for (i, time) in times.iter().enumerate() {
            ratios[i].push(times[0] / time);
            per_call[i].push(time / calls as f64);
        }
    }
    (
        ratios.into_iter().map(harness::median).collect(),
        per_call.into_iter().map(harness::median).collect(),
    )
}

/// The lines `scripts/bench` prints for the lookup; `spread` mirrors `entry`.
pub fn print(entry: &Value, spread: &Value) {
    let ns = |group: &str, key: &str| {
        let text = with_spread(&entry[group][key], &spread[group][key], 1);
        if text == "n/a" {
            text
        } else {
            format!("{text} ns")
        }
    };
    let ratio = |key: &str| {
        let text = with_spread(&entry[key], &spread[key], 2);
        if text == "n/a" {
            text
        } else {
            format!("{text}×")
        }
    };
    println!();
    println!("Table lookup: {}", entry["table"].as_str().unwrap_or(""));
    println!(
        "  generated {}   hand-written {}   CasADi C {}",
        ns("ns", "generated"),
        ns("ns", "hand_written"),
        ns("ns", "casadi_c")
    );
    println!(
        "  short rounds: generated {}   hand-written {}   CasADi C {}",
        ns("ns_short_rounds", "generated"),
        ns("ns_short_rounds", "hand_written"),
        ns("ns_short_rounds", "casadi_c")
    );
    println!(
        "  generated / hand-written {} (target ≤ 1.2×)   generated / CasADi C {} (target ≤ 0.2×), medians of per-round ratios",
        ratio("generated_over_hand_written"),
        ratio("generated_over_casadi_c")
    );
}
