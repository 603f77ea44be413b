//! Hand-written nonlinear aircraft model.
