//! Exports of the 4×4 transforms (`Rotation.fromMatrix4`, `r.toMatrix4`):
//! 16 numbers and a layout code in, the rotation (x, y, z, w) or the 16
//! numbers out through the scratch area.

use wasm_bindgen::prelude::*;

use super::codes::layout;
use super::rotation::{held, put_result};
use super::scratch::write;
use super::status::{fail, DONE};
use crate::error::finite;
use crate::{Error, Matrix4, MatrixLayout, MatrixOptions, Rotation, DEFAULT_MATRIX_TOLERANCE};

/// The layout code of [`rotation_from_matrix4`] for four rows.
pub const ROWS: u32 = 2;

/// From a 4×4 transform: 16 numbers in the layout of `layout_code` (0
/// row-major, 1 column-major, 2 the four rows of a nested array, read
/// row-major: its errors speak of rows, not layouts); the scale removed, the
/// translation ignored (no tolerance: the default, 1e-6).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_from_matrix4(
    m0: f64,
    m1: f64,
    m2: f64,
    m3: f64,
    m4: f64,
    m5: f64,
    m6: f64,
    m7: f64,
    m8: f64,
    m9: f64,
    m10: f64,
    m11: f64,
    m12: f64,
    m13: f64,
    m14: f64,
    m15: f64,
    layout_code: u32,
    orthonormalize: u32,
    tolerance: Option<f64>,
) -> u32 {
    let values = [
        m0, m1, m2, m3, m4, m5, m6, m7, m8, m9, m10, m11, m12, m13, m14, m15,
    ];
    put_result(read_matrix4_export(
        &values,
        layout_code,
        orthonormalize,
        tolerance,
        Rotation::from_matrix4_rows,
        Rotation::from_matrix4,
    ))
}

/// The reading shared by the 4×4 exports (of a rotation, of a rigid
/// transform): the options from their codes, then the core's reader of four
/// rows (`layout_code` [`ROWS`]) or of 16 numbers in a layout.
pub(super) fn read_matrix4_export<T>(
    values: &[f64; 16],
    layout_code: u32,
    orthonormalize: u32,
    tolerance: Option<f64>,
    rows: fn(&Matrix4, MatrixOptions) -> Result<T, Error>,
    flat: fn(&[f64; 16], MatrixLayout, MatrixOptions) -> Result<T, Error>,
) -> Result<T, Error> {
    let options = MatrixOptions {
        orthonormalize: orthonormalize != 0,
        tolerance: tolerance.unwrap_or(DEFAULT_MATRIX_TOLERANCE),
    };
    if layout_code == ROWS {
        let m = std::array::from_fn(|r| std::array::from_fn(|c| values[4 * r + c]));
        return rows(&m, options);
    }
    flat(values, layout(layout_code), options)
}

/// The 4×4 transform of a held rotation and a translation (finite), 16
/// numbers in a layout code, to the scratch area.
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn rotation_to_matrix4(
    x: f64,
    y: f64,
    z: f64,
    w: f64,
    tx: f64,
    ty: f64,
    tz: f64,
    layout_code: u32,
) -> u32 {
    let names = ["translation[0]", "translation[1]", "translation[2]"];
    for (name, value) in names.iter().zip([tx, ty, tz]) {
        if let Err(e) = finite(|| (*name).to_owned(), value) {
            return fail(e);
        }
    }
    write(&held(x, y, z, w).to_matrix4(layout(layout_code), [tx, ty, tz]));
    DONE
}
