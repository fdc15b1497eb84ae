//! An orbit camera: the student drags to turn around a target, scrolls to zoom.

use glam::{Mat4, Vec3};

/// A camera on a sphere around `target`, described by azimuth (about world y), elevation and distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Point looked at.
    pub target: Vec3,
    /// Angle about the world y axis, radians; 0 looks from +z towards −z.
    pub azimuth: f32,
    /// Angle above the ground plane, radians, kept inside (−π/2, π/2).
    pub elevation: f32,
    /// Distance from the target, world units.
    pub distance: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Default for OrbitCamera {
    /// Three-quarter view from the front-left and above, so that nose, top and left wing of an unrotated
    /// body are all visible.
    fn default() -> Self {
        Self { target: Vec3::ZERO, azimuth: 0.65, elevation: 0.38, distance: 6.0, fov_y: 40f32.to_radians() }
    }
}

impl OrbitCamera {
    /// Largest |elevation|: just short of the poles, where the view's up vector would be undefined.
    pub const MAX_ELEVATION: f32 = 1.55;
    /// Nearest the camera comes to its target (closer, bodies of size 1 fill more than the view).
    pub const MIN_DISTANCE: f32 = 1.0;
    /// Farthest the camera goes (farther, the largest scene is a few pixels).
    pub const MAX_DISTANCE: f32 = 60.0;

    /// The same camera with elevation and distance brought within their limits (the only camera the
    /// renderer uses: [`OrbitCamera::orbit`] and [`OrbitCamera::zoom`] keep to them, and a camera set
    /// from outside is clamped through this).
    #[must_use]
    pub fn clamped(self) -> Self {
        Self {
            elevation: self.elevation.clamp(-Self::MAX_ELEVATION, Self::MAX_ELEVATION),
            distance: self.distance.clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE),
            ..self
        }
    }

    /// The eye position in world coordinates.
    pub fn eye(&self) -> Vec3 {
        let (sa, ca) = self.azimuth.sin_cos();
        let (se, ce) = self.elevation.sin_cos();
        self.target + self.distance * Vec3::new(sa * ce, se, ca * ce)
    }

    /// The view-projection matrix for an aspect ratio `width / height` (wgpu's clip space, z in [0, 1]).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y);
        let proj = glam::camera::rh::proj::directx::perspective(self.fov_y, aspect, 0.05, 200.0);
        proj * view
    }

    /// Turns the camera by a drag of `(dx, dy)` radians, keeping the elevation off the poles.
    pub fn orbit(&mut self, dx: f32, dy: f32) {
        self.azimuth = (self.azimuth - dx).rem_euclid(core::f32::consts::TAU);
        self.elevation = (self.elevation + dy).clamp(-Self::MAX_ELEVATION, Self::MAX_ELEVATION);
    }

    /// Zooms by a factor (> 1 moves away), keeping the distance within
    /// [[`MIN_DISTANCE`](Self::MIN_DISTANCE), [`MAX_DISTANCE`](Self::MAX_DISTANCE)].
    pub fn zoom(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance * factor).clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE);
        }
    }
}
