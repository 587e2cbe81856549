//! Batch kernels over flat `&[f64]` / `&[f32]` arrays, shared by Rust and JavaScript.
//!
//! Every kernel reads each element into the scalar core ([`Rotation`]) and
//! writes it back out, so there is one copy of each formula. `f32` data is
//! widened to `f64` for the computation and rounded once on output.
//!
//! ```
//! use rotations::batch::{convert, ConvertOptions, Format};
//! let quaternions = [0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0]; // x,y,z,w: identity, then 180° about x
//! let vectors = convert(&quaternions, Format::parse("quaternion")?, Format::parse("rotation-vector")?,
//!                       &ConvertOptions::default())?;
//! assert_eq!(vectors, vec![0.0, 0.0, 0.0, std::f64::consts::PI, 0.0, 0.0]);
//! # Ok::<(), rotations::Error>(())
//! ```

use crate::error::{finite, Error};

pub use crate::format::{element_count, ConvertOptions, Element, Format};
pub use crate::transform_points::{transform_points, transform_points_into};

/// The element count of a pairwise operation: equal counts, or one side
/// with exactly one element that is used for every element of the other.
fn paired_count(
    first: &'static str,
    a: usize,
    second: &'static str,
    b: usize,
) -> Result<usize, Error> {
    if a == b || b == 1 {
        Ok(a)
    } else if a == 1 {
        Ok(b)
    } else {
        Err(Error::LengthMismatch {
            first,
            first_count: a,
            second,
            second_count: b,
        })
    }
}

/// Element counts `(na, nb, n)` of two x,y,z,w quaternion arrays of
/// `a` and `b` numbers.
pub(crate) fn quaternion_pair_counts(a: usize, b: usize) -> Result<(usize, usize, usize), Error> {
    let na = element_count("a", a, 4, || "a quaternion (x,y,z,w)".to_owned())?;
    let nb = element_count("b", b, 4, || "a quaternion (x,y,z,w)".to_owned())?;
    Ok((na, nb, paired_count("a", na, "b", nb)?))
}

/// Element counts `(nq, nv, n)` of `quaternions` and `vectors` numbers to rotate.
pub(crate) fn rotation_counts(
    quaternions: usize,
    vectors: usize,
) -> Result<(usize, usize, usize), Error> {
    let nq = element_count("quaternions", quaternions, 4, || {
        "a quaternion (x,y,z,w)".to_owned()
    })?;
    let nv = element_count("vectors", vectors, 3, || "a vector (x,y,z)".to_owned())?;
    Ok((nq, nv, paired_count("quaternions", nq, "vectors", nv)?))
}

/// The element count of `input` numbers in format `from`.
pub(crate) fn convert_count(input: usize, from: Format) -> Result<usize, Error> {
    element_count("input", input, from.stride(), || {
        format!("format \"{}\"", from.name())
    })
}

/// The slerp parameter, which must be finite.
pub(crate) fn slerp_time(t: f64) -> Result<f64, Error> {
    finite(|| "t".to_owned(), t)
}

fn check_output_length(len: usize, expected: usize) -> Result<(), Error> {
    if len == expected {
        Ok(())
    } else {
        Err(Error::WrongLength {
            argument: "output",
            expected,
            actual: len,
        })
    }
}

/// Elements per chunk when `f32` data goes through the `f64` kernels: the
/// kernels exist once, for `f64`, and `f32` is widened and rounded a chunk
/// at a time.
const CHUNK: usize = 256;

pub(crate) use crate::allocation::buffer;

/// Moves the element index of a batch error by `offset`.
fn shift(error: Error, offset: usize) -> Error {
    match error {
        Error::AtIndex { index, error } => Error::AtIndex {
            index: index + offset,
            error,
        },
        other => other,
    }
}

/// An `f64` kernel as [`chunked`] runs it: `(a, na, b, nb, out)`.
type WideKernel<'k> = dyn FnMut(&[f64], usize, &[f64], usize, &mut [f64]) -> Result<(), Error> + 'k;

/// Runs an `f64` kernel over `f32` (or any element type) data a chunk at a
/// time. `kernel(a, na, b, nb, out)` gets the chunk's elements of each input
/// (a single broadcast element stays single), and must write its elements in
/// order: when it fails at element i, elements 0..i are written (and are
/// written to `output` here too). One instance serves every kernel: the
/// kernel is called once per chunk, through a pointer.
fn chunked<T: Element>(
    (a, sa, na): (&[T], usize, usize),
    (b, sb, nb): (&[T], usize, usize),
    (output, so, n): (&mut [T], usize, usize),
    kernel: &mut WideKernel<'_>,
) -> Result<(), Error> {
    let chunk = CHUNK.min(n);
    let needed = chunk * (sa + sb + so);
    // The fixed scratch when it fits (it always does here) and is free: no
    // allocation per call, so wasm memory does not grow under JS's views.
    WIDE.with(|w| match w.try_borrow_mut() {
        Ok(mut wide) if needed <= WIDE_LENGTH => chunks(
            (a, sa, na),
            (b, sb, nb),
            (output, so, n),
            kernel,
            &mut wide[..needed],
        ),
        _ => chunks(
            (a, sa, na),
            (b, sb, nb),
            (output, so, n),
            kernel,
            &mut buffer(chunk, sa + sb + so)?,
        ),
    })
}

/// Numbers the widened chunks of [`chunked`] can take: [`CHUNK`] elements of
/// the largest strides (a conversion from and to 4×4 matrices: 16 in, 16 out).
const WIDE_LENGTH: usize = CHUNK * 32;

thread_local! {
    /// The widened chunks of [`chunked`] (zeros: in wasm, static memory).
    static WIDE: std::cell::RefCell<[f64; WIDE_LENGTH]> = const { std::cell::RefCell::new([0.0; WIDE_LENGTH]) };
}

/// The loop of [`chunked`], with `wide` split into the chunks' widened
/// inputs and outputs.
fn chunks<T: Element>(
    (a, sa, na): (&[T], usize, usize),
    (b, sb, nb): (&[T], usize, usize),
    (output, so, n): (&mut [T], usize, usize),
    kernel: &mut WideKernel<'_>,
    wide: &mut [f64],
) -> Result<(), Error> {
    let chunk = CHUNK.min(n);
    let (wide_a, rest) = wide.split_at_mut(chunk * sa);
    let (wide_b, wide_out) = rest.split_at_mut(chunk * sb);
    for start in (0..n).step_by(CHUNK) {
        let count = CHUNK.min(n - start);
        let (ca, cb) = (
            if na == 1 { 1 } else { count },
            if nb == 1 { 1 } else { count },
        );
        let (oa, ob) = (
            if na == 1 { 0 } else { start },
            if nb == 1 { 0 } else { start },
        );
        T::widen(&a[oa * sa..(oa + ca) * sa], &mut wide_a[..ca * sa]);
        T::widen(&b[ob * sb..(ob + cb) * sb], &mut wide_b[..cb * sb]);
        let result = kernel(
            &wide_a[..ca * sa],
            ca,
            &wide_b[..cb * sb],
            cb,
            &mut wide_out[..count * so],
        );
        // Kernels write their elements in order, so after a failure the
        // results before the bad element are in `wide_out`: the first error
        // is theirs if one of them is beyond T's range.
        let done = match &result {
            Ok(()) => count,
            Err(e) => e.index().unwrap_or(0).min(count),
        };
        narrow(
            &wide_out[..done * so],
            so,
            start,
            &mut output[start * so..(start + done) * so],
        )?;
        result.map_err(|e| shift(e, start))?;
    }
    Ok(())
}

/// Rounds f64 results to `T` into `output` (of the same length); a result
/// beyond `T`'s range is an [`Error::Float32Overflow`] of its element
/// (numbered from `start`), and only the elements before it are kept.
fn narrow<T: Element>(
    wide: &[f64],
    stride: usize,
    start: usize,
    output: &mut [T],
) -> Result<(), Error> {
    if T::narrow(wide, output) {
        return Ok(());
    }
    let k = output.iter().position(|v| !v.is_finite()).unwrap_or(0);
    Err(Error::Float32Overflow { argument: "result" }.at_index(start + k / stride))
}

/// Converts N rotations from one format to another, into `output` (which
/// must hold exactly N × `to.stride()` numbers). An invalid element stops the
/// conversion with an [`Error::AtIndex`] naming it.
pub fn convert_into<T: Element>(
    input: &[T],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    output: &mut [T],
) -> Result<(), Error> {
    let (in_stride, out_stride) = (from.stride(), to.stride());
    let n = convert_count(input.len(), from)?;
    check_output_length(output.len(), n * out_stride)?;
    let rounding = T::MATRIX_ROUNDING;
    if let (Some(i), Some(o)) = (T::as_f64(input), T::as_f64_mut(output)) {
        return convert_f64(i, from, to, options, rounding, o);
    }
    // Quaternion ↔ matrix and Euler → quaternion read and write `T`
    // themselves (their outputs are bounded, so nothing overflows `T`); the
    // rest widens a chunk at a time.
    if let Some(result) = crate::kernels::convert_direct(input, from, to, options, output) {
        return result;
    }
    chunked(
        (input, in_stride, n),
        (&[], 0, 0),
        (output, out_stride, n),
        &mut |i, _, _, _, o| convert_f64(i, from, to, options, rounding, o),
    )
}

/// `convert_into` on `f64` numbers: a tight kernel where there is one, the
/// general loop otherwise.
fn convert_f64(
    input: &[f64],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [f64],
) -> Result<(), Error> {
    if let Some(result) = crate::kernels::convert_fast(input, from, to, options, rounding, output) {
        return result;
    }
    convert_loop(input, from, to, options, rounding, output)
}

/// The conversion loop of the formats without a tight kernel: each element
/// read into the scalar core and written out (one instance for all
/// strides up to nine; the reads and writes are calls, which dominate its
/// time). 4×4 output (16 numbers) has its own instance, so that the others
/// keep their nine-number writes.
fn convert_loop(
    input: &[f64],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [f64],
) -> Result<(), Error> {
    if from.is_transform() && to.is_transform() {
        // Rotation and translation: the translation is kept.
        return crate::transform_formats::convert_transforms(input, from, to, options, output);
    }
    if to.write_can_fail() {
        return convert_loop_fallible(input, from, to, options, rounding, output);
    }
    if let Format::Matrix4(layout) = to {
        return convert_elements(input, from, options, rounding, output, 16, |r| {
            r.to_matrix4(layout, [0.0; 3])
        });
    }
    convert_elements(input, from, options, rounding, output, to.stride(), |r| {
        to.write_padded(r, options)
    })
}

/// The loop of [`convert_loop`], writing each rotation's `write(rotation)`
/// (at least `stride` numbers) into its `stride` numbers of `output`.
#[inline(always)]
fn convert_elements<const N: usize>(
    input: &[f64],
    from: Format,
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [f64],
    stride: usize,
    write: impl Fn(&crate::Rotation) -> [f64; N],
) -> Result<(), Error> {
    let elements = input
        .chunks_exact(from.stride())
        .zip(output.chunks_exact_mut(stride));
    for (i, (source, target)) in elements.enumerate() {
        let rotation = from
            .read_rounded(source, options, rounding)
            .map_err(|e| e.at_index(i))?;
        let written = write(&rotation);
        for (t, v) in target.iter_mut().zip(written) {
            *t = v;
        }
    }
    Ok(())
}

/// `convert_loop` into a format whose writing can fail (`"rodrigues"`:
/// a half turn has no finite Gibbs vector): each write checked, the error
/// named by its element. Its own loop, so that the loop of the other
/// formats has no check to make.
#[cold]
#[inline(never)]
fn convert_loop_fallible(
    input: &[f64],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    rounding: f64,
    output: &mut [f64],
) -> Result<(), Error> {
    let elements = input
        .chunks_exact(from.stride())
        .zip(output.chunks_exact_mut(to.stride()));
    for (i, (source, target)) in elements.enumerate() {
        let rotation = from
            .read_rounded(source, options, rounding)
            .map_err(|e| e.at_index(i))?;
        let written = to
            .try_write_padded(&rotation, options)
            .map_err(|e| e.at_index(i))?;
        for (t, v) in target.iter_mut().zip(written) {
            *t = v;
        }
    }
    Ok(())
}

/// Converts N rotations from one format to another.
///
/// ```
/// use rotations::batch::{convert, ConvertOptions, Format};
/// use rotations::AngleUnit;
/// let degrees = ConvertOptions { unit: AngleUnit::Degrees, ..ConvertOptions::default() };
/// let q = convert(&[90.0f32, 0.0, 0.0], Format::parse("euler-ZYX")?, Format::parse("quaternion")?, &degrees)?;
/// assert!((q[2] - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn convert<T: Element>(
    input: &[T],
    from: Format,
    to: Format,
    options: &ConvertOptions,
) -> Result<Vec<T>, Error> {
    let n = convert_count(input.len(), from)?;
    let mut output = buffer(n, to.stride())?;
    convert_into(input, from, to, options, &mut output)?;
    Ok(output)
}

/// Element-wise products `a[i] · b[i]` of x,y,z,w quaternions into `output`.
/// Either side may hold a single quaternion, used for every element.
pub fn compose_quaternions_into<T: Element>(
    a: &[T],
    b: &[T],
    output: &mut [T],
) -> Result<(), Error> {
    // On `T` directly (the products are unit: nothing overflows `T`).
    let (na, nb, n) = quaternion_pair_counts(a.len(), b.len())?;
    check_output_length(output.len(), 4 * n)?;
    crate::kernels::compose_loop(
        a.as_chunks().0,
        na,
        b.as_chunks().0,
        nb,
        output.as_chunks_mut().0,
    )
}

/// Element-wise products `a[i] · b[i]` of x,y,z,w quaternions (canonical output).
///
/// ```
/// use rotations::batch::compose_quaternions;
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// let q = compose_quaternions(&[0.0, 0.0, h, h], &[0.0, 0.0, h, h])?; // 90° + 90° about z
/// assert!((q[2] - 1.0).abs() < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn compose_quaternions<T: Element>(a: &[T], b: &[T]) -> Result<Vec<T>, Error> {
    let (_, _, n) = quaternion_pair_counts(a.len(), b.len())?;
    let mut output = buffer(n, 4)?;
    compose_quaternions_into(a, b, &mut output)?;
    Ok(output)
}

/// Rotates vectors (x,y,z, 3 per vector) by x,y,z,w quaternions into
/// `output`. Either side may hold a single element, used for all.
pub fn rotate_vectors_into<T: Element>(
    quaternions: &[T],
    vectors: &[T],
    output: &mut [T],
) -> Result<(), Error> {
    let (nq, nv, n) = rotation_counts(quaternions.len(), vectors.len())?;
    check_output_length(output.len(), 3 * n)?;
    // On `T` directly (the kernel names a result beyond `T`'s range).
    crate::kernels::rotate_loop(
        quaternions.as_chunks().0,
        nq,
        vectors.as_chunks().0,
        nv,
        output.as_chunks_mut().0,
    )
}

/// Rotates vectors (x,y,z) by x,y,z,w quaternions, element by element.
///
/// ```
/// use rotations::batch::rotate_vectors;
/// let h = std::f64::consts::FRAC_1_SQRT_2;
/// let v = rotate_vectors(&[0.0, h, 0.0, h], &[1.0, 0.0, 0.0])?; // 90° about y
/// assert!((v[2] + 1.0).abs() < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn rotate_vectors<T: Element>(quaternions: &[T], vectors: &[T]) -> Result<Vec<T>, Error> {
    let (_, _, n) = rotation_counts(quaternions.len(), vectors.len())?;
    let mut output = buffer(n, 3)?;
    rotate_vectors_into(quaternions, vectors, &mut output)?;
    Ok(output)
}

/// Slerps `a[i]` towards `b[i]` (x,y,z,w) by `t` into `output`. Either side
/// may hold a single quaternion.
pub fn slerp_quaternions_into<T: Element>(
    a: &[T],
    b: &[T],
    t: f64,
    output: &mut [T],
) -> Result<(), Error> {
    slerp_time(t)?;
    // Directly on `T` (its results are unit quaternions: nothing overflows
    // `f32`); widening a chunk at a time cost about 1.2× its time.
    let (na, nb, n) = quaternion_pair_counts(a.len(), b.len())?;
    check_output_length(output.len(), 4 * n)?;
    crate::kernels::slerp_loop(
        a.as_chunks().0,
        na,
        b.as_chunks().0,
        nb,
        t,
        output.as_chunks_mut().0,
    )
}

/// Slerps `a[i]` towards `b[i]` (x,y,z,w quaternions) by `t`, shortest path.
///
/// ```
/// use rotations::batch::slerp_quaternions;
/// let q = slerp_quaternions(&[0.0f64, 0.0, 0.0, 1.0], &[0.0, 0.0, 1.0, 0.0], 0.5)?;
/// assert!((q[2] - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-15);
/// # Ok::<(), rotations::Error>(())
/// ```
pub fn slerp_quaternions<T: Element>(a: &[T], b: &[T], t: f64) -> Result<Vec<T>, Error> {
    let (_, _, n) = quaternion_pair_counts(a.len(), b.len())?;
    let mut output = buffer(n, 4)?;
    slerp_quaternions_into(a, b, t, &mut output)?;
    Ok(output)
}
