//! The WebAssembly export surface under the TypeScript API (`js/src/`).
//!
//! Every export moves plain numbers: arguments are `f64`/`u32`, results are
//! written to a fixed scratch area ([`scratch`]) or, when their size is only
//! known here, to a reused result buffer, and the return value is a status
//! (0 = done, 1 = failed). After a failure the error is kept in [`status`]
//! until the TypeScript layer fetches its message, code, class and index.
//! Names of sequences, formats, orders and layouts are parsed here once
//! ([`codes`]) and cached as small codes in JS. No export computes a rotation
//! itself: each calls the core.

pub mod batch;
pub mod codes;
pub mod davenport;
pub mod fitting;
pub mod geometry;
pub mod keyframes;
pub mod matrix4;
pub mod memory;
pub mod numbers;
pub mod rigid;
pub mod rodrigues;
pub mod rotation;
pub mod scratch;
pub mod status;
pub mod transform_points;
pub mod velocities;
