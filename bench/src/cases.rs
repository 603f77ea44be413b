//! The benchmarked kernels, their inputs, and the four implementations (plus
//! the floor) of each, as functions of one sample writing one flat buffer.

use flightgen::generated as g;
use flightgen_tests::reference;
use std::hint::black_box;

/// Every output of a kernel, concatenated (largest: aircraft fused, 102).
pub type Buffer = [f64; 128];

/// One point: state, input and parameters, as slices of the kernel's sizes.
#[derive(Clone, Debug)]
pub struct Sample {
    pub x: [f64; 12],
    pub u: Vec<f64>,
    pub p: Vec<f64>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    RigidBody,
    Aircraft,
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
    let (x, u, p) = (&s.x, &s.u[..], &s.p[..]);
    match (kernel.family, kernel.which) {
        (Family::RigidBody, Which::Xdot) => rigid_body_xdot(x, arr(u), arr(p), out(b, 0)),
        (Family::RigidBody, Which::DxdotDx) => rigid_body_dxdot_dx(x, arr(u), arr(p), out(b, 0)),
        (Family::RigidBody, Which::DxdotDu) => rigid_body_dxdot_du(x, arr(u), arr(p), out(b, 0)),
        (Family::RigidBody, Which::Fused) => {
            let (xdot, rest) = b.split_at_mut(12);
            let (dx, rest) = rest.split_at_mut(rigid_body_fused::DXDOT_DX_NNZ);
            rigid_body_fused(x, arr(u), arr(p), out(xdot, 0), out(dx, 0), out(rest, 0))
        }
        (Family::Aircraft, Which::Xdot) => aircraft_xdot(x, arr(u), arr(p), out(b, 0)),
        (Family::Aircraft, Which::DxdotDx) => aircraft_dxdot_dx(x, arr(u), arr(p), out(b, 0)),
        (Family::Aircraft, Which::DxdotDu) => aircraft_dxdot_du(x, arr(u), arr(p), out(b, 0)),
        (Family::Aircraft, Which::Fused) => {
            let (xdot, rest) = b.split_at_mut(12);
            let (dx, rest) = rest.split_at_mut(aircraft_fused::DXDOT_DX_NNZ);
            aircraft_fused(x, arr(u), arr(p), out(xdot, 0), out(dx, 0), out(rest, 0))
        }
    }
}

/// The hand-written reference (state derivatives only).
pub fn reference(kernel: &Kernel, s: &Sample, b: &mut Buffer) -> bool {
    if kernel.which != Which::Xdot {
        return false;
    }
    let xdot = match kernel.family {
        Family::RigidBody => reference::rigid_body::state_derivative(&s.x, arr(&s.u), arr(&s.p)),
        Family::Aircraft => reference::aircraft::state_derivative(&s.x, arr(&s.u), arr(&s.p)),
    };
    b[..12].copy_from_slice(&xdot);
    true
}

/// The kernel's transcendental calls alone, on the sample's own arguments:
/// the floor no implementation of the same model can go below without
/// making fewer calls. `all_layers` counts what CasADi's C calls: every
/// atmosphere layer's `pow` and `exp`, as its `if_else` evaluates them (the
/// generated Rust evaluates only the layer it is in), and `sin α`, `cos α`.
#[inline(always)]
pub fn floor(kernel: &Kernel, s: &Sample, all_layers: bool) -> f64 {
    let x = &s.x;
    let mut sum = 0.0;
    let attitude = |sum: &mut f64| {
        let (a, b) = black_box(x[6]).sin_cos();
        let (c, d) = black_box(x[7]).sin_cos();
        let (e, f) = black_box(x[8]).sin_cos();
        *sum += a + b + c + d + e + f + black_box(x[7]).tan();
    };
    match kernel.family {
        Family::RigidBody => {
            if kernel.which != Which::DxdotDu {
                attitude(&mut sum);
            }
        }
        Family::Aircraft => {
            let (u, v, w) = (x[0], x[1], x[2]);
            let speed2 = u * u + v * v + w * w;
            let alpha = black_box(w).atan2(black_box(u));
            let speed = black_box(speed2).sqrt();
            sum += alpha + speed;
            // sin α, cos α: CasADi's C calls them; the generated kernel takes
            // them as w/√(u²+w²), u/√(u²+w²) (codegen's trig_of_atan2).
            if all_layers {
                let (sa, ca) = alpha.sin_cos();
                sum += sa + ca;
            }
            // Atmosphere: temperature ratio and the layer's pressure law.
            let h = -x[11];
            let theta_ratio = 1.0 - 2.2557e-5 * h;
            let derivative = kernel.which != Which::Xdot;
            let per_layer = if derivative && kernel.which != Which::DxdotDu {
                2
            } else {
                1
            };
            let layer = if h < 11_000.0 {
                0
            } else if h < 20_000.0 {
                1
            } else {
                2
            };
            for candidate in 0..3 {
                if !all_layers && candidate != layer {
                    continue;
                }
                for k in 0..per_layer {
                    let k = f64::from(k);
                    sum += match candidate {
                        0 => black_box(theta_ratio).powf(5.255_879_812_716_677 - k),
                        1 if k == 0.0 => black_box(-1.577e-4 * (h - 11_000.0)).exp(),
                        1 => 0.0,
                        _ => black_box(theta_ratio).powf(-34.163_218_782_658_4 - k),
                    };
                }
            }
            sum += black_box(0.3 * theta_ratio).powf(black_box(s.p[10]));
            if derivative && kernel.which != Which::DxdotDu {
                sum += black_box(0.3 * theta_ratio).powf(black_box(s.p[10] - 1.0));
                sum += black_box(speed2 + 1.0).sqrt();
            }
            if kernel.which != Which::DxdotDu {
                sum += black_box(v / speed).asin() + black_box(288.0 * theta_ratio).sqrt();
                attitude(&mut sum);
            }
        }
    }
    sum
}
