//! Vectors allocated with a typed error instead of an abort when memory
//! cannot hold them (wasm32 has at most 4 GiB).

use crate::error::Error;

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
