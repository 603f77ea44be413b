//! The batched kernels against the scalar ones, lane by lane.
//!
//! Each batched op computes the scalar op's bits in each lane (codegen/src/emit/batch.rs:
//! IEEE arithmetic and `sqrt` in vector registers, flightgen's own `atan2` and
//! `asin` the same code in both, the other functions per lane),
//! so each lane must equal the scalar kernel at that point bit for bit (any
//! NaN equals any NaN: packed and scalar instructions may propagate
//! different NaN payloads). Checked for every kernel, in f64 × 4 lanes and
//! f32 × 8 lanes, at 10,000 random points each, in both copies: `k_batch`
//! (on this machine's AVX registers, `F64x4` and `F32x8`, when it has AVX2)
//! and `k_batch_portable` (arrays, as on a CPU without). Lanes are drawn
//! independently, so a batch mixes atmosphere layers (every aircraft kernel
//! has their branches; the test asserts such mixed batches occur), table
//! cells and the regions beyond both table edges; one batch in five has a
//! NaN in one input of one lane, and the other lanes must still equal their
//! scalar values.

use core::array::from_fn;

use flightgen::aircraft::Aircraft;
use flightgen::generated as g;
use flightgen::layout::AIRCRAFT_PARAM_LEN;
use flightgen_tests::repo_root;
use flightgen_tests::sample::{aircraft_point, perturbed_aircraft};

/// Points per kernel and float type.
const POINTS: usize = 10_000;

/// Every input of one point, in argument order.
type Point = Vec<Vec<f64>>;

fn b747() -> [f64; AIRCRAFT_PARAM_LEN] {
    Aircraft::load(repo_root().join("core/aircraft/b747.toml"))
        .expect("b747.toml loads")
        .params()
}

/// An aircraft (x, u, p): anywhere in the envelope, every atmosphere layer.
fn aircraft(rng: &mut fastrand::Rng, base: &[f64; AIRCRAFT_PARAM_LEN]) -> Point {
    let (x, u) = aircraft_point(rng);
    vec![
        x.to_vec(),
        u.to_vec(),
        perturbed_aircraft(rng, base).to_vec(),
    ]
}

/// A trim (z, c, p): α, δe, δT and V, h (−500 m … 30 km), γ.
fn trim(rng: &mut fastrand::Rng, base: &[f64; AIRCRAFT_PARAM_LEN]) -> Point {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let z = vec![range(-0.2, 0.4), range(-0.4, 0.4), range(0.0, 1.0)];
    let c = vec![
        range(60.0, 320.0),
        range(-500.0, 30_000.0),
        range(-0.2, 0.2),
    ];
    vec![z, c, perturbed_aircraft(rng, base).to_vec()]
}

/// Any other kernel: each input nonzero spread over a few orders of
/// magnitude and both signs, or, one time in four, a small integer (table
/// breakpoints are often integers: points exactly on a breakpoint). Values
/// are not physical; the property checked does not need them to be.
fn generic(rng: &mut fastrand::Rng, sizes: &[usize]) -> Point {
    sizes
        .iter()
        .map(|&n| {
            (0..n)
                .map(|_| {
                    if rng.u8(0..4) == 0 {
                        f64::from(rng.i32(-40..=60))
                    } else {
                        (rng.f64() * 2.0 - 1.0) * 10f64.powf(rng.f64() * 7.0 - 3.0)
                    }
                })
                .collect()
        })
        .collect()
}

/// Whether a scalar and a lane agree: the same bits, or both NaN.
fn same<T: flightgen::Real>(lane: T, scalar: T) -> bool {
    (lane.is_nan() && scalar.is_nan())
        || lane.to_f64() == scalar.to_f64() && lane.is_sign_negative() == scalar.is_sign_negative()
}

/// The layer of the standard atmosphere at geopotential-ish height `h` (m).
fn layer(h: f64) -> u8 {
    if h < 11_000.0 {
        0
    } else if h < 20_000.0 {
        1
    } else {
        2
    }
}

/// Checks `$kernel_batch::<$t, $n>` against `$kernel::<$t>` at [`POINTS`]
/// points from `$sample`; returns the number of batches whose lanes took
/// different atmosphere layers (per `$layer_of`, a function of a point).
macro_rules! check {
    ($t:ty, $n:literal, $kernel:ident, $batch:ident, $portable:ident, $sample:expr, $layer_of:expr,
     ($($input:ident),+), ($($output:ident),+)) => {{
        use g::$kernel as k;
        let mut rng = fastrand::Rng::with_seed(0xBA7C4 ^ stringify!($kernel).len() as u64);
        let sample = $sample;
        let layer_of = $layer_of;
        let mut mixed = 0;
        for batch in 0..POINTS / $n {
            let mut points: [Point; $n] = from_fn(|_| sample(&mut rng));
            let layers: Vec<Option<u8>> = points.iter().map(|p| layer_of(p)).collect();
            if layers[0].is_some() && layers.iter().any(|l| *l != layers[0]) {
                mixed += 1;
            }
            if batch % 5 == 4 {
                let lane = rng.usize(0..$n);
                let arg = rng.usize(0..points[lane].len());
                if !points[lane][arg].is_empty() {
                    let nz = rng.usize(0..points[lane][arg].len());
                    points[lane][arg][nz] = f64::NAN;
                }
            }
            let mut arg = 0;
            $(
                let a = arg;
                let $input: [[$t; $n]; _] =
                    from_fn(|i| from_fn(|lane| points[lane][a][i] as $t));
                arg += 1;
            )+
            let _ = arg;
            $(let mut $output: [[$t; $n]; _] = from_fn(|_| [0.0; $n]);)+
            k::$batch($(&$input),+, $(&mut $output),+);
            let batched: Vec<Vec<[$t; $n]>> = vec![$($output.to_vec()),+];
            k::$portable($(&$input),+, $(&mut $output),+);
            let portable: Vec<Vec<[$t; $n]>> = vec![$($output.to_vec()),+];
            for lane in 0..$n {
                $(let $input: [$t; _] = from_fn(|i| $input[i][lane]);)+
                $(let mut $output: [$t; _] = from_fn(|_| 0.0);)+
                k::$kernel($(&$input),+, $(&mut $output),+);
                let scalar: Vec<Vec<$t>> = vec![$($output.to_vec()),+];
                for (o, ((lanes, portable), values)) in batched.iter().zip(&portable).zip(&scalar).enumerate() {
                    for (i, ((lanes, portable), &value)) in lanes.iter().zip(portable).zip(values).enumerate() {
                        assert!(
                            same(lanes[lane], portable[lane]),
                            "{} ({}×{}): output {o}[{i}] lane {lane}: dispatched {:e}, portable {:e}, point {:?}",
                            stringify!($kernel), stringify!($t), $n, lanes[lane], portable[lane], points[lane]
                        );
                        assert!(
                            same(lanes[lane], value),
                            "{} ({}×{}): output {o}[{i}] lane {lane}: batched {:e}, scalar {:e}, point {:?}",
                            stringify!($kernel), stringify!($t), $n, lanes[lane], value, points[lane]
                        );
                    }
                }
            }
        }
        mixed
    }};
}

/// The kernels checked at [`generic`] points, each with its inputs' sizes.
macro_rules! generic_kernels {
    ($t:ty, $n:literal, $none:ident; $($kernel:ident, $batch:ident, $portable:ident, ($($input:ident: $size:ident),+), ($($output:ident),+);)+) => {
        $(
            {
                use g::$kernel as k;
                let sizes = [$(k::$size),+];
                check!($t, $n, $kernel, $batch, $portable, |rng: &mut fastrand::Rng| generic(rng, &sizes),
                    $none, ($($input),+), ($($output),+));
            }
        )+
    };
}

/// Every kernel in one float type and lane count; returns the number of
/// batches of aircraft kernels that mixed atmosphere layers.
macro_rules! every_kernel {
    ($t:ty, $n:literal) => {{
        let base = b747();
        let air = |rng: &mut fastrand::Rng| aircraft(rng, &base);
        let altitude = |p: &Point| Some(layer(-p[0][11]));
        let none = |_: &Point| None;
        let mut mixed = 0;
        mixed += check!($t, $n, aircraft_xdot, aircraft_xdot_batch, aircraft_xdot_batch_portable, air, altitude, (x, u, p), (xdot));
        mixed += check!($t, $n, aircraft_dxdot_dx, aircraft_dxdot_dx_batch, aircraft_dxdot_dx_batch_portable, air, altitude, (x, u, p), (dxdot_dx));
        mixed += check!($t, $n, aircraft_dxdot_du, aircraft_dxdot_du_batch, aircraft_dxdot_du_batch_portable, air, altitude, (x, u, p), (dxdot_du));
        mixed += check!($t, $n, aircraft_fused, aircraft_fused_batch, aircraft_fused_batch_portable, air, altitude, (x, u, p), (xdot, dxdot_dx, dxdot_du));
        mixed += check!($t, $n, aircraft_air_data, aircraft_air_data_batch, aircraft_air_data_batch_portable, air, altitude, (x, u, p), (y));
        mixed += check!($t, $n, aircraft_trim, aircraft_trim_batch, aircraft_trim_batch_portable,
            |rng: &mut fastrand::Rng| trim(rng, &base), |p: &Point| Some(layer(p[1][1])),
            (z, c, p), (r, dr_dz));
        generic_kernels! { $t, $n, none;
            rigid_body_xdot, rigid_body_xdot_batch, rigid_body_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            rigid_body_dxdot_dx, rigid_body_dxdot_dx_batch, rigid_body_dxdot_dx_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (dxdot_dx);
            rigid_body_dxdot_du, rigid_body_dxdot_du_batch, rigid_body_dxdot_du_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (dxdot_du);
            rigid_body_fused, rigid_body_fused_batch, rigid_body_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            rigid_body_full_tensor_xdot, rigid_body_full_tensor_xdot_batch, rigid_body_full_tensor_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            rigid_body_full_tensor_fused, rigid_body_full_tensor_fused_batch, rigid_body_full_tensor_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            earth_sphere_xdot, earth_sphere_xdot_batch, earth_sphere_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            earth_sphere_fused, earth_sphere_fused_batch, earth_sphere_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            earth_rotating_sphere_xdot, earth_rotating_sphere_xdot_batch, earth_rotating_sphere_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            earth_rotating_sphere_fused, earth_rotating_sphere_fused_batch, earth_rotating_sphere_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            earth_wgs84_xdot, earth_wgs84_xdot_batch, earth_wgs84_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            earth_wgs84_fused, earth_wgs84_fused_batch, earth_wgs84_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            earth_sphere_outputs, earth_sphere_outputs_batch, earth_sphere_outputs_batch_portable, (x: X_NNZ, w: W_NNZ), (y);
            earth_rotating_sphere_outputs, earth_rotating_sphere_outputs_batch, earth_rotating_sphere_outputs_batch_portable, (x: X_NNZ, w: W_NNZ), (y);
            earth_wgs84_outputs, earth_wgs84_outputs_batch, earth_wgs84_outputs_batch_portable, (x: X_NNZ, w: W_NNZ), (y);
            earth_sphere_state_from_geodetic, earth_sphere_state_from_geodetic_batch, earth_sphere_state_from_geodetic_batch_portable, (g: G_NNZ), (x);
            earth_wgs84_state_from_geodetic, earth_wgs84_state_from_geodetic_batch, earth_wgs84_state_from_geodetic_batch_portable, (g: G_NNZ), (x);
            f16_xdot, f16_xdot_batch, f16_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            f16_dxdot_dx, f16_dxdot_dx_batch, f16_dxdot_dx_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (dxdot_dx);
            f16_dxdot_du, f16_dxdot_du_batch, f16_dxdot_du_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (dxdot_du);
            f16_fused, f16_fused_batch, f16_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            f16_air_data, f16_air_data_batch, f16_air_data_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (y);
            nesc_f16_xdot, nesc_f16_xdot_batch, nesc_f16_xdot_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot);
            nesc_f16_dxdot_dx, nesc_f16_dxdot_dx_batch, nesc_f16_dxdot_dx_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (dxdot_dx);
            nesc_f16_dxdot_du, nesc_f16_dxdot_du_batch, nesc_f16_dxdot_du_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (dxdot_du);
            nesc_f16_fused, nesc_f16_fused_batch, nesc_f16_fused_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (xdot, dxdot_dx, dxdot_du);
            nesc_f16_force_moment, nesc_f16_force_moment_batch, nesc_f16_force_moment_batch_portable, (x: X_NNZ, u: U_NNZ, p: P_NNZ), (y);
            aircraft_trim_steady, aircraft_trim_steady_batch, aircraft_trim_steady_batch_portable, (z: Z_NNZ, c: C_NNZ, p: P_NNZ), (r, dr_dz, x_trim);
            f16_trim_steady, f16_trim_steady_batch, f16_trim_steady_batch_portable, (z: Z_NNZ, c: C_NNZ, p: P_NNZ), (r, dr_dz, x_trim);
            nesc_f16_trim_steady, nesc_f16_trim_steady_batch, nesc_f16_trim_steady_batch_portable, (z: Z_NNZ, c: C_NNZ, p: P_NNZ), (r, dr_dz, x_trim);
            nesc_f16_wgs84_trim, nesc_f16_wgs84_trim_batch, nesc_f16_wgs84_trim_batch_portable, (z: Z_NNZ, c: C_NNZ, p: P_NNZ), (r, dr_dz, x_trim);
            table_cz0, table_cz0_batch, table_cz0_batch_portable, (x: X_NNZ), (y);
            table_dlda, table_dlda_batch, table_dlda_batch_portable, (x: X_NNZ), (y);
            table_cl, table_cl_batch, table_cl_batch_portable, (x: X_NNZ), (y);
            table_temperature, table_temperature_batch, table_temperature_batch_portable, (x: X_NNZ), (y);
            table_thrust, table_thrust_batch, table_thrust_batch_portable, (x: X_NNZ), (y);
            table_example, table_example_batch, table_example_batch_portable, (x: X_NNZ), (y);
            table_example_jacobian, table_example_jacobian_batch, table_example_jacobian_batch_portable, (x: X_NNZ), (dy_dx);
            table_example_gradient, table_example_gradient_batch, table_example_gradient_batch_portable, (x: X_NNZ), (dcroll_dx);
        }
        mixed
    }};
}

#[test]
fn every_lane_is_the_scalar_kernel_f64() {
    let mixed = every_kernel!(f64, 4);
    assert!(
        mixed > 1_000,
        "only {mixed} batches mixed atmosphere layers"
    );
}

#[test]
fn every_lane_is_the_scalar_kernel_f32() {
    let mixed = every_kernel!(f32, 8);
    assert!(
        mixed > 1_000,
        "only {mixed} batches mixed atmosphere layers"
    );
}
