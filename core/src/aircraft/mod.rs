//! Aircraft files: loading, validation and the kernel parameter array.
