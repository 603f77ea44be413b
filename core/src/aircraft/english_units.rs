//! English (foot–pound–second) to SI conversion factors, for derivative tables
//! written with `units = "english"`. Each factor is "SI units per English unit".

/// 1 ft = 0.3048 m (exact, international foot).
pub const METRES_PER_FOOT: f64 = 0.3048;
/// 1 lbf = 4.4482216152605 N (exact: 0.45359237 kg × 9.80665 m/s²).
pub const NEWTONS_PER_POUND_FORCE: f64 = 4.4482216152605;
/// 1 slug = 1 lbf·s²/ft (exact: about 14.5939029372 kg).
pub const KILOGRAMS_PER_SLUG: f64 = NEWTONS_PER_POUND_FORCE / METRES_PER_FOOT;
/// 1 slug·ft² (exact: about 1.35581794833 kg·m²).
pub const KG_M2_PER_SLUG_FT2: f64 = KILOGRAMS_PER_SLUG * METRES_PER_FOOT * METRES_PER_FOOT;

/// The physical dimension of a derivative-table field, which fixes its
/// English-to-SI factor. (Angles and throttle fractions need none.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Dimension {
    /// ft → m.
    Length,
    /// ft² → m².
    Area,
    /// ft/s → m/s.
    Velocity,
    /// ft/s² → m/s².
    Acceleration,
    /// slug/ft³ → kg/m³.
    Density,
    /// slug → kg.
    Mass,
    /// lbf → N: weight, and force per radian of control or per unit throttle.
    Force,
    /// ft·lbf → N·m: moment per radian of control or per unit throttle.
    Moment,
    /// slug·ft² → kg·m².
    Inertia,
    /// lbf/(ft/s) → N/(m/s): Xu, Xw, Zu, Zw, Yv.
    ForcePerVelocity,
    /// lbf/(rad/s) → N/(rad/s): Xq, Zq, Yp, Yr.
    ForcePerRate,
    /// lbf/(ft/s²) → N/(m/s²): Xẇ, Zẇ.
    ForcePerAcceleration,
    /// ft·lbf/(ft/s) → N·m/(m/s): Mu, Mw, Lv, Nv.
    MomentPerVelocity,
    /// ft·lbf/(rad/s) → N·m/(rad/s): Mq, Lp, Lr, Np, Nr.
    MomentPerRate,
    /// ft·lbf/(ft/s²) → N·m/(m/s²): Mẇ.
    MomentPerAcceleration,
}

impl Dimension {
    /// SI units per English unit of this dimension.
    pub(crate) fn si_per_english(self) -> f64 {
        let ft = METRES_PER_FOOT;
        let lbf = NEWTONS_PER_POUND_FORCE;
        match self {
            Dimension::Length | Dimension::Velocity | Dimension::Acceleration => ft,
            Dimension::Area => ft * ft,
            Dimension::Density => KILOGRAMS_PER_SLUG / (ft * ft * ft),
            Dimension::Mass => KILOGRAMS_PER_SLUG,
            Dimension::Force | Dimension::ForcePerRate => lbf,
            Dimension::Inertia => KG_M2_PER_SLUG_FT2,
            Dimension::ForcePerVelocity | Dimension::ForcePerAcceleration => lbf / ft,
            Dimension::MomentPerVelocity | Dimension::MomentPerAcceleration => lbf,
            Dimension::Moment | Dimension::MomentPerRate => lbf * ft,
        }
    }
}
