//! The bodies the generated registry ([`super::registry`]) gives each kind:
//! [`super::VehicleFile`] for its file type, and [`super::Vehicle`] for its
//! [`super::FileVehicle`] from its kernel modules. Written once here, so a
//! kind's entry in the registry is data: a file type, a kernel prefix and
//! the control of each role.

use nalgebra::allocator::Allocator;
use nalgebra::{DMatrix, DefaultAllocator, Dim, Dyn, OMatrix};

/// Dense `nrow × ncol` matrix of a kernel's CCS nonzeros.
#[doc(hidden)]
pub fn dense_ccs(
    nrow: usize,
    ncol: usize,
    colind: &[usize],
    row: &[usize],
    nz: &[f64],
) -> DMatrix<f64> {
    dense_ccs_sized(Dyn(nrow), Dyn(ncol), colind, row, nz)
}

/// [`dense_ccs`] in a matrix of nalgebra dimensions `R × C`: `Const` ones
/// put it on the stack.
pub(crate) fn dense_ccs_sized<R: Dim, C: Dim>(
    nrow: R,
    ncol: C,
    colind: &[usize],
    row: &[usize],
    nz: &[f64],
) -> OMatrix<f64, R, C>
where
    DefaultAllocator: Allocator<R, C>,
{
    let mut out = OMatrix::zeros_generic(nrow, ncol);
    for col in 0..ncol.value() {
        for k in colind[col]..colind[col + 1] {
            out[(row[k], col)] = nz[k];
        }
    }
    out
}

/// `impl VehicleFile for $file` from the file's own fields and methods and
/// the parameter labels of kernel module `$fused`.
macro_rules! vehicle_file {
    ($file:ty, $fused:ident) => {
        impl crate::vehicle::VehicleFile for $file {
            type Params = [f64; crate::generated::$fused::P_NROW];
            const PARAM_NAMES: &'static [&'static str] = &crate::generated::$fused::P_ROW_LABELS;
            const PARAM_UNITS: &'static [&'static str] = &crate::generated::$fused::P_ROW_UNITS;
            fn name(&self) -> &str {
                &self.name
            }
            fn limits(&self) -> &crate::aircraft::Limits {
                &self.limits
            }
            fn flight_condition(&self) -> &crate::aircraft::FlightCondition {
                &self.flight_condition
            }
            fn params(&self) -> Self::Params {
                <$file>::params(self)
            }
            fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
                <$file>::set_param(self, name, value)
            }
            fn notes(&self) -> &[String] {
                <$file>::notes(self)
            }
        }
    };
}
pub(crate) use vehicle_file;

/// `impl Vehicle for $vehicle` (a type with a field `file: $file`,
/// `param_array()` and `new(file)`, as [`FileVehicle`](crate::vehicle::FileVehicle)
/// has and [`registry!`](crate::registry) writes) from its kernel modules
/// `crate::generated::{$xdot,
/// $fused, $steady}` of the calling crate, the Mach number's source (`air_data $module` with
/// a `mach` output, or `atmosphere`: the standard one at h = −z_d) and the
/// kernel label of each role's control, in the order of
/// [`ControlRole::ALL`](super::ControlRole::ALL); and, where the kind has
/// one, its batched sweep (`batched_sweep path`), its diagnosis of a
/// failed trim (`no_trim_diagnosis path`) and its own straight-flight trim
/// for a run's start (`straight_trim path`) and the aircraft its batched
/// Monte Carlo lanes fly (`montecarlo_lanes path`).
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! vehicle_kernels {
    ($vehicle:ty, $file:ty, $xdot:ident, $fused:ident, $steady:ident, $mach:ident $($air:ident)?, [$($role:literal),*] $(, batched_sweep $sweep:path)? $(, no_trim_diagnosis $diagnosis:path)? $(, straight_trim $straight:path)? $(, montecarlo_lanes $lanes:path)?) => {
        impl $crate::vehicle::Vehicle<{ crate::generated::$fused::X_NROW }, { crate::generated::$fused::U_NROW }>
            for $vehicle
        {
            const STATE_NAMES: [&'static str; crate::generated::$fused::X_NROW] = crate::generated::$fused::X_ROW_LABELS;
            const STATE_UNITS: [&'static str; crate::generated::$fused::X_NROW] = crate::generated::$fused::X_ROW_UNITS;
            const CONTROL_NAMES: [&'static str; crate::generated::$fused::U_NROW] = crate::generated::$fused::U_ROW_LABELS;
            const CONTROL_UNITS: [&'static str; crate::generated::$fused::U_NROW] = crate::generated::$fused::U_ROW_UNITS;
            const ROLE_INDEX: [usize; 4] = [$($crate::layout::index_of(&crate::generated::$fused::U_ROW_LABELS, $role)),*];

            fn name(&self) -> &str {
                $crate::vehicle::VehicleFile::name(&self.file)
            }
            fn params(&self) -> &[f64] {
                self.param_array()
            }
            fn param_names(&self) -> &'static [&'static str] {
                <$file as $crate::vehicle::VehicleFile>::PARAM_NAMES
            }
            fn param_units(&self) -> &'static [&'static str] {
                <$file as $crate::vehicle::VehicleFile>::PARAM_UNITS
            }
            fn set_param(&mut self, name: &str, value: f64) -> Option<()> {
                $crate::vehicle::VehicleFile::set_param(&mut self.file, name, value)?;
                *self = Self::new(self.file.clone());
                Some(())
            }
            fn limits(&self) -> &$crate::aircraft::Limits {
                $crate::vehicle::VehicleFile::limits(&self.file)
            }
            fn flight_condition(&self) -> &$crate::aircraft::FlightCondition {
                $crate::vehicle::VehicleFile::flight_condition(&self.file)
            }
            fn notes(&self) -> &[String] {
                $crate::vehicle::VehicleFile::notes(&self.file)
            }
            fn gravity(&self) -> f64 {
                self.param_array()[$crate::layout::index_of(&crate::generated::$fused::P_ROW_LABELS, "g")]
            }
            #[allow(unused_variables)] // `u` is unused where the atmosphere gives the Mach number.
            fn mach(&self, x: &[f64; crate::generated::$fused::X_NROW], u: &[f64; crate::generated::$fused::U_NROW]) -> f64 {
                $crate::mach!($mach $($air)?, x, u, self.param_array())
            }
            fn xdot(&self, x: &[f64; crate::generated::$fused::X_NROW], u: &[f64; crate::generated::$fused::U_NROW]) -> [f64; crate::generated::$fused::X_NROW] {
                let mut xdot = [0.0; crate::generated::$fused::X_NROW];
                crate::generated::$xdot::$xdot(x, u, self.param_array(), &mut xdot);
                xdot
            }
            fn jacobians(
                &self,
                x: &[f64; crate::generated::$fused::X_NROW],
                u: &[f64; crate::generated::$fused::U_NROW],
            ) -> (
                [f64; crate::generated::$fused::X_NROW],
                $crate::nalgebra::SMatrix<f64, { crate::generated::$fused::X_NROW }, { crate::generated::$fused::X_NROW }>,
                $crate::nalgebra::SMatrix<f64, { crate::generated::$fused::X_NROW }, { crate::generated::$fused::U_NROW }>,
            ) {
                use crate::generated::$fused as k;
                use $crate::sparse::{scatter_ccs, Sparsity};
                const DX: Sparsity = Sparsity::new(k::DXDOT_DX_NROW, k::DXDOT_DX_NCOL, &k::DXDOT_DX_COLIND, &k::DXDOT_DX_ROW);
                const DU: Sparsity = Sparsity::new(k::DXDOT_DU_NROW, k::DXDOT_DU_NCOL, &k::DXDOT_DU_COLIND, &k::DXDOT_DU_ROW);
                let mut xdot = [0.0; k::X_NROW];
                let (mut dx, mut du) = ([0.0; k::DXDOT_DX_NNZ], [0.0; k::DXDOT_DU_NNZ]);
                k::$fused(x, u, self.param_array(), &mut xdot, &mut dx, &mut du);
                let (mut a, mut b) = ($crate::nalgebra::SMatrix::zeros(), $crate::nalgebra::SMatrix::zeros());
                scatter_ccs(&DX, &dx, &mut a);
                scatter_ccs(&DU, &du, &mut b);
                (xdot, a, b)
            }
            fn steady_residual(
                &self,
                z: &$crate::nalgebra::DVector<f64>,
                c: &[f64; 5],
            ) -> ($crate::nalgebra::DVector<f64>, $crate::nalgebra::DMatrix<f64>, [f64; crate::generated::$fused::X_NROW]) {
                use crate::generated::$steady as k;
                let mut zz = [0.0; k::Z_NROW];
                zz.copy_from_slice(z.as_slice());
                let (mut r, mut dr, mut x) = ([0.0; k::R_NROW], [0.0; k::DR_DZ_NNZ], [0.0; k::X_TRIM_NNZ]);
                k::$steady(&zz, c, self.param_array(), &mut r, &mut dr, &mut x);
                let jac = $crate::vehicle::kernels::dense_ccs(k::DR_DZ_NROW, k::DR_DZ_NCOL, &k::DR_DZ_COLIND, &k::DR_DZ_ROW, &dr);
                ($crate::nalgebra::DVector::from_row_slice(&r), jac, x)
            }
            fn unknown_units(&self) -> &'static [&'static str] {
                &crate::generated::$steady::Z_ROW_UNITS
            }
            $(
            fn batched_sweep(&self, requests: &[$crate::trim::TrimRequest]) -> Option<Vec<$crate::sweep::Outcome>> {
                Some($sweep(&self.file, requests))
            }
            )?
            #[allow(unused_variables)] // `u` is unused where the state gives the air data.
            fn sample_air_data(&self, x: &[f64; crate::generated::$fused::X_NROW], u: &[f64; crate::generated::$fused::U_NROW]) -> [f64; 4] {
                $crate::sample_air_data!($mach $($air)?, x, u, self.param_array())
            }
            $(
            fn start_trim(
                &self,
                request: &$crate::trim::steady::SteadyRequest,
            ) -> Result<$crate::trim::steady::SteadyTrim<{ crate::generated::$fused::X_NROW }, { crate::generated::$fused::U_NROW }>, $crate::trim::steady::SteadyTrimError> {
                $straight(self, request)
            }
            )?
            $(
            fn explain_no_trim(&self, request: &$crate::trim::steady::SteadyRequest) -> Option<String> {
                $diagnosis(&self.file, request)
            }
            )?
            $(
            fn montecarlo_lanes(&self) -> Option<$crate::aircraft::Aircraft> {
                Some($lanes(&self.file))
            }
            )?
        }
    };
}

/// [`vehicle_kernels!`](crate::vehicle_kernels) for this crate's
/// [`FileVehicle`](super::FileVehicle) of `$file`.
macro_rules! file_vehicle {
    ($file:ty, $($rest:tt)*) => {
        $crate::vehicle_kernels!($crate::vehicle::FileVehicle<$file>, $file, $($rest)*);
    };
}
pub(crate) use file_vehicle;

/// The Mach number of a vehicle at (x, u): its air-data kernel's `mach`
/// output, or the standard atmosphere's speed of sound at h = −z_d.
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! mach {
    (air_data $air:ident, $x:expr, $u:expr, $p:expr) => {{
        use crate::generated::$air as k;
        const MACH: usize = $crate::layout::index_of(&k::Y_ROW_LABELS, "mach");
        let mut y = [0.0; k::Y_NNZ];
        k::$air($x, $u, $p, &mut y);
        y[MACH]
    }};
    (atmosphere, $x:expr, $u:expr, $p:expr) => {{
        $crate::vehicle::kernels::atmosphere_mach($x)
    }};
}

/// V, α, β, h of a vehicle at (x, u) in still air: the first four outputs
/// of its air-data kernel (which are those, by name: a test checks), or
/// from the state.
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! sample_air_data {
    (air_data $air:ident, $x:expr, $u:expr, $p:expr) => {{
        use crate::generated::$air as k;
        let mut y = [0.0; k::Y_NNZ];
        k::$air($x, $u, $p, &mut y);
        [y[0], y[1], y[2], y[3]]
    }};
    (atmosphere, $x:expr, $u:expr, $p:expr) => {{
        $crate::vehicle::kernels::air_data_of_state($x)
    }};
}

/// V, α, β, h from the body velocity and z_d, in still air.
#[doc(hidden)]
pub fn air_data_of_state(x: &[f64]) -> [f64; 4] {
    use crate::layout::state_index as s;
    let (u, v, w) = (x[s::U], x[s::V], x[s::W]);
    let speed = (u * u + v * v + w * w).sqrt();
    [speed, w.atan2(u), (v / speed).asin(), -x[s::Z_D]]
}

/// |v| over the standard atmosphere's speed of sound at h = −z_d.
#[doc(hidden)]
pub fn atmosphere_mach(x: &[f64]) -> f64 {
    use crate::layout::state_index as s;
    let speed = (x[s::U] * x[s::U] + x[s::V] * x[s::V] + x[s::W] * x[s::W]).sqrt();
    speed / crate::atmosphere::standard_atmosphere(-x[s::Z_D]).speed_of_sound_m_s
}

/// `impl RoundEarthVehicle for $vehicle` (as for [`vehicle_kernels!`](crate::vehicle_kernels))
/// from its round-Earth kernel modules in the calling crate's `crate::generated`: the force and moment `$force` (reading `air`, the air
/// data alone, or `motion`, also s = the free air acceleration, the
/// inertial rates and the own states), the wings-level trim `$trim` and the
/// mass properties `$earth`. Each takes a leading slice of the vehicle's
/// parameters (its `P_NNZ` first), as derive composes them.
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! round_earth_kernels {
    ($vehicle:ty, $force:ident, $force_jacobian:ident, $trim:ident, $earth:ident, $reads:ident) => {
        impl
            $crate::vehicle::RoundEarthVehicle<
                { crate::generated::$trim::X_TRIM_NNZ },
                { crate::generated::$force::U_NNZ },
                { crate::generated::$trim::Z_NNZ },
            > for $vehicle
        {
            const UNKNOWN_NAMES: [&'static str; crate::generated::$trim::Z_NNZ] =
                crate::generated::$trim::Z_ROW_LABELS;
            const STATE_NAMES: [&'static str; crate::generated::$trim::X_TRIM_NNZ] =
                crate::generated::$trim::X_TRIM_ROW_LABELS;
            const CONTROL_NAMES: [&'static str; crate::generated::$force::U_NNZ] =
                crate::generated::$force::U_ROW_LABELS;

            fn vehicle_name(&self) -> &str {
                $crate::vehicle::VehicleFile::name(&self.file)
            }
            fn earth_parameters(&self) -> [f64; 7] {
                use crate::generated::$earth as k;
                let p = self.param_array().as_ref();
                let mut out = [0.0; 7];
                k::$earth(&core::array::from_fn(|i| p[i]), &mut out);
                out
            }
            fn wings_level(
                &self,
                z: &$crate::nalgebra::SVector<f64, { crate::generated::$trim::Z_NNZ }>,
                c: &[f64; 7],
            ) -> $crate::simulate::WingsLevelEvaluation<
                { crate::generated::$trim::Z_NNZ },
                { crate::generated::$trim::X_TRIM_NNZ },
            > {
                use crate::generated::$trim as k;
                use $crate::sparse::{scatter_ccs, Sparsity};
                const DR: Sparsity = Sparsity::new(
                    k::DR_DZ_NROW,
                    k::DR_DZ_NCOL,
                    &k::DR_DZ_COLIND,
                    &k::DR_DZ_ROW,
                );
                let p = self.param_array().as_ref();
                let (mut r, mut dr, mut x) =
                    ([0.0; k::R_NNZ], [0.0; k::DR_DZ_NNZ], [0.0; k::X_TRIM_NNZ]);
                k::$trim(
                    &(*z).into(),
                    c,
                    &core::array::from_fn(|i| p[i]),
                    &mut r,
                    &mut dr,
                    &mut x,
                );
                let mut jacobian = $crate::nalgebra::SMatrix::zeros();
                scatter_ccs(&DR, &dr, &mut jacobian);
                $crate::simulate::WingsLevelEvaluation {
                    r: r.into(),
                    jacobian,
                    state: x,
                }
            }
            fn trim_controls(
                &self,
                z: &[f64; crate::generated::$trim::Z_NNZ],
            ) -> [f64; crate::generated::$force::U_NNZ] {
                use crate::generated::{$force as f, $trim as k};
                const THROTTLE: usize =
                    $crate::layout::index_of(&f::U_ROW_LABELS, k::Z_ROW_LABELS[1]);
                const ELEVATOR: usize =
                    $crate::layout::index_of(&f::U_ROW_LABELS, k::Z_ROW_LABELS[2]);
                let mut u = [0.0; f::U_NNZ];
                u[THROTTLE] = z[1];
                u[ELEVATOR] = z[2];
                u
            }
            fn trim_travel(&self) -> [(f64, f64); 2] {
                let l = $crate::vehicle::VehicleFile::limits(&self.file);
                [
                    (l.throttle_min, l.throttle_max),
                    (l.elevator_min, l.elevator_max),
                ]
            }
            fn force_moment(
                &self,
                air: &[f64; 9],
                a0: &[f64; 3],
                x: &[f64; crate::generated::$trim::X_TRIM_NNZ],
                u: &[f64; crate::generated::$force::U_NNZ],
                xdot: &mut [f64; crate::generated::$trim::X_TRIM_NNZ],
            ) -> [f64; 6] {
                use crate::generated::$force as k;
                let p = self.param_array().as_ref();
                let p: [f64; k::P_NNZ] = core::array::from_fn(|i| p[i]);
                let mut y = [0.0; k::Y_NNZ];
                $crate::round_earth_call!($reads, $force, air, a0, x, u, &p, &mut y);
                for (rate, value) in xdot[13..].iter_mut().zip(&y[6..]) {
                    *rate = *value;
                }
                [y[0], y[1], y[2], y[3], y[4], y[5]]
            }
            fn force_moment_jacobian(
                &self,
                air: &[f64; 9],
                a0: &[f64; 3],
                x: &[f64; crate::generated::$trim::X_TRIM_NNZ],
                u: &[f64; crate::generated::$force::U_NNZ],
            ) -> $crate::vehicle::ForceMomentJacobian {
                let p = self.param_array().as_ref();
                $crate::round_earth_jacobian_call!($reads, $force_jacobian, air, a0, x, u, p)
            }
        }
    };
}

/// [`round_earth_kernels!`](crate::round_earth_kernels) for this crate's
/// [`FileVehicle`](super::FileVehicle) of `$file`.
macro_rules! round_earth_vehicle {
    ($file:ty, $($rest:tt)*) => {
        $crate::round_earth_kernels!($crate::vehicle::FileVehicle<$file>, $($rest)*);
    };
}
pub(crate) use round_earth_vehicle;

/// One call of a force-and-moment Jacobian kernel, as
/// [`round_earth_call!`](crate::round_earth_call) calls its kernel: its
/// Jacobians dense.
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! round_earth_jacobian_call {
    (motion, $jacobian:ident, $air:expr, $a0:expr, $x:expr, $u:expr, $p:expr) => {{
        use crate::generated::$jacobian as k;
        let (a0, x, p) = ($a0, $x, $p);
        let s: [f64; k::S_NNZ] =
            core::array::from_fn(|i| if i < 3 { a0[i] } else { x[10 + i - 3] });
        let p: [f64; k::P_NNZ] = core::array::from_fn(|i| p[i]);
        let (mut dx, mut ds, mut du) = (
            [0.0; k::DY_DX_NNZ],
            [0.0; k::DY_DS_NNZ],
            [0.0; k::DY_DU_NNZ],
        );
        k::$jacobian($air, &s, $u, &p, &mut dx, &mut ds, &mut du);
        let motion = $crate::vehicle::kernels::dense_ccs(
            k::DY_DS_NROW,
            k::DY_DS_NCOL,
            &k::DY_DS_COLIND,
            &k::DY_DS_ROW,
            &ds,
        );
        $crate::force_moment_jacobian_of!(k, dx, du, motion)
    }};
    (air, $jacobian:ident, $air:expr, $a0:expr, $x:expr, $u:expr, $p:expr) => {{
        use crate::generated::$jacobian as k;
        let (_, x, p) = ($a0, $x, $p);
        let p: [f64; k::P_NNZ] = core::array::from_fn(|i| p[i]);
        let (mut dx, mut du) = ([0.0; k::DY_DX_NNZ], [0.0; k::DY_DU_NNZ]);
        k::$jacobian($air, $u, &p, &mut dx, &mut du);
        let motion = $crate::nalgebra::DMatrix::zeros(k::DY_DX_NROW, 6 + x.len() - 13);
        $crate::force_moment_jacobian_of!(k, dx, du, motion)
    }};
}

/// The [`ForceMomentJacobian`](crate::vehicle::ForceMomentJacobian) of the
/// Jacobian kernel module `$k`'s nonzeros `$dx` (air data), `$du`
/// (controls) and the dense `$motion`.
#[doc(hidden)]
#[macro_export]
macro_rules! force_moment_jacobian_of {
    ($k:ident, $dx:ident, $du:ident, $motion:ident) => {
        $crate::vehicle::ForceMomentJacobian {
            air: $crate::vehicle::kernels::dense_ccs(
                $k::DY_DX_NROW,
                $k::DY_DX_NCOL,
                &$k::DY_DX_COLIND,
                &$k::DY_DX_ROW,
                &$dx,
            ),
            motion: $motion,
            controls: $crate::vehicle::kernels::dense_ccs(
                $k::DY_DU_NROW,
                $k::DY_DU_NCOL,
                &$k::DY_DU_COLIND,
                &$k::DY_DU_ROW,
                &$du,
            ),
        }
    };
}

/// One call of a force-and-moment kernel: with s = (a₀, the inertial
/// rates x[10..13], the own states x[13..]) where it reads them (`motion`),
/// the air data alone (`air`).
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! round_earth_call {
    (motion, $force:ident, $air:expr, $a0:expr, $x:expr, $u:expr, $p:expr, $y:expr) => {{
        use crate::generated::$force as k;
        let (a0, x) = ($a0, $x);
        let s: [f64; k::S_NNZ] =
            core::array::from_fn(|i| if i < 3 { a0[i] } else { x[10 + i - 3] });
        k::$force($air, &s, $u, $p, $y);
    }};
    (air, $force:ident, $air:expr, $a0:expr, $x:expr, $u:expr, $p:expr, $y:expr) => {{
        let _ = ($a0, $x);
        crate::generated::$force::$force($air, $u, $p, $y);
    }};
}
