//! Every vehicle kind over a round Earth (docs/conventions.md, "Round-Earth
//! vehicles"): [`RoundEarthVehicle`], implemented for each kind's
//! [`FileVehicle`](super::FileVehicle) by the registry from its kernels
//! `<prefix>_force_moment`, `<prefix>_wgs84_trim` and
//! `<prefix>_earth_parameters` (`round_earth_vehicle!` in `kernels.rs`),
//! and reached through [`AnyVehicle::visit_round_earth`](super::AnyVehicle::visit_round_earth).

use nalgebra::{Const, DMatrix, DimMin, SVector};

use crate::simulate::WingsLevelEvaluation;

/// A vehicle over a round Earth. Its state is the Earth's 13 (ECEF position,
/// Earth-relative velocity, q_BE, inertial rates) and then its own (`NS` in
/// all); `NU` controls; `NZ` unknowns of its wings-level trim over WGS-84
/// (θ, throttle, elevator, its own states).
pub trait RoundEarthVehicle<const NS: usize, const NU: usize, const NZ: usize>: Sync {
    /// The trim's unknowns, by the kernel's labels.
    const UNKNOWN_NAMES: [&'static str; NZ];
    /// The state's names: the Earth's 13, then the vehicle's own.
    const STATE_NAMES: [&'static str; NS];
    /// The controls, by the kernel's labels.
    const CONTROL_NAMES: [&'static str; NU];

    /// The file's name of the vehicle.
    fn vehicle_name(&self) -> &str;
    /// Mass and inertia for `earth_*_xdot` (m, Ix, Iy, Iz, Ixy, Iyz, Ixz).
    fn earth_parameters(&self) -> [f64; 7];
    /// The wings-level trim residual over WGS-84, its Jacobian and the
    /// state at the unknowns `z` and the condition `c` (lat, lon, h, v_N,
    /// v_E, v_D, ψ).
    fn wings_level(&self, z: &SVector<f64, NZ>, c: &[f64; 7]) -> WingsLevelEvaluation<NZ, NS>;
    /// The controls of a trim: its throttle and elevator, the others zero.
    fn trim_controls(&self, z: &[f64; NZ]) -> [f64; NU];
    /// The file's travel of the throttle and the elevator (z[1], z[2]).
    fn trim_travel(&self) -> [(f64, f64); 2];
    /// Force (N) and moment (N·m) at the output kernel's air data `air`
    /// (u_a, v_a, w_a, p_e, q_e, r_e, h, ρ, a), the free air acceleration
    /// `a0`, the state `x` and controls `u`; the own states' rates go to
    /// `xdot[13..]`.
    fn force_moment(
        &self,
        air: &[f64; 9],
        a0: &[f64; 3],
        x: &[f64; NS],
        u: &[f64; NU],
        xdot: &mut [f64; NS],
    ) -> [f64; 6];
    /// The Jacobians of [`force_moment`](Self::force_moment)'s force,
    /// moment and own-state rates at the same arguments
    /// (`<prefix>_force_moment_jacobian`).
    fn force_moment_jacobian(
        &self,
        air: &[f64; 9],
        a0: &[f64; 3],
        x: &[f64; NS],
        u: &[f64; NU],
    ) -> ForceMomentJacobian;
}

/// A force-and-moment kernel's Jacobians at one point, dense. Rows: the
/// force (N), the moment (N·m), then the rates of the vehicle's own states.
#[derive(Clone, Debug, PartialEq)]
pub struct ForceMomentJacobian {
    /// With respect to the air data (u_a, v_a, w_a, p_e, q_e, r_e, h, ρ, a).
    pub air: DMatrix<f64>,
    /// With respect to s: the free air acceleration a₀, the inertial rates
    /// (x[10..13]) and the own states (x[13..]); zero for a kernel that
    /// reads the air data alone.
    pub motion: DMatrix<f64>,
    /// With respect to the controls.
    pub controls: DMatrix<f64>,
}

/// Work on a vehicle over a round Earth, compiled for its sizes.
pub trait RoundEarthVisitor {
    /// What the work gives.
    type Output;
    /// Does the work. (The bound lets nalgebra factor NZ × NZ matrices.)
    fn visit<V: RoundEarthVehicle<NS, NU, NZ>, const NS: usize, const NU: usize, const NZ: usize>(
        self,
        vehicle: &V,
    ) -> Self::Output
    where
        Const<NZ>: DimMin<Const<NZ>, Output = Const<NZ>>;
}
