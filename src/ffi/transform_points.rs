//! The exports of `transformPoints` and `transformPointsInto`: points moved
//! by affine 4×4 matrices over blocks of wasm memory (a `WasmArray`, or the
//! chunk block that transform-points.ts streams typed arrays through), and
//! the shape check that lets JS check a whole call before it streams it.

use wasm_bindgen::prelude::*;

use super::codes::layout;
use super::memory::{numbers, numbers_mut};
use super::status::status;
use crate::batch;
use crate::transform_points::transform_points_counts;

macro_rules! transform_points_export {
    ($t:ty, $name:ident) => {
        /// `transformPoints`: `matrices[i]` (16 numbers, layout code `layout`:
        /// 0 row-major, 1 column-major) on `points[i]` into `output`.
        #[wasm_bindgen]
        #[allow(clippy::too_many_arguments)]
        pub fn $name(
            matrices: usize,
            matrices_length: usize,
            points: usize,
            points_length: usize,
            output: usize,
            output_length: usize,
            layout_code: u32,
        ) -> u32 {
            // SAFETY: JS passes valid blocks, the output disjoint from the
            // inputs (as in `super::batch`).
            let (m, p, o) = unsafe {
                (
                    numbers::<$t>(matrices, matrices_length),
                    numbers::<$t>(points, points_length),
                    numbers_mut::<$t>(output, output_length),
                )
            };
            status(batch::transform_points_into(m, p, layout(layout_code), o))
        }
    };
}

transform_points_export!(f64, transform_points_f64);
transform_points_export!(f32, transform_points_f32);

/// Checks the shapes of a whole `transformPoints` over `matrices_length`
/// and `points_length` numbers.
#[wasm_bindgen]
pub fn transform_points_shape(matrices_length: usize, points_length: usize) -> u32 {
    status(transform_points_counts(matrices_length, points_length).map(drop))
}
