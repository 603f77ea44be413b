//! A small timing harness: implementations run interleaved, round after round,
//! on the same inputs; each figure is the median over rounds of the time per
//! call. No statistics crate, no timed unit tests.

use std::time::Instant;

/// One implementation under test: runs `calls` calls (over its inputs, in
/// turn) and returns nothing; results go through `black_box`.
pub struct Candidate<'a> {
    pub label: &'static str,
    pub run: Box<dyn FnMut(usize) + 'a>,
}

/// Settings for one measurement.
#[derive(Clone, Copy, Debug)]
pub struct Plan {
    /// Rounds; the figure is the median over them.
    pub rounds: usize,
    /// Target wall time of one candidate in one round.
    pub round_ns: f64,
}

impl Plan {
    pub fn new(quick: bool) -> Self {
        if quick {
            Plan {
                rounds: 5,
                round_ns: 2e6,
            }
        } else {
            Plan {
                rounds: 21,
                round_ns: 2e7,
            }
        }
    }
}

/// Times every candidate, interleaved: in each round every candidate runs
/// once, in a rotating order. Returns the median ns per call of each.
pub fn measure(plan: Plan, candidates: &mut [Candidate<'_>]) -> Vec<f64> {
    // Calibrate the number of calls per round on a short warm run.
    let calls: Vec<usize> = candidates
        .iter_mut()
        .map(|candidate| {
            (candidate.run)(1000);
            let mut n = 64usize;
            loop {
                let start = Instant::now();
                (candidate.run)(n);
                let elapsed = start.elapsed().as_nanos() as f64;
                if elapsed > plan.round_ns / 10.0 || n > 1 << 30 {
                    let per_call = elapsed / n as f64;
                    break ((plan.round_ns / per_call) as usize).max(1);
                }
                n *= 4;
            }
        })
        .collect();
    let mut samples = vec![Vec::with_capacity(plan.rounds); candidates.len()];
    for round in 0..plan.rounds {
        for k in 0..candidates.len() {
            let index = (k + round) % candidates.len();
            let start = Instant::now();
            (candidates[index].run)(calls[index]);
            let elapsed = start.elapsed().as_nanos() as f64;
            samples[index].push(elapsed / calls[index] as f64);
        }
    }
    samples.into_iter().map(median).collect()
}

pub fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

/// Wall time of one call of `f`, median of `repeats`.
pub fn once<R>(repeats: usize, mut f: impl FnMut() -> R) -> (f64, R) {
    let mut last = None;
    let mut times = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let start = Instant::now();
        let result = f();
        times.push(start.elapsed().as_nanos() as f64);
        last = Some(result);
    }
    (median(times), last.expect("at least one repeat"))
}
