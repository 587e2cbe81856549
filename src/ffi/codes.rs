//! Names as small codes. JS asks once per name (`parse_…`, which keeps the
//! error when the name is unknown) and then passes the code on every call.
//! Codes from JS always come from these parsers; a stray one is read modulo
//! the table instead of trapping.

use wasm_bindgen::prelude::*;

use super::status::fail;
use crate::batch::Format;
use crate::{AngleUnit, EulerSequence, MatrixLayout, QuaternionOrder};

/// The sequence of a code from [`parse_sequence`].
#[inline(always)]
pub fn sequence(code: u32) -> EulerSequence {
    EulerSequence::ALL[code as usize % EulerSequence::ALL.len()]
}

fn sequence_code(sequence: EulerSequence) -> i32 {
    EulerSequence::ALL
        .iter()
        .position(|s| *s == sequence)
        .map_or(-1, |i| i as i32)
}

/// The code of a sequence name (`"ZYX"`, `"zyz"`, …), or −1 (error kept).
#[wasm_bindgen]
pub fn parse_sequence(name: &str) -> i32 {
    match EulerSequence::parse(name) {
        Ok(s) => sequence_code(s),
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// Codes of the formats that are not Euler angles; Euler formats are
/// `EULER + sequence code`.
const EULER: u32 = 8;

/// The code of `"matrix4"`; `"matrix4-column-major"` is the next.
const MATRIX4: u32 = 32;

/// The codes of the other transform formats: `"dual-quaternion"`, then
/// `"dual-quaternion-wxyz"`, `"exp-coords"`, `"translation-quaternion"`.
const DUAL_QUATERNION: u32 = 34;
const EXP_COORDS: u32 = 36;
const TRANSLATION_QUATERNION: u32 = 37;

/// The format of a code from [`parse_format`].
#[inline(always)]
pub fn format(code: u32) -> Format {
    match code {
        0 => Format::Quaternion(QuaternionOrder::Xyzw),
        1 => Format::Quaternion(QuaternionOrder::Wxyz),
        2 => Format::Matrix(MatrixLayout::RowMajor),
        3 => Format::Matrix(MatrixLayout::ColumnMajor),
        4 => Format::RotationVector,
        5 => Format::AxisAngle,
        6 => Format::ModifiedRodrigues,
        7 => Format::Rodrigues,
        MATRIX4 => Format::Matrix4(MatrixLayout::RowMajor),
        33 => Format::Matrix4(MatrixLayout::ColumnMajor),
        DUAL_QUATERNION => Format::DualQuaternion(QuaternionOrder::Xyzw),
        35 => Format::DualQuaternion(QuaternionOrder::Wxyz),
        EXP_COORDS => Format::ExpCoords,
        TRANSLATION_QUATERNION => Format::TranslationQuaternion,
        _ => Format::Euler(sequence(code.saturating_sub(EULER))),
    }
}

/// The code of a batch format name, or −1 (error kept).
#[wasm_bindgen]
pub fn parse_format(name: &str) -> i32 {
    match Format::parse(name) {
        Ok(f) => match f {
            Format::Quaternion(QuaternionOrder::Xyzw) => 0,
            Format::Quaternion(QuaternionOrder::Wxyz) => 1,
            Format::Matrix(MatrixLayout::RowMajor) => 2,
            Format::Matrix(MatrixLayout::ColumnMajor) => 3,
            Format::RotationVector => 4,
            Format::AxisAngle => 5,
            Format::ModifiedRodrigues => 6,
            Format::Rodrigues => 7,
            Format::Euler(s) => EULER as i32 + sequence_code(s),
            Format::Matrix4(MatrixLayout::RowMajor) => MATRIX4 as i32,
            Format::Matrix4(MatrixLayout::ColumnMajor) => MATRIX4 as i32 + 1,
            Format::DualQuaternion(QuaternionOrder::Xyzw) => DUAL_QUATERNION as i32,
            Format::DualQuaternion(QuaternionOrder::Wxyz) => DUAL_QUATERNION as i32 + 1,
            Format::ExpCoords => EXP_COORDS as i32,
            Format::TranslationQuaternion => TRANSLATION_QUATERNION as i32,
        },
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// Numbers per rotation of a format code.
#[wasm_bindgen]
pub fn format_stride(code: u32) -> usize {
    format(code).stride()
}

/// The order of a code from [`parse_order`].
#[inline(always)]
pub fn order(code: u32) -> QuaternionOrder {
    if code == 1 {
        QuaternionOrder::Wxyz
    } else {
        QuaternionOrder::Xyzw
    }
}

/// 0 for `"xyzw"`, 1 for `"wxyz"`, or −1 (error kept).
#[wasm_bindgen]
pub fn parse_order(name: &str) -> i32 {
    match QuaternionOrder::parse(name) {
        Ok(QuaternionOrder::Xyzw) => 0,
        Ok(QuaternionOrder::Wxyz) => 1,
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// The layout of a code from [`parse_layout`].
#[inline(always)]
pub fn layout(code: u32) -> MatrixLayout {
    if code == 1 {
        MatrixLayout::ColumnMajor
    } else {
        MatrixLayout::RowMajor
    }
}

/// 0 for `"row-major"`, 1 for `"column-major"`, or −1 (error kept).
#[wasm_bindgen]
pub fn parse_layout(name: &str) -> i32 {
    match MatrixLayout::parse(name) {
        Ok(MatrixLayout::RowMajor) => 0,
        Ok(MatrixLayout::ColumnMajor) => 1,
        Err(e) => {
            fail(e);
            -1
        }
    }
}

/// The angle unit of a `degrees` flag (1 = degrees).
#[inline(always)]
pub fn unit(degrees: u32) -> AngleUnit {
    AngleUnit::from_degrees_flag(degrees != 0)
}
