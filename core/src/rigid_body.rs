//! Typed layer over the rigid-body kernels.
//!
//! The generated kernels in [`crate::generated`] exchange flat arrays in the
//! orders of [`crate::layout`]. This module names those entries
//! ([`State`], [`ForcesMoments`]), checks the parameters once
//! ([`RigidBodyParams`], [`FullInertiaParams`]) and turns the kernels'
//! compressed-column Jacobians into dense nalgebra matrices.

use core::fmt;

use nalgebra::SMatrix;

use crate::generated::{
    rigid_body_full_tensor_fused, rigid_body_full_tensor_xdot, rigid_body_fused, rigid_body_xdot,
};
use crate::layout::{
    FORCE_MOMENT_LEN, FULL_INERTIA_PARAM_LEN, FULL_INERTIA_PARAM_NAMES, RIGID_BODY_PARAM_LEN,
    RIGID_BODY_PARAM_NAMES, STATE_LEN,
};
use crate::sparse::{scatter_ccs, Sparsity};

/// The rigid-body state: body-axis velocity and rates, Euler angles, position
/// in flat-earth north-east-down axes.
///
/// A state derivative is returned as a `State` as well; each field then holds
/// the time derivative of that quantity, in its unit per second.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct State {
    /// Body-axis velocity along x (forward), m/s.
    pub u: f64,
    /// Body-axis velocity along y (right wing), m/s.
    pub v: f64,
    /// Body-axis velocity along z (down), m/s.
    pub w: f64,
    /// Roll rate, about body x, rad/s.
    pub p: f64,
    /// Pitch rate, about body y, rad/s.
    pub q: f64,
    /// Yaw rate, about body z, rad/s.
    pub r: f64,
    /// Bank angle φ, rad.
    pub phi: f64,
    /// Pitch angle θ, rad; the Euler kinematics are singular at ±π/2.
    pub theta: f64,
    /// Heading ψ, rad; not wrapped.
    pub psi: f64,
    /// Position north, m.
    pub x_n: f64,
    /// Position east, m.
    pub y_e: f64,
    /// Position down, m (altitude is `-z_d`).
    pub z_d: f64,
}

impl State {
    /// From an array in the order of [`STATE_NAMES`](crate::layout::STATE_NAMES).
    pub const fn from_array(x: [f64; STATE_LEN]) -> Self {
        let [u, v, w, p, q, r, phi, theta, psi, x_n, y_e, z_d] = x;
        Self {
            u,
            v,
            w,
            p,
            q,
            r,
            phi,
            theta,
            psi,
            x_n,
            y_e,
            z_d,
        }
    }

    /// To an array in the order of [`STATE_NAMES`](crate::layout::STATE_NAMES).
    pub const fn to_array(&self) -> [f64; STATE_LEN] {
        [
            self.u, self.v, self.w, self.p, self.q, self.r, self.phi, self.theta, self.psi,
            self.x_n, self.y_e, self.z_d,
        ]
    }
}

impl From<[f64; STATE_LEN]> for State {
    fn from(x: [f64; STATE_LEN]) -> Self {
        Self::from_array(x)
    }
}

impl From<State> for [f64; STATE_LEN] {
    fn from(state: State) -> Self {
        state.to_array()
    }
}

/// Net aerodynamic and propulsive force and moment about the centre of mass,
/// body axes. Gravity is not included: the equations add it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ForcesMoments {
    /// Force along body x (forward), X, N.
    pub x_force: f64,
    /// Force along body y (right wing), Y, N.
    pub y_force: f64,
    /// Force along body z (down), Z, N.
    pub z_force: f64,
    /// Rolling moment about body x, L, N·m.
    pub rolling_moment: f64,
    /// Pitching moment about body y, M, N·m.
    pub pitching_moment: f64,
    /// Yawing moment about body z, N, N·m.
    pub yawing_moment: f64,
}

impl ForcesMoments {
    /// From an array in the order of [`FORCE_MOMENT_NAMES`](crate::layout::FORCE_MOMENT_NAMES).
    pub const fn from_array(u: [f64; FORCE_MOMENT_LEN]) -> Self {
        let [x_force, y_force, z_force, rolling_moment, pitching_moment, yawing_moment] = u;
        Self {
            x_force,
            y_force,
            z_force,
            rolling_moment,
            pitching_moment,
            yawing_moment,
        }
    }

    /// To an array in the order of [`FORCE_MOMENT_NAMES`](crate::layout::FORCE_MOMENT_NAMES).
    pub const fn to_array(&self) -> [f64; FORCE_MOMENT_LEN] {
        [
            self.x_force,
            self.y_force,
            self.z_force,
            self.rolling_moment,
            self.pitching_moment,
            self.yawing_moment,
        ]
    }
}

impl From<[f64; FORCE_MOMENT_LEN]> for ForcesMoments {
    fn from(u: [f64; FORCE_MOMENT_LEN]) -> Self {
        Self::from_array(u)
    }
}

impl From<ForcesMoments> for [f64; FORCE_MOMENT_LEN] {
    fn from(forces: ForcesMoments) -> Self {
        forces.to_array()
    }
}

/// Why a set of mass properties was rejected.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamsError {
    /// A parameter is NaN or infinite; the name is as in [`RIGID_BODY_PARAM_NAMES`].
    NotFinite(&'static str),
    /// The mass is not positive.
    NonPositiveMass,
    /// Gravity is negative.
    NegativeGravity,
    /// A moment of inertia is not positive; the name is as in [`RIGID_BODY_PARAM_NAMES`].
    NonPositiveInertia(&'static str),
    /// A moment of inertia exceeds the sum of the other two, which no mass
    /// distribution allows (`Ix + Iy − Iz = 2∫z² dm ≥ 0`, and so on).
    TriangleInequality,
    /// The inertia tensor is not positive definite: for a symmetric vehicle
    /// `Ix Iz ≤ Ixz²`, so the roll and yaw equations cannot be solved.
    NotPositiveDefinite,
}

impl fmt::Display for ParamsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NotFinite(name) => write!(f, "{name} is not finite"),
            Self::NonPositiveMass => f.write_str("mass must be positive"),
            Self::NegativeGravity => f.write_str("gravity must not be negative"),
            Self::NonPositiveInertia(name) => write!(f, "{name} must be positive"),
            Self::TriangleInequality => {
                f.write_str("each moment of inertia must not exceed the sum of the other two")
            }
            Self::NotPositiveDefinite => f.write_str("the inertia tensor is not positive definite"),
        }
    }
}

impl std::error::Error for ParamsError {}

/// The [`ParamsError`] for a rule of `crate::aircraft::validate` (the rules
/// aircraft and scenario files are checked with) that the parameter at
/// `index` broke; `names` are the parameters' names.
fn params_error(
    index: usize,
    reason: crate::aircraft::Reason,
    names: &[&'static str],
) -> ParamsError {
    use crate::aircraft::Reason;
    match (reason, index) {
        (Reason::NotFinite, _) => ParamsError::NotFinite(names[index]),
        (Reason::NotPositive, 0) => ParamsError::NonPositiveMass,
        (Reason::Negative, _) => ParamsError::NegativeGravity,
        (Reason::NotPositive, _) => ParamsError::NonPositiveInertia(names[index]),
        (Reason::InertiaTriangle, _) => ParamsError::TriangleInequality,
        _ => ParamsError::NotPositiveDefinite,
    }
}

/// Mass properties of a vehicle with left/right symmetry (`Ixy = Iyz = 0`),
/// body axes, and the gravity it flies in. Checked on construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidBodyParams {
    mass: f64,
    gravity: f64,
    ix: f64,
    iy: f64,
    iz: f64,
    ixz: f64,
}

impl RigidBodyParams {
    /// Checks and stores the parameters: every value finite, `mass > 0`,
    /// `gravity ≥ 0`, `Ix, Iy, Iz > 0` meeting the triangle inequalities, and
    /// `Ix Iz > Ixz²` (so that `Γ = Ix Iz − Ixz² > 0`).
    ///
    /// `mass` in kg, `gravity` in m/s², the moments and the product of inertia
    /// `ixz = ∫ x z dm` in kg·m².
    pub fn new(
        mass: f64,
        gravity: f64,
        ix: f64,
        iy: f64,
        iz: f64,
        ixz: f64,
    ) -> Result<Self, ParamsError> {
        let params = [mass, gravity, ix, iy, iz, ixz];
        crate::aircraft::validate::symmetric_rigid_body(&params).map_err(|(index, broken)| {
            params_error(index, broken.reason, &RIGID_BODY_PARAM_NAMES)
        })?;
        Ok(Self {
            mass,
            gravity,
            ix,
            iy,
            iz,
            ixz,
        })
    }

    /// From an array in the order of [`RIGID_BODY_PARAM_NAMES`], with the checks of
    /// [`RigidBodyParams::new`].
    pub fn from_array(p: [f64; RIGID_BODY_PARAM_LEN]) -> Result<Self, ParamsError> {
        let [mass, gravity, ix, iy, iz, ixz] = p;
        Self::new(mass, gravity, ix, iy, iz, ixz)
    }

    /// The kernels' parameter array, in the order of [`RIGID_BODY_PARAM_NAMES`].
    pub const fn to_array(&self) -> [f64; RIGID_BODY_PARAM_LEN] {
        [self.mass, self.gravity, self.ix, self.iy, self.iz, self.ixz]
    }

    /// Mass m, kg.
    pub const fn mass(&self) -> f64 {
        self.mass
    }
    /// Gravitational acceleration g, m/s².
    pub const fn gravity(&self) -> f64 {
        self.gravity
    }
    /// Moment of inertia about body x, `Ix = ∫(y² + z²) dm`, kg·m².
    pub const fn ix(&self) -> f64 {
        self.ix
    }
    /// Moment of inertia about body y, `Iy = ∫(z² + x²) dm`, kg·m².
    pub const fn iy(&self) -> f64 {
        self.iy
    }
    /// Moment of inertia about body z, `Iz = ∫(x² + y²) dm`, kg·m².
    pub const fn iz(&self) -> f64 {
        self.iz
    }
    /// Product of inertia `Ixz = ∫ x z dm` (positive integral), kg·m².
    pub const fn ixz(&self) -> f64 {
        self.ixz
    }

    /// The state derivative ẋ under `forces` (`rigid_body_xdot`).
    pub fn state_derivative(&self, state: &State, forces: &ForcesMoments) -> State {
        let mut xdot = [0.0; STATE_LEN];
        rigid_body_xdot::rigid_body_xdot(
            &state.to_array(),
            &forces.to_array(),
            &self.to_array(),
            &mut xdot,
        );
        State::from_array(xdot)
    }

    /// The state derivative and its exact Jacobians, from one call of the
    /// fused kernel (`rigid_body_fused`).
    pub fn jacobians(&self, state: &State, forces: &ForcesMoments) -> Jacobians {
        use rigid_body_fused as k;
        let mut xdot = [0.0; STATE_LEN];
        let mut dxdot_dx = [0.0; k::DXDOT_DX_NNZ];
        let mut dxdot_du = [0.0; k::DXDOT_DU_NNZ];
        k::rigid_body_fused(
            &state.to_array(),
            &forces.to_array(),
            &self.to_array(),
            &mut xdot,
            &mut dxdot_dx,
            &mut dxdot_du,
        );
        Jacobians::scatter(xdot, &FUSED_DXDOT_DX, &dxdot_dx, &FUSED_DXDOT_DU, &dxdot_du)
    }
}

/// Mass properties of a vehicle without left/right symmetry, body axes, and
/// the gravity it flies in. Checked on construction.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FullInertiaParams {
    mass: f64,
    gravity: f64,
    ix: f64,
    iy: f64,
    iz: f64,
    ixy: f64,
    iyz: f64,
    ixz: f64,
}

impl FullInertiaParams {
    /// Checks and stores the parameters: every value finite, `mass > 0`,
    /// `gravity ≥ 0`, `Ix, Iy, Iz > 0` meeting the triangle inequalities, and
    /// the tensor `[[Ix, −Ixy, −Ixz], [−Ixy, Iy, −Iyz], [−Ixz, −Iyz, Iz]]`
    /// positive definite (leading minors positive), so that it can be inverted.
    ///
    /// `mass` in kg, `gravity` in m/s², moments and products of inertia
    /// (`ixy = ∫ x y dm`, `iyz = ∫ y z dm`, `ixz = ∫ x z dm`) in kg·m².
    #[allow(clippy::too_many_arguments)] // one argument per kernel parameter
    pub fn new(
        mass: f64,
        gravity: f64,
        ix: f64,
        iy: f64,
        iz: f64,
        ixy: f64,
        iyz: f64,
        ixz: f64,
    ) -> Result<Self, ParamsError> {
        crate::aircraft::validate::rigid_body(&[mass, gravity, ix, iy, iz, ixy, iyz, ixz])
            .map_err(|(index, broken)| {
                params_error(index, broken.reason, &FULL_INERTIA_PARAM_NAMES)
            })?;
        let minor2 = ix * iy - ixy * ixy;
        let det = ix * (iy * iz - iyz * iyz)
            - ixy * (ixy * iz + iyz * ixz)
            - ixz * (ixy * iyz + iy * ixz);
        if minor2 <= 0.0 || det <= 0.0 {
            return Err(ParamsError::NotPositiveDefinite);
        }
        Ok(Self {
            mass,
            gravity,
            ix,
            iy,
            iz,
            ixy,
            iyz,
            ixz,
        })
    }

    /// From an array in the order of [`FULL_INERTIA_PARAM_NAMES`], with the
    /// checks of [`FullInertiaParams::new`].
    pub fn from_array(p: [f64; FULL_INERTIA_PARAM_LEN]) -> Result<Self, ParamsError> {
        let [mass, gravity, ix, iy, iz, ixy, iyz, ixz] = p;
        Self::new(mass, gravity, ix, iy, iz, ixy, iyz, ixz)
    }

    /// The kernels' parameter array, in the order of [`FULL_INERTIA_PARAM_NAMES`].
    pub const fn to_array(&self) -> [f64; FULL_INERTIA_PARAM_LEN] {
        [
            self.mass,
            self.gravity,
            self.ix,
            self.iy,
            self.iz,
            self.ixy,
            self.iyz,
            self.ixz,
        ]
    }

    /// Mass m, kg.
    pub const fn mass(&self) -> f64 {
        self.mass
    }
    /// Gravitational acceleration g, m/s².
    pub const fn gravity(&self) -> f64 {
        self.gravity
    }
    /// Moment of inertia about body x, kg·m².
    pub const fn ix(&self) -> f64 {
        self.ix
    }
    /// Moment of inertia about body y, kg·m².
    pub const fn iy(&self) -> f64 {
        self.iy
    }
    /// Moment of inertia about body z, kg·m².
    pub const fn iz(&self) -> f64 {
        self.iz
    }
    /// Product of inertia `Ixy = ∫ x y dm`, kg·m².
    pub const fn ixy(&self) -> f64 {
        self.ixy
    }
    /// Product of inertia `Iyz = ∫ y z dm`, kg·m².
    pub const fn iyz(&self) -> f64 {
        self.iyz
    }
    /// Product of inertia `Ixz = ∫ x z dm`, kg·m².
    pub const fn ixz(&self) -> f64 {
        self.ixz
    }

    /// The state derivative ẋ under `forces` (`rigid_body_full_tensor_xdot`).
    pub fn state_derivative(&self, state: &State, forces: &ForcesMoments) -> State {
        let mut xdot = [0.0; STATE_LEN];
        rigid_body_full_tensor_xdot::rigid_body_full_tensor_xdot(
            &state.to_array(),
            &forces.to_array(),
            &self.to_array(),
            &mut xdot,
        );
        State::from_array(xdot)
    }

    /// The state derivative and its exact Jacobians, from one call of the
    /// fused kernel (`rigid_body_full_tensor_fused`).
    pub fn jacobians(&self, state: &State, forces: &ForcesMoments) -> Jacobians {
        use rigid_body_full_tensor_fused as k;
        let mut xdot = [0.0; STATE_LEN];
        let mut dxdot_dx = [0.0; k::DXDOT_DX_NNZ];
        let mut dxdot_du = [0.0; k::DXDOT_DU_NNZ];
        k::rigid_body_full_tensor_fused(
            &state.to_array(),
            &forces.to_array(),
            &self.to_array(),
            &mut xdot,
            &mut dxdot_dx,
            &mut dxdot_du,
        );
        Jacobians::scatter(
            xdot,
            &FULL_TENSOR_FUSED_DXDOT_DX,
            &dxdot_dx,
            &FULL_TENSOR_FUSED_DXDOT_DU,
            &dxdot_du,
        )
    }
}

impl From<RigidBodyParams> for FullInertiaParams {
    /// A symmetric vehicle is a full-tensor one with `Ixy = Iyz = 0`; its
    /// tensor is positive definite whenever `Ix Iz > Ixz²` and `Iy > 0`.
    fn from(p: RigidBodyParams) -> Self {
        Self {
            mass: p.mass,
            gravity: p.gravity,
            ix: p.ix,
            iy: p.iy,
            iz: p.iz,
            ixy: 0.0,
            iyz: 0.0,
            ixz: p.ixz,
        }
    }
}

/// The state derivative at one point and its exact Jacobians there, dense.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobians {
    /// ẋ, each field in its unit per second.
    pub state_derivative: State,
    /// ∂ẋ/∂x, rows and columns in the order of [`STATE_NAMES`](crate::layout::STATE_NAMES).
    pub dxdot_dx: SMatrix<f64, STATE_LEN, STATE_LEN>,
    /// ∂ẋ/∂u, rows in the order of [`STATE_NAMES`](crate::layout::STATE_NAMES), columns in the order of
    /// [`FORCE_MOMENT_NAMES`](crate::layout::FORCE_MOMENT_NAMES).
    pub dxdot_du: SMatrix<f64, STATE_LEN, FORCE_MOMENT_LEN>,
}

impl Jacobians {
    fn scatter(
        xdot: [f64; STATE_LEN],
        dx_pattern: &Sparsity,
        dx_nonzeros: &[f64],
        du_pattern: &Sparsity,
        du_nonzeros: &[f64],
    ) -> Self {
        let mut jacobians = Self {
            state_derivative: State::from_array(xdot),
            dxdot_dx: SMatrix::zeros(),
            dxdot_du: SMatrix::zeros(),
        };
        scatter_ccs(dx_pattern, dx_nonzeros, &mut jacobians.dxdot_dx);
        scatter_ccs(du_pattern, du_nonzeros, &mut jacobians.dxdot_du);
        jacobians
    }
}

/// Pattern of `rigid_body_fused`'s ∂ẋ/∂x.
pub const FUSED_DXDOT_DX: Sparsity = {
    use rigid_body_fused as k;
    Sparsity::new(
        k::DXDOT_DX_NROW,
        k::DXDOT_DX_NCOL,
        &k::DXDOT_DX_COLIND,
        &k::DXDOT_DX_ROW,
    )
};
/// Pattern of `rigid_body_fused`'s ∂ẋ/∂u.
pub const FUSED_DXDOT_DU: Sparsity = {
    use rigid_body_fused as k;
    Sparsity::new(
        k::DXDOT_DU_NROW,
        k::DXDOT_DU_NCOL,
        &k::DXDOT_DU_COLIND,
        &k::DXDOT_DU_ROW,
    )
};
/// Pattern of `rigid_body_full_tensor_fused`'s ∂ẋ/∂x.
pub const FULL_TENSOR_FUSED_DXDOT_DX: Sparsity = {
    use rigid_body_full_tensor_fused as k;
    Sparsity::new(
        k::DXDOT_DX_NROW,
        k::DXDOT_DX_NCOL,
        &k::DXDOT_DX_COLIND,
        &k::DXDOT_DX_ROW,
    )
};
/// Pattern of `rigid_body_full_tensor_fused`'s ∂ẋ/∂u.
pub const FULL_TENSOR_FUSED_DXDOT_DU: Sparsity = {
    use rigid_body_full_tensor_fused as k;
    Sparsity::new(
        k::DXDOT_DU_NROW,
        k::DXDOT_DU_NCOL,
        &k::DXDOT_DU_COLIND,
        &k::DXDOT_DU_ROW,
    )
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_and_forces_round_trip_through_arrays_in_convention_order() {
        let x: [f64; 12] = core::array::from_fn(|i| i as f64 + 0.5);
        let state = State::from(x);
        assert_eq!(
            (state.u, state.r, state.theta, state.z_d),
            (0.5, 5.5, 7.5, 11.5)
        );
        assert_eq!(<[f64; 12]>::from(state), x);
        let u = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let forces = ForcesMoments::from(u);
        assert_eq!(
            (forces.z_force, forces.rolling_moment, forces.yawing_moment),
            (3.0, 4.0, 6.0)
        );
        assert_eq!(<[f64; 6]>::from(forces), u);
    }

    #[test]
    fn plausible_params_are_accepted_and_kept_in_order() {
        let p = RigidBodyParams::new(1200.0, 9.81, 1400.0, 2100.0, 3300.0, -120.0).unwrap();
        assert_eq!(p.to_array(), [1200.0, 9.81, 1400.0, 2100.0, 3300.0, -120.0]);
        assert_eq!(RigidBodyParams::from_array(p.to_array()), Ok(p));
        let full = FullInertiaParams::from(p);
        assert_eq!(
            full.to_array(),
            [1200.0, 9.81, 1400.0, 2100.0, 3300.0, 0.0, 0.0, -120.0]
        );
        assert_eq!(FullInertiaParams::from_array(full.to_array()), Ok(full));
        // A flat plate: Iz = Ix + Iy exactly.
        assert!(RigidBodyParams::new(1.0, 9.81, 0.1, 0.2, 0.1 + 0.2, 0.0).is_ok());
    }

    #[test]
    fn implausible_params_are_rejected() {
        let ok = [1200.0, 9.81, 1400.0, 2100.0, 3300.0, 120.0];
        let with = |i: usize, value: f64| {
            let mut p = ok;
            p[i] = value;
            RigidBodyParams::from_array(p)
        };
        assert_eq!(with(0, 0.0), Err(ParamsError::NonPositiveMass));
        assert_eq!(with(0, f64::NAN), Err(ParamsError::NotFinite("m")));
        assert_eq!(with(5, f64::INFINITY), Err(ParamsError::NotFinite("Ixz")));
        assert_eq!(with(1, -9.81), Err(ParamsError::NegativeGravity));
        assert_eq!(with(3, -1.0), Err(ParamsError::NonPositiveInertia("Iy")));
        assert_eq!(with(4, 3600.0), Err(ParamsError::TriangleInequality));
        // Meets the triangle inequalities, but Ix Iz < Ixz².
        assert_eq!(with(5, 2200.0), Err(ParamsError::NotPositiveDefinite));

        // Leading minors all positive except the determinant.
        let indefinite = FullInertiaParams::new(1.0, 9.81, 2.0, 2.0, 2.0, 1.9, 1.9, 0.0);
        assert_eq!(indefinite, Err(ParamsError::NotPositiveDefinite));
        assert!(FullInertiaParams::new(1.0, 9.81, 2.0, 2.0, 2.0, 0.5, 0.4, 0.3).is_ok());
    }
}
