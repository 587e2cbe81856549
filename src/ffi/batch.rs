//! Batch exports over numbers in wasm memory: `WasmArray` blocks, the
//! chunk block that JS streams typed arrays through, or the workspace that
//! JS copies whole typed arrays into. Addresses and lengths (in numbers)
//! come from the TypeScript layer, which got them from
//! [`chunk_block`](super::memory::chunk_block),
//! [`workspace`](super::memory::workspace) or
//! [`allocate`](super::memory::allocate) and never passes an output block
//! that overlaps an input. The shape checks and `out` errors here let JS
//! check a whole call before it streams it chunk by chunk.

use wasm_bindgen::prelude::*;

use super::codes::{format, unit};
use super::memory::{numbers, numbers_mut};
use super::status::{fail, status};
use crate::batch::{self, ConvertOptions, Element};
use crate::sequence::{make_quaternions_continuous, unwrap_euler_angles};
use crate::{AngleUnit, Error, MatrixOptions, DEFAULT_MATRIX_TOLERANCE};

/// The blocks of a one-input kernel.
///
/// # Safety
/// As [`numbers`] and [`numbers_mut`]: JS passes valid, disjoint blocks.
unsafe fn one<'a, T>(input: (usize, usize), output: (usize, usize)) -> (&'a [T], &'a mut [T]) {
    (numbers(input.0, input.1), numbers_mut(output.0, output.1))
}

/// The blocks of a two-input kernel.
///
/// # Safety
/// As [`one`].
unsafe fn two<'a, T>(
    a: (usize, usize),
    b: (usize, usize),
    output: (usize, usize),
) -> (&'a [T], &'a [T], &'a mut [T]) {
    (
        numbers(a.0, a.1),
        numbers(b.0, b.1),
        numbers_mut(output.0, output.1),
    )
}

macro_rules! typed_exports {
    ($t:ty, $convert:ident, $compose:ident, $rotate:ident, $slerp:ident, $continuous:ident, $unwrap:ident) => {
        /// `convert` from format code `from` to `to` over the block at
        /// `input` into the block at `output` (no tolerance: the default).
        #[wasm_bindgen]
        #[allow(clippy::too_many_arguments)]
        pub fn $convert(
            input: usize,
            input_length: usize,
            output: usize,
            output_length: usize,
            from: u32,
            to: u32,
            degrees: u32,
            orthonormalize: u32,
            tolerance: Option<f64>,
        ) -> u32 {
            let options = ConvertOptions {
                unit: unit(degrees),
                matrix: MatrixOptions {
                    orthonormalize: orthonormalize != 0,
                    tolerance: tolerance.unwrap_or(DEFAULT_MATRIX_TOLERANCE),
                },
            };
            // SAFETY: see the module documentation.
            let (i, o) = unsafe { one::<$t>((input, input_length), (output, output_length)) };
            status(batch::convert_into(
                i,
                format(from),
                format(to),
                &options,
                o,
            ))
        }

        /// `composeQuaternions`: `a[i] · b[i]` into `output`.
        #[wasm_bindgen]
        pub fn $compose(
            a: usize,
            a_length: usize,
            b: usize,
            b_length: usize,
            output: usize,
            output_length: usize,
        ) -> u32 {
            // SAFETY: see the module documentation.
            let (a, b, o) =
                unsafe { two::<$t>((a, a_length), (b, b_length), (output, output_length)) };
            status(batch::compose_quaternions_into(a, b, o))
        }

        /// `rotateVectors`: `q[i] v[i]` into `output`.
        #[wasm_bindgen]
        pub fn $rotate(
            quaternions: usize,
            quaternions_length: usize,
            vectors: usize,
            vectors_length: usize,
            output: usize,
            output_length: usize,
        ) -> u32 {
            // SAFETY: see the module documentation.
            let (q, v, o) = unsafe {
                two::<$t>(
                    (quaternions, quaternions_length),
                    (vectors, vectors_length),
                    (output, output_length),
                )
            };
            status(batch::rotate_vectors_into(q, v, o))
        }

        /// `slerpQuaternions`: `a[i]` towards `b[i]` by `t` into `output`.
        #[wasm_bindgen]
        #[allow(clippy::too_many_arguments)]
        pub fn $slerp(
            a: usize,
            a_length: usize,
            b: usize,
            b_length: usize,
            t: f64,
            output: usize,
            output_length: usize,
        ) -> u32 {
            // SAFETY: see the module documentation.
            let (a, b, o) =
                unsafe { two::<$t>((a, a_length), (b, b_length), (output, output_length)) };
            status(batch::slerp_quaternions_into(a, b, t, o))
        }

        /// `continuousQuaternions`, in place.
        #[wasm_bindgen]
        pub fn $continuous(address: usize, length: usize) -> u32 {
            // SAFETY: see the module documentation.
            let values = unsafe { numbers_mut::<$t>(address, length) };
            status(in_place(values, make_quaternions_continuous))
        }

        /// `unwrapEulerAngles`, in place.
        #[wasm_bindgen]
        pub fn $unwrap(address: usize, length: usize, degrees: u32) -> u32 {
            let unit: AngleUnit = unit(degrees);
            // SAFETY: see the module documentation.
            let values = unsafe { numbers_mut::<$t>(address, length) };
            status(in_place(values, |v| unwrap_euler_angles(v, unit)))
        }
    };
}

/// Checks the shape of a whole `convert` of `input_length` numbers in
/// format `from` (the error `convert_f64` and `convert_f32` give for it).
#[wasm_bindgen]
pub fn convert_shape(input_length: usize, from: u32) -> u32 {
    status(batch::convert_count(input_length, format(from)).map(drop))
}

/// Checks the shapes of a whole `composeQuaternions` (or, with `slerp` 1,
/// `slerpQuaternions` by `t`) over `a_length` and `b_length` numbers.
#[wasm_bindgen]
pub fn quaternion_pairs_shape(a_length: usize, b_length: usize, slerp: u32, t: f64) -> u32 {
    let time = if slerp != 0 {
        batch::slerp_time(t).map(drop)
    } else {
        Ok(())
    };
    status(time.and_then(|()| batch::quaternion_pair_counts(a_length, b_length).map(drop)))
}

/// Checks the shapes of a whole `rotateVectors` over `quaternions_length`
/// and `vectors_length` numbers.
#[wasm_bindgen]
pub fn rotation_shape(quaternions_length: usize, vectors_length: usize) -> u32 {
    status(batch::rotation_counts(quaternions_length, vectors_length).map(drop))
}

/// What an `out` option must be, by the code JS passes to [`out_wrong_type`].
const OUT_TYPES: [&str; 3] = [
    "a Float64Array or a Float32Array",
    "a Float64Array, like the input",
    "a Float32Array, like the input",
];

/// Keeps the error of an `out` option of the wrong type and returns 1:
/// `expected` 0 for any of the two typed arrays, 1 (2) for a Float64Array
/// (Float32Array) like the input; `actual`, the value as JS describes it.
#[wasm_bindgen]
pub fn out_wrong_type(expected: u32, actual: String) -> u32 {
    let expected = OUT_TYPES
        .get(expected as usize)
        .copied()
        .unwrap_or(OUT_TYPES[0]);
    fail(Error::WrongType {
        argument: "options.out".to_owned(),
        expected,
        actual,
    })
}

/// Keeps the error of an `out` option of `actual` numbers where the result
/// has `expected`, and returns 1.
#[wasm_bindgen]
pub fn out_wrong_length(expected: f64, actual: f64) -> u32 {
    // (f64 → usize saturates; JS lengths are whole numbers.)
    fail(Error::WrongLength {
        argument: "options.out",
        expected: expected as usize,
        actual: actual as usize,
    })
}

/// Runs an in-place `f64` kernel on numbers of either type: `f64` numbers
/// directly (nothing allocated, so wasm memory does not grow; a kernel that
/// fails may have written some), `f32` widened and rounded back (written
/// back only when the kernel succeeds).
fn in_place<T: Element>(
    values: &mut [T],
    kernel: impl FnOnce(&mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    if let Some(wide) = T::as_f64_mut(values) {
        return kernel(wide);
    }
    let mut wide = batch::buffer::<f64>(values.len(), 1)?;
    for (w, v) in wide.iter_mut().zip(values.iter()) {
        *w = v.to_f64();
    }
    kernel(&mut wide)?;
    for (v, w) in values.iter_mut().zip(wide) {
        *v = T::from_f64(w);
    }
    Ok(())
}

typed_exports!(
    f64,
    convert_f64,
    compose_quaternions_f64,
    rotate_vectors_f64,
    slerp_quaternions_f64,
    continuous_quaternions_f64,
    unwrap_euler_angles_f64
);
typed_exports!(
    f32,
    convert_f32,
    compose_quaternions_f32,
    rotate_vectors_f32,
    slerp_quaternions_f32,
    continuous_quaternions_f32,
    unwrap_euler_angles_f32
);
