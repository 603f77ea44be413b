//! Typed layer over the rigid-body kernels.
