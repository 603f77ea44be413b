//! Generated kernels (placeholder until the first `scripts/regen`).
