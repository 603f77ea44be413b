//! Physical validation of a parsed aircraft file. Each rule has its own error
//! kind and message, so a bad file says exactly what is wrong with it.

use super::error::{AircraftFileError, AircraftFileErrorKind as Kind};
use super::model::Aircraft;
use super::toml_location::SourceFile;

/// Largest magnitude accepted for an angle in radians. Anything above 90° in
/// these fields is far more likely to be degrees written by mistake.
const LARGEST_PLAUSIBLE_ANGLE_RAD: f64 = core::f64::consts::FRAC_PI_2;

/// Rejects NaN and infinities (TOML accepts `nan` and `inf`).
pub(crate) fn finite(
    source: &SourceFile<'_>,
    path: &str,
    value: f64,
) -> Result<(), AircraftFileError> {
    if value.is_finite() {
        return Ok(());
    }
    Err(source.field_error(
        path,
        Kind::NotFinite,
        format!("the value is {value}, but every number must be finite"),
        "replace it with a finite number (TOML's `nan` and `inf` are not allowed)",
    ))
}

/// Requires `value > 0`; `unit` names the expected unit in the fix (empty for
/// dimensionless quantities).
pub(crate) fn positive(
    source: &SourceFile<'_>,
    path: &str,
    value: f64,
    unit: &str,
) -> Result<(), AircraftFileError> {
    if value > 0.0 {
        return Ok(());
    }
    let fix = if unit.is_empty() {
        "give a positive value".to_owned()
    } else {
        format!("give a positive value in {unit}")
    };
    Err(source.field_error(
        path,
        Kind::NotPositive,
        format!("must be greater than zero, but is {value}"),
        fix,
    ))
}

/// Requires `value ≥ 0`; `unit` names the expected unit in the fix (empty for
/// dimensionless quantities).
pub(crate) fn non_negative(
    source: &SourceFile<'_>,
    path: &str,
    value: f64,
    unit: &str,
) -> Result<(), AircraftFileError> {
    if value >= 0.0 {
        return Ok(());
    }
    let fix = if unit.is_empty() {
        "give a value of zero or more".to_owned()
    } else {
        format!("give a value of zero or more, in {unit}")
    };
    Err(source.field_error(
        path,
        Kind::Negative,
        format!("must not be negative, but is {value}"),
        fix,
    ))
}

/// Requires `min < max` for a pair of limits.
fn ordered(
    source: &SourceFile<'_>,
    min_path: &str,
    min: f64,
    max_path: &str,
    max: f64,
) -> Result<(), AircraftFileError> {
    if min < max {
        return Ok(());
    }
    Err(source.field_error(
        min_path,
        Kind::LimitsInverted,
        format!("lower limit {min} is not below the upper limit `{max_path}` = {max}"),
        format!("make `{min_path}` smaller than `{max_path}` (swap them if they were entered the wrong way round)"),
    ))
}

/// Rejects angles that can only be degrees.
pub(crate) fn radians(
    source: &SourceFile<'_>,
    path: &str,
    value: f64,
) -> Result<(), AircraftFileError> {
    if value.abs() <= LARGEST_PLAUSIBLE_ANGLE_RAD {
        return Ok(());
    }
    Err(source.field_error(
        path,
        Kind::AngleLooksLikeDegrees,
        format!("{value} rad is more than 90°; angles in model files are in radians, and this looks like degrees"),
        format!("write the angle in radians ({value}° = {:.6} rad)", value.to_radians()),
    ))
}

/// Mass properties that a real body can have: positive moments of inertia, the
/// triangle inequalities, and Ix·Iz > Ixz² (positive-definite x–z block).
///
/// `paths` are the file paths of Ix, Iy, Iz and Ixz, in that order.
pub(crate) fn inertia(
    source: &SourceFile<'_>,
    paths: [&str; 4],
    [ix, iy, iz, ixz]: [f64; 4],
) -> Result<(), AircraftFileError> {
    let [ix_path, iy_path, iz_path, ixz_path] = paths;
    for (path, value) in [(ix_path, ix), (iy_path, iy), (iz_path, iz)] {
        positive(source, path, value, "kg·m²")?;
    }
    // Each moment is a sum of two of ∫x², ∫y², ∫z², so no one moment can
    // exceed the sum of the other two.
    for (path, label, largest, others, other_labels) in [
        (iz_path, "Iz", iz, ix + iy, "Ix + Iy"),
        (ix_path, "Ix", ix, iy + iz, "Iy + Iz"),
        (iy_path, "Iy", iy, iz + ix, "Iz + Ix"),
    ] {
        if largest > others {
            return Err(source.field_error(
                path,
                Kind::InertiaTriangle,
                format!(
                    "{label} = {largest} exceeds {other_labels} = {others}; no real mass distribution has these moments of inertia"
                ),
                "check the moments of inertia (kg·m²); one of them is probably mistyped",
            ));
        }
    }
    if ix * iz <= ixz * ixz {
        return Err(source.field_error(
            ixz_path,
            Kind::InertiaProduct,
            format!(
                "Ixz² = {:.6e} is not below Ix·Iz = {:.6e}, so the inertia tensor is not positive definite",
                ixz * ixz,
                ix * iz
            ),
            "check Ixz (kg·m²); it is usually a small fraction of Ix and Iz",
        ));
    }
    Ok(())
}

/// All the physical rules of a coefficient-form aircraft file.
pub(crate) fn aircraft(
    aircraft: &Aircraft,
    source: &SourceFile<'_>,
) -> Result<(), AircraftFileError> {
    let params = aircraft.params();
    for (path, value) in Aircraft::param_file_paths().iter().zip(params) {
        finite(source, path, value)?;
    }
    let l = &aircraft.limits;
    let fc = &aircraft.flight_condition;
    let optional = |value: Option<f64>| value.unwrap_or(0.0);
    for (path, value) in [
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
        ("limits.speed_min", optional(l.speed_min)),
        ("limits.speed_max", optional(l.speed_max)),
        ("flight_condition.altitude", fc.altitude),
        ("flight_condition.speed", optional(fc.speed)),
        ("flight_condition.mach", optional(fc.mach)),
        ("flight_condition.gamma", fc.gamma),
    ] {
        finite(source, path, value)?;
    }

    positive(source, "mass.mass", aircraft.mass.mass, "kg")?;
    positive(source, "g", aircraft.g, "m/s²")?;
    let m = &aircraft.mass;
    inertia(
        source,
        ["mass.ix", "mass.iy", "mass.iz", "mass.ixz"],
        [m.ix, m.iy, m.iz, m.ixz],
    )?;
    positive(source, "geometry.s_ref", aircraft.geometry.s_ref, "m²")?;
    positive(source, "geometry.c_bar", aircraft.geometry.c_bar, "m")?;
    positive(source, "geometry.b_span", aircraft.geometry.b_span, "m")?;
    non_negative(
        source,
        "thrust.max_sea_level",
        aircraft.thrust.max_sea_level,
        "N",
    )?;
    non_negative(source, "aero.mach_ref", aircraft.aero.mach_ref, "")?;
    non_negative(source, "aero.c_drag_0", aircraft.aero.c_drag_0, "")?;
    non_negative(source, "aero.c_drag_k", aircraft.aero.c_drag_k, "")?;

    limits(aircraft, source)?;
    flight_condition(aircraft, source)
}

/// `[limits]`: radians, ordered pairs, throttle within 0…1, positive speeds.
fn limits(aircraft: &Aircraft, source: &SourceFile<'_>) -> Result<(), AircraftFileError> {
    let l = &aircraft.limits;
    let angle_pairs = [
        ("alpha", l.alpha_min, l.alpha_max),
        ("elevator", l.elevator_min, l.elevator_max),
        ("aileron", l.aileron_min, l.aileron_max),
        ("rudder", l.rudder_min, l.rudder_max),
    ];
    for (name, min, max) in angle_pairs {
        let (min_path, max_path) = (format!("limits.{name}_min"), format!("limits.{name}_max"));
        radians(source, &min_path, min)?;
        radians(source, &max_path, max)?;
        ordered(source, &min_path, min, &max_path, max)?;
    }
    for (path, value) in [
        ("limits.throttle_min", l.throttle_min),
        ("limits.throttle_max", l.throttle_max),
    ] {
        if !(0.0..=1.0).contains(&value) {
            return Err(source.field_error(
                path,
                Kind::ThrottleOutOfRange,
                format!("throttle {value} is outside 0…1 (δT is a fraction of maximum thrust)"),
                "give throttle limits between 0 and 1, e.g. throttle_min = 0.0, throttle_max = 1.0",
            ));
        }
    }
    ordered(
        source,
        "limits.throttle_min",
        l.throttle_min,
        "limits.throttle_max",
        l.throttle_max,
    )?;
    if let Some(speed_min) = l.speed_min {
        positive(source, "limits.speed_min", speed_min, "m/s")?;
    }
    if let Some(speed_max) = l.speed_max {
        positive(source, "limits.speed_max", speed_max, "m/s")?;
    }
    if let (Some(speed_min), Some(speed_max)) = (l.speed_min, l.speed_max) {
        ordered(
            source,
            "limits.speed_min",
            speed_min,
            "limits.speed_max",
            speed_max,
        )?;
    }
    Ok(())
}

/// `[flight_condition]`: exactly one of speed or Mach, positive, within limits.
fn flight_condition(aircraft: &Aircraft, source: &SourceFile<'_>) -> Result<(), AircraftFileError> {
    let fc = &aircraft.flight_condition;
    match (fc.speed, fc.mach) {
        (Some(_), Some(_)) => {
            return Err(source.field_error(
                "flight_condition.mach",
                Kind::ExactlyOneOf,
                "both `speed` and `mach` are given; the flight condition needs exactly one",
                "keep either `speed` (true airspeed, m/s) or `mach`, and delete the other",
            ))
        }
        (None, None) => return Err(source.field_error(
            "flight_condition.speed",
            Kind::ExactlyOneOf,
            "neither `speed` nor `mach` is given; the flight condition needs exactly one",
            "add `speed = <true airspeed, m/s>` or `mach = <Mach number>` to [flight_condition]",
        )),
        (Some(speed), None) => positive(source, "flight_condition.speed", speed, "m/s")?,
        (None, Some(mach)) => positive(source, "flight_condition.mach", mach, "")?,
    }
    radians(source, "flight_condition.gamma", fc.gamma)?;

    let speed = fc.true_airspeed();
    let l = &aircraft.limits;
    let below = l.speed_min.is_some_and(|min| speed < min);
    let above = l.speed_max.is_some_and(|max| speed > max);
    if below || above {
        let path = if fc.speed.is_some() {
            "flight_condition.speed"
        } else {
            "flight_condition.mach"
        };
        return Err(source.field_error(
            path,
            Kind::OutsideLimits,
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
