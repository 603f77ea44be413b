//! The generated rigid-body kernels against the hand-written reference
//! (`flightgen_tests::reference::rigid_body`), at random states far outside a
//! normal flight envelope: Ixz ≠ 0, rates up to 5 rad/s, |θ| up to 80°.
//!
//! Norm: entry by entry, `|kernel − reference| ≤ 1e-12 · max(1, |reference|)`
//! ([`compare::is_close`]). Both sides evaluate the same equations in double
//! precision, in different orders; they differ by a few roundings of the
//! largest term (≈ 1e-16 relative to terms of at most a few thousand here),
//! so 1e-12 leaves a wide margin for rounding and none for a wrong term.

use flightgen::generated::{
    rigid_body_full_tensor_fused::{self as full_tensor_fused, rigid_body_full_tensor_fused},
    rigid_body_full_tensor_xdot::rigid_body_full_tensor_xdot,
    rigid_body_fused::{self as fused, rigid_body_fused},
    rigid_body_xdot::rigid_body_xdot,
};
use flightgen::layout::STATE_NAMES;
use flightgen::rigid_body::{
    ForcesMoments, FullInertiaParams, RigidBodyParams, State, FULL_TENSOR_FUSED_DXDOT_DU,
    FULL_TENSOR_FUSED_DXDOT_DX, FUSED_DXDOT_DU, FUSED_DXDOT_DX,
};
use flightgen::sparse::scatter_ccs;
use flightgen_tests::compare::{assert_close, vector_label};
use flightgen_tests::finite_difference;
use flightgen_tests::reference::rigid_body as reference;
use flightgen_tests::sample::Sampler;
use nalgebra::SMatrix;

/// Random cases per test.
const CASES: usize = 2000;
/// See the module documentation.
const TOLERANCE: f64 = 1e-12;

fn sampler(seed: u64) -> Sampler<impl FnMut() -> f64> {
    let mut rng = fastrand::Rng::with_seed(seed);
    Sampler::new(move || rng.f64())
}

fn largest_moment_of_inertia(ix: f64, iy: f64, iz: f64) -> f64 {
    ix.max(iy).max(iz)
}

fn symmetric_kernel(x: &[f64; 12], u: &[f64; 6], p: &[f64; 6]) -> [f64; 12] {
    let mut xdot = [0.0; 12];
    rigid_body_xdot(x, u, p, &mut xdot);
    xdot
}

fn full_tensor_kernel(x: &[f64; 12], u: &[f64; 6], p: &[f64; 8]) -> [f64; 12] {
    let mut xdot = [0.0; 12];
    rigid_body_full_tensor_xdot(x, u, p, &mut xdot);
    xdot
}

#[test]
fn symmetric_kernel_matches_reference_at_random_states() {
    let mut sample = sampler(0x5eed_0001);
    let (mut coupled, mut steep, mut fast) = (0, 0, 0);
    for case in 0..CASES {
        let p = sample.symmetric_params();
        let x = sample.state();
        let u = sample.input(p[0], p[1], largest_moment_of_inertia(p[2], p[3], p[4]));
        assert_close(
            &format!("case {case}: rigid_body_xdot vs reference"),
            &symmetric_kernel(&x, &u, &p),
            &reference::state_derivative(&x, &u, &p),
            TOLERANCE,
            vector_label(&STATE_NAMES),
        );
        coupled += usize::from(p[5].abs() > 1e-3 * p[2].min(p[4]));
        steep += usize::from(x[7].abs() > 78f64.to_radians());
        fast += usize::from(x[3..6].iter().any(|rate| rate.abs() > 4.0));
    }
    // The sample must reach the cases the test is about.
    assert!(
        coupled > CASES * 9 / 10,
        "only {coupled} cases with a sizeable Ixz"
    );
    assert!(steep > CASES / 4, "only {steep} cases with |θ| > 78°");
    assert!(
        fast > CASES / 4,
        "only {fast} cases with a rate above 4 rad/s"
    );
}

#[test]
fn full_tensor_kernel_without_xy_yz_products_matches_symmetric_kernel() {
    let mut sample = sampler(0x5eed_0002);
    for case in 0..CASES {
        let p = sample.symmetric_params();
        let [m, g, ix, iy, iz, ixz] = p;
        let x = sample.state();
        let u = sample.input(m, g, largest_moment_of_inertia(ix, iy, iz));
        assert_close(
            &format!("case {case}: rigid_body_full_tensor_xdot (Ixy = Iyz = 0) vs rigid_body_xdot"),
            &full_tensor_kernel(&x, &u, &[m, g, ix, iy, iz, 0.0, 0.0, ixz]),
            &symmetric_kernel(&x, &u, &p),
            TOLERANCE,
            vector_label(&STATE_NAMES),
        );
    }
}

#[test]
fn full_tensor_kernel_matches_full_tensor_reference() {
    let mut sample = sampler(0x5eed_0003);
    for case in 0..CASES {
        let p = sample.full_tensor_params();
        let [m, g, ix, iy, iz, ixy, iyz, _] = p;
        // The products must really be there, or this repeats the test above.
        assert!(ixy.abs() > 0.0 && iyz.abs() > 0.0, "case {case}: {p:?}");
        let x = sample.state();
        let u = sample.input(m, g, largest_moment_of_inertia(ix, iy, iz));
        assert_close(
            &format!("case {case}: rigid_body_full_tensor_xdot vs reference"),
            &full_tensor_kernel(&x, &u, &p),
            &reference::state_derivative_full_tensor(&x, &u, &p),
            TOLERANCE,
            vector_label(&STATE_NAMES),
        );
    }
}

/// The f32 instantiation of the kernel against the f64 one, both at the same
/// (f32-rounded) arguments, so that only the arithmetic differs.
///
/// Norm: `|ẋ_f32 − ẋ_f64| ≤ 64 ε_f32 · s_i` with
/// `s_i = |ẋ_i| + Σ_j |∂ẋ_i/∂z_j| |z_j|` over every argument z = (x, u, p):
/// the first-order effect of perturbing every argument by one unit of
/// relative error, which is what an f32 evaluation amounts to. 64 ε_f32
/// ≈ 7.6e-6 allows for the few dozen roundings on the longest path. The
/// sensitivities come from central differences of the reference; they only
/// set a scale, so their own accuracy does not matter.
#[test]
fn f32_kernel_agrees_with_f64_kernel_to_single_precision() {
    const SINGLE_TOLERANCE: f64 = 64.0 * f32::EPSILON as f64;
    let mut sample = sampler(0x5eed_0004);
    for case in 0..CASES {
        let p = sample.symmetric_params();
        let mut x = sample.state();
        // Unwrapped headings would inflate the navigation rows' scale.
        x[8] = x[8].sin().atan2(x[8].cos());
        let u = sample.input(p[0], p[1], largest_moment_of_inertia(p[2], p[3], p[4]));
        let (x32, u32, p32) = (
            x.map(|v| v as f32),
            u.map(|v| v as f32),
            p.map(|v| v as f32),
        );
        let (x, u, p) = (x32.map(f64::from), u32.map(f64::from), p32.map(f64::from));

        let mut xdot32 = [0.0f32; 12];
        rigid_body_xdot(&x32, &u32, &p32, &mut xdot32);
        let xdot = symmetric_kernel(&x, &u, &p);

        let mut arguments = [0.0; 24];
        arguments[..12].copy_from_slice(&x);
        arguments[12..18].copy_from_slice(&u);
        arguments[18..].copy_from_slice(&p);
        let split = |z: &[f64; 24]| {
            let (x, rest) = z.split_at(12);
            let (u, p) = rest.split_at(6);
            reference::state_derivative(
                x.try_into().expect("12"),
                u.try_into().expect("6"),
                p.try_into().expect("6"),
            )
        };
        let sensitivities = finite_difference::jacobian(split, &arguments, &[1.0; 24]);
        for i in 0..12 {
            let scale = xdot[i].abs()
                + (0..24)
                    .map(|j| (sensitivities[j * 12 + i] * arguments[j]).abs())
                    .sum::<f64>();
            let error = (f64::from(xdot32[i]) - xdot[i]).abs();
            assert!(
                error <= SINGLE_TOLERANCE * scale,
                "case {case}: {}: f32 {} vs f64 {}, error {error:e} > {SINGLE_TOLERANCE:e} · {scale:e}",
                STATE_NAMES[i],
                xdot32[i],
                xdot[i]
            );
        }
    }
}

#[test]
fn typed_layer_returns_exactly_what_the_kernels_compute() {
    let mut sample = sampler(0x5eed_0005);
    for _ in 0..100 {
        let p = sample.symmetric_params();
        let x = sample.state();
        let u = sample.input(p[0], p[1], largest_moment_of_inertia(p[2], p[3], p[4]));
        let params = RigidBodyParams::from_array(p).expect("a point cloud is a physical body");
        let (state, forces) = (State::from(x), ForcesMoments::from(u));

        let xdot = params.state_derivative(&state, &forces);
        assert_eq!(xdot.to_array(), symmetric_kernel(&x, &u, &p));

        let mut raw_xdot = [0.0; 12];
        let mut raw_dx = [0.0; fused::DXDOT_DX_NNZ];
        let mut raw_du = [0.0; fused::DXDOT_DU_NNZ];
        rigid_body_fused(&x, &u, &p, &mut raw_xdot, &mut raw_dx, &mut raw_du);
        let jacobians = params.jacobians(&state, &forces);
        assert_eq!(jacobians.state_derivative.to_array(), raw_xdot);
        let mut dense_dx = SMatrix::<f64, 12, 12>::zeros();
        let mut dense_du = SMatrix::<f64, 12, 6>::zeros();
        scatter_ccs(&FUSED_DXDOT_DX, &raw_dx, &mut dense_dx);
        scatter_ccs(&FUSED_DXDOT_DU, &raw_du, &mut dense_du);
        assert_eq!(jacobians.dxdot_dx, dense_dx);
        assert_eq!(jacobians.dxdot_du, dense_du);

        let p8 = sample.full_tensor_params();
        let full = FullInertiaParams::from_array(p8).expect("a point cloud is a physical body");
        let xdot = full.state_derivative(&state, &forces);
        assert_eq!(xdot.to_array(), full_tensor_kernel(&x, &u, &p8));
        let mut raw_dx = [0.0; full_tensor_fused::DXDOT_DX_NNZ];
        let mut raw_du = [0.0; full_tensor_fused::DXDOT_DU_NNZ];
        rigid_body_full_tensor_fused(&x, &u, &p8, &mut raw_xdot, &mut raw_dx, &mut raw_du);
        let jacobians = full.jacobians(&state, &forces);
        assert_eq!(jacobians.state_derivative.to_array(), raw_xdot);
        scatter_ccs(&FULL_TENSOR_FUSED_DXDOT_DX, &raw_dx, &mut dense_dx);
        scatter_ccs(&FULL_TENSOR_FUSED_DXDOT_DU, &raw_du, &mut dense_du);
        assert_eq!(jacobians.dxdot_dx, dense_dx);
        assert_eq!(jacobians.dxdot_du, dense_du);
    }
}
