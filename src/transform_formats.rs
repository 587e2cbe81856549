//! The transform formats of `convert` (`"matrix4"`, `"matrix4-column-major"`,
//! `"dual-quaternion"`, `"dual-quaternion-wxyz"`, `"exp-coords"`,
//! `"translation-quaternion"`): each element read into a [`RigidTransform`]
//! and written from one, so that a conversion between two of them keeps the
//! translation. Every formula is the core's ([`RigidTransform`]'s
//! constructors and views); this module only maps numbers to them.

use crate::error::Error;
use crate::format::{ConvertOptions, Format};
use crate::rigid::RigidTransform;
use crate::rotation::{QuaternionOrder, Rotation};

impl Format {
    /// Whether one element of the format is a rigid transform (rotation and
    /// translation): `"matrix4"`, `"matrix4-column-major"`,
    /// `"dual-quaternion"`, `"dual-quaternion-wxyz"`, `"exp-coords"`,
    /// `"translation-quaternion"`. Between two of them `convert` keeps the
    /// translation; to a rotation format it is dropped, from one it is 0.
    ///
    /// ```
    /// use rotations::batch::Format;
    /// assert!(Format::parse("translation-quaternion")?.is_transform());
    /// assert!(!Format::parse("quaternion")?.is_transform());
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn is_transform(&self) -> bool {
        matches!(
            self,
            Format::Matrix4(_)
                | Format::DualQuaternion(_)
                | Format::ExpCoords
                | Format::TranslationQuaternion
        )
    }

    /// Reads one transform from exactly `stride()` numbers: a transform
    /// format by its [`RigidTransform`] constructor (`"matrix4"` by
    /// [`RigidTransform::from_matrix4`] with `options.matrix`, the dual
    /// quaternions by [`RigidTransform::from_dual_quaternion`], `"exp-coords"`
    /// by [`RigidTransform::from_exp_coords`], `"translation-quaternion"` by
    /// [`RigidTransform::from_components`] of the translation and the
    /// normalised x,y,z,w quaternion); a rotation format as the rotation
    /// with translation 0.
    ///
    /// ```
    /// use rotations::batch::{ConvertOptions, Format};
    /// let pose = [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0]; // ROS: position, then orientation x,y,z,w
    /// let tf = Format::parse("translation-quaternion")?.read_transform(&pose, &ConvertOptions::default())?;
    /// assert_eq!(tf.translation(), [1.0, 2.0, 3.0]);
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn read_transform(
        &self,
        values: &[f64],
        options: &ConvertOptions,
    ) -> Result<RigidTransform, Error> {
        if values.len() != self.stride() {
            return Err(Error::WrongLength {
                argument: "transform",
                expected: self.stride(),
                actual: values.len(),
            });
        }
        let fixed = |k: usize| values[k];
        match *self {
            Format::Matrix4(layout) => RigidTransform::from_matrix4(
                &std::array::from_fn(fixed),
                layout,
                options.matrix,
            ),
            Format::DualQuaternion(order) => {
                RigidTransform::from_dual_quaternion(std::array::from_fn(fixed), order)
            }
            Format::ExpCoords => RigidTransform::from_exp_coords(std::array::from_fn(fixed)),
            Format::TranslationQuaternion => {
                let rotation = Rotation::from_quaternion_array(
                    [values[3], values[4], values[5], values[6]],
                    QuaternionOrder::Xyzw,
                )?;
                RigidTransform::from_components([values[0], values[1], values[2]], rotation)
            }
            _ => Ok(RigidTransform::from_rotation(self.read(values, options)?)),
        }
    }

    /// Writes one transform into exactly `stride()` numbers: a transform
    /// format in full (`"matrix4"` as `[[R, t], [0, 1]]`, the dual
    /// quaternions canonical, `"exp-coords"` the SE(3) logarithm,
    /// `"translation-quaternion"` the translation then the canonical x,y,z,w
    /// quaternion); a rotation format gets the rotation only. Fails where
    /// the format cannot hold the transform: `"exp-coords"` whose translation
    /// part overflows, `"rodrigues"` of a half turn.
    ///
    /// ```
    /// use rotations::batch::{ConvertOptions, Format};
    /// use rotations::RigidTransform;
    /// let tf = RigidTransform::from_translation([2.0, 4.0, 6.0])?;
    /// let mut dq = [0.0; 8];
    /// Format::parse("dual-quaternion")?.write_transform(&tf, &ConvertOptions::default(), &mut dq)?;
    /// assert_eq!(dq, [0.0, 0.0, 0.0, 1.0, 1.0, 2.0, 3.0, 0.0]); // gl-matrix quat2
    /// # Ok::<(), rotations::Error>(())
    /// ```
    pub fn write_transform(
        &self,
        transform: &RigidTransform,
        options: &ConvertOptions,
        out: &mut [f64],
    ) -> Result<(), Error> {
        let mut put = |values: &[f64]| {
            for (o, v) in out.iter_mut().zip(values) {
                *o = *v;
            }
        };
        match *self {
            Format::Matrix4(layout) => put(&transform.to_matrix4(layout)),
            Format::DualQuaternion(order) => put(&transform.to_dual_quaternion(order)),
            Format::ExpCoords => put(&transform.to_exp_coords()?),
            Format::TranslationQuaternion => {
                let [x, y, z] = transform.translation();
                let q = transform.rotation().to_quaternion_array(QuaternionOrder::Xyzw);
                put(&[x, y, z, q[0], q[1], q[2], q[3]]);
            }
            _ => return self.write(&transform.rotation(), options, out),
        }
        Ok(())
    }
}

/// `convert` between two transform formats, translation kept: each element
/// read and written whole, in order; a bad element stops the loop with an
/// [`Error::AtIndex`] naming it (the elements before it written).
pub(crate) fn convert_transforms(
    input: &[f64],
    from: Format,
    to: Format,
    options: &ConvertOptions,
    output: &mut [f64],
) -> Result<(), Error> {
    let elements = input
        .chunks_exact(from.stride())
        .zip(output.chunks_exact_mut(to.stride()));
    for (i, (source, target)) in elements.enumerate() {
        let transform = from
            .read_transform(source, options)
            .map_err(|e| e.at_index(i))?;
        to.write_transform(&transform, options, target)
            .map_err(|e| e.at_index(i))?;
    }
    Ok(())
}
