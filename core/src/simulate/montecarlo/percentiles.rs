//! Percentiles of a set of values, by linear interpolation between the
//! closest ranks (Hyndman & Fan's definition 7, numpy's default): the
//! p-quantile of n sorted values x₀ ≤ … ≤ xₙ₋₁ is `x_k + f (x_{k+1} − x_k)`
//! with `h = (n − 1) p`, `k = ⌊h⌋`, `f = h − k`.

/// The `p`-quantiles (each in [0, 1]) of `values`, which are reordered;
/// NaN values are left out. `None` when no value is left.
pub fn quantiles<const P: usize>(values: &mut [f64], p: &[f64; P]) -> Option<[f64; P]> {
    // NaNs to the end, then only the rest is looked at.
    let mut finite = 0;
    for i in 0..values.len() {
        if !values[i].is_nan() {
            values.swap(i, finite);
            finite += 1;
        }
    }
    let values = &mut values[..finite];
    if values.is_empty() {
        return None;
    }
    let n = values.len();
    Some(p.map(|p| {
        let h = (n - 1) as f64 * p.clamp(0.0, 1.0);
        let k = (h.floor() as usize).min(n - 1);
        let (_, &mut low, above) = values.select_nth_unstable_by(k, f64::total_cmp);
        // The next order statistic is the smallest value above rank k.
        let high = above.iter().copied().fold(f64::INFINITY, f64::min);
        let fraction = h - k as f64;
        if fraction == 0.0 || above.is_empty() {
            low
        } else {
            low + fraction * (high - low)
        }
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_cases_by_hand() {
        assert_eq!(
            quantiles(&mut [3.0, 1.0, 2.0], &[0.0, 0.5, 1.0]),
            Some([1.0, 2.0, 3.0])
        );
        // h = 3 · 0.25 = 0.75 between 1 and 2.
        assert_eq!(quantiles(&mut [4.0, 1.0, 3.0, 2.0], &[0.25]), Some([1.75]));
        assert_eq!(quantiles(&mut [f64::NAN, 5.0], &[0.5]), Some([5.0]));
        assert_eq!(quantiles(&mut [f64::NAN], &[0.5]), None);
        assert_eq!(quantiles(&mut [], &[0.5]), None);
    }
}
