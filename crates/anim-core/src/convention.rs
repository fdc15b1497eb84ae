//! What other tools call the same rotation: the one change a rotation's numbers need between a right-handed
//! frame (ours, the lecture's, glTF's, three.js's, gl-matrix's) and a left-handed one (Unity's).
//!
//! Seen in a frame with one axis mirrored (`M = diag(±1)` with a single −1), the rotation `R` is `M R M`:
//! about the mirrored axis `M u`, but turning the other way (a mirror reverses the sense of turning), which
//! is the angle `θ` about `−M u`. Its quaternion is `(w, −M v)`: the mirrored axis's component kept, the
//! other two negated.
//!
//! Unity is left-handed with x right, y up and z forward; our airplane's nose is +z and its up +y, so our +x
//! (its left wing, x = y × z) is Unity's −x: mirror x, as glTFast's glTF import does. Then our `(w, x, y, z)`
//! is Unity's `new Quaternion(x, −y, −z, w)`.

use glam::DQuat;

/// An axis of the frame, `0 = x`, `1 = y`, `2 = z`.
pub type Axis = usize;

/// The rotation `q` as written in the frame with `axis` mirrored (see the module's documentation):
/// `(w, −M v)`. Mirroring twice gives `q` back. `axis` above 2 is read as z.
#[must_use]
pub fn mirror(q: DQuat, axis: Axis) -> DQuat {
    let keep = |k: Axis, c: f64| if k == axis.min(2) { c } else { -c };
    DQuat::from_xyzw(keep(0, q.x), keep(1, q.y), keep(2, q.z), q.w)
}
