//! Hand-written reference of the Stevens & Lewis F-16: subroutine `F` of
//! *Aircraft Control and Simulation* (Stevens, Lewis & Johnson, 3rd ed., 2015),
//! Appendix A, in the book's own units and state, with the book's own
//! interpolation.
//!
//! Written from the book's equations and code as the project's data notes give
//! them (docs/conventions.md "F-16"), not from the generated kernels or from
//! derive/. It shares only the numbers of the tables with derive: it reads the
//! same files, `derive/tables/f16/*.toml`, at run time, and interprets them
//! itself (CL and CN as printed over |β|, times sign β, ignoring the files'
//! odd extension).
//!
//! Units: ft, slug, lbf, s, °R; α, β, φ, θ, ψ in rad, P, Q, R in rad/s;
//! the surfaces in degrees, throttle 0…1, power in %.

use std::fs;
use std::path::Path;

/// The book's constants (Appendix A.1, A.5), in its units.
pub mod book {
    /// 1/m, 1/slug: the mass the book's check values were computed with
    /// (W = 20 490.446 lbf), not the 20 500 lb of its text.
    pub const INVERSE_MASS: f64 = 1.57e-3;
    /// ft/s².
    pub const G: f64 = 32.17;
    /// slug·ft². Jxx = 9 496 as the book's code has it (its text prints 9 456).
    pub const JXX: f64 = 9496.0;
    pub const JYY: f64 = 55814.0;
    pub const JZZ: f64 = 63100.0;
    /// ∫xz dm, positive, as in the book's equations (`+AXZ`).
    pub const JXZ: f64 = 982.0;
    /// ft².
    pub const S: f64 = 300.0;
    /// ft.
    pub const B: f64 = 30.0;
    /// ft.
    pub const CBAR: f64 = 11.32;
    /// Moment reference of the tables, fraction of c̄.
    pub const XCG_REF: f64 = 0.35;
    /// Engine angular momentum along +x body, slug·ft²/s.
    pub const HX: f64 = 160.0;
}

/// SI per unit of the book: exact definitions (international foot and pound,
/// standard gravity; 1 slug = 1 lbf·s²/ft).
pub mod units {
    pub const METRES_PER_FOOT: f64 = 0.3048;
    pub const NEWTONS_PER_POUND_FORCE: f64 = 0.453_592_37 * 9.806_65;
    pub const KILOGRAMS_PER_SLUG: f64 = NEWTONS_PER_POUND_FORCE / METRES_PER_FOOT;
    pub const KG_M2_PER_SLUG_FT2: f64 = KILOGRAMS_PER_SLUG * METRES_PER_FOOT * METRES_PER_FOOT;
}

/// The generated kernels' parameter array (derive/flightgen_derive/f16.py
/// `PARAMETERS`: m, g, Ix, Iy, Iz, Ixz, S, b, c̄, xcg_ref, xcg, h_x; SI) for
/// the book's aircraft at the moment reference `xcg`.
pub fn kernel_parameters(xcg: f64) -> [f64; 12] {
    use units::*;
    let ft = METRES_PER_FOOT;
    [
        KILOGRAMS_PER_SLUG / book::INVERSE_MASS,
        book::G * ft,
        book::JXX * KG_M2_PER_SLUG_FT2,
        book::JYY * KG_M2_PER_SLUG_FT2,
        book::JZZ * KG_M2_PER_SLUG_FT2,
        book::JXZ * KG_M2_PER_SLUG_FT2,
        book::S * ft * ft,
        book::B * ft,
        book::CBAR * ft,
        book::XCG_REF,
        xcg,
        book::HX * KG_M2_PER_SLUG_FT2,
    ]
}

/// The book's grids; the files must have exactly these breakpoints, since the
/// book's index arithmetic (`S = 0.2*ALPHA` …) assumes them.
const ALPHA: [f64; 12] = [
    -10.0, -5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0, 45.0,
];
const ELEVATOR: [f64; 5] = [-24.0, -12.0, 0.0, 12.0, 24.0];
const BETA_ABS: [f64; 7] = [0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0];
const BETA_SIGNED: [f64; 7] = [-30.0, -20.0, -10.0, 0.0, 10.0, 20.0, 30.0];
const ALTITUDE: [f64; 6] = [0.0, 10000.0, 20000.0, 30000.0, 40000.0, 50000.0];
const MACH: [f64; 6] = [0.0, 0.2, 0.4, 0.6, 0.8, 1.0];

/// A table as the book indexes it: `rows[j][i]`, i along the first axis (α,
/// or altitude for thrust), j along the second (one row per printed line).
#[derive(Clone, Debug)]
pub struct Grid {
    rows: Vec<Vec<f64>>,
}

impl Grid {
    /// Reads `derive/tables/f16/f16_<name>.toml` and checks its axes against
    /// the book's grids `axes`.
    fn load(directory: &Path, name: &str, axes: &[&[f64]]) -> Grid {
        let path = directory.join(format!("f16_{name}.toml"));
        let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let document: toml::Table = text
            .parse()
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let file_axes = document["axes"].as_array().expect("axes");
        assert_eq!(file_axes.len(), axes.len(), "{}: axes", path.display());
        for (axis, expected) in file_axes.iter().zip(axes) {
            let points: Vec<f64> = axis["breakpoints"]
                .as_array()
                .expect("breakpoints")
                .iter()
                .map(number)
                .collect();
            assert_eq!(&points, expected, "{}: breakpoints", path.display());
        }
        let values = document["values"].as_array().expect("values");
        let rows: Vec<Vec<f64>> = if axes.len() == 1 {
            vec![values.iter().map(number).collect()]
        } else {
            values
                .iter()
                .map(|row| row.as_array().expect("a row").iter().map(number).collect())
                .collect()
        };
        let columns = axes[0].len();
        let count = axes.get(1).map_or(1, |a| a.len());
        assert_eq!(rows.len(), count, "{}: rows", path.display());
        assert!(
            rows.iter().all(|r| r.len() == columns),
            "{}",
            path.display()
        );
        Grid { rows }
    }

    /// `A(i, j)` with the book's (possibly negative) indices and the offsets
    /// of its DIMENSION statements.
    fn at(&self, i: i32, i_offset: i32, j: i32, j_offset: i32) -> f64 {
        self.rows[(j + j_offset) as usize][(i + i_offset) as usize]
    }
}

fn number(value: &toml::Value) -> f64 {
    value
        .as_float()
        .or_else(|| value.as_integer().map(|i| i as f64))
        .expect("a number")
}

/// Every table of Appendix A.
#[derive(Clone, Debug)]
pub struct Tables {
    /// D(1)..D(9) of DAMP: CXq, CYr, CYp, CZq, Clr, Clp, Cmq, Cnr, Cnp.
    damp: Vec<Grid>,
    cx: Grid,
    cz0: Grid,
    cm: Grid,
    cl: Grid,
    cn: Grid,
    dlda: Grid,
    dldr: Grid,
    dnda: Grid,
    dndr: Grid,
    idle: Grid,
    mil: Grid,
    max: Grid,
}

impl Tables {
    /// The tables of `derive/tables/f16/`.
    pub fn load() -> Tables {
        Tables::load_from(&crate::repo_root().join("derive/tables/f16"))
    }

    pub fn load_from(directory: &Path) -> Tables {
        let alpha = |name: &str| Grid::load(directory, name, &[&ALPHA]);
        let by = |name: &str, second: &[f64]| Grid::load(directory, name, &[&ALPHA, second]);
        let thrust = |name: &str| Grid::load(directory, name, &[&ALTITUDE, &MACH]);
        Tables {
            damp: [
                "cxq", "cyr", "cyp", "czq", "clr", "clp", "cmq", "cnr", "cnp",
            ]
            .map(alpha)
            .to_vec(),
            cx: by("cx", &ELEVATOR),
            cz0: alpha("cz0"),
            cm: by("cm", &ELEVATOR),
            cl: by("cl", &BETA_ABS),
            cn: by("cn", &BETA_ABS),
            dlda: by("dlda", &BETA_SIGNED),
            dldr: by("dldr", &BETA_SIGNED),
            dnda: by("dnda", &BETA_SIGNED),
            dndr: by("dndr", &BETA_SIGNED),
            idle: thrust("thrust_idle"),
            mil: thrust("thrust_mil"),
            max: thrust("thrust_max"),
        }
    }
}

// --- the book's interpolation ---------------------------------------------

/// Fortran `INT`: truncation toward zero.
fn int(x: f64) -> i32 {
    x.trunc() as i32
}

/// Fortran `INT(SIGN(1.1, D))`: +1 for D ≥ 0 (also D = 0), −1 below.
fn step_toward(d: f64) -> i32 {
    if d >= 0.0 {
        1
    } else {
        -1
    }
}

/// The book's index into a table along one argument: `K = INT(S)` clamped
/// to `low..=high`, `DA = S − K`, `L = K + INT(SIGN(1.1, DA))`; the value is
/// then `A(K) + |DA| (A(L) − A(K))`.
fn index(s: f64, low: i32, high: i32) -> (i32, i32, f64) {
    let k = int(s).clamp(low, high);
    let d = s - f64::from(k);
    (k, k + step_toward(d), d)
}

/// The α index of every aero table: `S = 0.2*ALPHA`, K clamped to −1..8.
fn alpha_index(alpha_deg: f64) -> (i32, i32, f64) {
    index(0.2 * alpha_deg, -1, 8)
}

/// `A(K) + |DA| (A(L) − A(K))` along α, then `V + (W − V) |DB|` along the
/// second index (M, N, DB): the book's bilinear form.
fn bilinear(grid: &Grid, alpha_deg: f64, (m, n, db): (i32, i32, f64), j_offset: i32) -> f64 {
    let (k, l, da) = alpha_index(alpha_deg);
    let t = grid.at(k, 2, m, j_offset);
    let u = grid.at(k, 2, n, j_offset);
    let v = t + da.abs() * (grid.at(l, 2, m, j_offset) - t);
    let w = u + da.abs() * (grid.at(l, 2, n, j_offset) - u);
    v + (w - v) * db.abs()
}

fn along_alpha(grid: &Grid, alpha_deg: f64) -> f64 {
    let (k, l, da) = alpha_index(alpha_deg);
    grid.at(k, 2, 0, 0) + da.abs() * (grid.at(l, 2, 0, 0) - grid.at(k, 2, 0, 0))
}

/// DAMP: D(1)..D(9), per rad.
pub fn damp(t: &Tables, alpha_deg: f64) -> [f64; 9] {
    std::array::from_fn(|i| along_alpha(&t.damp[i], alpha_deg))
}

/// CX(α, el) and CM(α, el): `S = EL/12; M = INT(S)` clamped to −1..1.
fn by_elevator(grid: &Grid, alpha_deg: f64, elevator_deg: f64) -> f64 {
    bilinear(grid, alpha_deg, index(elevator_deg / 12.0, -1, 1), 2)
}

pub fn cx(t: &Tables, alpha_deg: f64, elevator_deg: f64) -> f64 {
    by_elevator(&t.cx, alpha_deg, elevator_deg)
}

pub fn cm(t: &Tables, alpha_deg: f64, elevator_deg: f64) -> f64 {
    by_elevator(&t.cm, alpha_deg, elevator_deg)
}

/// CY = −.02 β + .021 (ail/20) + .086 (rdr/30), degrees.
pub fn cy(beta_deg: f64, aileron_deg: f64, rudder_deg: f64) -> f64 {
    -0.02 * beta_deg + 0.021 * (aileron_deg / 20.0) + 0.086 * (rudder_deg / 30.0)
}

/// CZ = CZ0(α) (1 − (β/57.3)²) − .19 (el/25), degrees.
pub fn cz(t: &Tables, alpha_deg: f64, beta_deg: f64, elevator_deg: f64) -> f64 {
    let b = beta_deg / 57.3;
    along_alpha(&t.cz0, alpha_deg) * (1.0 - b * b) - 0.19 * (elevator_deg / 25.0)
}

/// CL and CN: the table over |β| (`S = .2*ABS(BETA); M = INT(S)`, 0 → 1,
/// ≥ 6 → 5), times `SIGN(1., BETA)` (+1 at β = 0).
fn odd_in_beta(grid: &Grid, alpha_deg: f64, beta_deg: f64) -> f64 {
    let value = bilinear(grid, alpha_deg, index(0.2 * beta_deg.abs(), 1, 5), 0);
    if beta_deg >= 0.0 {
        value
    } else {
        -value
    }
}

pub fn cl(t: &Tables, alpha_deg: f64, beta_deg: f64) -> f64 {
    odd_in_beta(&t.cl, alpha_deg, beta_deg)
}

pub fn cn(t: &Tables, alpha_deg: f64, beta_deg: f64) -> f64 {
    odd_in_beta(&t.cn, alpha_deg, beta_deg)
}

/// DLDA, DLDR, DNDA, DNDR over signed β: `S = .1*BETA; M = INT(S)`, ≥ 3 → 2.
/// The book maps only M = −3 to −2, so β ≤ −40° indexes outside its array;
/// here every M ≤ −3 maps to −2 (AeroBenchVVPython's fix), which extends
/// the end segment linearly like every other edge.
fn by_signed_beta(grid: &Grid, alpha_deg: f64, beta_deg: f64) -> f64 {
    bilinear(grid, alpha_deg, index(0.1 * beta_deg, -2, 2), 3)
}

pub fn dlda(t: &Tables, alpha_deg: f64, beta_deg: f64) -> f64 {
    by_signed_beta(&t.dlda, alpha_deg, beta_deg)
}

pub fn dldr(t: &Tables, alpha_deg: f64, beta_deg: f64) -> f64 {
    by_signed_beta(&t.dldr, alpha_deg, beta_deg)
}

pub fn dnda(t: &Tables, alpha_deg: f64, beta_deg: f64) -> f64 {
    by_signed_beta(&t.dnda, alpha_deg, beta_deg)
}

pub fn dndr(t: &Tables, alpha_deg: f64, beta_deg: f64) -> f64 {
    by_signed_beta(&t.dndr, alpha_deg, beta_deg)
}

// --- engine and air data --------------------------------------------------

/// TGEAR: commanded power, %.
pub fn tgear(throttle: f64) -> f64 {
    if throttle <= 0.77 {
        64.94 * throttle
    } else {
        217.38 * throttle - 117.38
    }
}

/// RTAU, 1/s.
pub fn rtau(dp: f64) -> f64 {
    if dp <= 25.0 {
        1.0
    } else if dp >= 50.0 {
        0.1
    } else {
        1.9 - 0.036 * dp
    }
}

/// PDOT(P3 = power, P1 = commanded), %/s.
pub fn pdot(p3: f64, p1: f64) -> f64 {
    let (t, p2);
    if p1 >= 50.0 {
        if p3 >= 50.0 {
            t = 5.0;
            p2 = p1;
        } else {
            p2 = 60.0;
            t = rtau(p2 - p3);
        }
    } else if p3 >= 50.0 {
        t = 5.0;
        p2 = 40.0;
    } else {
        p2 = p1;
        t = rtau(p2 - p3);
    }
    t * (p2 - p3)
}

/// One of the three thrust tables, bilinear in altitude and Mach as THRUST
/// does it: `H = .0001*ALT; I = INT(H)`, ≥ 5 → 4; `RM = 5*RMACH; M = INT(RM)`,
/// ≥ 5 → 4. The book has no lower clamp on I, so ALT ≤ −10 000 ft indexes
/// outside its array; here I ≥ 0, which extends the end segment linearly.
fn thrust_table(grid: &Grid, altitude_ft: f64, mach: f64) -> f64 {
    let h = 0.0001 * altitude_ft;
    let i = int(h).clamp(0, 4);
    let dh = h - f64::from(i);
    let rm = 5.0 * mach;
    let m = int(rm).clamp(0, 4);
    let dm = rm - f64::from(m);
    let cdh = 1.0 - dh;
    let s = grid.at(i, 0, m, 0) * cdh + grid.at(i + 1, 0, m, 0) * dh;
    let t = grid.at(i, 0, m + 1, 0) * cdh + grid.at(i + 1, 0, m + 1, 0) * dh;
    s + (t - s) * dm
}

/// THRUST(POW, ALT, RMACH), lbf.
pub fn thrust(tables: &Tables, power: f64, altitude_ft: f64, mach: f64) -> f64 {
    let mil = thrust_table(&tables.mil, altitude_ft, mach);
    if power < 50.0 {
        let idle = thrust_table(&tables.idle, altitude_ft, mach);
        idle + (mil - idle) * power * 0.02
    } else {
        let max = thrust_table(&tables.max, altitude_ft, mach);
        mil + (max - mil) * (power - 50.0) * 0.02
    }
}

/// ADC(VT, ALT): (Mach, q̄ in lbf/ft²).
pub fn adc(vt: f64, altitude_ft: f64) -> (f64, f64) {
    let r0 = 2.377e-3;
    let tfac = 1.0 - 0.703e-5 * altitude_ft;
    let t = if altitude_ft >= 35000.0 {
        390.0
    } else {
        519.0 * tfac
    };
    let rho = r0 * tfac.powf(4.14);
    (vt / (1.4 * 1716.3 * t).sqrt(), 0.5 * rho * vt * vt)
}

// --- subroutine F -----------------------------------------------------------

/// What subroutine F computes: the book's ẋ (V̇T, α̇, β̇, φ̇, θ̇, ψ̇, Ṗ, Q̇, Ṙ,
/// Ṅ, Ė, ḣ, POẆ) and, on the way, the body-axis accelerations (U̇, V̇, Ẇ),
/// ft/s².
#[derive(Clone, Copy, Debug)]
pub struct Derivative {
    pub xdot: [f64; 13],
    pub body_acceleration: [f64; 3],
}

/// CXT, CYT, CZT, CLT, CMT, CNT of subroutine F at α, β (deg), the surfaces
/// (el, ail, rdr, deg), VT (ft/s), the damping's rates (P, Q, R rad/s) and the
/// moment reference xcg (fraction of c̄).
pub fn coefficients(
    t: &Tables,
    [alpha, beta]: [f64; 2],
    [el, ail, rdr]: [f64; 3],
    vt: f64,
    [p, q, r]: [f64; 3],
    xcg: f64,
) -> [f64; 6] {
    use book::*;
    let mut cxt = cx(t, alpha, el);
    let mut cyt = cy(beta, ail, rdr);
    let mut czt = cz(t, alpha, beta, el);
    let dail = ail / 20.0;
    let drdr = rdr / 30.0;
    let mut clt = cl(t, alpha, beta) + dlda(t, alpha, beta) * dail + dldr(t, alpha, beta) * drdr;
    let mut cmt = cm(t, alpha, el);
    let mut cnt = cn(t, alpha, beta) + dnda(t, alpha, beta) * dail + dndr(t, alpha, beta) * drdr;

    let tvt = 0.5 / vt;
    let b2v = B * tvt;
    let cq = CBAR * q * tvt;
    let d = damp(t, alpha);
    cxt += cq * d[0];
    cyt += b2v * (d[1] * r + d[2] * p);
    czt += cq * d[3];
    clt += b2v * (d[4] * r + d[5] * p);
    cmt += cq * d[6] + czt * (XCG_REF - xcg);
    cnt += b2v * (d[7] * r + d[8] * p) - cyt * (XCG_REF - xcg) * CBAR / B;
    [cxt, cyt, czt, clt, cmt, cnt]
}

/// Subroutine F at the book's state `x` = (VT, α, β, φ, θ, ψ, P, Q, R, N, E,
/// h, POW), controls `u` = (throttle, el, ail, rdr in degrees) and moment
/// reference `xcg` (fraction of c̄).
pub fn subroutine_f(t: &Tables, x: &[f64; 13], u: &[f64; 4], xcg: f64) -> Derivative {
    use book::*;
    let rtod = 180.0 / std::f64::consts::PI;
    let [vt, alpha_rad, beta_rad, phi, theta, psi, p, q, r, _, _, alt, pow] = *x;
    let [thtl, el, ail, rdr] = *u;
    let (alpha, beta) = (alpha_rad * rtod, beta_rad * rtod);

    let (mach, qbar) = adc(vt, alt);
    let cpow = tgear(thtl);
    let pow_dot = pdot(pow, cpow);
    let thrust = thrust(t, pow, alt, mach);

    let [cxt, cyt, czt, clt, cmt, cnt] =
        coefficients(t, [alpha, beta], [el, ail, rdr], vt, [p, q, r], xcg);

    let cbta = beta_rad.cos();
    let uu = vt * alpha_rad.cos() * cbta;
    let vv = vt * beta_rad.sin();
    let ww = vt * alpha_rad.sin() * cbta;
    let (sth, cth) = theta.sin_cos();
    let (sph, cph) = phi.sin_cos();
    let (spsi, cpsi) = psi.sin_cos();
    let qs = qbar * S;
    let qsb = qs * B;
    let rmqs = INVERSE_MASS * qs;
    let gcth = G * cth;
    let qsph = q * sph;
    let ay = rmqs * cyt;
    let az = rmqs * czt;

    let udot = r * vv - q * ww - G * sth + INVERSE_MASS * (qs * cxt + thrust);
    let vdot = p * ww - r * uu + gcth * sph + ay;
    let wdot = q * uu - p * vv + gcth * cph + az;
    let dum = uu * uu + ww * ww;
    let vt_dot = (uu * udot + vv * vdot + ww * wdot) / vt;
    let alpha_dot = (uu * wdot - ww * udot) / dum;
    let beta_dot = (vt * vdot - vv * vt_dot) * cbta / dum;

    let phi_dot = p + (sth / cth) * (qsph + r * cph);
    let theta_dot = q * cph - r * sph;
    let psi_dot = (qsph + r * cph) / cth;

    // Exact inertia: the book's XPQ, XQR, ZPQ, YPR and Γ from Jxx..Jxz.
    let xpq = JXZ * (JXX - JYY + JZZ);
    let gam = JXX * JZZ - JXZ * JXZ;
    let xqr = JZZ * (JZZ - JYY) + JXZ * JXZ;
    let zpq = (JXX - JYY) * JXX + JXZ * JXZ;
    let ypr = JZZ - JXX;
    let roll = qsb * clt;
    let pitch = qs * CBAR * cmt;
    let yaw = qsb * cnt;
    let pq = p * q;
    let qr = q * r;
    let qhx = q * HX;
    let p_dot = (xpq * pq - xqr * qr + JZZ * roll + JXZ * (yaw + qhx)) / gam;
    let q_dot = (ypr * p * r - JXZ * (p * p - r * r) + pitch - r * HX) / JYY;
    let r_dot = (zpq * pq - xpq * qr + JXZ * roll + JXX * (yaw + qhx)) / gam;

    let t1 = sph * cpsi;
    let t2 = cph * sth;
    let t3 = sph * spsi;
    let s1 = cth * cpsi;
    let s2 = cth * spsi;
    let s3 = t1 * sth - cph * spsi;
    let s4 = t3 * sth + cph * cpsi;
    let s5 = sph * cth;
    let s6 = t2 * cpsi + t3;
    let s7 = t2 * spsi - t1;
    let s8 = cph * cth;
    let north_dot = uu * s1 + vv * s3 + ww * s6;
    let east_dot = uu * s2 + vv * s4 + ww * s7;
    let alt_dot = uu * sth - vv * s5 - ww * s8;

    Derivative {
        xdot: [
            vt_dot, alpha_dot, beta_dot, phi_dot, theta_dot, psi_dot, p_dot, q_dot, r_dot,
            north_dot, east_dot, alt_dot, pow_dot,
        ],
        body_acceleration: [udot, vdot, wdot],
    }
}

// --- the kernels' SI body-axis form ------------------------------------------

use units::METRES_PER_FOOT;

/// The book's state (VT ft/s, α, β, φ, θ, ψ, P, Q, R, N, E, h ft, POW) from
/// the kernel's SI body-axis state.
pub fn book_state(x: &[f64; 13]) -> [f64; 13] {
    let [u, v, w] = [x[0], x[1], x[2]];
    let speed = (u * u + v * v + w * w).sqrt();
    [
        speed / METRES_PER_FOOT,
        w.atan2(u),
        (v / speed).asin(),
        x[6],
        x[7],
        x[8],
        x[3],
        x[4],
        x[5],
        x[9] / METRES_PER_FOOT,
        x[10] / METRES_PER_FOOT,
        -x[11] / METRES_PER_FOOT,
        x[12],
    ]
}

/// The kernel's SI body-axis state from the book's.
pub fn body_state(b: &[f64; 13]) -> [f64; 13] {
    let [vt, alpha, beta] = [b[0] * METRES_PER_FOOT, b[1], b[2]];
    [
        vt * alpha.cos() * beta.cos(),
        vt * beta.sin(),
        vt * alpha.sin() * beta.cos(),
        b[6],
        b[7],
        b[8],
        b[3],
        b[4],
        b[5],
        b[9] * METRES_PER_FOOT,
        b[10] * METRES_PER_FOOT,
        -b[11] * METRES_PER_FOOT,
        b[12],
    ]
}

/// The book's controls (throttle, el, ail, rdr in degrees) from the kernel's (rad).
pub fn book_controls(u: &[f64; 4]) -> [f64; 4] {
    [
        u[0],
        u[1].to_degrees(),
        u[2].to_degrees(),
        u[3].to_degrees(),
    ]
}

/// The reference's ẋ in the kernel's SI body-axis form: (U̇, V̇, Ẇ) are the
/// accelerations subroutine F computes on its way to V̇T, α̇, β̇.
pub fn reference_xdot(t: &Tables, x: &[f64; 13], u: &[f64; 4], xcg: f64) -> [f64; 13] {
    let f = subroutine_f(t, &book_state(x), &book_controls(u), xcg);
    let [ud, vd, wd] = f.body_acceleration;
    let d = f.xdot;
    [
        ud * METRES_PER_FOOT,
        vd * METRES_PER_FOOT,
        wd * METRES_PER_FOOT,
        d[6],
        d[7],
        d[8],
        d[3],
        d[4],
        d[5],
        d[9] * METRES_PER_FOOT,
        d[10] * METRES_PER_FOOT,
        -d[11] * METRES_PER_FOOT,
        d[12],
    ]
}

/// A point anywhere in the tables and beyond every edge of them: α −30…70°,
/// β ±45°, every surface beyond its travel, 20 to 450 m/s (Mach up to 1.3,
/// beyond the thrust tables), altitude −4 km (below the tables' 0 ft and the
/// book's own −10 000 ft index limit) to 20 km (beyond 50 000 ft, both sides
/// of the ADC's 35 000 ft), power −5…105 %, throttle −0.05…1.05, xcg 0.2…0.5.
pub fn random_point(rng: &mut fastrand::Rng) -> ([f64; 13], [f64; 4], f64) {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    let book = [
        range(20.0, 450.0) / METRES_PER_FOOT,
        range(-30.0, 70.0).to_radians(),
        range(-45.0, 45.0).to_radians(),
        range(-3.1, 3.1),
        range(-80.0, 80.0).to_radians(),
        range(-3.1, 3.1),
        range(-2.0, 2.0),
        range(-2.0, 2.0),
        range(-2.0, 2.0),
        range(-1e4, 1e4) / METRES_PER_FOOT,
        range(-1e4, 1e4) / METRES_PER_FOOT,
        range(-4000.0, 20_000.0) / METRES_PER_FOOT,
        range(-5.0, 105.0),
    ];
    let u = [
        range(-0.05, 1.05),
        range(-30.0, 30.0).to_radians(),
        range(-25.0, 25.0).to_radians(),
        range(-35.0, 35.0).to_radians(),
    ];
    (body_state(&book), u, range(0.2, 0.5))
}

/// True when `value` is within `margin` of `k · spacing` for some integer k.
fn near_multiple(value: f64, spacing: f64, margin: f64) -> bool {
    let r = value / spacing;
    (r - r.round()).abs() * spacing < margin
}

/// True when a central difference at this point could straddle a kink of the
/// model: a breakpoint of any table, or a threshold of the engine or ADC.
/// There the one-sided slopes differ and a central difference is neither.
pub fn near_a_kink(x: &[f64; 13], u: &[f64; 4]) -> bool {
    let b = book_state(x);
    let c = book_controls(u);
    let (alpha, beta) = (b[1].to_degrees(), b[2].to_degrees());
    let (altitude, power, throttle) = (b[11], b[12], c[0]);
    let (mach, _) = adc(b[0], altitude);
    let commanded = tgear(throttle);
    let target = match (commanded >= 50.0, power >= 50.0) {
        (true, false) => 60.0,
        (false, true) => 40.0,
        _ => commanded,
    };
    let change = target - power;
    near_multiple(alpha, 5.0, 0.05)
        || near_multiple(beta, 5.0, 0.05)
        || near_multiple(c[1], 12.0, 0.01)
        || near_multiple(mach, 0.2, 1e-4)
        || near_multiple(altitude, 10_000.0, 10.0)
        || (altitude - 35_000.0).abs() < 10.0
        || (power - 50.0).abs() < 0.01
        || (throttle - 0.77).abs() < 1e-3
        || (commanded - 50.0).abs() < 0.1
        || (change - 25.0).abs() < 0.01
        || (change - 50.0).abs() < 0.01
}

/// The F-16 over a round Earth (`f16_force_moment`), in SI: force (N),
/// moment about the centre of mass (N·m) and the power rate (%/s) from the
/// air data `air` = (u_a, v_a, w_a m/s, p, q, r rad/s relative to the air,
/// h m, ρ, a: unread, the book's ADC gives them), `s` = (free air
/// acceleration: unread, inertial p, q, r rad/s, power %), the kernel's
/// controls (throttle, surfaces in rad) and xcg. The engine's angular
/// momentum HX along x turns with the inertial rates: M −= R HX, N += Q HX,
/// as subroutine F's Q̇ and Ṙ have it.
pub fn round_earth_force_moment(
    t: &Tables,
    air: &[f64; 9],
    s: &[f64; 7],
    u: &[f64; 4],
    xcg: f64,
) -> [f64; 7] {
    use book::*;
    use units::{METRES_PER_FOOT, NEWTONS_PER_POUND_FORCE};
    let [ua, va, wa, p, q, r, h, ..] = *air;
    let vt = (ua * ua + va * va + wa * wa).sqrt() / METRES_PER_FOOT;
    let rtod = 180.0 / std::f64::consts::PI;
    let (alpha, beta) = (
        wa.atan2(ua) * rtod,
        (va / (vt * METRES_PER_FOOT)).asin() * rtod,
    );
    let alt = h / METRES_PER_FOOT;
    let [thtl, el, ail, rdr] = book_controls(u);
    let power = s[6];
    let (mach, qbar) = adc(vt, alt);
    let thrust = thrust(t, power, alt, mach);
    let c = coefficients(t, [alpha, beta], [el, ail, rdr], vt, [p, q, r], xcg);
    let qs = qbar * S;
    let (q_i, r_i) = (s[4], s[5]);
    let newton_metre = NEWTONS_PER_POUND_FORCE * METRES_PER_FOOT;
    let lbf = [qs * c[0] + thrust, qs * c[1], qs * c[2]].map(|f| f * NEWTONS_PER_POUND_FORCE);
    let ft_lbf = [
        qs * B * c[3],
        qs * CBAR * c[4] - r_i * HX,
        qs * B * c[5] + q_i * HX,
    ]
    .map(|m| m * newton_metre);
    [
        lbf[0],
        lbf[1],
        lbf[2],
        ft_lbf[0],
        ft_lbf[1],
        ft_lbf[2],
        pdot(power, tgear(thtl)),
    ]
}
