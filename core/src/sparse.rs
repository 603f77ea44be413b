//! Compressed-column sparsity and scattering kernel outputs into dense nalgebra matrices.
