//! Hand-written U.S. Standard Atmosphere 1976.
//!
//! Written from the layer equations in `docs/conventions.md` ("Atmosphere"):
//! three layers on geopotential altitude (0–11 km lapse −6.5 K/km, 11–20 km
//! isothermal, 20–32 km lapse +1.0 K/km). Below 0 m the first layer continues and
//! above 32 km the third does, so the function is smooth and defined everywhere
//! a simulation might wander.

/// Effective earth radius for the geopotential conversion, m.
pub const EARTH_RADIUS_M: f64 = 6_356_766.0;
/// Standard gravity, m/s².
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;
/// Specific gas constant of air, J/(kg·K).
pub const GAS_CONSTANT_J_KG_K: f64 = 287.05287;
/// Ratio of specific heats of air, –.
pub const HEAT_CAPACITY_RATIO: f64 = 1.4;
/// Sea-level temperature, K.
pub const SEA_LEVEL_TEMPERATURE_K: f64 = 288.15;
/// Sea-level pressure, Pa.
pub const SEA_LEVEL_PRESSURE_PA: f64 = 101_325.0;
/// Sea-level density `p0 / (R T0)` ≈ 1.2250 kg/m³. The thrust model's `ρ0`.
pub const SEA_LEVEL_DENSITY_KG_M3: f64 =
    SEA_LEVEL_PRESSURE_PA / (GAS_CONSTANT_J_KG_K * SEA_LEVEL_TEMPERATURE_K);

/// Geopotential altitude at the top of the first layer (tropopause), m.
const TROPOPAUSE_M: f64 = 11_000.0;
/// Geopotential altitude at the top of the isothermal layer, m.
const STRATOSPHERE_1_TOP_M: f64 = 20_000.0;
/// Temperature gradient of the first layer, K/m (temperature falls).
const LAPSE_TROPOSPHERE_K_M: f64 = -0.0065;
/// Temperature gradient of the third layer, K/m (temperature rises).
const LAPSE_STRATOSPHERE_2_K_M: f64 = 0.001;

/// Air properties at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AtmosphereState {
    /// Static temperature T, K.
    pub temperature_k: f64,
    /// Static pressure p, Pa.
    pub pressure_pa: f64,
    /// Density ρ = p / (R T), kg/m³.
    pub density_kg_m3: f64,
    /// Speed of sound a = sqrt(γ R T), m/s.
    pub speed_of_sound_m_s: f64,
}

/// Geopotential altitude `H = r0 h / (r0 + h)`, m, from geometric altitude `h`, m.
pub fn geopotential_altitude_m(geometric_altitude_m: f64) -> f64 {
    EARTH_RADIUS_M * geometric_altitude_m / (EARTH_RADIUS_M + geometric_altitude_m)
}

/// Pressure ratio across a layer with a linear temperature gradient, from the
/// hydrostatic equation: `p/p_b = (T/T_b)^(−g0/(R λ))`.
fn gradient_layer_pressure(
    base_pressure_pa: f64,
    base_temperature_k: f64,
    temperature_k: f64,
    lapse_k_m: f64,
) -> f64 {
    base_pressure_pa
        * (temperature_k / base_temperature_k)
            .powf(-STANDARD_GRAVITY_M_S2 / (GAS_CONSTANT_J_KG_K * lapse_k_m))
}

/// Pressure ratio across an isothermal layer: `p/p_b = exp(−g0 ΔH/(R T))`.
fn isothermal_layer_pressure(
    base_pressure_pa: f64,
    temperature_k: f64,
    height_above_base_m: f64,
) -> f64 {
    base_pressure_pa
        * (-STANDARD_GRAVITY_M_S2 * height_above_base_m / (GAS_CONSTANT_J_KG_K * temperature_k))
            .exp()
}

/// The standard atmosphere at geometric altitude `h`, m (h = −z_d).
pub fn standard_atmosphere(geometric_altitude_m: f64) -> AtmosphereState {
    let h = geopotential_altitude_m(geometric_altitude_m);

    // Layer-base values follow from the layers below; computing them here
    // (rather than tabulating rounded constants) keeps T and p continuous.
    let t11 = SEA_LEVEL_TEMPERATURE_K + LAPSE_TROPOSPHERE_K_M * TROPOPAUSE_M;
    let p11 = gradient_layer_pressure(
        SEA_LEVEL_PRESSURE_PA,
        SEA_LEVEL_TEMPERATURE_K,
        t11,
        LAPSE_TROPOSPHERE_K_M,
    );

    let (temperature_k, pressure_pa) = if h <= TROPOPAUSE_M {
        let t = SEA_LEVEL_TEMPERATURE_K + LAPSE_TROPOSPHERE_K_M * h;
        (
            t,
            gradient_layer_pressure(
                SEA_LEVEL_PRESSURE_PA,
                SEA_LEVEL_TEMPERATURE_K,
                t,
                LAPSE_TROPOSPHERE_K_M,
            ),
        )
    } else if h <= STRATOSPHERE_1_TOP_M {
        (t11, isothermal_layer_pressure(p11, t11, h - TROPOPAUSE_M))
    } else {
        let p20 = isothermal_layer_pressure(p11, t11, STRATOSPHERE_1_TOP_M - TROPOPAUSE_M);
        let t = t11 + LAPSE_STRATOSPHERE_2_K_M * (h - STRATOSPHERE_1_TOP_M);
        (
            t,
            gradient_layer_pressure(p20, t11, t, LAPSE_STRATOSPHERE_2_K_M),
        )
    };

    AtmosphereState {
        temperature_k,
        pressure_pa,
        density_kg_m3: pressure_pa / (GAS_CONSTANT_J_KG_K * temperature_k),
        speed_of_sound_m_s: (HEAT_CAPACITY_RATIO * GAS_CONSTANT_J_KG_K * temperature_k).sqrt(),
    }
}
