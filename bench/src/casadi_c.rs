//! CasADi's own generated C, compiled by build.rs with `-O3` when
//! `FLIGHTGEN_BENCH_CASADI_C_DIR` points at it (scripts/bench does).
//!
//! Each function has CasADi's calling convention:
//! `int f(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem)`.

/// `casadi_int` as CasADi's generated C defines it by default (`long long int`).
type CasadiInt = i64;

/// A CasADi C function with its work arrays, ready to call.
#[derive(Clone, Copy)]
pub struct CFunction {
    eval: unsafe extern "C" fn(
        *const *const f64,
        *const *mut f64,
        *mut CasadiInt,
        *mut f64,
        i32,
    ) -> i32,
    work:
        unsafe extern "C" fn(*mut CasadiInt, *mut CasadiInt, *mut CasadiInt, *mut CasadiInt) -> i32,
}

/// Work arrays large enough for every benchmarked function (checked).
pub struct Workspace {
    iw: [CasadiInt; 64],
    w: Vec<f64>,
}

impl Workspace {
    pub fn new() -> Self {
        Workspace {
            iw: [0; 64],
            w: vec![0.0; 1 << 16],
        }
    }
}

impl CFunction {
    /// Checks the function's declared work sizes against ours, for [`call`](Self::call).
    pub fn check(&self, n_in: usize, n_out: usize, workspace: &Workspace) {
        self.check_slots::<ARGS>(n_in, n_out, workspace);
    }

    /// Checks the function's declared work sizes against ours, with `A`
    /// argument and result slots ([`call_with`](Self::call_with)).
    pub fn check_slots<const A: usize>(&self, n_in: usize, n_out: usize, workspace: &Workspace) {
        let (mut sz_arg, mut sz_res, mut sz_iw, mut sz_w) = (0, 0, 0, 0);
        // SAFETY: CasADi's `_work` only writes the four sizes.
        let status = unsafe { (self.work)(&mut sz_arg, &mut sz_res, &mut sz_iw, &mut sz_w) };
        assert_eq!(status, 0);
        assert!(
            sz_arg as usize <= A && sz_res as usize <= A,
            "CasADi needs {sz_arg} argument and {sz_res} result slots, more than {A}"
        );
        assert!(n_in <= A && n_out <= A);
        assert!(sz_iw as usize <= workspace.iw.len() && sz_w as usize <= workspace.w.len());
    }

    /// Calls the function on `inputs` writing `outputs`.
    #[inline(always)]
    pub fn call(&self, inputs: &[&[f64]], outputs: &mut [&mut [f64]], workspace: &mut Workspace) {
        self.call_with::<ARGS>(inputs, outputs, workspace);
    }

    /// [`call`](Self::call) with `A` argument and result slots: a function
    /// that calls others (the F-16's interpolants and their Jacobians) uses
    /// the slots past its own inputs and outputs for the calls' pointers.
    #[inline(always)]
    pub fn call_with<const A: usize>(
        &self,
        inputs: &[&[f64]],
        outputs: &mut [&mut [f64]],
        workspace: &mut Workspace,
    ) {
        let mut arg = [core::ptr::null::<f64>(); A];
        let mut res = [core::ptr::null_mut::<f64>(); A];
        for (slot, input) in arg.iter_mut().zip(inputs) {
            *slot = input.as_ptr();
        }
        for (slot, output) in res.iter_mut().zip(outputs.iter_mut()) {
            *slot = output.as_mut_ptr();
        }
        // SAFETY: every pointer is valid for the sizes CasADi's sparsity
        // patterns declare (the same as the generated kernels', checked by the
        // agreement test before timing), and the work arrays and the slots
        // are at least as large as `_work` says (`check_slots`).
        let status = unsafe {
            (self.eval)(
                arg.as_ptr(),
                res.as_ptr(),
                workspace.iw.as_mut_ptr(),
                workspace.w.as_mut_ptr(),
                0,
            )
        };
        debug_assert_eq!(status, 0);
    }
}

/// Argument and result slots of [`CFunction::call`].
const ARGS: usize = 8;
/// Argument and result slots for the F-16s' functions (CasADi 3.8.2 asks
/// for 9 arguments in ∂ẋ/∂x of either; checked).
pub const WIDE_ARGS: usize = 16;

macro_rules! c_functions {
    ($($name:ident / $work:ident),* $(,)?) => {
        extern "C" {
            $(
                fn $name(arg: *const *const f64, res: *const *mut f64, iw: *mut CasadiInt, w: *mut f64, mem: i32) -> i32;
                fn $work(sz_arg: *mut CasadiInt, sz_res: *mut CasadiInt, sz_iw: *mut CasadiInt, sz_w: *mut CasadiInt) -> i32;
            )*
        }

        /// The CasADi C function generated for kernel `name`.
        pub fn lookup(name: &str) -> Option<CFunction> {
            match name {
                $(stringify!($name) => Some(CFunction { eval: $name, work: $work }),)*
                _ => None,
            }
        }
    };
}

c_functions! {
    rigid_body_xdot / rigid_body_xdot_work,
    rigid_body_dxdot_dx / rigid_body_dxdot_dx_work,
    rigid_body_dxdot_du / rigid_body_dxdot_du_work,
    rigid_body_fused / rigid_body_fused_work,
    aircraft_xdot / aircraft_xdot_work,
    aircraft_dxdot_dx / aircraft_dxdot_dx_work,
    aircraft_dxdot_du / aircraft_dxdot_du_work,
    aircraft_fused / aircraft_fused_work,
    f16_xdot / f16_xdot_work,
    f16_dxdot_dx / f16_dxdot_dx_work,
    f16_dxdot_du / f16_dxdot_du_work,
    f16_fused / f16_fused_work,
    nesc_f16_xdot / nesc_f16_xdot_work,
    nesc_f16_dxdot_dx / nesc_f16_dxdot_dx_work,
    nesc_f16_dxdot_du / nesc_f16_dxdot_du_work,
    nesc_f16_fused / nesc_f16_fused_work,
    earth_wgs84_xdot / earth_wgs84_xdot_work,
    table_dlda / table_dlda_work,
}
