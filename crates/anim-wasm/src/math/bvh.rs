//! `Bvh`: a BioVision motion-capture clip, read, sampled and written (anim-core's `bvh`).

use crate::args;
use anim_core::ErrorParam;
use anim_core::bvh::{self, BvhErrorKind, FrameInterp};
use anim_core::quat;
use anim_core::skeleton::Pose;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// The JS `Error` for a file the reader refused: `"text: line L, column C: …"` with code `bvh-…` and
/// params `line`, `column` (and `expected`, `found`, `count`, `max` or the reason `why` where the kind has them).
fn parse_error(e: &bvh::BvhError) -> JsValue {
    let mut params = vec![("line", ErrorParam::Count(e.line)), ("column", ErrorParam::Count(e.column))];
    let mut found: Option<String> = None;
    match &e.kind {
        BvhErrorKind::Expected { expected, found: f } => {
            params.push(("expected", ErrorParam::Text(expected)));
            found = Some(f.clone());
        }
        BvhErrorKind::UnknownChannel(f) | BvhErrorKind::BadNumber(f) => found = Some(f.clone()),
        BvhErrorKind::WrongValueCount { expected, found: n }
        | BvhErrorKind::FrameCountMismatch { declared: expected, found: n } => {
            params.push(("expected", ErrorParam::Count(*expected)));
            params.push(("count", ErrorParam::Count(*n)));
        }
        BvhErrorKind::TooManyJoints(max) | BvhErrorKind::TooManyFrames(max) => {
            params.push(("max", ErrorParam::Count(*max)));
        }
        // The reason in words (which brace, which rule of the tree), worded in the page's language by its table.
        BvhErrorKind::Unbalanced(why) | BvhErrorKind::BadHierarchy(why) => params.push(("why", ErrorParam::Text(why))),
        BvhErrorKind::MissingMotion => {}
    }
    let err = args::fail("text", e.code(), format!("text: {e}"), &params);
    if let Some(f) = found
        && let Ok(p) = js_sys::Reflect::get(&err, &JsValue::from_str("params"))
    {
        let _ = js_sys::Reflect::set(&p, &JsValue::from_str("found"), &JsValue::from_str(&f));
    }
    err
}

fn interpolation(v: &JsValue) -> Result<FrameInterp, JsValue> {
    let name = args::choice("interpolation", v, &["slerp", "euler", "step"])?;
    Ok(FrameInterp::from_name(name).unwrap_or(FrameInterp::Slerp))
}

/// A motion-capture clip from a BVH file: its hierarchy (joints in file order, end sites included) and
/// motion, sampled at any time by slerp per joint, by interpolating the Euler channels, or stepped.
#[wasm_bindgen]
pub struct Bvh {
    inner: bvh::Bvh,
    scratch: RefCell<(bvh::LocalPose, Pose)>,
}

#[wasm_bindgen]
impl Bvh {
    /// Reads BVH text (CRLF or LF, tabs, any spacing). Throws an `Error` naming the line and column of
    /// the first fault (`code` `bvh-expected`, `bvh-unknown-channel`, `bvh-not-a-number`,
    /// `bvh-wrong-count`, `bvh-no-motion`, `bvh-unbalanced`, `bvh-too-many-joints`,
    /// `bvh-too-many-frames`, `bvh-frame-count`, `bvh-hierarchy`). At most 1,024 joints, 1,000,000
    /// frames and 16,000,000 values.
    pub fn parse(text: JsValue) -> Result<Bvh, JsValue> {
        let Some(text) = text.as_string() else {
            return Err(args::fail("text", "not-a-string", "text must be a string (the BVH file's text)", &[]));
        };
        let inner = bvh::Bvh::parse(&text).map_err(|e| parse_error(&e))?;
        Ok(Bvh { inner, scratch: RefCell::new(Default::default()) })
    }

    /// Joints, end sites included.
    #[wasm_bindgen(getter, js_name = jointCount)]
    pub fn joint_count(&self) -> usize {
        self.inner.joint_count()
    }

    /// Frames of motion.
    #[wasm_bindgen(getter, js_name = frameCount)]
    pub fn frame_count(&self) -> usize {
        self.inner.frame_count()
    }

    /// Seconds per frame.
    #[wasm_bindgen(getter, js_name = frameTime)]
    pub fn frame_time(&self) -> f64 {
        self.inner.frame_time()
    }

    /// Seconds from the first frame to the last: `(frameCount − 1) · frameTime`.
    #[wasm_bindgen(getter)]
    pub fn duration(&self) -> f64 {
        self.inner.duration()
    }

    /// Each joint's name (`"End Site"` for end sites), in file order.
    #[wasm_bindgen(js_name = jointNames)]
    pub fn joint_names(&self) -> Vec<String> {
        self.inner.joints().iter().map(|j| j.name.clone()).collect()
    }

    /// Each joint's parent, `-1` for a root.
    pub fn parents(&self) -> Vec<i32> {
        self.inner.joints().iter().map(|j| j.parent.map_or(-1, |p| p as i32)).collect()
    }

    /// Each joint's offset from its parent, in the parent's frame (3 numbers a joint, as the file's `OFFSET`s).
    pub fn offsets(&self) -> Vec<f64> {
        self.inner.joints().iter().flat_map(|j| j.offset.to_array()).collect()
    }

    /// World positions in the rest pose (3 numbers per joint, the file's units): the offsets alone, no
    /// channel applied — the bind pose a skin is made in (`Skin.around(bvh.parents(), bvh.restPositions())`).
    #[wasm_bindgen(js_name = restPositions)]
    pub fn rest_positions(&self) -> Vec<f64> {
        self.inner.skeleton().forward().positions.iter().flat_map(|p| p.to_array()).collect()
    }

    /// 1 for each end site, 0 for the other joints.
    #[wasm_bindgen(js_name = endSites)]
    pub fn end_sites(&self) -> Vec<u8> {
        self.inner.joints().iter().map(|j| u8::from(j.end_site)).collect()
    }

    /// Each joint's channels as the file names them, space-separated (`""` for end sites).
    pub fn channels(&self) -> Vec<String> {
        self.inner.joints().iter().map(|j| j.channels.iter().map(|c| c.name()).collect::<Vec<_>>().join(" ")).collect()
    }

    /// World positions (3 numbers per joint, the file's units) at `time` seconds (clamped to
    /// `[0, duration]`), between frames by `interpolation` `"slerp"`, `"euler"` or `"step"`.
    #[wasm_bindgen(js_name = worldPositions)]
    pub fn world_positions(
        &self,
        time: f64,
        #[wasm_bindgen(unchecked_param_type = "'slerp' | 'euler' | 'step'")] interpolation: JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        self.sample(time, &interpolation, |p| p.positions.iter().flat_map(|v| v.to_array()).collect())
    }

    /// World rotations (4 numbers `w, x, y, z` per joint) at `time`, as `worldPositions`.
    #[wasm_bindgen(js_name = worldRotations)]
    pub fn world_rotations(
        &self,
        time: f64,
        #[wasm_bindgen(unchecked_param_type = "'slerp' | 'euler' | 'step'")] interpolation: JsValue,
    ) -> Result<Vec<f64>, JsValue> {
        self.sample(time, &interpolation, |p| p.rotations.iter().flat_map(|q| quat::to_wxyz(*q)).collect())
    }

    /// Every joint's local pose at each of `times` (each clamped to `[0, duration]`) by `interpolation`, as glTF
    /// nodes animate: `{ rotations, translations }`, 4 numbers `w, x, y, z` and 3 (offset plus position
    /// channels, the parent's frame) a joint, joint after joint within a time, time after time.
    #[wasm_bindgen(js_name = sampleLocal, unchecked_return_type = "{ rotations: Float64Array; translations: Float64Array }")]
    pub fn sample_local(
        &self,
        times: args::NumberArray,
        #[wasm_bindgen(unchecked_param_type = "'slerp' | 'euler' | 'step'")] interpolation: JsValue,
    ) -> Result<JsValue, JsValue> {
        let times = args::any_numbers("times", &times)?;
        let interp = self::interpolation(&interpolation)?;
        let n = self.inner.joint_count();
        if times.len().saturating_mul(n) > 4_000_000 {
            return Err(args::fail(
                "times",
                "out-of-range",
                "times × jointCount must be at most 4,000,000 poses",
                &[("max", ErrorParam::Count(4_000_000))],
            ));
        }
        let mut s = self.scratch.borrow_mut();
        let (locals, _) = &mut *s;
        let (mut r, mut t) = (Vec::with_capacity(4 * n * times.len()), Vec::with_capacity(3 * n * times.len()));
        for time in times {
            self.inner.local_pose_into(time, interp, locals);
            r.extend(locals.rotations.iter().flat_map(|q| quat::to_wxyz(*q)));
            t.extend((0..n).flat_map(|j| self.inner.node_translation(j, locals).to_array()));
        }
        let o = js_sys::Object::new();
        args::set_field(&o, "rotations", js_sys::Float64Array::from(r.as_slice()));
        args::set_field(&o, "translations", js_sys::Float64Array::from(t.as_slice()));
        Ok(o.into())
    }

    /// World positions at many times in one call: 3 `f32` per joint per time, time after time (what a
    /// trail or a whole clip's playback draws). `times` in seconds, each clamped to `[0, duration]`.
    #[wasm_bindgen(js_name = samplePositions)]
    pub fn sample_positions(
        &self,
        times: args::NumberArray,
        #[wasm_bindgen(unchecked_param_type = "'slerp' | 'euler' | 'step'")] interpolation: JsValue,
    ) -> Result<Vec<f32>, JsValue> {
        let times = args::any_numbers("times", &times)?;
        let interp = self::interpolation(&interpolation)?;
        let n = self.inner.joint_count();
        if times.len().saturating_mul(n) > 16_000_000 {
            return Err(args::fail(
                "times",
                "out-of-range",
                "times × jointCount must be at most 16,000,000 positions",
                &[("max", ErrorParam::Count(16_000_000))],
            ));
        }
        let mut s = self.scratch.borrow_mut();
        let (locals, pose) = &mut *s;
        let mut out = Vec::with_capacity(3 * n * times.len());
        for t in times {
            self.inner.world_pose_into(t, interp, locals, pose);
            out.extend(pose.positions.iter().flat_map(|p| p.as_vec3().to_array()));
        }
        Ok(out)
    }

    /// The BVH text of the clip (tabs, one frame per line, each number in the shortest form that reads
    /// back to the same value): `Bvh.parse(b.toString())` is the same clip.
    #[wasm_bindgen(js_name = toString)]
    pub fn to_bvh_string(&self) -> String {
        self.inner.to_string()
    }
}

impl Bvh {
    /// The clip (for the retarget, which reads its skeleton and samples its poses).
    pub(crate) fn clip(&self) -> &bvh::Bvh {
        &self.inner
    }

    /// `f` of the clip's world pose at `time` by `mode` (the time and mode checked as `worldPositions` checks them).
    pub(crate) fn with_pose<R>(&self, time: f64, mode: &JsValue, f: impl FnOnce(&Pose) -> R) -> Result<R, JsValue> {
        let time = args::number("time", time)?;
        let interp = interpolation(mode)?;
        let mut s = self.scratch.borrow_mut();
        let (locals, pose) = &mut *s;
        self.inner.world_pose_into(time, interp, locals, pose);
        Ok(f(pose))
    }

    fn sample(&self, time: f64, mode: &JsValue, out: impl Fn(&Pose) -> Vec<f64>) -> Result<Vec<f64>, JsValue> {
        let time = args::number("time", time)?;
        let interp = interpolation(mode)?;
        let mut s = self.scratch.borrow_mut();
        let (locals, pose) = &mut *s;
        self.inner.world_pose_into(time, interp, locals, pose);
        Ok(out(pose))
    }
}
