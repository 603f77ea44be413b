//! Eigenvalues, labelled flight modes and mode shapes.
