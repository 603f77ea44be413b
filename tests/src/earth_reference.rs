//! Hand-written reference of the round-Earth models (derive/flightgen_derive/earth.py,
//! docs/conventions.md "Round Earths"), written from the equations, not from
//! the derivation, and in different forms wherever there is a choice:
//!
//! - geodetic latitude by fixed-point iteration φ ← atan2(z + e² N(φ) sin φ, ρ)
//!   run to convergence (each pass gains a factor ≈ e² = 0.0067, so 16 passes are
//!   beyond double precision), where the kernels use Vermeille's closed form;
//! - J2 gravitation as −μ/r² [(1 + c (1 − 5 s²)) r̂ + 2 c s ẑ], c = 3/2 J2 (a/r)²,
//!   s = z/r, where the kernels scale each component;
//! - ω̇ by the adjugate inverse of the inertia tensor, where the kernels eliminate
//!   q̇ first;
//! - Euler angles by asin of −c₁₃, where the kernels use atan2 (the test keeps
//!   |θ| below 89°).
//!
//! State x (13): ECEF position (m), Earth-relative velocity in ECEF axes (m/s),
//! q_BE scalar first, inertial body rates (rad/s). Parameters p (7): m (kg),
//! Ix, Iy, Iz, Ixy, Iyz, Ixz (kg·m²). Input u (6): body-axis force (N) and moment
//! (N·m), gravitation excluded.

use crate::reference::atmosphere::standard_atmosphere;

/// A planet: an ellipsoid of revolution (a sphere when f = 0) rotating about z.
#[derive(Clone, Copy, Debug)]
pub struct Planet {
    /// Equatorial radius a, m.
    pub equatorial_radius_m: f64,
    /// Flattening f.
    pub flattening: f64,
    /// ω_E, rad/s.
    pub rotation_rate_rad_s: f64,
    /// GM, m³/s².
    pub gravitational_parameter_m3_s2: f64,
    /// J2 (0: 1/R² gravitation).
    pub j2: f64,
}

/// WGS-84 (NIMA TR8350.2, Tables 3.1 and 3.3: J2 = −√5 C̄₂,₀).
pub const WGS84: Planet = Planet {
    equatorial_radius_m: 6_378_137.0,
    flattening: 1.0 / 298.257_223_563,
    rotation_rate_rad_s: 7.292_115e-5,
    gravitational_parameter_m3_s2: 3.986_004_418e14,
    j2: 2.236_067_977_499_79 * 0.484_166_774_985e-3,
};

/// The NESC cases' sphere: WGS-84 authalic radius, WGS-84 GM, not rotating.
pub const SPHERE: Planet = Planet {
    equatorial_radius_m: 6_371_007.180_9,
    flattening: 0.0,
    rotation_rate_rad_s: 0.0,
    gravitational_parameter_m3_s2: 3.986_004_418e14,
    j2: 0.0,
};

/// [`SPHERE`] rotating at the WGS-84 rate.
pub const ROTATING_SPHERE: Planet = Planet {
    rotation_rate_rad_s: 7.292_115e-5,
    ..SPHERE
};

/// Rate (1/s) of the norm-keeping term of the quaternion kinematics.
pub const QUATERNION_NORM_GAIN: f64 = 1.0;

/// A vector.
pub type V3 = [f64; 3];
/// A 3×3 matrix, row-major.
pub type M3 = [[f64; 3]; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn mul(m: &M3, v: V3) -> V3 {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}

/// mᵀ.
pub fn transpose(m: &M3) -> M3 {
    [
        [m[0][0], m[1][0], m[2][0]],
        [m[0][1], m[1][1], m[2][1]],
        [m[0][2], m[1][2], m[2][2]],
    ]
}

fn matmul(a: &M3, b: &M3) -> M3 {
    let bt = transpose(b);
    [
        [dot(a[0], bt[0]), dot(a[0], bt[1]), dot(a[0], bt[2])],
        [dot(a[1], bt[0]), dot(a[1], bt[1]), dot(a[1], bt[2])],
        [dot(a[2], bt[0]), dot(a[2], bt[1]), dot(a[2], bt[2])],
    ]
}

fn scale(v: V3, s: f64) -> V3 {
    [v[0] * s, v[1] * s, v[2] * s]
}

fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn norm(v: V3) -> f64 {
    dot(v, v).sqrt()
}

/// C_EB (body → ECEF) of the unit quaternion q/|q|: the rotation matrix of the
/// quaternion, written with the unit-norm identities (1 − 2(…)) after
/// normalising, where the kernels use the homogeneous form over |q|².
pub fn ecef_from_body(q: &[f64; 4]) -> M3 {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    let [w, x, y, z] = q.map(|c| c / n);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

/// C_NE (ECEF → north-east-down) at geodetic latitude and longitude, rad.
pub fn ned_from_ecef(lat: f64, lon: f64) -> M3 {
    let (sl, cl) = lat.sin_cos();
    let (so, co) = lon.sin_cos();
    [
        [-sl * co, -sl * so, cl],
        [-so, co, 0.0],
        [-cl * co, -cl * so, -sl],
    ]
}

/// Gravitational acceleration (no centrifugal term), ECEF, m/s².
pub fn gravitation(planet: &Planet, r: V3) -> V3 {
    let distance = norm(r);
    let radial = scale(r, 1.0 / distance);
    let mu_r2 = planet.gravitational_parameter_m3_s2 / (distance * distance);
    let c = 1.5 * planet.j2 * (planet.equatorial_radius_m / distance).powi(2);
    let s = r[2] / distance;
    let along_r = scale(radial, -mu_r2 * (1.0 + c * (1.0 - 5.0 * s * s)));
    add(along_r, [0.0, 0.0, -mu_r2 * 2.0 * c * s])
}

/// ECEF position, m, of geodetic latitude, longitude (rad) and altitude (m).
pub fn ecef_from_geodetic(planet: &Planet, lat: f64, lon: f64, h: f64) -> V3 {
    let e2 = planet.flattening * (2.0 - planet.flattening);
    let n = planet.equatorial_radius_m / (1.0 - e2 * lat.sin().powi(2)).sqrt();
    [
        (n + h) * lat.cos() * lon.cos(),
        (n + h) * lat.cos() * lon.sin(),
        (n * (1.0 - e2) + h) * lat.sin(),
    ]
}

/// Geodetic latitude, longitude (rad) and altitude (m) of an ECEF point.
pub fn geodetic_from_ecef(planet: &Planet, r: V3) -> (f64, f64, f64) {
    let a = planet.equatorial_radius_m;
    let e2 = planet.flattening * (2.0 - planet.flattening);
    let rho = r[0].hypot(r[1]);
    let mut lat = r[2].atan2(rho);
    for _ in 0..16 {
        let n = a / (1.0 - e2 * lat.sin().powi(2)).sqrt();
        lat = (r[2] + e2 * n * lat.sin()).atan2(rho);
    }
    // h along the normal: ρ cos φ + z sin φ − a √(1 − e² sin² φ).
    let h = rho * lat.cos() + r[2] * lat.sin() - a * (1.0 - e2 * lat.sin().powi(2)).sqrt();
    (lat, r[1].atan2(r[0]), h)
}

fn inertia_matrix(p: &[f64; 7]) -> M3 {
    let [_, ix, iy, iz, ixy, iyz, ixz] = *p;
    [[ix, -ixy, -ixz], [-ixy, iy, -iyz], [-ixz, -iyz, iz]]
}

fn inverse(m: &M3) -> M3 {
    let cofactor = |r: usize, c: usize| {
        let (r1, r2) = ((r + 1) % 3, (r + 2) % 3);
        let (c1, c2) = ((c + 1) % 3, (c + 2) % 3);
        m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]
    };
    let det = m[0][0] * cofactor(0, 0) + m[0][1] * cofactor(0, 1) + m[0][2] * cofactor(0, 2);
    // The inverse is the transposed cofactor matrix over the determinant.
    let mut out = [[0.0; 3]; 3];
    for (r, row) in out.iter_mut().enumerate() {
        for (c, value) in row.iter_mut().enumerate() {
            *value = cofactor(c, r) / det;
        }
    }
    out
}

/// ω_BE = ω_BI − C_BE ω_E, body axes.
pub fn earth_relative_rate(planet: &Planet, x: &[f64; 13]) -> V3 {
    let c_be = transpose(&ecef_from_body(&[x[6], x[7], x[8], x[9]]));
    sub(
        [x[10], x[11], x[12]],
        mul(&c_be, [0.0, 0.0, planet.rotation_rate_rad_s]),
    )
}

/// ẋ of the 13-state round-Earth equations.
pub fn state_derivative(planet: &Planet, x: &[f64; 13], u: &[f64; 6], p: &[f64; 7]) -> [f64; 13] {
    let r = [x[0], x[1], x[2]];
    let v = [x[3], x[4], x[5]];
    let q = [x[6], x[7], x[8], x[9]];
    let omega = [x[10], x[11], x[12]];
    let earth = [0.0, 0.0, planet.rotation_rate_rad_s];
    let c_eb = ecef_from_body(&q);
    let specific_force = scale(mul(&c_eb, [u[0], u[1], u[2]]), 1.0 / p[0]);
    let coriolis = scale(cross(earth, v), 2.0);
    let centrifugal = cross(earth, cross(earth, r));
    let v_dot = sub(
        sub(add(specific_force, gravitation(planet, r)), coriolis),
        centrifugal,
    );
    // q̇ = ½ q ⊗ (0, ω_BE) + ½ k (1 − |q|²) q, the Hamilton product expanded.
    let [pe, qe, re] = earth_relative_rate(planet, x);
    let [q0, q1, q2, q3] = q;
    let stabilise = 0.5 * QUATERNION_NORM_GAIN * (1.0 - (q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3));
    let q_dot = [
        0.5 * (-q1 * pe - q2 * qe - q3 * re) + stabilise * q0,
        0.5 * (q0 * pe + q2 * re - q3 * qe) + stabilise * q1,
        0.5 * (q0 * qe + q3 * pe - q1 * re) + stabilise * q2,
        0.5 * (q0 * re + q1 * qe - q2 * pe) + stabilise * q3,
    ];
    let inertia = inertia_matrix(p);
    let gyroscopic = cross(omega, mul(&inertia, omega));
    let omega_dot = mul(&inverse(&inertia), sub([u[3], u[4], u[5]], gyroscopic));
    [
        v[0],
        v[1],
        v[2],
        v_dot[0],
        v_dot[1],
        v_dot[2],
        q_dot[0],
        q_dot[1],
        q_dot[2],
        q_dot[3],
        omega_dot[0],
        omega_dot[1],
        omega_dot[2],
    ]
}

/// The output vector of the kernels (`earth_*_outputs`, same order): lat,
/// lon, h, v_NED, φ θ ψ, ω_BE, air-relative body velocity, airspeed, T, p,
/// ρ, a, Mach, q̄, |g|, |q|; `wind_ned` is the air mass's velocity over the
/// Earth.
pub fn outputs(planet: &Planet, x: &[f64; 13], wind_ned: &[f64; 3]) -> [f64; 24] {
    let r = [x[0], x[1], x[2]];
    let v = [x[3], x[4], x[5]];
    let (lat, lon, h) = geodetic_from_ecef(planet, r);
    let c_ne = ned_from_ecef(lat, lon);
    let c_be = transpose(&ecef_from_body(&[x[6], x[7], x[8], x[9]]));
    let c_bn = matmul(&c_be, &transpose(&c_ne));
    let phi = c_bn[1][2].atan2(c_bn[2][2]);
    let theta = (-c_bn[0][2]).asin();
    let psi = c_bn[0][1].atan2(c_bn[0][0]);
    let v_ned = mul(&c_ne, v);
    let air = mul(&c_bn, sub(v_ned, *wind_ned));
    let airspeed = norm(air);
    let atmosphere = standard_atmosphere(h);
    let omega_be = earth_relative_rate(planet, x);
    [
        lat,
        lon,
        h,
        v_ned[0],
        v_ned[1],
        v_ned[2],
        phi,
        theta,
        psi,
        omega_be[0],
        omega_be[1],
        omega_be[2],
        air[0],
        air[1],
        air[2],
        airspeed,
        atmosphere.temperature_k,
        atmosphere.pressure_pa,
        atmosphere.density_kg_m3,
        atmosphere.speed_of_sound_m_s,
        airspeed / atmosphere.speed_of_sound_m_s,
        0.5 * atmosphere.density_kg_m3 * airspeed * airspeed,
        norm(gravitation(planet, r)),
        (x[6] * x[6] + x[7] * x[7] + x[8] * x[8] + x[9] * x[9]).sqrt(),
    ]
}

/// C_BN of the 3-2-1 Euler angles (φ, θ, ψ), as printed in docs/conventions.md.
pub fn body_from_ned(phi: f64, theta: f64, psi: f64) -> M3 {
    let (sf, cf) = phi.sin_cos();
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = psi.sin_cos();
    [
        [ct * cp, ct * sp, -st],
        [sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct],
        [cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct],
    ]
}

/// What a geodetic initial condition g = (lat, lon, h, v_NED, Euler φ θ ψ
/// w.r.t. NED, inertial body rates) stands for: the ECEF position and
/// velocity, and C_BE = C_BN C_NE, which the state's quaternion must rotate by
/// (a quaternion and its negative are the same attitude, so the matrix is
/// what is compared).
pub fn state_from_geodetic(planet: &Planet, g: &[f64; 12]) -> (V3, V3, M3) {
    let [lat, lon, h, vn, ve, vd, phi, theta, psi, ..] = *g;
    let c_ne = ned_from_ecef(lat, lon);
    (
        ecef_from_geodetic(planet, lat, lon, h),
        mul(&transpose(&c_ne), [vn, ve, vd]),
        matmul(&body_from_ned(phi, theta, psi), &c_ne),
    )
}

/// Random points for the round-Earth checks (tests/tests/earth_kernels.rs and
/// the kernel report), from a source of uniform numbers in `[0, 1)`.
pub mod sample {
    use super::{ecef_from_geodetic, outputs, Planet};
    use crate::sample::Sampler;
    use std::f64::consts::PI;

    /// A state anywhere on the globe up to 30 km (every atmosphere layer),
    /// any velocity up to 300 m/s, any attitude with |θ| < 89° (the
    /// reference's asin Euler angles lose digits beyond), a quaternion of norm
    /// within 1e-3 of 1 (so the norm-keeping term is exercised), rates up to
    /// 2 rad/s.
    pub fn state<F: FnMut() -> f64>(s: &mut Sampler<F>, planet: &Planet) -> [f64; 13] {
        let r = ecef_from_geodetic(
            planet,
            s.range(-1.56, 1.56),
            s.range(-PI, PI),
            s.range(-500.0, 30_000.0),
        );
        loop {
            let mut q = [
                s.range(-1.0, 1.0),
                s.range(-1.0, 1.0),
                s.range(-1.0, 1.0),
                s.range(-1.0, 1.0),
            ];
            let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
            let scale = s.range(0.999, 1.001) / n;
            q.iter_mut().for_each(|c| *c *= scale);
            let x = [
                r[0],
                r[1],
                r[2],
                s.range(-300.0, 300.0),
                s.range(-300.0, 300.0),
                s.range(-300.0, 300.0),
                q[0],
                q[1],
                q[2],
                q[3],
                s.range(-2.0, 2.0),
                s.range(-2.0, 2.0),
                s.range(-2.0, 2.0),
            ];
            if outputs(planet, &x, &[0.0; 3])[7].abs() < 89f64.to_radians() {
                return x;
            }
        }
    }

    /// (m, Ix, Iy, Iz, Ixy, Iyz, Ixz) of a physically possible body.
    pub fn parameters<F: FnMut() -> f64>(s: &mut Sampler<F>) -> [f64; 7] {
        let [m, _, ix, iy, iz, ixy, iyz, ixz] = s.full_tensor_params();
        [m, ix, iy, iz, ixy, iyz, ixz]
    }

    /// Force and moment of the size the body's weight and inertia make
    /// interesting.
    pub fn input<F: FnMut() -> f64>(s: &mut Sampler<F>, p: &[f64; 7]) -> [f64; 6] {
        s.input(p[0], 9.8, p[1].max(p[2]).max(p[3]))
    }

    /// Typical sizes of the state variables for Jacobian columns: position
    /// 1e6 m, velocity 100 m/s, quaternion 1, rate 1 rad/s.
    pub const STATE_SCALES: [f64; 13] = [
        1e6, 1e6, 1e6, 100.0, 100.0, 100.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0,
    ];

    /// Difference steps of the state variables: `cbrt(ε)` times 10⁵ m
    /// (0.6 m) for the position, not times its 6·10⁶ m, whose step of 38 m
    /// would leave a truncation error of (h/H)²/6 ≈ 4·10⁻⁶ in the pressure
    /// and density (H ≈ 8 km, the atmosphere's scale height); at 0.6 m it
    /// is 10⁻⁹, and the rounding of a 200 m/s airspeed 10⁻¹⁴ m/s per 1.2 m.
    /// The others as `finite_difference::step` takes them.
    pub fn state_steps(x: &[f64; 13]) -> [f64; 13] {
        core::array::from_fn(|j| match j {
            0..=2 => f64::EPSILON.cbrt() * 1e5,
            _ => crate::finite_difference::step(x[j], STATE_SCALES[j]),
        })
    }

    /// Typical sizes of the inputs: the weight m · 10 m/s² for forces, the
    /// largest inertia · 1 rad/s² for moments.
    pub fn input_scales(p: &[f64; 7]) -> [f64; 6] {
        let force = p[0] * 10.0;
        let moment = p[1].max(p[2]).max(p[3]);
        [force, force, force, moment, moment, moment]
    }
}

/// The free air acceleration a₀ (`earth_*_air_acceleration`): the body-frame
/// rate of change of the air-relative velocity v_a = C_BE (v − C_EN w) with no
/// force applied, in a wind w steady in NED,
/// d/dt v_a = −ω_BE × v_a + C_BE (v̇ − C_EN (ω_EN × w)), v̇ = g − 2Ω × v −
/// Ω × (Ω × r), the NED frame turning over the Earth at the transport rate
/// ω_EN = (λ̇ cos φ, −φ̇, −λ̇ sin φ), φ̇ = v_N/(R_M + h), λ̇ = v_E/((R_N + h) cos φ),
/// R_N = a/W, R_M = a (1 − e²)/W³, W = √(1 − e² sin² φ).
pub fn air_acceleration(planet: &Planet, x: &[f64; 13], wind_ned: &[f64; 3]) -> V3 {
    let (r, v) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
    let earth = [0.0, 0.0, planet.rotation_rate_rad_s];
    let v_dot = sub(
        sub(gravitation(planet, r), scale(cross(earth, v), 2.0)),
        cross(earth, cross(earth, r)),
    );
    let (lat, lon, h) = geodetic_from_ecef(planet, r);
    let c_ne = ned_from_ecef(lat, lon);
    let c_en = transpose(&c_ne);
    let [vn, ve, _] = mul(&c_ne, v);
    let e2 = planet.flattening * (2.0 - planet.flattening);
    let w = (1.0 - e2 * lat.sin().powi(2)).sqrt();
    let prime_vertical = planet.equatorial_radius_m / w;
    let meridian = planet.equatorial_radius_m * (1.0 - e2) / (w * w * w);
    let (lat_rate, lon_rate) = (vn / (meridian + h), ve / ((prime_vertical + h) * lat.cos()));
    let transport = [lon_rate * lat.cos(), -lat_rate, -lon_rate * lat.sin()];
    let c_be = transpose(&ecef_from_body(&[x[6], x[7], x[8], x[9]]));
    let v_air = mul(&c_be, sub(v, mul(&c_en, *wind_ned)));
    let wind_rate = mul(&c_en, cross(transport, *wind_ned));
    sub(
        mul(&c_be, sub(v_dot, wind_rate)),
        cross(earth_relative_rate(planet, x), v_air),
    )
}

/// The air data a force-and-moment kernel reads, from the outputs `y`:
/// (u_a, v_a, w_a, ω_BE, h, ρ, a).
pub fn air_of(y: &[f64; 24]) -> [f64; 9] {
    [y[12], y[13], y[14], y[9], y[10], y[11], y[2], y[18], y[19]]
}

/// What a control law senses (`earth_*_sensed`): α, β, the equivalent
/// airspeed V √(ρ/ρ₀) (ρ₀ this reference atmosphere's at sea level), the
/// body's rates relative to NED, ω_BN = ω_BI − C_BN ω_NI^N with the NED
/// frame's inertial rate ω_NI^N = ((ω_E + λ̇) cos φ, −φ̇, −(ω_E + λ̇) sin φ),
/// φ̇ = v_N/(R_M + h), λ̇ = v_E/((R_N + h) cos φ), and the ground track
/// atan2(v_E, v_N) and speed.
pub fn sensed(planet: &Planet, x: &[f64; 13], wind_ned: &[f64; 3]) -> [f64; 8] {
    let y = outputs(planet, x, wind_ned);
    let [lat, lon, h, vn, ve] = [y[0], y[1], y[2], y[3], y[4]];
    let [u, v, w, airspeed, density] = [y[12], y[13], y[14], y[15], y[18]];
    let e2 = planet.flattening * (2.0 - planet.flattening);
    let root = (1.0 - e2 * lat.sin().powi(2)).sqrt();
    let prime_vertical = planet.equatorial_radius_m / root;
    let meridian = planet.equatorial_radius_m * (1.0 - e2) / (root * root * root);
    let lon_rate = ve / ((prime_vertical + h) * lat.cos());
    let turn = planet.rotation_rate_rad_s + lon_rate;
    let frame = [turn * lat.cos(), -vn / (meridian + h), -turn * lat.sin()];
    let c_be = transpose(&ecef_from_body(&[x[6], x[7], x[8], x[9]]));
    let c_bn = matmul(&c_be, &transpose(&ned_from_ecef(lat, lon)));
    let relative = sub([x[10], x[11], x[12]], mul(&c_bn, frame));
    let sea_level = standard_atmosphere(0.0).density_kg_m3;
    [
        w.atan2(u),
        (v / airspeed).asin(),
        airspeed * (density / sea_level).sqrt(),
        relative[0],
        relative[1],
        relative[2],
        ve.atan2(vn),
        vn.hypot(ve),
    ]
}
