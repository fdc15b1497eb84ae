//! The JS math API (exported to JavaScript), one file per anim-core module. Each function checks its
//! arguments ([`crate::args`]) and calls anim-core; nothing is computed here. Feature `math` gives the
//! quaternion, angle, curve and track functions; feature `batch` the batch paths and `QuatBuffer`; feature `articulated` the `Skeleton` and `Bvh`
//! classes, feature `dynamics` `RigidBody`, `PlanarArm`, `MassSpring`, `ParticleSystem`, `Fluid` and `Flock`; feature `sky` the `Sky` (see Cargo.toml for which module has which).

#[cfg(feature = "batch")]
mod batch;
#[cfg(feature = "batch")]
mod buffer;
#[cfg(feature = "articulated")]
mod bvh;
#[cfg(feature = "dynamics")]
mod dynamics;
#[cfg(feature = "dynamics")]
mod elastic;
#[cfg(feature = "math")]
mod euler;
#[cfg(feature = "math")]
mod follow;
#[cfg(feature = "math")]
mod hermite;
#[cfg(feature = "math")]
mod interp;
#[cfg(feature = "math")]
mod matrix;
#[cfg(feature = "dynamics")]
mod particles;
#[cfg(feature = "math")]
mod quat;
#[cfg(feature = "articulated")]
mod retarget;
#[cfg(feature = "dynamics")]
mod rigid;
#[cfg(feature = "math")]
mod scratch;
#[cfg(feature = "articulated")]
mod skeleton;
#[cfg(feature = "articulated")]
mod skin;
#[cfg(feature = "sky")]
mod sky;
#[cfg(feature = "math")]
mod sphere;
#[cfg(feature = "math")]
mod track;

/// Seeds are whole numbers a JS number holds exactly.
#[cfg(any(feature = "dynamics", feature = "sky"))]
pub(crate) const MAX_SEED: f64 = 9_007_199_254_740_991.0;
