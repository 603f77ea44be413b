//! One interface over the vehicles trim, linearize, modes and simulate work
//! on: the coefficient-form aircraft (12 states, controls δe, δa, δr, δT),
//! the Stevens & Lewis F-16 (13 states: the 12 body-axis states then the
//! engine power; controls throttle, elevator, aileron, rudder) and the NESC
//! F-16 (12 states; controls throttle, elevator, aileron, rudder).
//!
//! [`Vehicle`] is generic over the state and control lengths, so every array
//! keeps its size; [`LoadedVehicle`] is the enum over the model files that
//! the command line dispatches on. Names, units and orders come from the
//! generated modules through [`crate::layout`].

use nalgebra::{DMatrix, DVector, SMatrix};

use crate::aircraft::{Aircraft, F16Aircraft, Limits, NescF16Aircraft};
use crate::layout::{
    AIRCRAFT_PARAM_LEN, AIRCRAFT_PARAM_NAMES, AIRCRAFT_PARAM_UNITS, CONTROL_LEN, CONTROL_NAMES,
    CONTROL_UNITS, F16_CONTROL_LEN, F16_CONTROL_NAMES, F16_CONTROL_UNITS, F16_PARAM_LEN,
    F16_PARAM_NAMES, F16_PARAM_UNITS, F16_STATE_LEN, F16_STATE_NAMES, F16_STATE_UNITS,
    NESC_F16_CONTROL_LEN, NESC_F16_CONTROL_NAMES, NESC_F16_CONTROL_UNITS, NESC_F16_PARAM_LEN,
    NESC_F16_PARAM_NAMES, NESC_F16_PARAM_UNITS, STATE_LEN, STATE_NAMES, STATE_UNITS,
};
use crate::sparse::{scatter_ccs, Sparsity};

/// What a control does, whatever the vehicle calls it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlRole {
    /// Pitch control.
    Elevator,
    /// Roll control.
    Aileron,
    /// Yaw control.
    Rudder,
    /// Thrust (0…1).
    Throttle,
}

impl ControlRole {
    /// Every role, in the order of the JSON keys.
    pub const ALL: [ControlRole; 4] = [
        ControlRole::Elevator,
        ControlRole::Aileron,
        ControlRole::Rudder,
        ControlRole::Throttle,
    ];

    /// The role's name (`elevator`, …), as the command line and JSON use it.
    pub fn name(self) -> &'static str {
        match self {
            ControlRole::Elevator => "elevator",
            ControlRole::Aileron => "aileron",
            ControlRole::Rudder => "rudder",
            ControlRole::Throttle => "throttle",
        }
    }
}

/// A vehicle with `NX` states (the 12 body-axis states first) and `NU`
/// controls, evaluated through its generated kernels.
pub trait Vehicle<const NX: usize, const NU: usize> {
    /// State names, in array order (from the generated kernels).
    const STATE_NAMES: [&'static str; NX];
    /// State units, in array order.
    const STATE_UNITS: [&'static str; NX];
    /// Control names, in array order.
    const CONTROL_NAMES: [&'static str; NU];
    /// Control units, in array order.
    const CONTROL_UNITS: [&'static str; NU];
    /// The control array index of each role, in the order of [`ControlRole::ALL`].
    const ROLE_INDEX: [usize; 4];

    /// Human-readable name.
    fn name(&self) -> &str;
    /// The kernels' parameter array, SI.
    fn params(&self) -> &[f64];
    /// Parameter names, in array order.
    fn param_names(&self) -> &'static [&'static str];
    /// Parameter units, in array order.
    fn param_units(&self) -> &'static [&'static str];
    /// Sets one parameter by name (`--set xcg=0.30`) in the vehicle and its
    /// file's values; `None` when it has no such parameter (the names are
    /// [`Vehicle::param_names`]).
    fn set_param(&mut self, name: &str, value: f64) -> Option<()>;
    /// The file's limits (α range, control travel and rates).
    fn limits(&self) -> &Limits;
    /// Gravitational acceleration, m/s² (the model's own g).
    fn gravity(&self) -> f64;

    /// Mach number at (x, u), from the vehicle's air-data kernel (its own
    /// atmosphere: the standard one, or the F-16 book's ADC).
    fn mach(&self, x: &[f64; NX], u: &[f64; NU]) -> f64;
    /// ẋ at (x, u).
    fn xdot(&self, x: &[f64; NX], u: &[f64; NU]) -> [f64; NX];
    /// ẋ, ∂ẋ/∂x and ∂ẋ/∂u at (x, u), from the fused kernel.
    fn jacobians(
        &self,
        x: &[f64; NX],
        u: &[f64; NU],
    ) -> ([f64; NX], SMatrix<f64, NX, NX>, SMatrix<f64, NX, NU>);
    /// The steady-flight residual r(z) and ∂r/∂z of the `<vehicle>_trim_steady`
    /// kernel at unknowns z = (α, β, controls, extra states) and condition
    /// c = (V, h, γ, ψ̇, q_pull).
    /// Also returns the state it was evaluated at (position and heading zero).
    fn steady_residual(
        &self,
        z: &DVector<f64>,
        c: &[f64; 5],
    ) -> (DVector<f64>, DMatrix<f64>, [f64; NX]);
    /// The units of the unknowns z, in order (from the generated kernel).
    fn unknown_units(&self) -> &'static [&'static str];

    /// Index of the control playing `role`.
    fn control(role: ControlRole) -> usize {
        Self::ROLE_INDEX[role as usize]
    }

    /// Position limits of each control, in array order.
    fn control_limits(&self) -> [(f64, f64); NU] {
        let l = self.limits();
        let mut out = [(f64::NEG_INFINITY, f64::INFINITY); NU];
        out[Self::control(ControlRole::Elevator)] = (l.elevator_min, l.elevator_max);
        out[Self::control(ControlRole::Aileron)] = (l.aileron_min, l.aileron_max);
        out[Self::control(ControlRole::Rudder)] = (l.rudder_min, l.rudder_max);
        out[Self::control(ControlRole::Throttle)] = (l.throttle_min, l.throttle_max);
        out
    }

    /// Rate limits of each control (rad/s or 1/s), where the file gives them.
    fn control_rate_limits(&self) -> [Option<f64>; NU] {
        let l = self.limits();
        let mut out = [None; NU];
        out[Self::control(ControlRole::Elevator)] = l.elevator_rate_max;
        out[Self::control(ControlRole::Aileron)] = l.aileron_rate_max;
        out[Self::control(ControlRole::Rudder)] = l.rudder_rate_max;
        out
    }
}

/// Dense `nrow × ncol` matrix of a kernel's CCS nonzeros.
fn dense_ccs(
    nrow: usize,
    ncol: usize,
    colind: &[usize],
    row: &[usize],
    nz: &[f64],
) -> DMatrix<f64> {
    let mut out = DMatrix::zeros(nrow, ncol);
    for col in 0..ncol {
        for k in colind[col]..colind[col + 1] {
            out[(row[k], col)] = nz[k];
        }
    }
    out
}

/// The coefficient-form aircraft as a [`Vehicle`].
#[derive(Clone, Debug, PartialEq)]
pub struct CoefficientVehicle {
    /// The file it came from.
    pub aircraft: Aircraft,
    params: [f64; AIRCRAFT_PARAM_LEN],
}

impl CoefficientVehicle {
    /// The vehicle of an aircraft file, with the file's parameters.
    pub fn new(aircraft: Aircraft) -> Self {
        let params = aircraft.params();
        Self { aircraft, params }
    }

    /// The parameter array (after any [`Vehicle::set_param`]).
    pub fn param_array(&self) -> &[f64; AIRCRAFT_PARAM_LEN] {
        &self.params
    }
}

/// The methods of a [`Vehicle`] that call its generated kernels: one body for
/// every vehicle, given the state and control lengths and the kernel modules
/// (air data with a `mach` output, if the vehicle has one, ẋ, fused, steady
/// trim). A vehicle without an air-data kernel writes its own `mach`.
macro_rules! kernel_methods {
    ($nx:expr, $nu:expr, $air_data:ident, $xdot:ident, $fused:ident, $steady:ident) => {
        fn mach(&self, x: &[f64; $nx], u: &[f64; $nu]) -> f64 {
            use crate::generated::$air_data as k;
            const MACH: usize = crate::layout::index_of(&k::Y_ROW_LABELS, "mach");
            let mut y = [0.0; k::Y_NNZ];
            k::$air_data(x, u, &self.params, &mut y);
            y[MACH]
        }
        kernel_methods!($nx, $nu, $xdot, $fused, $steady);
    };
    ($nx:expr, $nu:expr, $xdot:ident, $fused:ident, $steady:ident) => {
        fn xdot(&self, x: &[f64; $nx], u: &[f64; $nu]) -> [f64; $nx] {
            let mut xdot = [0.0; $nx];
            crate::generated::$xdot::$xdot(x, u, &self.params, &mut xdot);
            xdot
        }
        fn jacobians(
            &self,
            x: &[f64; $nx],
            u: &[f64; $nu],
        ) -> ([f64; $nx], SMatrix<f64, $nx, $nx>, SMatrix<f64, $nx, $nu>) {
            use crate::generated::$fused as k;
            const DX: Sparsity = Sparsity::new(
                k::DXDOT_DX_NROW,
                k::DXDOT_DX_NCOL,
                &k::DXDOT_DX_COLIND,
                &k::DXDOT_DX_ROW,
            );
            const DU: Sparsity = Sparsity::new(
                k::DXDOT_DU_NROW,
                k::DXDOT_DU_NCOL,
                &k::DXDOT_DU_COLIND,
                &k::DXDOT_DU_ROW,
            );
            let mut xdot = [0.0; $nx];
            let (mut dx, mut du) = ([0.0; k::DXDOT_DX_NNZ], [0.0; k::DXDOT_DU_NNZ]);
            k::$fused(x, u, &self.params, &mut xdot, &mut dx, &mut du);
            let (mut a, mut b) = (SMatrix::zeros(), SMatrix::zeros());
            scatter_ccs(&DX, &dx, &mut a);
            scatter_ccs(&DU, &du, &mut b);
            (xdot, a, b)
        }
        fn steady_residual(
            &self,
            z: &DVector<f64>,
            c: &[f64; 5],
        ) -> (DVector<f64>, DMatrix<f64>, [f64; $nx]) {
            use crate::generated::$steady as k;
            let mut zz = [0.0; k::Z_NROW];
            zz.copy_from_slice(z.as_slice());
            let (mut r, mut dr, mut x) =
                ([0.0; k::R_NROW], [0.0; k::DR_DZ_NNZ], [0.0; k::X_TRIM_NNZ]);
            k::$steady(&zz, c, &self.params, &mut r, &mut dr, &mut x);
            let jac = dense_ccs(
                k::DR_DZ_NROW,
                k::DR_DZ_NCOL,
                &k::DR_DZ_COLIND,
                &k::DR_DZ_ROW,
                &dr,
            );
            (DVector::from_row_slice(&r), jac, x)
        }
        fn unknown_units(&self) -> &'static [&'static str] {
            &crate::generated::$steady::Z_ROW_UNITS
        }
    };
}

impl Vehicle<STATE_LEN, CONTROL_LEN> for CoefficientVehicle {
    const STATE_NAMES: [&'static str; STATE_LEN] = STATE_NAMES;
    const STATE_UNITS: [&'static str; STATE_LEN] = STATE_UNITS;
    const CONTROL_NAMES: [&'static str; CONTROL_LEN] = CONTROL_NAMES;
    const CONTROL_UNITS: [&'static str; CONTROL_LEN] = CONTROL_UNITS;
    const ROLE_INDEX: [usize; 4] = {
        use crate::layout::control_index as c;
        [c::ELEVATOR, c::AILERON, c::RUDDER, c::THROTTLE]
    };

    fn name(&self) -> &str {
        &self.aircraft.name
    }
    fn params(&self) -> &[f64] {
        &self.params
    }
    fn param_names(&self) -> &'static [&'static str] {
        &AIRCRAFT_PARAM_NAMES
    }
    fn param_units(&self) -> &'static [&'static str] {
        &AIRCRAFT_PARAM_UNITS
    }
    fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        self.aircraft.set_param(name, value)?;
        self.params = self.aircraft.params();
        Some(())
    }
    fn limits(&self) -> &Limits {
        &self.aircraft.limits
    }
    fn gravity(&self) -> f64 {
        self.params[crate::layout::index_of(&AIRCRAFT_PARAM_NAMES, "g")]
    }
    kernel_methods!(
        STATE_LEN,
        CONTROL_LEN,
        aircraft_air_data,
        aircraft_xdot,
        aircraft_fused,
        aircraft_trim_steady
    );
}

/// The Stevens & Lewis F-16 as a [`Vehicle`].
#[derive(Clone, Debug, PartialEq)]
pub struct F16Vehicle {
    /// The file it came from.
    pub aircraft: F16Aircraft,
    params: [f64; F16_PARAM_LEN],
}

impl F16Vehicle {
    /// The vehicle of an F-16 file, with the file's parameters.
    pub fn new(aircraft: F16Aircraft) -> Self {
        let params = aircraft.params();
        Self { aircraft, params }
    }

    /// The parameter array (after any [`Vehicle::set_param`]).
    pub fn param_array(&self) -> &[f64; F16_PARAM_LEN] {
        &self.params
    }
}

impl Vehicle<F16_STATE_LEN, F16_CONTROL_LEN> for F16Vehicle {
    const STATE_NAMES: [&'static str; F16_STATE_LEN] = F16_STATE_NAMES;
    const STATE_UNITS: [&'static str; F16_STATE_LEN] = F16_STATE_UNITS;
    const CONTROL_NAMES: [&'static str; F16_CONTROL_LEN] = F16_CONTROL_NAMES;
    const CONTROL_UNITS: [&'static str; F16_CONTROL_LEN] = F16_CONTROL_UNITS;
    const ROLE_INDEX: [usize; 4] = {
        use crate::layout::f16_control_index as c;
        [c::ELEVATOR, c::AILERON, c::RUDDER, c::THROTTLE]
    };

    fn name(&self) -> &str {
        &self.aircraft.name
    }
    fn params(&self) -> &[f64] {
        &self.params
    }
    fn param_names(&self) -> &'static [&'static str] {
        &F16_PARAM_NAMES
    }
    fn param_units(&self) -> &'static [&'static str] {
        &F16_PARAM_UNITS
    }
    fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        self.aircraft.set_param(name, value)?;
        self.params = self.aircraft.params();
        Some(())
    }
    fn limits(&self) -> &Limits {
        &self.aircraft.limits
    }
    fn gravity(&self) -> f64 {
        self.params[crate::layout::f16_param_index::G]
    }
    kernel_methods!(
        F16_STATE_LEN,
        F16_CONTROL_LEN,
        f16_air_data,
        f16_xdot,
        f16_fused,
        f16_trim_steady
    );
}

/// The NESC F-16 (the DAVE-ML model of `derive/daveml/nesc-f16/`) as a
/// [`Vehicle`]: the 12 body-axis states (no engine state), controls throttle,
/// elevator, aileron, rudder with the model files' signs.
#[derive(Clone, Debug, PartialEq)]
pub struct NescF16Vehicle {
    /// The file it came from.
    pub aircraft: NescF16Aircraft,
    params: [f64; NESC_F16_PARAM_LEN],
}

impl NescF16Vehicle {
    /// The vehicle of a NESC F-16 file, with the file's parameters.
    pub fn new(aircraft: NescF16Aircraft) -> Self {
        let params = aircraft.params();
        Self { aircraft, params }
    }

    /// The parameter array (after any [`Vehicle::set_param`]).
    pub fn param_array(&self) -> &[f64; NESC_F16_PARAM_LEN] {
        &self.params
    }
}

impl Vehicle<STATE_LEN, NESC_F16_CONTROL_LEN> for NescF16Vehicle {
    const STATE_NAMES: [&'static str; STATE_LEN] = STATE_NAMES;
    const STATE_UNITS: [&'static str; STATE_LEN] = STATE_UNITS;
    const CONTROL_NAMES: [&'static str; NESC_F16_CONTROL_LEN] = NESC_F16_CONTROL_NAMES;
    const CONTROL_UNITS: [&'static str; NESC_F16_CONTROL_LEN] = NESC_F16_CONTROL_UNITS;
    const ROLE_INDEX: [usize; 4] = {
        use crate::layout::index_of;
        let names = &NESC_F16_CONTROL_NAMES;
        [
            index_of(names, "elevator"),
            index_of(names, "aileron"),
            index_of(names, "rudder"),
            index_of(names, "throttle"),
        ]
    };

    fn name(&self) -> &str {
        &self.aircraft.name
    }
    fn params(&self) -> &[f64] {
        &self.params
    }
    fn param_names(&self) -> &'static [&'static str] {
        &NESC_F16_PARAM_NAMES
    }
    fn param_units(&self) -> &'static [&'static str] {
        &NESC_F16_PARAM_UNITS
    }
    fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        self.aircraft.set_param(name, value)?;
        self.params = self.aircraft.params();
        Some(())
    }
    fn limits(&self) -> &Limits {
        &self.aircraft.limits
    }
    fn gravity(&self) -> f64 {
        self.params[crate::layout::index_of(&NESC_F16_PARAM_NAMES, "g")]
    }
    /// The kernels' own atmosphere (US 1976 at h = −z_d, the one
    /// [`crate::atmosphere`] evaluates): the model has no air-data kernel.
    fn mach(&self, x: &[f64; STATE_LEN], _u: &[f64; NESC_F16_CONTROL_LEN]) -> f64 {
        use crate::layout::state_index as s;
        let speed = (x[s::U] * x[s::U] + x[s::V] * x[s::V] + x[s::W] * x[s::W]).sqrt();
        speed / crate::atmosphere::standard_atmosphere(-x[s::Z_D]).speed_of_sound_m_s
    }
    kernel_methods!(
        STATE_LEN,
        NESC_F16_CONTROL_LEN,
        nesc_f16_xdot,
        nesc_f16_fused,
        nesc_f16_trim_steady
    );
}

/// A vehicle loaded from any model file that has nonlinear equations.
#[derive(Clone, Debug, PartialEq)]
pub enum LoadedVehicle {
    /// A coefficient-form aircraft (`kind = "coefficients"`).
    Coefficients(Box<CoefficientVehicle>),
    /// The Stevens & Lewis F-16 (`kind = "f16"`).
    F16(Box<F16Vehicle>),
    /// The NESC F-16 (`kind = "nesc-f16"`).
    NescF16(Box<NescF16Vehicle>),
}

impl LoadedVehicle {
    /// The parameter names of the vehicle, for `--set` and its errors.
    pub fn param_names(&self) -> &'static [&'static str] {
        match self {
            LoadedVehicle::Coefficients(v) => v.param_names(),
            LoadedVehicle::F16(v) => v.param_names(),
            LoadedVehicle::NescF16(v) => v.param_names(),
        }
    }

    /// Sets one parameter by name; `None` when the vehicle has no such parameter.
    pub fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
        match self {
            LoadedVehicle::Coefficients(v) => v.set_param(name, value),
            LoadedVehicle::F16(v) => v.set_param(name, value),
            LoadedVehicle::NescF16(v) => v.set_param(name, value),
        }
    }
}
