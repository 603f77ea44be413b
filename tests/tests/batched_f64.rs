//! The batched kernels against the scalar ones in f64 × 4 lanes
//! (tests/tests/batched/mod.rs).

mod batched;

#[test]
fn every_lane_is_the_scalar_kernel_f64() {
    let (mixed, checked) = batched::every_kernel::<f64, 4>();
    batched::assert_coverage(&checked);
    assert!(
        mixed > 1_000,
        "only {mixed} batches mixed atmosphere layers"
    );
}
