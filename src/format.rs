//! The layout of one rotation in a flat array ([`Format`]), the options of a
//! conversion, and the number types batch data comes in ([`Element`]): what
//! the batch functions ([`crate::batch`]) and their tight loops
//! ([`crate::kernels`]) share. Re-exported from [`crate::batch`].

use crate::angle::AngleUnit;
use crate::error::Error;
use crate::euler::EulerSequence;
use crate::matrix::{MatrixLayout, MatrixOptions};
use crate::rigid::RigidTransform;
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
    /// 3 numbers, `"modified-rodrigues"`: axis × tan(θ/4), |p| ≤ 1 on output.
    ModifiedRodrigues,
    /// 3 numbers, `"rodrigues"`: axis × tan(θ/2) (Gibbs vector); a half turn
    /// has none and is an error on output.
    Rodrigues,
    /// 16 numbers, `"matrix4"` (row-major) or `"matrix4-column-major"`
    /// (three.js `Matrix4.elements`, gl-matrix `mat4`): an affine 4×4
    /// transform `T·R·S`, read with the scale removed (see
    /// [`Rotation::from_matrix4`]) and written as `[[R, t], [0, 1]]`. A
    /// transform format: to another transform format (`"matrix4"` itself
    /// included) the translation is kept; to a rotation format it is
    /// dropped; from a rotation format it is 0.
    Matrix4(MatrixLayout),
    /// 8 numbers, `"dual-quaternion"` (the real part x,y,z,w, then the dual
    /// part x,y,z,w: gl-matrix `quat2`) or `"dual-quaternion-wxyz"` (each
    /// part w,x,y,z): a unit dual quaternion, read as
    /// [`RigidTransform::from_dual_quaternion`] (normalised; a zero real part
    /// is an error) and written canonical (real part `w ≥ 0`). A transform
    /// format, as [`Format::Matrix4`].
    DualQuaternion(QuaternionOrder),
    /// 6 numbers, `"exp-coords"`: the rotation vector, then the translation
    /// part of the twist (scipy's `as_exp_coords`), always in radians; see
    /// [`RigidTransform::from_exp_coords`]. A transform format, as
    /// [`Format::Matrix4`].
    ExpCoords,
    /// 7 numbers, `"translation-quaternion"`: the translation x, y, z, then
    /// the x,y,z,w quaternion (a ROS pose: position, then orientation). A
    /// transform format, as [`Format::Matrix4`].
    TranslationQuaternion,
}

impl Format {
    /// Parses a format name: `"quaternion"` (also `"quaternion-xyzw"`),
    /// `"quaternion-wxyz"`, `"matrix"` (also `"matrix-row-major"`),
    /// `"matrix-column-major"`, `"rotation-vector"`, `"axis-angle"`,
    /// `"modified-rodrigues"`, `"rodrigues"`, `"euler-"` followed by any
    /// of the 24 sequences, or a transform format: `"matrix4"` (also
    /// `"matrix4-row-major"`), `"matrix4-column-major"`, `"dual-quaternion"`
    /// (also `"dual-quaternion-xyzw"`), `"dual-quaternion-wxyz"`,
    /// `"exp-coords"`, `"translation-quaternion"`.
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
            "modified-rodrigues" => Format::ModifiedRodrigues,
            "rodrigues" => Format::Rodrigues,
            "matrix4" | "matrix4-row-major" => Format::Matrix4(MatrixLayout::RowMajor),
            "matrix4-column-major" => Format::Matrix4(MatrixLayout::ColumnMajor),
            "dual-quaternion" | "dual-quaternion-xyzw" => {
                Format::DualQuaternion(QuaternionOrder::Xyzw)
            }
            "dual-quaternion-wxyz" => Format::DualQuaternion(QuaternionOrder::Wxyz),
            "exp-coords" => Format::ExpCoords,
            "translation-quaternion" => Format::TranslationQuaternion,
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
            Format::ModifiedRodrigues => "modified-rodrigues".to_owned(),
            Format::Rodrigues => "rodrigues".to_owned(),
            Format::Matrix4(MatrixLayout::RowMajor) => "matrix4".to_owned(),
            Format::Matrix4(MatrixLayout::ColumnMajor) => "matrix4-column-major".to_owned(),
            Format::DualQuaternion(QuaternionOrder::Xyzw) => "dual-quaternion".to_owned(),
            Format::DualQuaternion(QuaternionOrder::Wxyz) => "dual-quaternion-wxyz".to_owned(),
            Format::ExpCoords => "exp-coords".to_owned(),
            Format::TranslationQuaternion => "translation-quaternion".to_owned(),
        }
    }

    /// Numbers per rotation.
    pub fn stride(&self) -> usize {
        match self {
            Format::Quaternion(_) | Format::AxisAngle => 4,
            Format::Matrix(_) => 9,
            Format::RotationVector
            | Format::Euler(_)
            | Format::ModifiedRodrigues
            | Format::Rodrigues => 3,
            Format::Matrix4(_) => 16,
            Format::DualQuaternion(_) => 8,
            Format::ExpCoords => 6,
            Format::TranslationQuaternion => 7,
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
                unit.rotation_vector_to_radians([values[0], values[1], values[2]]),
            ),
            Format::AxisAngle => Rotation::from_axis_angle(
                [values[0], values[1], values[2]],
                unit.to_radians(values[3]),
            ),
            Format::Euler(sequence) => Rotation::from_euler(
                sequence,
                [values[0], values[1], values[2]].map(|v| unit.to_radians(v)),
            ),
            Format::ModifiedRodrigues => {
                Rotation::from_modified_rodrigues([values[0], values[1], values[2]])
            }
            Format::Rodrigues => Rotation::from_rodrigues([values[0], values[1], values[2]]),
            Format::Matrix4(layout) => {
                let flat: [f64; 16] = std::array::from_fn(|k| values[k]);
                Rotation::from_matrix4(&flat, layout, options.matrix)
            }
            // The rotation of the whole transform, every number checked (as
            // "matrix4" checks its translation).
            Format::DualQuaternion(_) | Format::ExpCoords | Format::TranslationQuaternion => {
                Ok(self.read_transform(values, options)?.rotation())
            }
        }
    }

    /// Writes one rotation into exactly `stride()` numbers. Only
    /// `"rodrigues"` can fail: a half turn has no finite Gibbs vector
    /// ([`Error::NoRodriguesVector`]).
    pub fn write(
        &self,
        rotation: &Rotation,
        options: &ConvertOptions,
        out: &mut [f64],
    ) -> Result<(), Error> {
        if let Format::Matrix4(layout) = *self {
            for (o, v) in out.iter_mut().zip(rotation.to_matrix4(layout, [0.0; 3])) {
                *o = v;
            }
            return Ok(());
        }
        let padded = self.try_write_padded(rotation, options)?;
        for (o, v) in out.iter_mut().zip(padded) {
            *o = v;
        }
        Ok(())
    }

    /// Whether writing can fail ([`Format::try_write_padded`]); the other
    /// formats write every rotation.
    #[inline]
    pub(crate) fn write_can_fail(&self) -> bool {
        matches!(self, Format::Rodrigues)
    }

    /// `write_padded`, or the error of a rotation the format cannot hold
    /// (a half turn as `"rodrigues"`).
    #[inline]
    pub(crate) fn try_write_padded(
        &self,
        rotation: &Rotation,
        options: &ConvertOptions,
    ) -> Result<[f64; 9], Error> {
        match self {
            Format::Rodrigues => {
                let g = rotation.to_rodrigues()?;
                Ok([g[0], g[1], g[2], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
            }
            _ => Ok(self.write_padded(rotation, options)),
        }
    }

    /// One rotation as `stride()` numbers, padded with zeros to nine
    /// (fixed-size, so the batch loops copy nothing at run-time lengths).
    /// For a format that [can fail](Format::write_can_fail), zeros where
    /// [`Format::try_write_padded`] fails: callers check that first.
    /// [`Format::Matrix4`] (16 numbers) does not fit: its writers call
    /// [`Rotation::to_matrix4`] instead (`write`, the batch loop), and here it
    /// gets only its 3×3 part, row-major.
    pub(crate) fn write_padded(&self, rotation: &Rotation, options: &ConvertOptions) -> [f64; 9] {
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
            Format::ModifiedRodrigues => put(&rotation.to_modified_rodrigues()),
            Format::Rodrigues => put(&rotation.to_rodrigues().unwrap_or([0.0; 3])),
            Format::Matrix4(_) => put(&rotation.to_matrix_array(MatrixLayout::RowMajor)),
            // Transform formats, translation 0.
            Format::DualQuaternion(order) => {
                put(&RigidTransform::from_rotation(*rotation).to_dual_quaternion(order))
            }
            // (The logarithm fails only when its translation part overflows:
            // with translation 0 it never does.)
            Format::ExpCoords => put(
                &RigidTransform::from_rotation(*rotation)
                    .to_exp_coords()
                    .unwrap_or([0.0; 6]),
            ),
            Format::TranslationQuaternion => {
                let q = rotation.to_quaternion_array(QuaternionOrder::Xyzw);
                put(&[0.0, 0.0, 0.0, q[0], q[1], q[2], q[3]]);
            }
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
