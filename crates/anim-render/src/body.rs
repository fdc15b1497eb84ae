//! The scene's data contract: one body record, the kinds of body, the other records' float counts (lines,
//! and anim-core's particle and surface records), and their checks. How a frame's bodies become instanced
//! draws is in `draws.rs`. Everything here is plain data, testable without a GPU.

use anim_core::ErrorParam;
use bytemuck::{Pod, Zeroable};

/// One body of the scene, exactly as it crosses the JS boundary and sits in the GPU's instance buffer:
/// [`BODY_FLOATS`] `f32`s, in this order.
///
/// | floats | field |
/// |---|---|
/// | 0–2 | `position` x, y, z |
/// | 3 | `scale` |
/// | 4–7 | `rotation`, a quaternion `w, x, y, z` (scalar first; normalised on the GPU, zero draws unrotated) |
/// | 8–10 | `tint`, linear RGB |
/// | 11 | `tint_amount`: 0 keeps the mesh's own colours, 1 paints it flat in the tint |
/// | 12 | `kind`: a [`Kind`] as a float |
/// | 13 | `opacity`: 1 opaque; below [`OPAQUE_THRESHOLD`] drawn translucent after everything opaque |
/// | 14 | `axes`: body-axes length in units of the scale (0: none) |
/// | 15 | `up`: "up" arrow length in units of the scale (0: none) |
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Body {
    /// Where the body's origin is, world units.
    pub position: [f32; 3],
    /// Uniform scale of the mesh.
    pub scale: f32,
    /// Orientation quaternion `w, x, y, z`.
    pub rotation: [f32; 4],
    /// Flat colour, linear RGB.
    pub tint: [f32; 3],
    /// How much of the tint replaces the mesh's colours, 0–1.
    pub tint_amount: f32,
    /// The mesh: a [`Kind`] as a float (the record is all floats, so one buffer carries it).
    pub kind: f32,
    /// 1 opaque, less is translucent.
    pub opacity: f32,
    /// Body-axes length in units of the scale; 0 draws none.
    pub axes: f32,
    /// "Up" arrow length in units of the scale; 0 draws none.
    pub up: f32,
}

/// Floats per [`Body`]: the stride of [`crate::Renderer::set_bodies`]'s slice.
pub const BODY_FLOATS: usize = size_of::<Body>() / size_of::<f32>();

/// Floats per line vertex in [`crate::Renderer::set_lines`]: position x, y, z; colour, linear RGB.
pub const LINE_VERTEX_FLOATS: usize = 6;

/// Opacity at or above which a body is drawn opaque (writing depth); below it, translucent. Just under 1,
/// so that an opacity of 1 that went through an `f32` conversion still counts as opaque.
pub const OPAQUE_THRESHOLD: f32 = 0.999;

/// The meshes a body can be.
#[repr(u32)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The airplane: nose +z, top +y, left wing +x.
    Airplane = 0,
    /// The spaceship-like camera: lens +z, fin on top +y.
    Camera = 1,
    /// A gimbal ring of radius 1 about its local z axis.
    Ring = 2,
    /// A sphere of radius 1 (points, the unit sphere).
    Sphere = 3,
    /// An arrow of length 1 along local +y (a vector, the "up" direction).
    Arrow = 4,
    /// An octahedral bone from the origin (its head, the joint) to `(0, 1, 0)` (its tail, the child
    /// joint), widest (0.1 across each way) a tenth of the way along, as Blender draws bones.
    Bone = 5,
    /// A solid brick with edges 0.5, 1 and 1.5 along x, y and z (the rigid-body demo's box, principal
    /// moments in the ratio 13 : 10 : 5), centred on the origin, its faces in pale tints of their axis's
    /// colour (±x red, ±y green, ±z blue), the + faces darker, so that a flip reads at a glance.
    Brick = 6,
}

impl Kind {
    /// Every kind, in the order of their numbers (the renderer's meshes are in this order too).
    pub const ALL: [Kind; 7] =
        [Kind::Airplane, Kind::Camera, Kind::Ring, Kind::Sphere, Kind::Arrow, Kind::Bone, Kind::Brick];

    /// The kind with number `v`, or `None` for anything that is not one of them exactly.
    #[must_use]
    pub fn from_f32(v: f32) -> Option<Kind> {
        Self::ALL.into_iter().find(|k| *k as u32 as f32 == v)
    }
}

impl Body {
    /// A body of `kind` at the origin, unrotated, opaque, scale 1, no tint, axes or arrow.
    #[must_use]
    pub fn new(kind: Kind) -> Self {
        Self {
            position: [0.0; 3],
            scale: 1.0,
            rotation: [1.0, 0.0, 0.0, 0.0],
            tint: [0.0; 3],
            tint_amount: 0.0,
            kind: kind as u32 as f32,
            opacity: 1.0,
            axes: 0.0,
            up: 0.0,
        }
    }

    /// The same body at `p`.
    #[must_use]
    pub fn at(mut self, p: [f32; 3]) -> Self {
        self.position = p;
        self
    }

    /// The same body turned by the quaternion `w, x, y, z`.
    #[must_use]
    pub fn rotated(mut self, wxyz: [f32; 4]) -> Self {
        self.rotation = wxyz;
        self
    }

    /// The same body scaled by `s`.
    #[must_use]
    pub fn scaled(mut self, s: f32) -> Self {
        self.scale = s;
        self
    }

    /// The same body tinted `rgb` (linear) by `amount`.
    #[must_use]
    pub fn tinted(mut self, rgb: [f32; 3], amount: f32) -> Self {
        self.tint = rgb;
        self.tint_amount = amount;
        self
    }

    /// The same body with opacity `o`.
    #[must_use]
    pub fn with_opacity(mut self, o: f32) -> Self {
        self.opacity = o;
        self
    }

    /// The same body with body axes of length `len` (in units of the scale).
    #[must_use]
    pub fn with_axes(mut self, len: f32) -> Self {
        self.axes = len;
        self
    }

    /// The same body with an "up" arrow of length `len` (in units of the scale).
    #[must_use]
    pub fn with_up(mut self, len: f32) -> Self {
        self.up = len;
        self
    }

    /// Whether it is drawn in the translucent pass (see [`OPAQUE_THRESHOLD`]).
    #[must_use]
    pub fn is_translucent(&self) -> bool {
        self.opacity < OPAQUE_THRESHOLD
    }
}

/// Why [`bodies_from_floats`] or [`check_lines`] refused its input; the renderer is left as it was.
#[derive(Clone, Debug, PartialEq)]
pub enum SceneDataError {
    /// The slice's length is not a multiple of the record size.
    Length {
        /// How many floats were given.
        floats: usize,
        /// The record size they must be a multiple of.
        record: usize,
    },
    /// A value is NaN or infinite: record `record`, float `index` within it.
    NonFinite {
        /// Which record.
        record: usize,
        /// Which float of it.
        index: usize,
    },
    /// A record of fixed size (the lighting) given another number of floats.
    Count {
        /// How many floats were given.
        floats: usize,
        /// How many it takes.
        expected: usize,
    },
    /// The lighting's direction towards the light is zero.
    ZeroDirection,
    /// A body's kind is not one of [`Kind::ALL`].
    Kind {
        /// Which body.
        record: usize,
        /// The number it gave.
        kind: f32,
    },
}

impl SceneDataError {
    /// The English message, with the one number that is not a count (a body's kind) written by `num`:
    /// `Display` passes Rust's formatting; the wasm bindings pass JavaScript's `String(x)`, so that Rust's
    /// float formatting is not in the modules every page downloads.
    #[must_use]
    pub fn describe(&self, num: &dyn Fn(f64) -> String) -> String {
        match self {
            Self::Length { floats, record } => format!("{floats} floats is not a multiple of {record}"),
            Self::NonFinite { record, index } => format!("item {record}, float {index} is not a finite number"),
            Self::Count { floats, expected } => format!("{floats} floats, expected {expected}"),
            Self::ZeroDirection => "the direction towards the light is zero".into(),
            Self::Kind { record, kind } => {
                format!("body {record} has kind {}, not one of 0–{}", num(f64::from(*kind)), Kind::ALL.len() - 1)
            }
        }
    }
}

impl SceneDataError {
    /// The values the message quotes, by name, with `problem` naming the variant (`"length"`,
    /// `"non-finite"`, `"count"`, `"zero-direction"`, `"kind"`), so that a page can say the same in its own language.
    #[must_use]
    pub fn params(&self) -> Vec<(&'static str, ErrorParam)> {
        use ErrorParam::{Count, Number, Text};
        match *self {
            Self::Length { floats, record } => {
                vec![("problem", Text("length")), ("floats", Count(floats)), ("record", Count(record))]
            }
            Self::NonFinite { record, index } => {
                vec![("problem", Text("non-finite")), ("record", Count(record)), ("index", Count(index))]
            }
            Self::Count { floats, expected } => {
                vec![("problem", Text("count")), ("floats", Count(floats)), ("expected", Count(expected))]
            }
            Self::ZeroDirection => vec![("problem", Text("zero-direction"))],
            Self::Kind { record, kind } => vec![
                ("problem", Text("kind")),
                ("record", Count(record)),
                ("kind", Number(f64::from(kind))),
                ("max", Count(Kind::ALL.len() - 1)),
            ],
        }
    }
}

impl core::fmt::Display for SceneDataError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(&self.describe(&|x| x.to_string()))
    }
}

impl std::error::Error for SceneDataError {}

fn check_records(data: &[f32], record: usize) -> Result<(), SceneDataError> {
    if data.len() % record != 0 {
        return Err(SceneDataError::Length { floats: data.len(), record });
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(SceneDataError::NonFinite { record: i / record, index: i % record });
    }
    Ok(())
}

/// The bodies in a flat slice of [`BODY_FLOATS`] floats each, checked: whole records, finite, known kinds.
///
/// # Errors
/// [`SceneDataError`] for the first thing wrong.
pub fn bodies_from_floats(data: &[f32]) -> Result<&[Body], SceneDataError> {
    check_records(data, BODY_FLOATS)?;
    let bodies: &[Body] = bytemuck::cast_slice(data);
    if let Some((record, b)) = bodies.iter().enumerate().find(|(_, b)| Kind::from_f32(b.kind).is_none()) {
        return Err(SceneDataError::Kind { record, kind: b.kind });
    }
    Ok(bodies)
}

/// Checks a line list: whole segments (two vertices of [`LINE_VERTEX_FLOATS`]), finite values.
///
/// # Errors
/// [`SceneDataError`] for the first thing wrong.
pub fn check_lines(data: &[f32]) -> Result<(), SceneDataError> {
    check_records(data, 2 * LINE_VERTEX_FLOATS)
}

/// Floats per particle ([`crate::Renderer::set_particles`]): anim-core's [`anim_core::layout::ParticleInstance`]
/// (centre `x, y, z`, diameter, linear RGBA), the record the particle systems write.
pub const PARTICLE_FLOATS: usize = anim_core::layout::PARTICLE_FLOATS;

/// `Ok` for whole particles of [`PARTICLE_FLOATS`] floats, every value finite (one vectorised pass:
/// 100,000 particles are checked every frame).
///
/// # Errors
/// A length that is not whole particles, or a non-finite value.
pub fn check_particles(data: &[f32]) -> Result<(), SceneDataError> {
    if data.len() % PARTICLE_FLOATS != 0 {
        return Err(SceneDataError::Length { floats: data.len(), record: PARTICLE_FLOATS });
    }
    match anim_core::batch::first_non_finite(data) {
        Some(i) => Err(SceneDataError::NonFinite { record: i / PARTICLE_FLOATS, index: i % PARTICLE_FLOATS }),
        None => Ok(()),
    }
}

/// Floats of the lighting record ([`crate::Renderer::set_lighting`]): anim-core's
/// [`anim_core::layout::Lighting`] (direction towards the light, its colour times intensity, ambient,
/// background; linear RGB).
pub const LIGHTING_FLOATS: usize = anim_core::layout::LIGHTING_FLOATS;

/// The lighting record in `data`, checked: exactly [`LIGHTING_FLOATS`] floats, finite, a non-zero direction.
///
/// # Errors
/// [`SceneDataError`] for the first thing wrong.
pub fn lighting_from_floats(data: &[f32]) -> Result<anim_core::layout::Lighting, SceneDataError> {
    if data.len() != LIGHTING_FLOATS {
        return Err(SceneDataError::Count { floats: data.len(), expected: LIGHTING_FLOATS });
    }
    check_records(data, LIGHTING_FLOATS)?;
    let f = |i: usize| [data[i], data[i + 1], data[i + 2]];
    let l = anim_core::layout::Lighting { direction: f(0), key: f(3), ambient: f(6), background: f(9) };
    if l.direction == [0.0; 3] {
        return Err(SceneDataError::ZeroDirection);
    }
    Ok(l)
}

/// Floats per vertex of the surface ([`crate::Renderer::set_surface`]): anim-core's
/// [`anim_core::layout::SurfaceVertex`] (position, normal, linear RGB), drawn as a [`crate::MeshVertex`].
pub const SURFACE_VERTEX_FLOATS: usize = anim_core::layout::SURFACE_VERTEX_FLOATS;

// The surface pipeline reads anim-core's surface vertices as mesh vertices: one layout, field for field.
const _: () = {
    use crate::MeshVertex;
    use anim_core::layout::SurfaceVertex;
    use core::mem::{offset_of, size_of};
    assert!(size_of::<MeshVertex>() == size_of::<SurfaceVertex>());
    assert!(offset_of!(MeshVertex, position) == offset_of!(SurfaceVertex, position));
    assert!(offset_of!(MeshVertex, normal) == offset_of!(SurfaceVertex, normal));
    assert!(offset_of!(MeshVertex, color) == offset_of!(SurfaceVertex, color));
};

/// `Ok` for a triangle list of [`SURFACE_VERTEX_FLOATS`] floats per vertex, every value finite.
///
/// # Errors
/// A length that is not whole triangles, or a non-finite value.
pub fn check_surface(data: &[f32]) -> Result<(), SceneDataError> {
    check_records(data, 3 * SURFACE_VERTEX_FLOATS)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn floats(bodies: &[Body]) -> Vec<f32> {
        bytemuck::cast_slice(bodies).to_vec()
    }

    #[test]
    fn body_is_sixteen_floats_in_the_documented_order() {
        assert_eq!(BODY_FLOATS, 16);
        let mut b = Body::new(Kind::Ring);
        b.position = [1.0, 2.0, 3.0];
        b.scale = 4.0;
        b.rotation = [5.0, 6.0, 7.0, 8.0];
        b.tint = [9.0, 10.0, 11.0];
        b.tint_amount = 12.0;
        b.opacity = 13.0;
        b.axes = 14.0;
        b.up = 15.0;
        assert_eq!(floats(&[b]), [1., 2., 3., 4., 5., 6., 7., 8., 9., 10., 11., 12., 2., 13., 14., 15.]);
    }

    #[test]
    fn bad_records_are_refused_with_where() {
        let good = floats(&[Body::new(Kind::Airplane), Body::new(Kind::Arrow)]);
        assert_eq!(bodies_from_floats(&good).unwrap().len(), 2);
        assert_eq!(bodies_from_floats(&good[..15]), Err(SceneDataError::Length { floats: 15, record: 16 }));
        let mut nan = good.clone();
        nan[16 + 5] = f32::NAN;
        assert_eq!(bodies_from_floats(&nan), Err(SceneDataError::NonFinite { record: 1, index: 5 }));
        for kind in [Kind::ALL.len() as f32, -1.0, 0.5] {
            let mut k = good.clone();
            k[16 + 12] = kind;
            assert_eq!(bodies_from_floats(&k), Err(SceneDataError::Kind { record: 1, kind }));
        }
        assert!(bodies_from_floats(&[]).unwrap().is_empty());
    }

    #[test]
    fn lines_must_be_whole_segments() {
        assert!(check_lines(&[0.0; 12]).is_ok());
        assert_eq!(check_lines(&[0.0; 6]), Err(SceneDataError::Length { floats: 6, record: 12 }));
    }

    #[test]
    fn lighting_is_exactly_one_finite_record_with_a_direction() {
        let mut good = [0.5; LIGHTING_FLOATS];
        assert_eq!(lighting_from_floats(&good).unwrap().background, [0.5; 3]);
        assert_eq!(lighting_from_floats(&[0.5; 24]), Err(SceneDataError::Count { floats: 24, expected: 12 }));
        good[7] = f32::INFINITY;
        assert_eq!(lighting_from_floats(&good), Err(SceneDataError::NonFinite { record: 0, index: 7 }));
        let mut dark = [0.5; LIGHTING_FLOATS];
        dark[..3].fill(0.0);
        assert_eq!(lighting_from_floats(&dark), Err(SceneDataError::ZeroDirection));
    }

    /// Edge: an opacity of 1 that lost a little in f32 is still opaque.
    #[test]
    fn opacity_just_below_one_is_opaque() {
        let mut b = Body::new(Kind::Sphere);
        b.opacity = 0.9995;
        assert!(!b.is_translucent());
        b.opacity = 0.99;
        assert!(b.is_translucent());
    }
}
