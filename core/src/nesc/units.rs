//! The NESC files' units from SI: the one place the conversions are written.

use crate::aircraft::english_units::{METRES_PER_FOOT, NEWTONS_PER_POUND_FORCE};

/// 1 slug = 1 lbf·s²/ft, kg (exact from the foot and the pound-force).
pub const KILOGRAMS_PER_SLUG: f64 = NEWTONS_PER_POUND_FORCE / METRES_PER_FOOT;
/// 1 nautical mile, m (exact).
pub const METRES_PER_NAUTICAL_MILE: f64 = 1852.0;
/// 1 °R = 5/9 K.
pub const KELVIN_PER_RANKINE: f64 = 5.0 / 9.0;

/// m → ft.
pub fn feet(metres: f64) -> f64 {
    metres / METRES_PER_FOOT
}

/// m/s → ft/min.
pub fn feet_per_minute(metres_per_second: f64) -> f64 {
    feet(metres_per_second) * 60.0
}

/// kg/m³ → slug/ft³.
pub fn slug_per_cubic_foot(kg_per_m3: f64) -> f64 {
    kg_per_m3 * METRES_PER_FOOT.powi(3) / KILOGRAMS_PER_SLUG
}

/// Pa → lbf/ft².
pub fn pounds_per_square_foot(pascals: f64) -> f64 {
    pascals * METRES_PER_FOOT * METRES_PER_FOOT / NEWTONS_PER_POUND_FORCE
}

/// K → °R.
pub fn rankine(kelvin: f64) -> f64 {
    kelvin / KELVIN_PER_RANKINE
}

/// m/s → nmi/h (knots).
pub fn knots(metres_per_second: f64) -> f64 {
    metres_per_second * 3600.0 / METRES_PER_NAUTICAL_MILE
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, what: &str) {
        assert!((a - b).abs() <= 1e-12 * b.abs(), "{what}: {a} against {b}");
    }

    /// Each conversion against a value of its unit's definition.
    #[test]
    fn conversions_match_the_units_definitions() {
        close(feet(0.3048), 1.0, "ft");
        close(feet_per_minute(0.3048 / 60.0), 1.0, "ft/min");
        // US 1976 sea level: 1.225 kg/m³ = 0.0023769 slug/ft³, 101 325 Pa =
        // 2116.22 lbf/ft², 288.15 K = 518.67 °R.
        close(
            slug_per_cubic_foot(1.225),
            0.002_376_892_406_675_4,
            "slug/ft³",
        );
        close(
            pounds_per_square_foot(101_325.0),
            2_116.216_623_673_557,
            "lbf/ft²",
        );
        close(rankine(288.15), 518.67, "°R");
        close(knots(1852.0 / 3600.0), 1.0, "kn");
        close(KILOGRAMS_PER_SLUG, 14.593_902_937_206_364, "slug");
    }
}
