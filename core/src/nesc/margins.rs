//! The margins by which the NESC simulators' range is widened, per quantity,
//! in the files' units: a fixed part, plus a part for what the simulators'
//! air data differ in.
//!
//! The fixed part covers what the simulators differ in below their spread
//! (the rotation rate 7.292115e-5 against 7.2921130e-5 rad/s, GM and J2 to
//! 1e-9 relative, foot conversions 3.28084 against 1/0.3048) and the files'
//! own rounding; each is far below what a wrong term would move the quantity
//! in 30 s (in case 1 the drop is 14,401 ft and 960 ft/s, the Coriolis drift
//! 2.1 ft/s east, the Earth turns the local frame by 0.125°).
//!
//! The air data depend on each simulator's own US 1976 implementation (its
//! sea-level density 1.225 against p0/(R T0) = 1.2249991 kg/m³, its
//! geopotential radius), which [`AIR_DATA_RELATIVE`] bounds. Through the drag
//! and the damping that relative difference moves the motion by that fraction
//! of what the air forces did to it, so the margin adds [`AIR_DATA_RELATIVE`]
//! times the air-force effect accumulated along the run ([`AirEffect`]):
//! ∫|f| dt for velocities, ∫∫|f| dt² for positions, and the same of the
//! aerodynamic angular acceleration for rates and angles. In the launched
//! cases 9 and 10 drag takes ~1,000 ft/s off the speed, so this is
//! ~0.01 ft/s, still far below the Coriolis effect there (4 ft/s).
//!
//! An absolute margin is also widened by the references' start spread
//! ([`super::start_spread`]): how far apart, at t = 0, the simulators are
//! that start as the candidate does. In cases 1–10 every simulator starts
//! from the same given state, so it is zero. In the trimmed F-16 cases 11
//! and 12 each simulator computes its own start, and sim_04 and sim_05 (the
//! two that trim wings level, as the run does) differ there by what their
//! trims differ by: 3.3e-5 deg/s in the inertial roll rate, 7.9e-4 deg/s in
//! yaw, 2.0e-4° in θ in case 11. The F-16 leaves its lateral axis untrimmed
//! (the sideways Coriolis force, 2Ω V sin φ = 0.015 m/s² in case 11, is not
//! balanced), so each run starts with a Dutch-roll transient (period ~2 s,
//! gone by ~30 s) whose amplitude, 5e-3 deg/s, is set by those start
//! differences; its rates are where the run comes nearest the range's edge
//! (up to 1.4e-5 deg/s beyond sim_05's at 1–5 s, inside the spread). After
//! the transient the run and sim_05 agree in roll and yaw rate to 2e-9 deg/s.

use super::units::feet;
use crate::simulate::EarthSimulation;

/// Relative difference allowed between US 1976 implementations.
pub const AIR_DATA_RELATIVE: f64 = 1e-5;

/// How a column's margin is made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Margin {
    /// A fixed margin plus [`AIR_DATA_RELATIVE`] times an accumulated air effect.
    Absolute(f64, Effect),
    /// This fraction of the largest magnitude published at that time.
    Relative(f64),
}

/// Which accumulated air-force effect a quantity is subject to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// None.
    None,
    /// A speed, ft/s.
    Speed,
    /// A speed, ft/min.
    SpeedPerMinute,
    /// A distance, ft.
    Distance,
    /// A distance as an arc of the Earth's equator, deg.
    Arc,
    /// An angular rate, deg/s.
    Rate,
    /// An angle, deg.
    Angle,
}

/// The margin of each column, by name prefix.
pub const MARGINS: &[(&str, Margin)] = &[
    ("gePosition_ft_", Margin::Absolute(0.01, Effect::Distance)),
    ("feVelocity_ft_s_", Margin::Absolute(1e-4, Effect::Speed)),
    ("altitudeMsl_ft", Margin::Absolute(0.01, Effect::Distance)),
    ("longitude_deg", Margin::Absolute(1e-9, Effect::Arc)),
    ("latitude_deg", Margin::Absolute(1e-9, Effect::Arc)),
    ("localGravity_ft_s2", Margin::Absolute(1e-7, Effect::None)),
    ("eulerAngle_deg_", Margin::Absolute(1e-6, Effect::Angle)),
    (
        "bodyAngularRateWrtEi_deg_s_",
        Margin::Absolute(1e-9, Effect::Rate),
    ),
    (
        "altitudeRateWrtMsl_ft_min",
        Margin::Absolute(0.01, Effect::SpeedPerMinute),
    ),
    ("speedOfSound_ft_s", Margin::Relative(AIR_DATA_RELATIVE)),
    ("airDensity_slug_ft3", Margin::Relative(AIR_DATA_RELATIVE)),
    (
        "ambientPressure_lbf_ft2",
        Margin::Relative(AIR_DATA_RELATIVE),
    ),
    (
        "ambientTemperature_dgR",
        Margin::Relative(AIR_DATA_RELATIVE),
    ),
    ("mach", Margin::Relative(AIR_DATA_RELATIVE)),
    (
        "dynamicPressure_lbf_ft2",
        Margin::Relative(AIR_DATA_RELATIVE),
    ),
    ("trueAirspeed_nmi_h", Margin::Relative(AIR_DATA_RELATIVE)),
];

/// The air forces' accumulated effect along a run up to some time, SI.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AirEffect {
    /// ∫|f_aero| dt, m/s.
    pub speed: f64,
    /// ∫∫|f_aero| dt², m.
    pub distance: f64,
    /// ∫|ω̇_aero| dt, rad/s.
    pub rate: f64,
    /// ∫∫|ω̇_aero| dt², rad.
    pub angle: f64,
}

impl AirEffect {
    /// The effect at every sample of a run, by the trapezoidal rule over the
    /// samples of the aerodynamic specific force and of the aerodynamic
    /// angular acceleration about each principal axis.
    pub fn along(run: &EarthSimulation) -> Vec<(f64, AirEffect)> {
        let p = run.mass_properties;
        let rates = |y| {
            let u = run.aerodynamics.force_moment(y);
            let force = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt() / p[0];
            let angular = (0..3)
                .map(|i| (u[3 + i] / p[1 + i]).powi(2))
                .sum::<f64>()
                .sqrt();
            (force, angular)
        };
        let mut effect = AirEffect::default();
        let mut out = Vec::with_capacity(run.samples.len());
        let mut previous = (0.0, rates(&run.samples[0].outputs));
        out.push((run.samples[0].t, effect));
        for sample in &run.samples[1..] {
            let now = rates(&sample.outputs);
            let dt = sample.t - previous.0;
            let (speed, rate) = (effect.speed, effect.rate);
            effect.speed += 0.5 * dt * (previous.1 .0 + now.0);
            effect.rate += 0.5 * dt * (previous.1 .1 + now.1);
            effect.distance += 0.5 * dt * (speed + effect.speed);
            effect.angle += 0.5 * dt * (rate + effect.rate);
            out.push((sample.t, effect));
            previous = (sample.t, now);
        }
        out
    }
}

/// The margin of `name`, or `None` for a column without one (not checked).
pub fn margin_of(name: &str) -> Option<Margin> {
    MARGINS
        .iter()
        .find(|(prefix, _)| name.starts_with(prefix))
        .map(|(_, m)| *m)
}

/// The margin of column `name` at a time where the simulators publish
/// `published`, after the air effect `air` (in the files' units).
pub fn margin(name: &str, published: &[f64], air: &AirEffect) -> Option<f64> {
    let largest = published.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    Some(match margin_of(name)? {
        Margin::Absolute(fixed, effect) => {
            let accumulated = match effect {
                Effect::None => 0.0,
                Effect::Speed => feet(air.speed),
                Effect::SpeedPerMinute => feet(air.speed) * 60.0,
                Effect::Distance => feet(air.distance),
                Effect::Arc => (air.distance / equatorial_radius()).to_degrees(),
                Effect::Rate => air.rate.to_degrees(),
                Effect::Angle => air.angle.to_degrees(),
            };
            fixed + AIR_DATA_RELATIVE * accumulated
        }
        Margin::Relative(m) => m * largest,
    })
}

/// WGS-84's equatorial radius, m, as the generated kernels have it (the
/// ECEF x of latitude 0, longitude 0, altitude 0).
fn equatorial_radius() -> f64 {
    let mut x = [0.0; 13];
    crate::generated::earth_wgs84_state_from_geodetic(&[0.0; 12], &mut x);
    x[0]
}
