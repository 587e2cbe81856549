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

use crate::angle::AngleUnit;
use crate::error::{finite, Error};
use crate::euler::EulerSequence;
use crate::matrix::{MatrixLayout, MatrixOptions};
use crate::rotation::{QuaternionOrder, Rotation};

/// The layout of one rotation in a flat array.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    /// 4 numbers; `"quaternion"` is x,y,z,w, `"quaternion-wxyz"` is w,x,y,z.
    Quaternion(QuaternionOrder),
    /// 9 numbers; `"matrix"` is row-major, `"matrix-column-major"` column-major.
    Matrix(MatrixLayout),
    /// 3 numbers, `"rotation-vector"`: axis × angle.
    RotationVector,
    /// 4 numbers, `"axis-angle"`: x, y, z of the axis, then the angle.
    AxisAngle,
    /// 3 numbers, `"euler-ZYX"`, `"euler-zyz"`, …: the angles of a sequence.
    Euler(EulerSequence),
}

impl Format {
    /// Parses a format name: `"quaternion"` (also `"quaternion-xyzw"`),
    /// `"quaternion-wxyz"`, `"matrix"` (also `"matrix-row-major"`),
    /// `"matrix-column-major"`, `"rotation-vector"`, `"axis-angle"`, or
    /// `"euler-"` followed by any of the 24 sequences.
    ///
    /// ```
    /// use rotations::batch::Format;
    /// assert_eq!(Format::parse("euler-zyz")?.stride(), 3);
    /// assert!(Format::parse("quat").is_err());
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn parse(name: &str) -> Result<Format, Error> {
        Ok(match name {
            "quaternion" | "quaternion-xyzw" => Format::Quaternion(QuaternionOrder::Xyzw),
            "quaternion-wxyz" => Format::Quaternion(QuaternionOrder::Wxyz),
            "matrix" | "matrix-row-major" => Format::Matrix(MatrixLayout::RowMajor),
            "matrix-column-major" => Format::Matrix(MatrixLayout::ColumnMajor),
            "rotation-vector" => Format::RotationVector,
            "axis-angle" => Format::AxisAngle,
            _ => match name.strip_prefix("euler-") {
                Some(sequence) => Format::Euler(EulerSequence::parse(sequence)?),
                None => {
                    return Err(Error::UnknownFormat {
                        format: name.to_owned(),
                    })
                }
            },
        })
    }

    /// The canonical name of the format (what `parse` accepts).
    pub fn name(&self) -> String {
        match self {
            Format::Quaternion(QuaternionOrder::Xyzw) => "quaternion".to_owned(),
            Format::Quaternion(QuaternionOrder::Wxyz) => "quaternion-wxyz".to_owned(),
            Format::Matrix(MatrixLayout::RowMajor) => "matrix".to_owned(),
            Format::Matrix(MatrixLayout::ColumnMajor) => "matrix-column-major".to_owned(),
            Format::RotationVector => "rotation-vector".to_owned(),
            Format::AxisAngle => "axis-angle".to_owned(),
            Format::Euler(sequence) => format!("euler-{sequence}"),
        }
    }

    /// Numbers per rotation.
    pub fn stride(&self) -> usize {
        match self {
            Format::Quaternion(_) | Format::AxisAngle => 4,
            Format::Matrix(_) => 9,
            Format::RotationVector | Format::Euler(_) => 3,
        }
    }

    /// Reads one rotation from exactly `stride()` numbers.
    pub fn read(&self, values: &[f64], options: &ConvertOptions) -> Result<Rotation, Error> {
        self.read_rounded(values, options, 32.0 * f64::EPSILON)
    }

    /// `read` for numbers whose rounding leaves a matrix up to `rounding`
    /// from orthogonal (32ε of `f32` for data that was `f32`).
    pub(crate) fn read_rounded(
        &self,
        values: &[f64],
        options: &ConvertOptions,
        rounding: f64,
    ) -> Result<Rotation, Error> {
        if values.len() != self.stride() {
            return Err(Error::WrongLength {
                argument: "rotation",
                expected: self.stride(),
                actual: values.len(),
            });
        }
        let unit = options.unit;
        match *self {
            Format::Quaternion(order) => {
                Rotation::from_quaternion_array([values[0], values[1], values[2], values[3]], order)
            }
            Format::Matrix(layout) => {
                let flat: [f64; 9] = std::array::from_fn(|k| values[k]);
                Rotation::from_matrix_rounded(&layout.read(&flat), options.matrix, rounding)
            }
            Format::RotationVector => Rotation::from_rotation_vector(
                [values[0], values[1], values[2]].map(|v| unit.to_radians_unreduced(v)),
            ),
            Format::AxisAngle => Rotation::from_axis_angle(
                [values[0], values[1], values[2]],
                unit.to_radians(values[3]),
            ),
            Format::Euler(sequence) => Rotation::from_euler(
                sequence,
                [values[0], values[1], values[2]].map(|v| unit.to_radians(v)),
            ),
        }
    }

    /// Writes one rotation into exactly `stride()` numbers.
    pub fn write(&self, rotation: &Rotation, options: &ConvertOptions, out: &mut [f64]) {
        let padded = self.write_padded(rotation, options);
        for (o, v) in out.iter_mut().zip(padded) {
            *o = v;
        }
    }

    /// One rotation as `stride()` numbers, padded with zeros to nine
    /// (fixed-size, so the batch loops copy nothing at run-time lengths).
    fn write_padded(&self, rotation: &Rotation, options: &ConvertOptions) -> [f64; 9] {
        let unit = options.unit;
        let mut out = [0.0; 9];
        let mut put = |values: &[f64]| {
            for (o, v) in out.iter_mut().zip(values) {
                *o = *v;
            }
        };
        match *self {
            Format::Quaternion(order) => put(&rotation.to_quaternion_array(order)),
            Format::Matrix(layout) => put(&rotation.to_matrix_array(layout)),
            Format::RotationVector => {
                put(&rotation.to_rotation_vector().map(|v| unit.from_radians(v)))
            }
            Format::AxisAngle => {
                let a = rotation.to_axis_angle();
                put(&[a.axis[0], a.axis[1], a.axis[2], unit.from_radians(a.angle)]);
            }
            Format::Euler(sequence) => put(&rotation
                .to_euler(sequence)
                .angles
                .map(|v| unit.from_radians(v))),
        }
        out
    }
}

/// Options of [`convert`]: the angle unit (for axis-angle, rotation vectors
/// and Euler angles) and how matrices are checked.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConvertOptions {
    /// Radians (default) or degrees, on input and output alike.
    pub unit: AngleUnit,
    /// Tolerance and orthonormalisation of matrix input.
    pub matrix: MatrixOptions,
}

/// A number type the kernels read and write: `f64` or `f32`.
pub trait Element: Copy + Default + sealed::Sealed {
    /// The orthogonality error a rotation matrix stored in this type has from
    /// rounding alone: 32ε of the type.
    const MATRIX_ROUNDING: f64;
    /// Widens to `f64` (exact).
    fn to_f64(self) -> f64;
    /// Rounds from `f64`.
    fn from_f64(value: f64) -> Self;
    /// Finite (not NaN or ±infinity).
    fn is_finite(self) -> bool;
    /// The numbers as `f64`, when they are (no copy needed).
    fn as_f64(values: &[Self]) -> Option<&[f64]>;
    /// The numbers as mutable `f64`, when they are.
    fn as_f64_mut(values: &mut [Self]) -> Option<&mut [f64]>;
    /// Widens `source` into `target` (of the same length).
    #[inline]
    fn widen(source: &[Self], target: &mut [f64]) {
        for (t, s) in target.iter_mut().zip(source) {
            *t = s.to_f64();
        }
    }
    /// Rounds `wide` into `target` (of the same length); true when every
    /// rounded number is finite. Branch-free, so that it vectorises.
    #[inline]
    fn narrow(wide: &[f64], target: &mut [Self]) -> bool {
        let mut finite = true;
        for (t, w) in target.iter_mut().zip(wide) {
            let v = Self::from_f64(*w);
            finite &= v.is_finite();
            *t = v;
        }
        finite
    }
}

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

impl Element for f64 {
    const MATRIX_ROUNDING: f64 = 32.0 * f64::EPSILON;
    #[inline]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
    #[inline]
    fn as_f64(values: &[Self]) -> Option<&[f64]> {
        Some(values)
    }
    #[inline]
    fn as_f64_mut(values: &mut [Self]) -> Option<&mut [f64]> {
        Some(values)
    }
    #[inline]
    fn to_f64(self) -> f64 {
        self
    }
    #[inline]
    fn from_f64(value: f64) -> Self {
        value
    }
}

impl Element for f32 {
    const MATRIX_ROUNDING: f64 = 32.0 * f32::EPSILON as f64;
    #[inline]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    #[inline]
    fn as_f64(_: &[Self]) -> Option<&[f64]> {
        None
    }
    #[inline]
    fn as_f64_mut(_: &mut [Self]) -> Option<&mut [f64]> {
        None
    }
    #[inline]
    fn to_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline]
    fn from_f64(value: f64) -> Self {
        value as f32
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline]
    fn widen(source: &[Self], target: &mut [f64]) {
        simd::widen(source, target)
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    #[inline]
    fn narrow(wide: &[f64], target: &mut [Self]) -> bool {
        simd::narrow(wide, target)
    }
}

/// `f32` ↔ `f64` four numbers at a time with WebAssembly SIMD (LLVM's own
/// vectorisation of the plain loops converts one lane at a time).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use core::arch::wasm32::*;

    pub(super) fn widen(source: &[f32], target: &mut [f64]) {
        let (s4, s_rest) = source.as_chunks::<4>();
        let (t4, t_rest) = target.as_chunks_mut::<4>();
        for (s, t) in s4.iter().zip(t4.iter_mut()) {
            // SAFETY: `s` is 16 readable bytes, `t` 32 writable ones
            // (unaligned access is allowed in wasm).
            unsafe {
                let v = v128_load(s.as_ptr().cast());
                let high = i32x4_shuffle::<2, 3, 2, 3>(v, v);
                v128_store(t.as_mut_ptr().cast(), f64x2_promote_low_f32x4(v));
                v128_store(t.as_mut_ptr().add(2).cast(), f64x2_promote_low_f32x4(high));
            }
        }
        for (t, s) in t_rest.iter_mut().zip(s_rest) {
            *t = f64::from(*s);
        }
    }

    pub(super) fn narrow(wide: &[f64], target: &mut [f32]) -> bool {
        let (w4, w_rest) = wide.as_chunks::<4>();
        let (t4, t_rest) = target.as_chunks_mut::<4>();
        let infinity = f32x4_splat(f32::INFINITY);
        let mut finite = u32x4_splat(u32::MAX);
        for (w, t) in w4.iter().zip(t4.iter_mut()) {
            // SAFETY: `w` is 32 readable bytes, `t` 16 writable ones.
            unsafe {
                let low = f32x4_demote_f64x2_zero(v128_load(w.as_ptr().cast()));
                let high = f32x4_demote_f64x2_zero(v128_load(w.as_ptr().add(2).cast()));
                let v = i32x4_shuffle::<0, 1, 4, 5>(low, high);
                finite = v128_and(finite, f32x4_lt(f32x4_abs(v), infinity));
                v128_store(t.as_mut_ptr().cast(), v);
            }
        }
        let mut all = i32x4_all_true(finite);
        for (t, w) in t_rest.iter_mut().zip(w_rest) {
            let v = *w as f32;
            all &= v.is_finite();
            *t = v;
        }
        all
    }
}

/// Number of elements of `stride` numbers in an array of `len`.
pub fn element_count(
    argument: &'static str,
    len: usize,
    stride: usize,
    what: impl FnOnce() -> String,
) -> Result<usize, Error> {
    if len % stride == 0 {
        Ok(len / stride)
    } else {
        Err(Error::NotMultiple {
            argument,
            stride,
            actual: len,
            what: what(),
        })
    }
}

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

/// Element counts `(na, nb, n)` of two x,y,z,w quaternion arrays.
fn quaternion_pair_counts<T>(a: &[T], b: &[T]) -> Result<(usize, usize, usize), Error> {
    let na = element_count("a", a.len(), 4, || "a quaternion (x,y,z,w)".to_owned())?;
    let nb = element_count("b", b.len(), 4, || "a quaternion (x,y,z,w)".to_owned())?;
    Ok((na, nb, paired_count("a", na, "b", nb)?))
}

/// Element counts `(nq, nv, n)` of quaternions and vectors to rotate.
fn rotation_counts<T>(quaternions: &[T], vectors: &[T]) -> Result<(usize, usize, usize), Error> {
    let nq = element_count("quaternions", quaternions.len(), 4, || {
        "a quaternion (x,y,z,w)".to_owned()
    })?;
    let nv = element_count("vectors", vectors.len(), 3, || {
        "a vector (x,y,z)".to_owned()
    })?;
    Ok((nq, nv, paired_count("quaternions", nq, "vectors", nv)?))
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

/// `count × stride` zeros for results, or an [`Error::OutOfMemory`]
/// instead of an abort when memory cannot hold them.
pub(crate) fn buffer<T: Copy + Default>(count: usize, stride: usize) -> Result<Vec<T>, Error> {
    let length = count.saturating_mul(stride);
    let mut v = reserved(length)?;
    v.resize(length, T::default());
    Ok(v)
}

/// An empty vector with room for `length` values, or an
/// [`Error::OutOfMemory`] instead of an abort.
pub(crate) fn reserved<T>(length: usize) -> Result<Vec<T>, Error> {
    let mut v = Vec::new();
    v.try_reserve_exact(length)
        .map_err(|_| Error::OutOfMemory {
            bytes: (length as u64).saturating_mul(std::mem::size_of::<T>() as u64),
        })?;
    Ok(v)
}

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
    let (mut wide_a, mut wide_b, mut wide_out) =
        (buffer(chunk, sa)?, buffer(chunk, sb)?, buffer(chunk, so)?);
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
    let n = element_count("input", input.len(), in_stride, || {
        format!("format \"{}\"", from.name())
    })?;
    check_output_length(output.len(), n * out_stride)?;
    let rounding = T::MATRIX_ROUNDING;
    if let (Some(i), Some(o)) = (T::as_f64(input), T::as_f64_mut(output)) {
        return convert_f64(i, from, to, options, rounding, o);
    }
    // Quaternion → matrix and Euler → quaternion read and write `T`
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
/// strides; the reads and writes are calls, which dominate its time).
fn convert_loop(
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
        let written = to.write_padded(&rotation, options);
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
    let n = element_count("input", input.len(), from.stride(), || {
        format!("format \"{}\"", from.name())
    })?;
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
    quaternion_pairs_into(a, b, output, crate::kernels::compose_loop)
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
    let (_, _, n) = quaternion_pair_counts(a, b)?;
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
    let (nq, nv, n) = rotation_counts(quaternions, vectors)?;
    check_output_length(output.len(), 3 * n)?;
    if let (Some(q64), Some(v64), Some(o64)) = (
        T::as_f64(quaternions),
        T::as_f64(vectors),
        T::as_f64_mut(output),
    ) {
        return rotate_f64(q64, nq, v64, nv, o64);
    }
    // Vectors are 3 per element: give them the larger buffer.
    chunked(
        (vectors, 3, nv),
        (quaternions, 4, nq),
        (output, 3, n),
        &mut |v, nv, q, nq, o| rotate_f64(q, nq, v, nv, o),
    )
}

/// The rotation kernel on `f64` numbers (one instance for every `T`).
fn rotate_f64(q: &[f64], nq: usize, v: &[f64], nv: usize, o: &mut [f64]) -> Result<(), Error> {
    crate::kernels::rotate_loop(
        q.as_chunks().0,
        nq,
        v.as_chunks().0,
        nv,
        o.as_chunks_mut().0,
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
    let (_, _, n) = rotation_counts(quaternions, vectors)?;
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
    finite(|| "t".to_owned(), t)?;
    quaternion_pairs_into(a, b, output, |a, na, b, nb, o| {
        crate::kernels::slerp_loop(a, na, b, nb, t, o)
    })
}

/// Runs a quaternion-pair kernel (`a[i]`, `b[i]` → `output[i]`, x,y,z,w) on
/// f64 slices directly and on f32 slices through f64 chunks.
fn quaternion_pairs_into<T: Element>(
    a: &[T],
    b: &[T],
    output: &mut [T],
    kernel: impl Fn(&[[f64; 4]], usize, &[[f64; 4]], usize, &mut [[f64; 4]]) -> Result<(), Error>,
) -> Result<(), Error> {
    let (na, nb, n) = quaternion_pair_counts(a, b)?;
    check_output_length(output.len(), 4 * n)?;
    let mut kernel = |a: &[f64], na, b: &[f64], nb, o: &mut [f64]| {
        kernel(
            a.as_chunks().0,
            na,
            b.as_chunks().0,
            nb,
            o.as_chunks_mut().0,
        )
    };
    if let (Some(a64), Some(b64), Some(o64)) = (T::as_f64(a), T::as_f64(b), T::as_f64_mut(output)) {
        return kernel(a64, na, b64, nb, o64);
    }
    chunked((a, 4, na), (b, 4, nb), (output, 4, n), &mut kernel)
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
    let (_, _, n) = quaternion_pair_counts(a, b)?;
    let mut output = buffer(n, 4)?;
    slerp_quaternions_into(a, b, t, &mut output)?;
    Ok(output)
}
