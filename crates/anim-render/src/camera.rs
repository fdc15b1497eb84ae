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

    /// The view's right and up directions in world coordinates (what camera-facing sprites are spanned
    /// by): right `= (target − eye) × ŷ`, normalised, and up `= right × (target − eye)`, normalised.
    pub fn billboard_axes(&self) -> (Vec3, Vec3) {
        let forward = (self.target - self.eye()).normalize_or(Vec3::NEG_Z);
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        (right, right.cross(forward).normalize_or(Vec3::Y))
    }

    /// The eye position in world coordinates.
    pub fn eye(&self) -> Vec3 {
        let (sa, ca) = self.azimuth.sin_cos();
        let (se, ce) = self.elevation.sin_cos();
        self.target + self.distance * Vec3::new(sa * ce, se, ca * ce)
    }

    /// The narrowest horizontal field of view the camera keeps, radians: in a tall or square view (a phone,
    /// a narrow embed) the vertical field widens until the width sees this much, so a scene laid out side
    /// by side (the slerp demo's three airplanes) stays in the picture. 51° is just under what 40° vertical
    /// gives at 4:3, so views of 4:3 and wider are unchanged.
    pub const MIN_FOV_X: f32 = 51.0 * core::f32::consts::PI / 180.0;

    /// The vertical field of view used at `aspect` (`width / height`): `fov_y`, or wider where the
    /// horizontal field would be narrower than [`MIN_FOV_X`](Self::MIN_FOV_X).
    #[must_use]
    pub fn effective_fov_y(&self, aspect: f32) -> f32 {
        let needed = 2.0 * ((Self::MIN_FOV_X / 2.0).tan() / aspect).atan();
        self.fov_y.max(needed)
    }

    /// The distance at which a row of bodies along the world's x axis, `half_width` to either side of the
    /// target (how the demos lay bodies out side by side), fits the view's width at `aspect` as this camera
    /// sees it: what keeps the whole row in the picture in a narrow view.
    #[must_use]
    pub fn distance_to_fit(&self, half_width: f32, aspect: f32) -> f32 {
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        let fov_x = 2.0 * ((self.effective_fov_y(aspect) / 2.0).tan() * aspect).atan();
        // The ends ±w·x are w·|cos a| to the side of the view axis and up to w·|sin a|·cos e nearer than the
        // target (a: azimuth, e: elevation); each must stay within tan(fov_x/2) of its depth.
        let (sa, ca) = self.azimuth.sin_cos();
        // 5 % of margin, so the ends are not on the very edge.
        let d = 1.05 * half_width * (ca.abs() / (fov_x / 2.0).tan() + sa.abs() * self.elevation.cos());
        d.clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE)
    }

    /// The view-projection matrix for an aspect ratio `width / height` (wgpu's clip space, z in [0, 1]).
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y);
        let proj = glam::camera::rh::proj::directx::perspective(self.effective_fov_y(aspect), aspect, 0.05, 200.0);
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Where a world point lands on screen, x and y in [−1, 1] when visible.
    fn ndc(c: &OrbitCamera, aspect: f32, p: Vec3) -> (f32, f32) {
        let v = c.view_proj(aspect) * p.extend(1.0);
        (v.x / v.w, v.y / v.w)
    }

    /// Edge: a view taller than wide still shows the slerp demo's outer airplanes (x = ±3.6 at 11 away).
    #[test]
    fn narrow_view_keeps_the_width_of_the_scene() {
        let c = OrbitCamera { azimuth: 0.45, elevation: 0.35, distance: 11.0, ..OrbitCamera::default() };
        for aspect in [0.5, 0.75, 1.0, 1.6, 2.4] {
            for x in [-3.6f32, 3.6] {
                let (sx, sy) = ndc(&c, aspect, Vec3::new(x, 0.0, 0.0));
                assert!(sx.abs() < 1.0 && sy.abs() < 1.0, "aspect {aspect}: x = {x} lands at ({sx}, {sy})");
            }
        }
    }

    /// A row framed by distance_to_fit lands inside the picture at every aspect ratio, seen at an angle.
    #[test]
    fn a_fitted_row_is_inside_the_picture() {
        for aspect in [0.4, 0.9, 1.0, 1.6, 3.0] {
            for azimuth in [0.0, 0.45, -0.6] {
                let mut c = OrbitCamera { azimuth, elevation: 0.35, ..OrbitCamera::default() };
                c.distance = c.distance_to_fit(5.0, aspect);
                for p in [Vec3::X * 5.0, -Vec3::X * 5.0] {
                    let (sx, sy) = ndc(&c, aspect, p);
                    assert!(
                        sx.abs() < 1.0 && sy.abs() < 1.0,
                        "aspect {aspect}, azimuth {azimuth}: {p} at ({sx}, {sy})"
                    );
                }
            }
        }
    }

    /// At 4:3 and wider the field of view is the camera's own (the reference images are 4:3).
    #[test]
    fn wide_views_keep_the_vertical_field_of_view() {
        let c = OrbitCamera::default();
        for aspect in [4.0 / 3.0, 1.6, 2.0] {
            assert_eq!(c.effective_fov_y(aspect), c.fov_y);
        }
        assert!(c.effective_fov_y(0.5) > c.fov_y);
    }
}
