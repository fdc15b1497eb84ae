//! `Retarget`: a BVH clip played on another skeleton (anim-core's `retarget`).

use super::bvh::Bvh;
use super::skeleton::{parent_list, vec3s};
use crate::args::{self, NumberArray};
use anim_core::retarget::{self, RetargetOptions};
use anim_core::skeleton::{Pose, Skeleton};
use anim_core::{ErrorParam, quat};
use wasm_bindgen::prelude::*;

/// A clip's motion on another skeleton: its joints matched to the clip's by name (Mixamo's `mixamorig:*`,
/// CMU's, the BioVision names) or by a hand-made map, each matched bone turned as the clip's, the root moved
/// by the clip's root scaled by the ratio of the hip heights.
#[wasm_bindgen]
pub struct Retarget {
    inner: retarget::Retarget,
    options: RetargetOptions,
    source_joints: usize,
    out: Pose,
}

#[wasm_bindgen]
impl Retarget {
    /// From a clip to a target skeleton in its rest pose: `parents` (`-1` for a root, else an earlier joint's
    /// index), `offsets` (3 numbers a joint, in the parent's frame) and `names` (one a joint); `options`
    /// `{ map: { targetName: sourceName, … }, inPlace = false }` (the map's pairs before the names' match;
    /// in place, the root's horizontal motion dropped).
    #[wasm_bindgen(constructor)]
    pub fn new(
        source: &Bvh,
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] parents: JsValue,
        offsets: NumberArray,
        #[wasm_bindgen(unchecked_param_type = "string[]")] names: JsValue,
        #[wasm_bindgen(unchecked_param_type = "{ map?: Record<string, string>; inPlace?: boolean } | undefined")]
        options: JsValue,
    ) -> Result<Retarget, JsValue> {
        let parents = parent_list(&parents)?;
        let o = args::numbers("offsets", &offsets, 3 * parents.len())?;
        let target = Skeleton::new(&parents, &vec3s(&o)).map_err(|e| args::core_error("offsets", e))?;
        let names = string_list("names", &names, parents.len())?;
        let clip = source.clip();
        let source_names: Vec<String> = clip.joints().iter().map(|j| j.name.clone()).collect();
        let opts = args::Options::new("options", &options)?;
        let in_place = opts.get("inPlace");
        let in_place = if in_place.is_undefined() {
            false
        } else {
            in_place.as_bool().ok_or_else(|| {
                args::fail(&opts.field("inPlace"), "not-a-boolean", "options.inPlace must be true or false", &[])
            })?
        };
        let mut pairs = Vec::new();
        let map = opts.get("map");
        if !map.is_undefined() && !map.is_null() {
            let entries = js_sys::Object::entries(map.dyn_ref::<js_sys::Object>().ok_or_else(|| {
                args::fail(
                    &opts.field("map"),
                    "not-an-object",
                    "options.map must be an object of target names to source names",
                    &[],
                )
            })?);
            for e in entries.iter() {
                let pair = js_sys::Array::from(&e);
                let (t, s) = (pair.get(0).as_string().unwrap_or_default(), pair.get(1).as_string());
                let field = format!("{}.{t}", opts.field("map"));
                let ti = names.iter().position(|n| *n == t).ok_or_else(|| {
                    args::fail(
                        &field,
                        "unknown-joint",
                        format!("{field}: no target joint is named {t}"),
                        &[("side", ErrorParam::Text("target"))],
                    )
                })?;
                let s = s.ok_or_else(|| {
                    args::fail(&field, "not-a-string", format!("{field} must be a source joint's name"), &[])
                })?;
                let si = source_names.iter().position(|n| *n == s).ok_or_else(|| {
                    args::fail(
                        &field,
                        "unknown-joint",
                        format!("{field}: the clip has no joint named {s}"),
                        &[("side", ErrorParam::Text("source"))],
                    )
                })?;
                pairs.push((ti, si));
            }
        }
        let inner =
            retarget::Retarget::new(&clip.skeleton(), &source_names, &target, &names, &pairs).map_err(|e| match e {
                anim_core::AnimError::OutOfRange { name: "target_names", .. } => args::fail(
                    "names",
                    "no-joint-matched",
                    "names: no joint of the target matches a joint of the clip (by name or by options.map)",
                    &[],
                ),
                e => args::core_error_in("options", &[], "names", e),
            })?;
        Ok(Retarget {
            inner,
            options: RetargetOptions { in_place },
            source_joints: clip.joint_count(),
            out: Pose::default(),
        })
    }

    /// For each target joint, the clip joint it follows (`-1`: none; it keeps its rest turn under its parent).
    pub fn mapping(&self) -> Vec<i32> {
        self.inner.map().iter().map(|m| m.map_or(-1, |s| s as i32)).collect()
    }

    /// The target's hip height over the clip's: how much the root's motion is scaled.
    #[wasm_bindgen(getter)]
    pub fn scale(&self) -> f64 {
        self.inner.scale()
    }

    /// The target's world pose for `clip` (the one it was made from) at `time` by `interpolation`
    /// (`"slerp"`, `"euler"` or `"step"`): `{ rotations, positions }`, 4 numbers `w, x, y, z` and 3 a joint.
    #[wasm_bindgen(unchecked_return_type = "{ rotations: Float64Array; positions: Float64Array }")]
    pub fn pose(
        &mut self,
        clip: &Bvh,
        time: f64,
        #[wasm_bindgen(unchecked_param_type = "'slerp' | 'euler' | 'step'")] interpolation: JsValue,
    ) -> Result<JsValue, JsValue> {
        if clip.clip().joint_count() != self.source_joints {
            return Err(args::fail(
                "clip",
                "wrong-clip",
                format!(
                    "clip has {} joints, the retarget was made for a clip of {}",
                    clip.clip().joint_count(),
                    self.source_joints
                ),
                &[
                    ("expected", ErrorParam::Count(self.source_joints)),
                    ("actual", ErrorParam::Count(clip.clip().joint_count())),
                ],
            ));
        }
        let (inner, options, out) = (&self.inner, &self.options, &mut self.out);
        clip.with_pose(time, &interpolation, |pose| inner.apply(pose, options, out))?
            .map_err(|e| args::core_error("clip", e))?;
        let o = js_sys::Object::new();
        let r: Vec<f64> = self.out.rotations.iter().flat_map(|q| quat::to_wxyz(*q)).collect();
        let p: Vec<f64> = self.out.positions.iter().flat_map(|p| p.to_array()).collect();
        args::set_field(&o, "rotations", js_sys::Float64Array::from(r.as_slice()));
        args::set_field(&o, "positions", js_sys::Float64Array::from(p.as_slice()));
        Ok(o.into())
    }
}

/// `len` strings.
fn string_list(name: &str, v: &JsValue, len: usize) -> Result<Vec<String>, JsValue> {
    let Some(a) = v.dyn_ref::<js_sys::Array>() else {
        return Err(args::fail(name, "not-an-array", format!("{name} must be an array of strings"), &[]));
    };
    let count = a.length() as usize;
    if count != len {
        return Err(args::fail(
            name,
            "wrong-name-count",
            format!("{name} must have {len} names (one a joint), got {count}"),
            &[("expected", ErrorParam::Count(len)), ("actual", ErrorParam::Count(count))],
        ));
    }
    a.iter()
        .enumerate()
        .map(|(i, s)| {
            s.as_string().ok_or_else(|| {
                args::fail(
                    &format!("{name}[{i}]"),
                    "not-a-string",
                    format!("{name}[{i}] must be a string"),
                    &[("index", ErrorParam::Count(i))],
                )
            })
        })
        .collect()
}
