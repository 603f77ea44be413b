//! The benchmarked kernels, their inputs, and the four implementations (plus
//! the floor) of each, as functions of one sample writing one flat buffer.

use flightgen::batch::Elementary;
use flightgen::generated as g;
use flightgen_tests::nesc_f16_reference::NescF16Reference;
use flightgen_tests::{f16_reference, reference};
use std::hint::black_box;
use std::sync::OnceLock;

/// Every output of a kernel, concatenated (largest: aircraft fused, 102).
pub type Buffer = [f64; 128];

/// One point: state, input and parameters, as slices of the kernel's sizes.
#[derive(Clone, Debug)]
pub struct Sample {
    pub x: Vec<f64>,
    pub u: Vec<f64>,
    pub p: Vec<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    RigidBody,
    Aircraft,
    /// The Stevens & Lewis F-16 (13 states, 4 controls, 12 parameters).
    F16,
    /// The NESC F-16 imported from DAVE-ML (12 states, 4 controls, 3
    /// parameters; derive/flightgen_derive/nesc_f16.py).
    NescF16,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Which {
    Xdot,
    DxdotDx,
    DxdotDu,
    Fused,
}

/// A kernel of the table.
#[derive(Clone, Copy, Debug)]
pub struct Kernel {
    pub name: &'static str,
    pub family: Family,
    pub which: Which,
    /// The nonzero count of each output.
    pub outputs: &'static [usize],
}

pub const KERNELS: &[Kernel] = &[
    Kernel {
        name: "rigid_body_xdot",
        family: Family::RigidBody,
        which: Which::Xdot,
        outputs: &[12],
    },
    Kernel {
        name: "rigid_body_dxdot_dx",
        family: Family::RigidBody,
        which: Which::DxdotDx,
        outputs: &[g::rigid_body_dxdot_dx::DXDOT_DX_NNZ],
    },
    Kernel {
        name: "rigid_body_dxdot_du",
        family: Family::RigidBody,
        which: Which::DxdotDu,
        outputs: &[g::rigid_body_dxdot_du::DXDOT_DU_NNZ],
    },
    Kernel {
        name: "rigid_body_fused",
        family: Family::RigidBody,
        which: Which::Fused,
        outputs: &[
            12,
            g::rigid_body_fused::DXDOT_DX_NNZ,
            g::rigid_body_fused::DXDOT_DU_NNZ,
        ],
    },
    Kernel {
        name: "aircraft_xdot",
        family: Family::Aircraft,
        which: Which::Xdot,
        outputs: &[12],
    },
    Kernel {
        name: "aircraft_dxdot_dx",
        family: Family::Aircraft,
        which: Which::DxdotDx,
        outputs: &[g::aircraft_dxdot_dx::DXDOT_DX_NNZ],
    },
    Kernel {
        name: "aircraft_dxdot_du",
        family: Family::Aircraft,
        which: Which::DxdotDu,
        outputs: &[g::aircraft_dxdot_du::DXDOT_DU_NNZ],
    },
    Kernel {
        name: "aircraft_fused",
        family: Family::Aircraft,
        which: Which::Fused,
        outputs: &[
            12,
            g::aircraft_fused::DXDOT_DX_NNZ,
            g::aircraft_fused::DXDOT_DU_NNZ,
        ],
    },
    Kernel {
        name: "f16_xdot",
        family: Family::F16,
        which: Which::Xdot,
        outputs: &[13],
    },
    Kernel {
        name: "f16_dxdot_dx",
        family: Family::F16,
        which: Which::DxdotDx,
        outputs: &[g::f16_dxdot_dx::DXDOT_DX_NNZ],
    },
    Kernel {
        name: "f16_dxdot_du",
        family: Family::F16,
        which: Which::DxdotDu,
        outputs: &[g::f16_dxdot_du::DXDOT_DU_NNZ],
    },
    Kernel {
        name: "f16_fused",
        family: Family::F16,
        which: Which::Fused,
        outputs: &[13, g::f16_fused::DXDOT_DX_NNZ, g::f16_fused::DXDOT_DU_NNZ],
    },
    Kernel {
        name: "nesc_f16_xdot",
        family: Family::NescF16,
        which: Which::Xdot,
        outputs: &[12],
    },
    Kernel {
        name: "nesc_f16_dxdot_dx",
        family: Family::NescF16,
        which: Which::DxdotDx,
        outputs: &[g::nesc_f16_dxdot_dx::DXDOT_DX_NNZ],
    },
    Kernel {
        name: "nesc_f16_dxdot_du",
        family: Family::NescF16,
        which: Which::DxdotDu,
        outputs: &[g::nesc_f16_dxdot_du::DXDOT_DU_NNZ],
    },
    Kernel {
        name: "nesc_f16_fused",
        family: Family::NescF16,
        which: Which::Fused,
        outputs: &[
            12,
            g::nesc_f16_fused::DXDOT_DX_NNZ,
            g::nesc_f16_fused::DXDOT_DU_NNZ,
        ],
    },
];

impl Kernel {
    pub fn total_outputs(&self) -> usize {
        self.outputs.iter().sum()
    }
}

fn arr<const N: usize>(slice: &[f64]) -> &[f64; N] {
    slice.try_into().expect("sample of the kernel's size")
}

fn out<const N: usize>(buffer: &mut [f64], at: usize) -> &mut [f64; N] {
    (&mut buffer[at..at + N])
        .try_into()
        .expect("buffer large enough")
}

/// The generated Rust kernel, f64.
#[inline(always)]
pub fn generated(kernel: &Kernel, s: &Sample, b: &mut Buffer) {
    use g::*;
    let (x, u, p) = (&s.x[..], &s.u[..], &s.p[..]);
    match (kernel.family, kernel.which) {
        (Family::RigidBody, Which::Xdot) => rigid_body_xdot(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::RigidBody, Which::DxdotDx) => {
            rigid_body_dxdot_dx(arr(x), arr(u), arr(p), out(b, 0))
        }
        (Family::RigidBody, Which::DxdotDu) => {
            rigid_body_dxdot_du(arr(x), arr(u), arr(p), out(b, 0))
        }
        (Family::RigidBody, Which::Fused) => {
            let (xdot, rest) = b.split_at_mut(12);
            let (dx, rest) = rest.split_at_mut(rigid_body_fused::DXDOT_DX_NNZ);
            rigid_body_fused(
                arr(x),
                arr(u),
                arr(p),
                out(xdot, 0),
                out(dx, 0),
                out(rest, 0),
            )
        }
        (Family::Aircraft, Which::Xdot) => aircraft_xdot(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::Aircraft, Which::DxdotDx) => aircraft_dxdot_dx(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::Aircraft, Which::DxdotDu) => aircraft_dxdot_du(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::Aircraft, Which::Fused) => {
            let (xdot, rest) = b.split_at_mut(12);
            let (dx, rest) = rest.split_at_mut(aircraft_fused::DXDOT_DX_NNZ);
            aircraft_fused(
                arr(x),
                arr(u),
                arr(p),
                out(xdot, 0),
                out(dx, 0),
                out(rest, 0),
            )
        }
        (Family::F16, Which::Xdot) => f16_xdot(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::F16, Which::DxdotDx) => f16_dxdot_dx(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::F16, Which::DxdotDu) => f16_dxdot_du(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::F16, Which::Fused) => {
            let (xdot, rest) = b.split_at_mut(13);
            let (dx, rest) = rest.split_at_mut(f16_fused::DXDOT_DX_NNZ);
            f16_fused(
                arr(x),
                arr(u),
                arr(p),
                out(xdot, 0),
                out(dx, 0),
                out(rest, 0),
            )
        }
        (Family::NescF16, Which::Xdot) => nesc_f16_xdot(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::NescF16, Which::DxdotDx) => nesc_f16_dxdot_dx(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::NescF16, Which::DxdotDu) => nesc_f16_dxdot_du(arr(x), arr(u), arr(p), out(b, 0)),
        (Family::NescF16, Which::Fused) => {
            let (xdot, rest) = b.split_at_mut(12);
            let (dx, rest) = rest.split_at_mut(nesc_f16_fused::DXDOT_DX_NNZ);
            nesc_f16_fused(
                arr(x),
                arr(u),
                arr(p),
                out(xdot, 0),
                out(dx, 0),
                out(rest, 0),
            )
        }
    }
}

/// The NESC F-16 reference, its tables read once from derive/daveml/nesc-f16/
/// (before anything is timed, like [`f16_tables`]).
fn nesc_f16_reference() -> &'static NescF16Reference {
    static REFERENCE: OnceLock<NescF16Reference> = OnceLock::new();
    REFERENCE.get_or_init(NescF16Reference::load)
}

/// The F-16 reference's tables, read once from derive/tables/f16/ (before
/// anything is timed: the agreement check calls the reference first).
fn f16_tables() -> &'static f16_reference::Tables {
    static TABLES: OnceLock<f16_reference::Tables> = OnceLock::new();
    TABLES.get_or_init(f16_reference::Tables::load)
}

/// The F-16 ADC's ρ ∝ (1 − k h)^4.14 (derive's `f16.Atmosphere`), for its floor.
const F16_DENSITY_EXPONENT: f64 = 4.14;

/// Where xcg is in the F-16's parameters, from the generated labels.
pub const F16_XCG: usize = label_index(&g::f16_xdot::P_ROW_LABELS, "xcg");

/// The position of `name` in `labels`, at compile time.
const fn label_index(labels: &[&str], name: &str) -> usize {
    let mut i = 0;
    while i < labels.len() {
        let (a, b) = (labels[i].as_bytes(), name.as_bytes());
        if a.len() == b.len() {
            let mut k = 0;
            while k < a.len() && a[k] == b[k] {
                k += 1;
            }
            if k == a.len() {
                return i;
            }
        }
        i += 1;
    }
    panic!("no such label");
}

/// The hand-written reference (state derivatives only).
pub fn reference(kernel: &Kernel, s: &Sample, b: &mut Buffer) -> bool {
    if kernel.which != Which::Xdot {
        return false;
    }
    match kernel.family {
        Family::RigidBody => b[..12].copy_from_slice(&reference::rigid_body::state_derivative(
            arr(&s.x),
            arr(&s.u),
            arr(&s.p),
        )),
        Family::Aircraft => b[..12].copy_from_slice(&reference::aircraft::state_derivative(
            arr(&s.x),
            arr(&s.u),
            arr(&s.p),
        )),
        // The reference takes the moment reference xcg; the rest of p is the
        // book's aircraft, which the samples use (kernel_timing::samples).
        Family::F16 => b[..13].copy_from_slice(&f16_reference::reference_xdot(
            f16_tables(),
            arr(&s.x),
            arr(&s.u),
            s.p[F16_XCG],
        )),
        Family::NescF16 => {
            b[..12].copy_from_slice(&nesc_f16_reference().xdot(arr(&s.x), arr(&s.u), arr(&s.p)))
        }
    }
    true
}

/// The kernel's transcendental calls alone, on the sample's own arguments:
/// the floor no implementation of the same model can go below without
/// making fewer calls. `all_layers` counts what CasADi's C calls: every
/// atmosphere layer's `pow` and `exp`, as its `if_else` evaluates them (the
/// generated Rust evaluates only the layer it is in), and `sin α`, `cos α`.
/// For the F-16 (one atmosphere law) it adds the `tan θ` CasADi's C calls.
/// Table lookups are not transcendental calls and are not in the floor.
#[inline(always)]
pub fn floor(kernel: &Kernel, s: &Sample, all_layers: bool) -> f64 {
    let x = &s.x;
    let mut sum = 0.0;
    let attitude = |sum: &mut f64| {
        let (a, b) = sin_cos(black_box(x[6]), all_layers);
        let (c, d) = sin_cos(black_box(x[7]), all_layers);
        let (e, f) = sin_cos(black_box(x[8]), all_layers);
        *sum += a + b + c + d + e + f + black_box(x[7]).tan();
    };
    match kernel.family {
        Family::RigidBody => {
            if kernel.which != Which::DxdotDu {
                attitude(&mut sum);
            }
        }
        Family::F16 => {
            let (u, v, w) = (x[0], x[1], x[2]);
            let speed = black_box(u * u + v * v + w * w).sqrt();
            sum += speed
                + atan2(black_box(w), black_box(u), all_layers)
                + asin(black_box(v / speed), all_layers);
            // The ADC: ρ ∝ (1 − k h)^4.14 and the speed of sound.
            let tfac = 1.0 + 2.3e-5 * x[11];
            sum += pow(black_box(tfac), F16_DENSITY_EXPONENT, all_layers)
                + black_box(1.4 * 287.0 * 288.0 * tfac).sqrt();
            // ∂/∂x: (1 − k h)^3.14 and asin′ = 1/√(1 − (v/V)²).
            let state_derivative = matches!(kernel.which, Which::DxdotDx | Which::Fused);
            if state_derivative {
                sum += pow(black_box(tfac), F16_DENSITY_EXPONENT - 1.0, all_layers);
            }
            if kernel.which != Which::DxdotDu {
                if state_derivative {
                    sum += black_box(1.0 - (v / speed) * (v / speed)).sqrt();
                }
                let (a, b) = sin_cos(black_box(x[6]), all_layers);
                let (c, d) = sin_cos(black_box(x[7]), all_layers);
                let (e, f) = sin_cos(black_box(x[8]), all_layers);
                sum += a + b + c + d + e + f;
                if all_layers {
                    sum += black_box(x[7]).tan();
                }
            }
        }
        Family::Aircraft => {
            let (u, v, w) = (x[0], x[1], x[2]);
            let speed2 = u * u + v * v + w * w;
            let alpha = atan2(black_box(w), black_box(u), all_layers);
            let speed = black_box(speed2).sqrt();
            sum += alpha + speed;
            // sin α, cos α: CasADi's C calls them; the generated kernel takes
            // them as w/√(u²+w²), u/√(u²+w²) (codegen's trig_of_atan2).
            if all_layers {
                let (sa, ca) = sin_cos(alpha, all_layers);
                sum += sa + ca;
            }
            let h = -x[11];
            let theta_ratio = 1.0 - 2.2557e-5 * h;
            let derivative = kernel.which != Which::Xdot;
            sum += atmosphere_floor(h, pressure_laws_per_layer(kernel.which), all_layers);
            sum += pow(black_box(0.3 * theta_ratio), black_box(s.p[10]), all_layers);
            if derivative && kernel.which != Which::DxdotDu {
                sum += pow(
                    black_box(0.3 * theta_ratio),
                    black_box(s.p[10] - 1.0),
                    all_layers,
                );
                sum += black_box(speed2 + 1.0).sqrt();
            }
            if kernel.which != Which::DxdotDu {
                sum +=
                    asin(black_box(v / speed), all_layers) + black_box(288.0 * theta_ratio).sqrt();
                attitude(&mut sum);
            }
        }
        Family::NescF16 => {
            // The calls of nesc_f16_* (their `Operations:` line) and, with
            // `all_layers`, of CasADi's C of the same function: α, β and V of
            // the air data, the US 1976 layer's pressure law, the speed of
            // sound, and (but in ∂ẋ/∂u) the attitude, asin′'s root in ∂ẋ/∂x.
            let (u, v, w) = (x[0], x[1], x[2]);
            let speed = black_box(u * u + v * v + w * w).sqrt();
            sum += speed
                + atan2(black_box(w), black_box(u), all_layers)
                + asin(black_box(v / speed), all_layers);
            let h = -x[11];
            sum += atmosphere_floor(h, pressure_laws_per_layer(kernel.which), all_layers);
            sum += black_box(288.15 - 0.0065 * h.min(11_000.0)).sqrt();
            if matches!(kernel.which, Which::DxdotDx | Which::Fused) {
                sum += black_box(1.0 - (v / speed) * (v / speed)).sqrt();
            }
            if kernel.which != Which::DxdotDu {
                let (a, b) = sin_cos(black_box(x[6]), all_layers);
                let (c, d) = sin_cos(black_box(x[7]), all_layers);
                let (e, f) = sin_cos(black_box(x[8]), all_layers);
                sum += a + b + c + d + e + f;
                if all_layers {
                    sum += black_box(x[7]).tan();
                }
            }
        }
    }
    sum
}

/// How many pressure-law calls of one atmosphere layer a kernel makes: the
/// law, and for ∂ẋ/∂x its derivative (one power lower).
fn pressure_laws_per_layer(which: Which) -> u32 {
    if matches!(which, Which::DxdotDx | Which::Fused) {
        2
    } else {
        1
    }
}

/// `x^y` as the kernels take it (flightgen's own, `Elementary::poly_pow`,
/// codegen's default) or, for the all-layers floor, as CasADi's C calls it
/// (`pow`); the functions below likewise.
#[inline(always)]
fn pow(x: f64, y: f64, casadi: bool) -> f64 {
    if casadi {
        x.powf(y)
    } else {
        x.poly_pow(y)
    }
}

#[inline(always)]
fn exp(x: f64, casadi: bool) -> f64 {
    if casadi {
        x.exp()
    } else {
        x.poly_exp()
    }
}

#[inline(always)]
fn sin_cos(x: f64, casadi: bool) -> (f64, f64) {
    if casadi {
        x.sin_cos()
    } else {
        x.poly_sin_cos()
    }
}

#[inline(always)]
fn atan2(y: f64, x: f64, casadi: bool) -> f64 {
    if casadi {
        y.atan2(x)
    } else {
        y.poly_atan2(x)
    }
}

#[inline(always)]
fn asin(x: f64, casadi: bool) -> f64 {
    if casadi {
        x.asin()
    } else {
        x.poly_asin()
    }
}

/// The three-layer standard atmosphere's `pow`/`exp` calls at altitude `h`
/// (m): the layer's own, or every layer's with `all_layers` (CasADi's
/// `if_else` evaluates both sides).
#[inline(always)]
fn atmosphere_floor(h: f64, per_layer: u32, all_layers: bool) -> f64 {
    let theta_ratio = 1.0 - 2.2557e-5 * h;
    let layer = if h < 11_000.0 {
        0
    } else if h < 20_000.0 {
        1
    } else {
        2
    };
    let mut sum = 0.0;
    for candidate in 0..3 {
        if !all_layers && candidate != layer {
            continue;
        }
        for k in 0..per_layer {
            let k = f64::from(k);
            sum += match candidate {
                0 => pow(
                    black_box(theta_ratio),
                    5.255_879_812_716_677 - k,
                    all_layers,
                ),
                1 if k == 0.0 => exp(black_box(-1.577e-4 * (h - 11_000.0)), all_layers),
                1 => 0.0,
                _ => pow(
                    black_box(theta_ratio),
                    -34.163_218_782_658_4 - k,
                    all_layers,
                ),
            };
        }
    }
    sum
}
