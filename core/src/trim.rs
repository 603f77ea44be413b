//! Trim: steady wings-level flight.
