//! The physical rules, each written once: a rule takes values and says what
//! is wrong with them ([`Broken`]), without knowing where they came from.
//! Aircraft files, derivative tables and scenarios tie a broken rule to a
//! field with [`TomlFile::check`]; [`crate::rigid_body`]'s typed parameters
//! use the same rules. The rest of this module is the aircraft file's own
//! validation.

use super::daveml_file::{DavemlAircraft, DavemlModel};
use super::error::{FileError, Reason};
use super::f16_file::F16Aircraft;
use super::model::{Aircraft, FlightCondition, Limits};
use super::nesc_f16_file::NescF16Aircraft;
use super::toml_file::TomlFile;

/// Largest magnitude accepted for an angle in radians. Anything above 90° in
/// these fields is far more likely to be degrees written by mistake.
const LARGEST_PLAUSIBLE_ANGLE_RAD: f64 = core::f64::consts::FRAC_PI_2;

/// A broken rule, before it is tied to a field of a file.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Broken {
    /// Which rule.
    pub reason: Reason,
    /// What is wrong, as a sentence.
    pub problem: String,
    /// How to fix it, as a sentence.
    pub fix: String,
}

/// The outcome of a rule.
pub(crate) type Rule = Result<(), Broken>;

/// Every broken rule of one file, collected so that the file reports them
/// all at once ([`FileError::further`]).
struct Findings<'f, 'a> {
    file: &'f TomlFile<'a>,
    errors: Vec<FileError>,
}

impl<'f, 'a> Findings<'f, 'a> {
    fn new(file: &'f TomlFile<'a>) -> Self {
        Findings {
            file,
            errors: Vec::new(),
        }
    }

    /// `rule` of the value at `path`.
    fn check(&mut self, path: &str, rule: Rule) {
        self.take(self.file.check(path, rule));
    }

    /// A check that ties its own field.
    fn take(&mut self, result: Result<(), FileError>) {
        if let Err(error) = result {
            self.errors.push(error);
        }
    }

    /// Every finding, the first with the rest behind it.
    fn done(self) -> Result<(), FileError> {
        FileError::all(self.errors).map_or(Ok(()), Err)
    }
}

fn broken(reason: Reason, problem: impl Into<String>, fix: impl Into<String>) -> Rule {
    Err(Broken {
        reason,
        problem: problem.into(),
        fix: fix.into(),
    })
}

/// "in kg" for the fix of a quantity in `unit`; nothing for a dimensionless one.
fn in_unit(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" in {unit}")
    }
}

/// Rejects NaN and infinities (TOML accepts `nan` and `inf`).
pub(crate) fn finite(value: f64) -> Rule {
    if value.is_finite() {
        return Ok(());
    }
    broken(
        Reason::NotFinite,
        format!("the value is {value}, but every number must be finite"),
        "replace it with a finite number (TOML's `nan` and `inf` are not allowed)",
    )
}

/// Requires `value > 0`; `unit` names the expected unit in the fix (empty for
/// dimensionless quantities).
pub(crate) fn positive(value: f64, unit: &str) -> Rule {
    if value > 0.0 {
        return Ok(());
    }
    broken(
        Reason::NotPositive,
        format!("must be greater than zero, but is {value}"),
        format!("give a positive value{}", in_unit(unit)),
    )
}

/// Requires `value ≥ 0`; `unit` as for [`positive`].
pub(crate) fn non_negative(value: f64, unit: &str) -> Rule {
    if value >= 0.0 {
        return Ok(());
    }
    let fix = if unit.is_empty() {
        "give a value of zero or more".to_owned()
    } else {
        format!("give a value of zero or more, in {unit}")
    };
    broken(
        Reason::Negative,
        format!("must not be negative, but is {value}"),
        fix,
    )
}

/// Requires `min < max` for a pair of limits named `min_name`, `max_name`.
pub(crate) fn ordered(min_name: &str, min: f64, max_name: &str, max: f64) -> Rule {
    if min < max {
        return Ok(());
    }
    broken(
        Reason::LimitsInverted,
        format!("lower limit {min} is not below the upper limit `{max_name}` = {max}"),
        format!("make `{min_name}` smaller than `{max_name}` (swap them if they were entered the wrong way round)"),
    )
}

/// Rejects angles that can only be degrees.
pub(crate) fn radians(value: f64) -> Rule {
    if value.abs() <= LARGEST_PLAUSIBLE_ANGLE_RAD {
        return Ok(());
    }
    broken(
        Reason::AngleLooksLikeDegrees,
        format!("{value} rad is more than 90°; angles in input files are in radians, and this looks like degrees"),
        format!("write the angle in radians ({value}° = {:.6} rad)", value.to_radians()),
    )
}

/// Requires a throttle setting within 0…1.
pub(crate) fn throttle(value: f64) -> Rule {
    if (0.0..=1.0).contains(&value) {
        return Ok(());
    }
    broken(
        Reason::ThrottleOutOfRange,
        format!("throttle {value} is outside 0…1 (δT is a fraction of maximum thrust)"),
        "give throttle limits between 0 and 1, e.g. throttle_min = 0.0, throttle_max = 1.0",
    )
}

/// Requires a position along the mean aerodynamic chord in % MAC, within
/// 1…100 %: below 1 it is far more likely a fraction of the chord (as the
/// Stevens & Lewis F-16 file writes `xcg`) than a centre of mass at the
/// leading edge.
pub(crate) fn percent_of_chord(value: f64) -> Rule {
    if (1.0..=100.0).contains(&value) {
        return Ok(());
    }
    let fix = if (0.0..1.0).contains(&value) {
        format!(
            "this field is in % MAC, and {value} looks like a fraction of the chord: write {}",
            100.0 * value
        )
    } else {
        "give the centre of mass in % MAC aft of the chord's leading edge, e.g. 25.0".to_owned()
    };
    broken(
        Reason::InvalidValue,
        format!("{value} % MAC is outside 1…100 % of the mean aerodynamic chord"),
        fix,
    )
}

/// The triangle inequalities of the principal-axis moments `[Ix, Iy, Iz]`
/// (kg·m²): each is a sum of two of ∫x², ∫y², ∫z², so none can exceed the sum
/// of the other two. On failure, the index (0 = Ix) of the moment that does.
pub(crate) fn inertia_triangle([ix, iy, iz]: [f64; 3]) -> Result<(), (usize, Broken)> {
    // A flat body meets the inequality with equality, and the rounded sum can
    // then fall an ulp or two short: allow that much.
    let slack = 4.0 * f64::EPSILON * (ix + iy + iz);
    for (index, label, largest, others, other_labels) in [
        (2, "Iz", iz, ix + iy, "Ix + Iy"),
        (0, "Ix", ix, iy + iz, "Iy + Iz"),
        (1, "Iy", iy, iz + ix, "Iz + Ix"),
    ] {
        if largest > others + slack {
            return broken(
                Reason::InertiaTriangle,
                format!(
                    "{label} = {largest} exceeds {other_labels} = {others}; no real mass distribution has these moments of inertia"
                ),
                "check the moments of inertia (kg·m²); one of them is probably mistyped",
            )
            .map_err(|broken| (index, broken));
        }
    }
    Ok(())
}

/// Ix·Iz > Ixz²: the x–z block of the inertia tensor is positive definite, so
/// the roll and yaw equations can be solved.
pub(crate) fn inertia_product_xz(ix: f64, iz: f64, ixz: f64) -> Rule {
    if ix * iz > ixz * ixz {
        return Ok(());
    }
    broken(
        Reason::InertiaProduct,
        format!(
            "Ixz² = {:.6e} is not below Ix·Iz = {:.6e}, so the inertia tensor is not positive definite",
            ixz * ixz,
            ix * iz
        ),
        "check Ixz (kg·m²); it is usually a small fraction of Ix and Iz",
    )
}

/// Principal-axis moments `[Ix, Iy, Iz]` that a real body can have, in
/// `unit`: each positive, and the triangle inequalities. On failure, the
/// index (0 = Ix) of the moment at fault.
pub(crate) fn principal_moments(moments: [f64; 3], unit: &str) -> Result<(), (usize, Broken)> {
    for (index, value) in moments.into_iter().enumerate() {
        positive(value, unit).map_err(|broken| (index, broken))?;
    }
    inertia_triangle(moments)
}

/// The parameters of a rigid body in kernel order, `[m, g, Ix, Iy, Iz, …]`
/// in SI units: every entry finite (products of inertia included), `m > 0`,
/// `g ≥ 0`, and [`principal_moments`]. On failure, the index of the entry at
/// fault. [`crate::rigid_body`]'s typed parameters and scenario files'
/// rigid bodies both check with this.
pub(crate) fn rigid_body(params: &[f64]) -> Result<(), (usize, Broken)> {
    for (index, value) in params.iter().enumerate() {
        finite(*value).map_err(|broken| (index, broken))?;
    }
    let &[mass, gravity, ix, iy, iz, ..] = params else {
        unreachable!("a rigid body has at least m, g, Ix, Iy, Iz")
    };
    positive(mass, "kg").map_err(|broken| (0, broken))?;
    non_negative(gravity, "m/s²").map_err(|broken| (1, broken))?;
    principal_moments([ix, iy, iz], "kg·m²").map_err(|(index, broken)| (index + 2, broken))
}

/// [`rigid_body`] for a body with left/right symmetry, `[m, g, Ix, Iy, Iz,
/// Ixz]`, and Ix·Iz > Ixz² ([`inertia_product_xz`]).
pub(crate) fn symmetric_rigid_body(params: &[f64; 6]) -> Result<(), (usize, Broken)> {
    rigid_body(params)?;
    inertia_product_xz(params[2], params[4], params[5]).map_err(|broken| (5, broken))
}

/// Mass properties that a real body can have: [`principal_moments`] and
/// Ix·Iz > Ixz². `paths` are the file paths of Ix, Iy, Iz and Ixz, in that
/// order; `unit` is the unit the file gives them in.
pub(crate) fn inertia(
    file: &TomlFile<'_>,
    paths: [&str; 4],
    [ix, iy, iz, ixz]: [f64; 4],
    unit: &str,
) -> Result<(), FileError> {
    principal_moments([ix, iy, iz], unit)
        .map_err(|(index, broken)| file.rule_error(paths[index], broken))?;
    file.check(paths[3], inertia_product_xz(ix, iz, ixz))
}

/// Every value of `fields` (path, value) finite.
pub(crate) fn all_finite<'p>(
    file: &TomlFile<'_>,
    fields: impl IntoIterator<Item = (&'p str, f64)>,
) -> Result<(), FileError> {
    fields
        .into_iter()
        .try_for_each(|(path, value)| file.check(path, finite(value)))
}

/// Exactly one of two alternative fields at paths `a` and `b` of
/// `section`: both given is an error at `b`, neither at `a`. `keep` names
/// the two for the fix of both, `add` is the fix of neither.
pub(crate) fn exactly_one_of<T>(
    file: &TomlFile<'_>,
    section: &str,
    (a, a_value): (&'static str, Option<T>),
    (b, b_value): (&'static str, Option<T>),
    keep: &str,
    add: &str,
) -> Result<(), FileError> {
    let name = |path: &'static str| path.rsplit('.').next().unwrap_or(path);
    let (path, problem, fix) = match (&a_value, &b_value) {
        (Some(_), None) | (None, Some(_)) => return Ok(()),
        (Some(_), Some(_)) => (
            b,
            format!(
                "both `{}` and `{}` are given; {section} needs exactly one",
                name(a),
                name(b)
            ),
            format!("keep either {keep} and delete the other"),
        ),
        (None, None) => (
            a,
            format!(
                "neither `{}` nor `{}` is given; {section} needs exactly one",
                name(a),
                name(b)
            ),
            add.to_owned(),
        ),
    };
    Err(file.field_error(path, Reason::ExactlyOneOf, problem, fix))
}

/// All the physical rules of a coefficient-form aircraft file. A value
/// that is not finite stops the reading (every rule after it would only
/// repeat it); the other rules are all checked, and all reported.
pub(crate) fn aircraft(aircraft: &Aircraft, file: &TomlFile<'_>) -> Result<(), FileError> {
    let param_paths = Aircraft::param_file_paths();
    all_finite(file, param_paths.into_iter().zip(aircraft.params()))?;
    limits_and_condition_finite(&aircraft.limits, &aircraft.flight_condition, file)?;

    let mut findings = Findings::new(file);
    let m = &aircraft.mass;
    findings.check("mass.mass", positive(m.mass, "kg"));
    findings.check("g", positive(aircraft.g, "m/s²"));
    findings.take(inertia(
        file,
        ["mass.ix", "mass.iy", "mass.iz", "mass.ixz"],
        [m.ix, m.iy, m.iz, m.ixz],
        "kg·m²",
    ));
    let geometry = &aircraft.geometry;
    findings.check("geometry.s_ref", positive(geometry.s_ref, "m²"));
    findings.check("geometry.c_bar", positive(geometry.c_bar, "m"));
    findings.check("geometry.b_span", positive(geometry.b_span, "m"));
    findings.check(
        "thrust.max_sea_level",
        non_negative(aircraft.thrust.max_sea_level, "N"),
    );
    let aero = &aircraft.aero;
    findings.check("aero.mach_ref", non_negative(aero.mach_ref, ""));
    findings.check("aero.c_drag_0", non_negative(aero.c_drag_0, ""));
    findings.check("aero.c_drag_k", non_negative(aero.c_drag_k, ""));
    limits_and_condition(&aircraft.limits, &aircraft.flight_condition, &mut findings);
    findings.done()
}

/// The rules of `[limits]` and, where they hold, of `[flight_condition]`
/// (whose speed is checked against them).
fn limits_and_condition(l: &Limits, fc: &FlightCondition, findings: &mut Findings<'_, '_>) {
    let before = findings.errors.len();
    limits(l, findings);
    if findings.errors.len() == before {
        findings.take(flight_condition(fc, l, findings.file));
    }
}

/// The finite-number check of every `[limits]` and `[flight_condition]` field.
fn limits_and_condition_finite(
    l: &Limits,
    fc: &FlightCondition,
    file: &TomlFile<'_>,
) -> Result<(), FileError> {
    let optional = |value: Option<f64>| value.unwrap_or(0.0);
    all_finite(
        file,
        [
            ("limits.alpha_min", l.alpha_min),
            ("limits.alpha_max", l.alpha_max),
            ("limits.elevator_min", l.elevator_min),
            ("limits.elevator_max", l.elevator_max),
            ("limits.aileron_min", l.aileron_min),
            ("limits.aileron_max", l.aileron_max),
            ("limits.rudder_min", l.rudder_min),
            ("limits.rudder_max", l.rudder_max),
            ("limits.throttle_min", l.throttle_min),
            ("limits.throttle_max", l.throttle_max),
            ("limits.elevator_rate_max", optional(l.elevator_rate_max)),
            ("limits.aileron_rate_max", optional(l.aileron_rate_max)),
            ("limits.rudder_rate_max", optional(l.rudder_rate_max)),
            ("limits.speed_min", optional(l.speed_min)),
            ("limits.speed_max", optional(l.speed_max)),
            ("flight_condition.altitude", fc.altitude),
            ("flight_condition.speed", optional(fc.speed)),
            ("flight_condition.mach", optional(fc.mach)),
            ("flight_condition.gamma", fc.gamma),
        ],
    )
}

/// All the physical rules of an F-16 file (`kind = "f16"`).
pub(crate) fn f16(aircraft: &F16Aircraft, file: &TomlFile<'_>) -> Result<(), FileError> {
    all_finite(
        file,
        F16Aircraft::param_file_paths()
            .into_iter()
            .zip(aircraft.params()),
    )?;
    limits_and_condition_finite(&aircraft.limits, &aircraft.flight_condition, file)?;
    let mut findings = Findings::new(file);
    let m = &aircraft.mass;
    findings.check("mass.mass", positive(m.mass, "kg"));
    findings.check("g", positive(aircraft.g, "m/s²"));
    findings.take(inertia(
        file,
        ["mass.ix", "mass.iy", "mass.iz", "mass.ixz"],
        [m.ix, m.iy, m.iz, m.ixz],
        "kg·m²",
    ));
    let geometry = &aircraft.geometry;
    findings.check("geometry.s_ref", positive(geometry.s_ref, "m²"));
    findings.check("geometry.c_bar", positive(geometry.c_bar, "m"));
    findings.check("geometry.b_span", positive(geometry.b_span, "m"));
    limits_and_condition(&aircraft.limits, &aircraft.flight_condition, &mut findings);
    findings.done()
}

/// All the physical rules of a NESC F-16 file (`kind = "nesc-f16"`).
pub(crate) fn nesc_f16(aircraft: &NescF16Aircraft, file: &TomlFile<'_>) -> Result<(), FileError> {
    all_finite(
        file,
        NescF16Aircraft::param_file_paths()
            .into_iter()
            .zip(aircraft.params()),
    )?;
    limits_and_condition_finite(&aircraft.limits, &aircraft.flight_condition, file)?;
    let mut findings = Findings::new(file);
    findings.check("mass.mass", positive(aircraft.mass.mass, "kg"));
    findings.check(
        "mass.cg_pct_mac",
        percent_of_chord(aircraft.mass.cg_pct_mac),
    );
    findings.check("g", positive(aircraft.g, "m/s²"));
    limits_and_condition(&aircraft.limits, &aircraft.flight_condition, &mut findings);
    findings.done()
}

/// All the physical rules of a DAVE-ML aircraft file: finite parameters, a
/// positive mass and g, and the limits and flight condition of every file.
pub(crate) fn daveml_aircraft<M: DavemlModel>(
    aircraft: &DavemlAircraft<M>,
    file: &TomlFile<'_>,
) -> Result<(), FileError> {
    let paths = DavemlAircraft::<M>::param_file_paths();
    let values = aircraft.params.as_ref();
    all_finite(
        file,
        paths.iter().map(String::as_str).zip(values.iter().copied()),
    )?;
    limits_and_condition_finite(&aircraft.limits, &aircraft.flight_condition, file)?;
    let mut findings = Findings::new(file);
    for (name, unit) in [("mass", "kg"), ("g", "m/s²")] {
        if let Some(i) = M::PARAM_NAMES.iter().position(|n| *n == name) {
            findings.check(&paths[i], positive(values[i], unit));
        }
    }
    limits_and_condition(&aircraft.limits, &aircraft.flight_condition, &mut findings);
    findings.done()
}

/// `[limits]`: radians, ordered pairs, throttle within 0…1, positive speeds.
fn limits(l: &Limits, findings: &mut Findings<'_, '_>) {
    let pair =
        |findings: &mut Findings<'_, '_>, min_path: &str, min: f64, max_path: &str, max: f64| {
            findings.check(min_path, ordered(min_path, min, max_path, max));
        };
    for (name, min, max) in [
        ("alpha", l.alpha_min, l.alpha_max),
        ("elevator", l.elevator_min, l.elevator_max),
        ("aileron", l.aileron_min, l.aileron_max),
        ("rudder", l.rudder_min, l.rudder_max),
    ] {
        let (min_path, max_path) = (format!("limits.{name}_min"), format!("limits.{name}_max"));
        findings.check(&min_path, radians(min));
        findings.check(&max_path, radians(max));
        pair(findings, &min_path, min, &max_path, max);
    }
    findings.check("limits.throttle_min", throttle(l.throttle_min));
    findings.check("limits.throttle_max", throttle(l.throttle_max));
    pair(
        findings,
        "limits.throttle_min",
        l.throttle_min,
        "limits.throttle_max",
        l.throttle_max,
    );
    for (path, rate) in [
        ("limits.elevator_rate_max", l.elevator_rate_max),
        ("limits.aileron_rate_max", l.aileron_rate_max),
        ("limits.rudder_rate_max", l.rudder_rate_max),
    ] {
        if let Some(rate) = rate {
            findings.check(path, positive(rate, "rad/s"));
        }
    }
    if let Some(speed_min) = l.speed_min {
        findings.check("limits.speed_min", positive(speed_min, "m/s"));
    }
    if let Some(speed_max) = l.speed_max {
        findings.check("limits.speed_max", positive(speed_max, "m/s"));
    }
    if let (Some(speed_min), Some(speed_max)) = (l.speed_min, l.speed_max) {
        pair(
            findings,
            "limits.speed_min",
            speed_min,
            "limits.speed_max",
            speed_max,
        );
    }
}

/// `[flight_condition]`: exactly one of speed or Mach, positive, within limits.
fn flight_condition(
    fc: &FlightCondition,
    l: &Limits,
    file: &TomlFile<'_>,
) -> Result<(), FileError> {
    exactly_one_of(
        file,
        "the flight condition",
        ("flight_condition.speed", fc.speed),
        ("flight_condition.mach", fc.mach),
        "`speed` (true airspeed, m/s) or `mach`,",
        "add `speed = <true airspeed, m/s>` or `mach = <Mach number>` to [flight_condition]",
    )?;
    if let Some(speed) = fc.speed {
        file.check("flight_condition.speed", positive(speed, "m/s"))?;
    }
    if let Some(mach) = fc.mach {
        file.check("flight_condition.mach", positive(mach, ""))?;
    }
    file.check("flight_condition.gamma", radians(fc.gamma))?;

    let speed = fc.true_airspeed();
    if l.speed_outside(speed).is_some() {
        let path = if fc.speed.is_some() {
            "flight_condition.speed"
        } else {
            "flight_condition.mach"
        };
        return Err(file.field_error(
            path,
            Reason::OutsideLimits,
            format!(
                "the flight condition's true airspeed {speed:.2} m/s is outside limits.speed_min…speed_max ({}…{} m/s)",
                l.speed_min.map_or("-".to_owned(), |v| v.to_string()),
                l.speed_max.map_or("-".to_owned(), |v| v.to_string()),
            ),
            "choose a default flight condition inside the aircraft's speed limits, or widen the limits",
        ));
    }
    Ok(())
}
