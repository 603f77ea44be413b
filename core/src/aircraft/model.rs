//! The coefficient-form aircraft: the typed contents of an aircraft file
//! (`kind = "coefficients"`), section by section. Every unit is SI and every
//! angle is in radians; `docs/aircraft-files.md` documents the file field by
//! field.

use serde::Deserialize;

/// A coefficient-form aircraft: mass, geometry, thrust, the aerodynamic model of
/// `docs/conventions.md`, limits and a default flight condition.
#[derive(Clone, Debug, PartialEq)]
pub struct Aircraft {
    /// Human-readable name.
    pub name: String,
    /// Gravitational acceleration g, m/s².
    pub g: f64,
    /// Mass and body-axis inertia.
    pub mass: MassProperties,
    /// Reference geometry.
    pub geometry: Geometry,
    /// Thrust model.
    pub thrust: Thrust,
    /// Aerodynamic coefficients and derivatives.
    pub aero: Aerodynamics,
    /// Angle, control and speed limits.
    pub limits: Limits,
    /// Default flight condition (e.g. the condition the data was taken at).
    pub flight_condition: FlightCondition,
    /// What the loader took where the file is silent (a missing Mach term
    /// is zero), in words, for the command line to show.
    pub notes: Vec<String>,
}

/// `[mass]`: mass and inertia about body axes through the centre of mass.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MassProperties {
    /// Mass m, kg.
    pub mass: f64,
    /// Ix = ∫(y² + z²) dm, body axes, kg·m².
    pub ix: f64,
    /// Iy = ∫(z² + x²) dm, body axes, kg·m².
    pub iy: f64,
    /// Iz = ∫(x² + y²) dm, body axes, kg·m².
    pub iz: f64,
    /// Ixz = ∫ x z dm (a positive integral), body axes, kg·m².
    pub ixz: f64,
}

/// `[geometry]`: reference geometry for the coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Wing reference area S, m².
    pub s_ref: f64,
    /// Mean aerodynamic chord c̄, m.
    pub c_bar: f64,
    /// Wing span b, m.
    pub b_span: f64,
}

/// `[thrust]`: T = δT · max_sea_level · (ρ/ρ0)^density_exponent along body x.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Thrust {
    /// Maximum (δT = 1) thrust at sea level, N.
    pub max_sea_level: f64,
    /// Exponent n of the density lapse (ρ/ρ0)^n, –.
    pub density_exponent: f64,
    /// Distance of the thrust line below the centre of mass (positive down), m.
    pub z_offset: f64,
}

/// `[aero]`: the coefficients of `docs/conventions.md` ("Coefficients"),
/// named as in the parameter array (entries 12–43). Derivatives are per
/// radian; Mach derivatives per unit Mach; Cl and Cn are stability-axis
/// moments. The Mach terms may be left out (zero: a low-speed aircraft);
/// every other coefficient is required.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aerodynamics {
    /// Mach number about which the Mach derivatives are taken, –.
    #[serde(default)]
    pub mach_ref: f64,
    /// CL at α = 0, M = M_ref, –.
    pub c_lift_0: f64,
    /// ∂CL/∂α, 1/rad.
    pub c_lift_alpha: f64,
    /// ∂CL/∂M, –.
    #[serde(default)]
    pub c_lift_mach: f64,
    /// ∂CL/∂q̂ with q̂ = q c̄/(2V), 1/rad.
    pub c_lift_q: f64,
    /// ∂CL/∂(α̇ c̄/2V), 1/rad.
    pub c_lift_alpha_dot: f64,
    /// ∂CL/∂δe, 1/rad.
    pub c_lift_de: f64,
    /// CD at minimum drag, –.
    pub c_drag_0: f64,
    /// Induced-drag factor k in CD0 + k (CL − CL_min_drag)², –.
    pub c_drag_k: f64,
    /// CL at minimum drag, –.
    pub c_lift_min_drag: f64,
    /// ∂CD/∂M, –.
    #[serde(default)]
    pub c_drag_mach: f64,
    /// Cm at α = 0, M = M_ref, δe = 0, –.
    pub c_m_0: f64,
    /// ∂Cm/∂α, 1/rad.
    pub c_m_alpha: f64,
    /// ∂Cm/∂M, –.
    #[serde(default)]
    pub c_m_mach: f64,
    /// ∂Cm/∂q̂, 1/rad.
    pub c_m_q: f64,
    /// ∂Cm/∂(α̇ c̄/2V), 1/rad.
    pub c_m_alpha_dot: f64,
    /// ∂Cm/∂δe, 1/rad.
    pub c_m_de: f64,
    /// ∂CY/∂β, 1/rad.
    pub c_y_beta: f64,
    /// ∂CY/∂p̂ with p̂ = p_s b/(2V), 1/rad.
    pub c_y_p: f64,
    /// ∂CY/∂r̂ with r̂ = r_s b/(2V), 1/rad.
    pub c_y_r: f64,
    /// ∂CY/∂δa, 1/rad.
    pub c_y_da: f64,
    /// ∂CY/∂δr, 1/rad.
    pub c_y_dr: f64,
    /// ∂Cl/∂β, 1/rad.
    pub c_roll_beta: f64,
    /// ∂Cl/∂p̂, 1/rad.
    pub c_roll_p: f64,
    /// ∂Cl/∂r̂, 1/rad.
    pub c_roll_r: f64,
    /// ∂Cl/∂δa, 1/rad.
    pub c_roll_da: f64,
    /// ∂Cl/∂δr, 1/rad.
    pub c_roll_dr: f64,
    /// ∂Cn/∂β, 1/rad.
    pub c_n_beta: f64,
    /// ∂Cn/∂p̂, 1/rad.
    pub c_n_p: f64,
    /// ∂Cn/∂r̂, 1/rad.
    pub c_n_r: f64,
    /// ∂Cn/∂δa, 1/rad.
    pub c_n_da: f64,
    /// ∂Cn/∂δr, 1/rad.
    pub c_n_dr: f64,
}

/// `[limits]`: the envelope trim and simulation stay inside.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Limits {
    /// Lowest angle of attack, rad.
    pub alpha_min: f64,
    /// Highest angle of attack, rad.
    pub alpha_max: f64,
    /// Most negative elevator δe (trailing edge up), rad.
    pub elevator_min: f64,
    /// Most positive elevator δe (trailing edge down), rad.
    pub elevator_max: f64,
    /// Most negative aileron δa, rad.
    pub aileron_min: f64,
    /// Most positive aileron δa (right trailing edge down), rad.
    pub aileron_max: f64,
    /// Most negative rudder δr, rad.
    pub rudder_min: f64,
    /// Most positive rudder δr (trailing edge left), rad.
    pub rudder_max: f64,
    /// Lowest throttle δT, within 0…1, –.
    pub throttle_min: f64,
    /// Highest throttle δT, within 0…1, –.
    pub throttle_max: f64,
    /// Fastest elevator motion, rad/s (optional; enforced in simulation).
    #[serde(default)]
    pub elevator_rate_max: Option<f64>,
    /// Fastest aileron motion, rad/s (optional; enforced in simulation).
    #[serde(default)]
    pub aileron_rate_max: Option<f64>,
    /// Fastest rudder motion, rad/s (optional; enforced in simulation).
    #[serde(default)]
    pub rudder_rate_max: Option<f64>,
    /// Lowest true airspeed, m/s (optional).
    #[serde(default)]
    pub speed_min: Option<f64>,
    /// Highest true airspeed, m/s (optional).
    #[serde(default)]
    pub speed_max: Option<f64>,
    /// What a requested condition outside `speed_min`…`speed_max` gets.
    #[serde(default)]
    pub outside: Outside,
}

/// `limits.outside`: what a requested flight condition outside the declared
/// envelope gets, as the file's author chose.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Outside {
    /// Refused as bad input (the default: the model was not meant for it).
    #[default]
    Error,
    /// Computed, and the result carries a warning.
    Warn,
}

impl Limits {
    /// Why the true airspeed `speed` (m/s) is outside `speed_min`…`speed_max`,
    /// as a sentence, or `None` inside (or with no speed limits).
    pub fn speed_outside(&self, speed: f64) -> Option<String> {
        let bound = |v: Option<f64>| v.map_or("–".to_owned(), |v| v.to_string());
        let envelope = format!(
            "the envelope `limits.speed_min`…`speed_max` is {}…{} m/s",
            bound(self.speed_min),
            bound(self.speed_max)
        );
        if let Some(min) = self.speed_min.filter(|&min| speed < min) {
            Some(format!(
                "V = {speed} m/s is below speed_min = {min} m/s ({envelope})"
            ))
        } else {
            self.speed_max
                .filter(|&max| speed > max)
                .map(|max| format!("V = {speed} m/s is above speed_max = {max} m/s ({envelope})"))
        }
    }
}

/// `[flight_condition]`: a default steady flight condition. Give the speed as
/// exactly one of `speed` (true airspeed) or `mach`.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightCondition {
    /// Geometric altitude h, m.
    pub altitude: f64,
    /// True airspeed V, m/s (exclusive with `mach`).
    #[serde(default)]
    pub speed: Option<f64>,
    /// Mach number, – (exclusive with `speed`).
    #[serde(default)]
    pub mach: Option<f64>,
    /// Flight-path angle γ (climb positive), rad.
    pub gamma: f64,
}

impl FlightCondition {
    /// True airspeed, m/s: `speed`, or `mach` times the standard-atmosphere
    /// speed of sound at `altitude`.
    pub fn true_airspeed(&self) -> f64 {
        match (self.speed, self.mach) {
            (Some(speed), _) => speed,
            (None, Some(mach)) => {
                mach * crate::atmosphere::standard_atmosphere(self.altitude).speed_of_sound_m_s
            }
            // Validation guarantees one of the two; NaN keeps a hand-built,
            // invalid condition from passing silently.
            (None, None) => f64::NAN,
        }
    }
}
