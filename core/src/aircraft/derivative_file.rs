//! Derivative-table files (`kind = "derivatives"`): parsing, validation and the
//! conversion of `units = "english"` tables to SI. The result is a
//! [`DerivativeTable`] in SI units; see `docs/aircraft-files.md` for the format.

use super::english_units::Dimension::{self, *};
use super::error::{FileError, Reason};
use super::load::expect_kind;
use super::model::Geometry;
use super::toml_file::TomlFile;
use super::validate::{self, positive, radians};
use crate::derivatives::{
    DerivativeTable, LateralControlDerivatives, LateralDerivatives, LateralInertia, LateralTable,
    LongitudinalControlDerivatives, LongitudinalDerivatives, LongitudinalTable, ReferenceCondition,
};
use serde::Deserialize;

/// The unit system a derivative table is written in (`units = ...`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum UnitSystem {
    /// `"si"` (the default): m, kg, N, s, rad.
    #[default]
    Si,
    /// `"english"`: ft, slug, lbf, s, rad; converted to SI on load.
    English,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DerivativeFile {
    #[allow(dead_code)] // Checked by `expect_kind`; here for deny_unknown_fields.
    kind: serde::de::IgnoredAny,
    name: String,
    #[serde(default)]
    units: UnitSystem,
    flight_condition: ConditionSection,
    geometry: Geometry,
    longitudinal: LongitudinalSection,
    #[serde(default)]
    longitudinal_controls: Option<LongitudinalControlsSection>,
    #[serde(default)]
    lateral: Option<LateralSection>,
    #[serde(default)]
    lateral_controls: Option<LateralControlsSection>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ConditionSection {
    u0: f64,
    rho: f64,
    theta0: f64,
    g: f64,
    #[serde(default)]
    mass: Option<f64>,
    #[serde(default)]
    weight: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LongitudinalSection {
    iy: f64,
    x_u: f64,
    x_w: f64,
    #[serde(default)]
    x_q: f64,
    #[serde(default)]
    x_w_dot: f64,
    z_u: f64,
    z_w: f64,
    z_q: f64,
    z_w_dot: f64,
    m_u: f64,
    m_w: f64,
    m_q: f64,
    m_w_dot: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LongitudinalControlsSection {
    x_de: f64,
    z_de: f64,
    m_de: f64,
    x_dt: f64,
    z_dt: f64,
    m_dt: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LateralSection {
    ix: f64,
    iz: f64,
    ixz: f64,
    y_v: f64,
    y_p: f64,
    y_r: f64,
    l_v: f64,
    l_p: f64,
    l_r: f64,
    n_v: f64,
    n_p: f64,
    n_r: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LateralControlsSection {
    y_da: f64,
    y_dr: f64,
    l_da: f64,
    l_dr: f64,
    n_da: f64,
    n_dr: f64,
}

impl DerivativeTable {
    super::load::file_loaders!(
        "a derivative-table file (`kind = \"derivatives\"`), converted to SI"
    );

    pub(crate) fn from_file(file: &TomlFile<'_>) -> Result<Self, FileError> {
        expect_kind(file, "derivatives")?;
        let raw: DerivativeFile = file.deserialize()?;
        validate_in_file_units(&raw, file)?;
        let table = to_si(&raw);
        validate_in_si(&table, file)?;
        Ok(table)
    }
}

/// Every number in the file with its path, in file units.
fn fields(file: &DerivativeFile) -> Vec<(String, f64)> {
    let c = &file.flight_condition;
    let geo = &file.geometry;
    let condition = [
        ("u0", c.u0),
        ("rho", c.rho),
        ("theta0", c.theta0),
        ("g", c.g),
    ]
    .into_iter()
    .chain(c.mass.map(|mass| ("mass", mass)))
    .chain(c.weight.map(|weight| ("weight", weight)));
    let geometry = [
        ("s_ref", geo.s_ref),
        ("c_bar", geo.c_bar),
        ("b_span", geo.b_span),
    ];
    let sections: [(&str, Vec<(&str, f64)>); 6] = [
        ("flight_condition", condition.collect()),
        ("geometry", geometry.to_vec()),
        ("longitudinal", file.longitudinal.named().to_vec()),
        (
            "longitudinal_controls",
            file.longitudinal_controls
                .as_ref()
                .map_or_else(Vec::new, |k| k.named().to_vec()),
        ),
        (
            "lateral",
            file.lateral
                .as_ref()
                .map_or_else(Vec::new, |l| l.named().to_vec()),
        ),
        (
            "lateral_controls",
            file.lateral_controls
                .as_ref()
                .map_or_else(Vec::new, |k| k.named().to_vec()),
        ),
    ];
    sections
        .into_iter()
        .flat_map(|(section, values)| {
            values
                .into_iter()
                .map(move |(name, value)| (format!("{section}.{name}"), value))
        })
        .collect()
}

impl LongitudinalSection {
    /// Each number with its name, in file order.
    fn named(&self) -> [(&'static str, f64); 13] {
        [
            ("iy", self.iy),
            ("x_u", self.x_u),
            ("x_w", self.x_w),
            ("x_q", self.x_q),
            ("x_w_dot", self.x_w_dot),
            ("z_u", self.z_u),
            ("z_w", self.z_w),
            ("z_q", self.z_q),
            ("z_w_dot", self.z_w_dot),
            ("m_u", self.m_u),
            ("m_w", self.m_w),
            ("m_q", self.m_q),
            ("m_w_dot", self.m_w_dot),
        ]
    }

    /// The section in SI, with its control derivatives.
    fn to_si(
        &self,
        f: &Factors,
        controls: Option<&LongitudinalControlsSection>,
    ) -> LongitudinalTable {
        LongitudinalTable {
            iy: self.iy * f.inertia,
            derivatives: LongitudinalDerivatives {
                x_u: self.x_u * f.force_per_velocity,
                x_w: self.x_w * f.force_per_velocity,
                x_q: self.x_q * f.force_per_rate,
                x_w_dot: self.x_w_dot * f.force_per_acceleration,
                z_u: self.z_u * f.force_per_velocity,
                z_w: self.z_w * f.force_per_velocity,
                z_q: self.z_q * f.force_per_rate,
                z_w_dot: self.z_w_dot * f.force_per_acceleration,
                m_u: self.m_u * f.moment_per_velocity,
                m_w: self.m_w * f.moment_per_velocity,
                m_q: self.m_q * f.moment_per_rate,
                m_w_dot: self.m_w_dot * f.moment_per_acceleration,
            },
            controls: controls.map(|k| LongitudinalControlDerivatives {
                x_de: k.x_de * f.force,
                z_de: k.z_de * f.force,
                m_de: k.m_de * f.moment,
                x_dt: k.x_dt * f.force,
                z_dt: k.z_dt * f.force,
                m_dt: k.m_dt * f.moment,
            }),
        }
    }
}

impl LongitudinalControlsSection {
    /// Each number with its name, in file order.
    fn named(&self) -> [(&'static str, f64); 6] {
        [
            ("x_de", self.x_de),
            ("z_de", self.z_de),
            ("m_de", self.m_de),
            ("x_dt", self.x_dt),
            ("z_dt", self.z_dt),
            ("m_dt", self.m_dt),
        ]
    }
}

impl LateralSection {
    /// Each number with its name, in file order.
    fn named(&self) -> [(&'static str, f64); 12] {
        [
            ("ix", self.ix),
            ("iz", self.iz),
            ("ixz", self.ixz),
            ("y_v", self.y_v),
            ("y_p", self.y_p),
            ("y_r", self.y_r),
            ("l_v", self.l_v),
            ("l_p", self.l_p),
            ("l_r", self.l_r),
            ("n_v", self.n_v),
            ("n_p", self.n_p),
            ("n_r", self.n_r),
        ]
    }

    /// The section in SI, with its control derivatives.
    fn to_si(&self, f: &Factors, controls: Option<&LateralControlsSection>) -> LateralTable {
        LateralTable {
            inertia: LateralInertia {
                ix: self.ix * f.inertia,
                iz: self.iz * f.inertia,
                ixz: self.ixz * f.inertia,
            },
            derivatives: LateralDerivatives {
                y_v: self.y_v * f.force_per_velocity,
                y_p: self.y_p * f.force_per_rate,
                y_r: self.y_r * f.force_per_rate,
                l_v: self.l_v * f.moment_per_velocity,
                l_p: self.l_p * f.moment_per_rate,
                l_r: self.l_r * f.moment_per_rate,
                n_v: self.n_v * f.moment_per_velocity,
                n_p: self.n_p * f.moment_per_rate,
                n_r: self.n_r * f.moment_per_rate,
            },
            controls: controls.map(|k| LateralControlDerivatives {
                y_da: k.y_da * f.force,
                y_dr: k.y_dr * f.force,
                l_da: k.l_da * f.moment,
                l_dr: k.l_dr * f.moment,
                n_da: k.n_da * f.moment,
                n_dr: k.n_dr * f.moment,
            }),
        }
    }
}

impl LateralControlsSection {
    /// Each number with its name, in file order.
    fn named(&self) -> [(&'static str, f64); 6] {
        [
            ("y_da", self.y_da),
            ("y_dr", self.y_dr),
            ("l_da", self.l_da),
            ("l_dr", self.l_dr),
            ("n_da", self.n_da),
            ("n_dr", self.n_dr),
        ]
    }
}

/// Rules that do not depend on the unit system.
fn validate_in_file_units(raw: &DerivativeFile, file: &TomlFile<'_>) -> Result<(), FileError> {
    let numbers = fields(raw);
    validate::all_finite(
        file,
        numbers.iter().map(|(path, value)| (path.as_str(), *value)),
    )?;
    let c = &raw.flight_condition;
    let (speed_unit, mass_unit, weight_unit, length_unit, inertia_unit) = match raw.units {
        UnitSystem::Si => ("m/s", "kg", "N", "m", "kg·m²"),
        UnitSystem::English => ("ft/s", "slug", "lbf", "ft", "slug·ft²"),
    };
    file.check("flight_condition.u0", positive(c.u0, speed_unit))?;
    file.check(
        "flight_condition.rho",
        positive(c.rho, "kg/m³ (slug/ft³ for English units)"),
    )?;
    file.check("flight_condition.theta0", radians(c.theta0))?;
    file.check(
        "flight_condition.g",
        positive(c.g, "m/s² (ft/s² for English units)"),
    )?;
    validate::exactly_one_of(
        file,
        "the flight condition",
        ("flight_condition.mass", c.mass),
        ("flight_condition.weight", c.weight),
        "`mass` or `weight` (mass = weight / g)",
        &format!("add `mass = <{mass_unit}>` or `weight = <{weight_unit}>` to [flight_condition]"),
    )?;
    if let Some(mass) = c.mass {
        file.check("flight_condition.mass", positive(mass, mass_unit))?;
    }
    if let Some(weight) = c.weight {
        file.check("flight_condition.weight", positive(weight, weight_unit))?;
    }
    let geometry = &raw.geometry;
    file.check(
        "geometry.s_ref",
        positive(geometry.s_ref, &format!("{length_unit}²")),
    )?;
    file.check("geometry.c_bar", positive(geometry.c_bar, length_unit))?;
    file.check("geometry.b_span", positive(geometry.b_span, length_unit))?;
    file.check(
        "longitudinal.iy",
        positive(raw.longitudinal.iy, inertia_unit),
    )?;
    if let Some(lateral) = &raw.lateral {
        validate::inertia(
            file,
            ["lateral.ix", "longitudinal.iy", "lateral.iz", "lateral.ixz"],
            [lateral.ix, raw.longitudinal.iy, lateral.iz, lateral.ixz],
            inertia_unit,
        )?;
    } else if raw.lateral_controls.is_some() {
        return Err(file.field_error(
            "lateral_controls",
            Reason::MissingField,
            "[lateral_controls] is given but [lateral] is not; control derivatives need the lateral table (and its inertia)",
            "add a [lateral] section, or delete [lateral_controls]",
        ));
    }
    Ok(())
}

/// Rules on the converted table.
fn validate_in_si(table: &DerivativeTable, file: &TomlFile<'_>) -> Result<(), FileError> {
    let z_w_dot = table.longitudinal.derivatives.z_w_dot;
    if table.condition.mass - z_w_dot <= 0.0 {
        return Err(file.field_error(
            "longitudinal.z_w_dot",
            Reason::Singular,
            format!(
                "m − Zẇ = {} kg is not positive, so the ẇ equation cannot be solved",
                table.condition.mass - z_w_dot
            ),
            "check Zẇ's magnitude and units (N·s²/m, or lbf·s²/ft for English units); it is normally a small fraction of the mass",
        ));
    }
    Ok(())
}

/// SI per file unit of each dimension a derivative table's numbers have:
/// 1 for an SI file.
struct Factors {
    force_per_velocity: f64,
    force_per_rate: f64,
    force_per_acceleration: f64,
    moment_per_velocity: f64,
    moment_per_rate: f64,
    moment_per_acceleration: f64,
    force: f64,
    moment: f64,
    inertia: f64,
}

/// The table in SI units.
fn to_si(file: &DerivativeFile) -> DerivativeTable {
    let factor = |dimension: Dimension| match file.units {
        UnitSystem::Si => 1.0,
        UnitSystem::English => dimension.si_per_english(),
    };
    let c = &file.flight_condition;
    let g = c.g * factor(Acceleration);
    // Validation guarantees exactly one of mass and weight.
    let mass = match (c.mass, c.weight) {
        (Some(mass), _) => mass * factor(Mass),
        (None, weight) => weight.unwrap_or(f64::NAN) * factor(Force) / g,
    };
    let condition = ReferenceCondition {
        u0: c.u0 * factor(Velocity),
        rho: c.rho * factor(Density),
        theta0: c.theta0,
        g,
        mass,
        s_ref: file.geometry.s_ref * factor(Area),
        c_bar: file.geometry.c_bar * factor(Length),
        b_span: file.geometry.b_span * factor(Length),
    };
    let f = Factors {
        force_per_velocity: factor(ForcePerVelocity),
        force_per_rate: factor(ForcePerRate),
        force_per_acceleration: factor(ForcePerAcceleration),
        moment_per_velocity: factor(MomentPerVelocity),
        moment_per_rate: factor(MomentPerRate),
        moment_per_acceleration: factor(MomentPerAcceleration),
        force: factor(Force),
        moment: factor(Moment),
        inertia: factor(Inertia),
    };
    DerivativeTable {
        name: file.name.clone(),
        condition,
        longitudinal: file
            .longitudinal
            .to_si(&f, file.longitudinal_controls.as_ref()),
        lateral: file
            .lateral
            .as_ref()
            .map(|l| l.to_si(&f, file.lateral_controls.as_ref())),
    }
}
