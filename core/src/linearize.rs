//! Linearization at trim in body and stability axes.
