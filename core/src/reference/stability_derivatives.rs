//! Closed-form dimensional stability derivatives from dimensionless coefficients.
