//! The records the simulations hand to the GPU (and the light the sky demo animates), each defined once: a `#[repr(C)]` struct of `f32`s whose
//! field order is the record's layout. anim-render re-exports them (its particle, surface and pose
//! pipelines read these strides), the render module's `bodyLayout()` exports their float counts, and the
//! page reads them from there; a test on each side fails if a copy disagrees.

/// One drawn particle: its centre, its diameter, its linear RGBA colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ParticleInstance {
    /// Centre, world coordinates (m).
    pub position: [f32; 3],
    /// Diameter (m).
    pub diameter: f32,
    /// Linear RGBA, alpha premultiplied by nothing (straight).
    pub color: [f32; 4],
}

/// One vertex of a drawn surface (a triangle list): position, unit normal, linear RGB.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SurfaceVertex {
    /// World coordinates (m).
    pub position: [f32; 3],
    /// Unit normal (zero where the surface is degenerate).
    pub normal: [f32; 3],
    /// Linear RGB.
    pub color: [f32; 3],
}

/// One agent's pose: position and orientation as a unit quaternion, `w` first (the JS API's order).
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    /// World coordinates (m).
    pub position: [f32; 3],
    /// `w, x, y, z`.
    pub orientation: [f32; 4],
}

/// A scene's light (what the sky demo animates): the direction towards the key light, its colour times its
/// intensity, the ambient light and the background, all linear RGB.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Lighting {
    /// Towards the key light (any length but zero; the renderer normalises it).
    pub direction: [f32; 3],
    /// The key light's colour times its intensity, linear RGB.
    pub key: [f32; 3],
    /// The ambient light, linear RGB.
    pub ambient: [f32; 3],
    /// The background (the sky), linear RGB.
    pub background: [f32; 3],
}

/// Floats per [`Lighting`].
pub const LIGHTING_FLOATS: usize = size_of::<Lighting>() / size_of::<f32>();

/// Floats per [`ParticleInstance`].
pub const PARTICLE_FLOATS: usize = size_of::<ParticleInstance>() / size_of::<f32>();
/// Floats per [`SurfaceVertex`].
pub const SURFACE_VERTEX_FLOATS: usize = size_of::<SurfaceVertex>() / size_of::<f32>();
/// Floats per [`Pose`].
pub const POSE_FLOATS: usize = size_of::<Pose>() / size_of::<f32>();

/// A record that is a run of `f32`s in its fields' order.
pub trait Record: Copy {
    /// Floats per record.
    const FLOATS: usize;
    /// Writes the record's floats into `out` (exactly [`Self::FLOATS`] long).
    fn write(&self, out: &mut [f32]);
}

impl Record for ParticleInstance {
    const FLOATS: usize = PARTICLE_FLOATS;
    fn write(&self, out: &mut [f32]) {
        out[..3].copy_from_slice(&self.position);
        out[3] = self.diameter;
        out[4..8].copy_from_slice(&self.color);
    }
}

impl Record for SurfaceVertex {
    const FLOATS: usize = SURFACE_VERTEX_FLOATS;
    fn write(&self, out: &mut [f32]) {
        out[..3].copy_from_slice(&self.position);
        out[3..6].copy_from_slice(&self.normal);
        out[6..9].copy_from_slice(&self.color);
    }
}

impl Record for Lighting {
    const FLOATS: usize = LIGHTING_FLOATS;
    fn write(&self, out: &mut [f32]) {
        out[..3].copy_from_slice(&self.direction);
        out[3..6].copy_from_slice(&self.key);
        out[6..9].copy_from_slice(&self.ambient);
        out[9..12].copy_from_slice(&self.background);
    }
}

impl Record for Pose {
    const FLOATS: usize = POSE_FLOATS;
    fn write(&self, out: &mut [f32]) {
        out[..3].copy_from_slice(&self.position);
        out[3..7].copy_from_slice(&self.orientation);
    }
}

/// Writes `count` records made by `record(i)` into `out`, [`Record::FLOATS`] each; returns the floats
/// written.
///
/// # Errors
/// [`crate::AnimError::LengthMismatch`] (named `out`) when `out` is shorter than `count · FLOATS`; nothing
/// is written then.
pub fn write_records<R: Record>(
    out: &mut [f32],
    count: usize,
    mut record: impl FnMut(usize) -> R,
) -> Result<usize, crate::AnimError> {
    let need = count * R::FLOATS;
    if out.len() < need {
        return Err(crate::AnimError::LengthMismatch { name: "out", expected: need, actual: out.len() });
    }
    for (i, o) in out[..need].chunks_exact_mut(R::FLOATS).enumerate() {
        record(i).write(o);
    }
    Ok(need)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_record_is_its_fields_floats_in_order_with_no_padding() {
        assert_eq!((PARTICLE_FLOATS, SURFACE_VERTEX_FLOATS, POSE_FLOATS, LIGHTING_FLOATS), (8, 9, 7, 12));
        let l = Lighting {
            direction: [1.0, 2.0, 3.0],
            key: [4.0, 5.0, 6.0],
            ambient: [7.0, 8.0, 9.0],
            background: [10.0, 11.0, 12.0],
        };
        let mut out = [0.0; 12];
        l.write(&mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 11.0, 12.0]);
        let p = ParticleInstance { position: [1.0, 2.0, 3.0], diameter: 4.0, color: [5.0, 6.0, 7.0, 8.0] };
        let mut out = [0.0; 8];
        p.write(&mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0]);
        let v = SurfaceVertex { position: [1.0, 2.0, 3.0], normal: [4.0, 5.0, 6.0], color: [7.0, 8.0, 9.0] };
        let mut out = [0.0; 9];
        v.write(&mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        let q = Pose { position: [1.0, 2.0, 3.0], orientation: [4.0, 5.0, 6.0, 7.0] };
        let mut out = [0.0; 7];
        q.write(&mut out);
        assert_eq!(out, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
    }

    #[test]
    fn a_short_buffer_is_refused_and_left_alone() {
        let mut out = [9.0; 15];
        let e = write_records(&mut out, 2, |_| ParticleInstance::default()).unwrap_err();
        assert_eq!(e, crate::AnimError::LengthMismatch { name: "out", expected: 16, actual: 15 });
        assert!(out.iter().all(|&x| x == 9.0));
    }
}
