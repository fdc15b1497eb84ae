//! `Skin`: a procedural skin around a skeleton, skinned by linear blend or dual quaternions (anim-core's
//! `skin`).

use super::skeleton::{index, parent_list, vec3s};
use crate::args::{self, NumberArray};
use anim_core::skin::procedural::{MAX_DETAIL, Options};
use anim_core::skin::{FrameSkin, Method, Twist};
use anim_core::{ErrorParam, quat};
use wasm_bindgen::prelude::*;

/// A skin of capsules around a skeleton's bones (weights handed over smoothly at the joints), posed by
/// linear blend skinning or dual-quaternion skinning.
#[wasm_bindgen]
pub struct Skin {
    inner: FrameSkin,
    scratch: Vec<f32>,
}

fn detail(o: &args::Options, key: &str, default: usize, lo: f64) -> Result<usize, JsValue> {
    o.number(key)?.map_or(Ok(default), |v| args::whole(&o.field(key), v, lo, MAX_DETAIL as f64))
}

#[wasm_bindgen]
impl Skin {
    /// A skin around a skeleton in its bind pose: `parents` (`-1` for a root, else an earlier joint's index)
    /// and world `positions` (3 numbers per joint; the bind pose has no turns, as a BVH clip's rest pose);
    /// `options` `{ rings = 12, sides = 16, capRings = 3, thickness = 0.18, maxRadius = 0.04, blend = 0.35 }`
    /// (rings along a bone 2–64, vertices around one 3–64, rings of each rounded end 0–64, the radius as a
    /// share of the bone's length at most `maxRadius` of the skeleton's size, the share of each bone's ends
    /// over which its weights hand over, 0–0.5).
    pub fn around(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] parents: JsValue,
        positions: NumberArray,
        #[wasm_bindgen(
            unchecked_param_type = "{ rings?: number; sides?: number; capRings?: number; thickness?: number; maxRadius?: number; blend?: number } | undefined"
        )]
        options: JsValue,
    ) -> Result<Skin, JsValue> {
        let parents = parent_list(&parents)?;
        let p = args::numbers("positions", &positions, 3 * parents.len())?;
        let d = Options::default();
        let o = args::Options::new("options", &options)?;
        let opts = Options {
            rings: detail(&o, "rings", d.rings, 2.0)?,
            sides: detail(&o, "sides", d.sides, 3.0)?,
            cap_rings: detail(&o, "capRings", d.cap_rings, 0.0)?,
            thickness: o.number("thickness")?.unwrap_or(d.thickness),
            max_radius: o.number("maxRadius")?.unwrap_or(d.max_radius),
            blend: o.number("blend")?.unwrap_or(d.blend),
        };
        let inner = FrameSkin::around(&parents, &vec3s(&p), &opts)
            .map_err(|e| args::core_error_in("options", &["parents", "positions"], "positions", e))?;
        Ok(Skin { inner, scratch: Vec::new() })
    }

    /// How many vertices.
    #[wasm_bindgen(getter, js_name = vertexCount)]
    pub fn vertex_count(&self) -> usize {
        self.inner.skin().positions().len()
    }

    /// How many triangles.
    #[wasm_bindgen(getter, js_name = triangleCount)]
    pub fn triangle_count(&self) -> usize {
        self.inner.skin().triangles().len()
    }

    /// Skins the mesh for a pose: `method` `"linear"` or `"dual-quaternion"`, world `rotations` (4 numbers
    /// `w, x, y, z` per joint, unit) and `positions` (3 per joint), as `Bvh.worldRotations` and
    /// `worldPositions` give them; `twist` `{ joint, child, angle }` (radians) turns `joint`'s subtree
    /// about its bone to `child` first, or `null`.
    pub fn pose(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "'linear' | 'dual-quaternion'")] method: JsValue,
        rotations: NumberArray,
        positions: NumberArray,
        #[wasm_bindgen(unchecked_param_type = "{ joint: number; child: number; angle: number } | null | undefined")]
        twist: JsValue,
    ) -> Result<(), JsValue> {
        let names: Vec<&'static str> = Method::ALL.iter().map(|m| m.name()).collect();
        let method = Method::from_name(args::choice("method", &method, &names)?).unwrap_or(Method::Linear);
        let n = self.inner.posed_positions().len();
        let r = args::numbers("rotations", &rotations, 4 * n)?;
        let p = args::numbers("positions", &positions, 3 * n)?;
        let twist = if twist.is_null() || twist.is_undefined() {
            None
        } else {
            let o = args::Options::new("twist", &twist)?;
            Some(Twist {
                joint: index(&o.field("joint"), &o.get("joint"), n)?,
                child: index(&o.field("child"), &o.get("child"), n)?,
                angle: args::number(&o.field("angle"), o.get("angle").as_f64().unwrap_or(f64::NAN))?,
            })
        };
        let rotations: Vec<_> = r.chunks_exact(4).map(|c| quat::from_wxyz([c[0], c[1], c[2], c[3]])).collect();
        self.inner
            .pose(method, &rotations, &vec3s(&p), twist)
            .map_err(|e| args::core_error_in("twist", &["rotations", "positions"], "rotations", e))
    }

    /// The skinned vertices of the last pose (3 `f32` a vertex; the bind pose before any).
    pub fn positions(&self) -> Vec<f32> {
        self.inner.positions_f32().to_vec()
    }

    /// Their unit normals (3 `f32` a vertex).
    pub fn normals(&self) -> Vec<f32> {
        self.inner.normals_f32().to_vec()
    }

    /// Each joint's inverse bind matrix (16 numbers a joint, column-major): glTF's `inverseBindMatrices`.
    #[wasm_bindgen(js_name = inverseBindMatrices)]
    pub fn inverse_bind_matrices(&self) -> Vec<f32> {
        self.inner.inverse_bind_matrices()
    }

    /// The bind pose's vertices and normals: `{ positions, normals }` (`Float32Array`s, 3 a vertex).
    #[wasm_bindgen(js_name = bindPose, unchecked_return_type = "{ positions: Float32Array; normals: Float32Array }")]
    pub fn bind_pose(&self) -> JsValue {
        let (p, n) = self.inner.bind_f32();
        let o = js_sys::Object::new();
        args::set_field(&o, "positions", js_sys::Float32Array::from(p));
        args::set_field(&o, "normals", js_sys::Float32Array::from(n));
        o.into()
    }

    /// The triangles, 3 vertex indices each, counter-clockwise from outside.
    pub fn triangles(&self) -> Vec<u32> {
        self.inner.skin().triangles().iter().flatten().copied().collect()
    }

    /// Each vertex's influences: 4 joint indices and 4 weights (summing to 1), as glTF's `JOINTS_0` and
    /// `WEIGHTS_0`: `{ joints: Uint32Array, weights: Float32Array }`.
    #[wasm_bindgen(unchecked_return_type = "{ joints: Uint32Array; weights: Float32Array }")]
    pub fn influences(&self) -> JsValue {
        let infs = self.inner.skin().influences();
        let joints: Vec<u32> = infs.iter().flat_map(|i| i.joints).collect();
        let weights: Vec<f32> = infs.iter().flat_map(|i| i.weights.map(|w| w as f32)).collect();
        let o = js_sys::Object::new();
        args::set_field(&o, "joints", js_sys::Uint32Array::from(joints.as_slice()));
        args::set_field(&o, "weights", js_sys::Float32Array::from(weights.as_slice()));
        o.into()
    }

    /// The last pose's joint positions after the twist (3 numbers a joint): where to draw the bones.
    #[wasm_bindgen(js_name = jointPositions)]
    pub fn joint_positions(&self) -> Vec<f64> {
        self.inner.posed_positions().iter().flat_map(|p| p.to_array()).collect()
    }

    /// The last pose's joint rotations after the twist (4 numbers `w, x, y, z` a joint).
    #[wasm_bindgen(js_name = jointRotations)]
    pub fn joint_rotations(&self) -> Vec<f64> {
        self.inner.posed_rotations().iter().flat_map(|q| quat::to_wxyz(*q)).collect()
    }

    /// The renderer's surface of the last pose (`setSurface`: 9 floats a triangle corner — position, normal,
    /// colour), in `color` (linear RGB, each in [0, 1]), each position `p · scale + offset` (`scale` in
    /// (0, 1e6], default 1; `offset` `[x, y, z]` within ±1e6, default none: the scene's units, a second
    /// figure beside the first).
    pub fn surface(
        &mut self,
        color: NumberArray,
        scale: Option<f64>,
        offset: Option<NumberArray>,
    ) -> Result<Vec<f32>, JsValue> {
        let c = args::numbers("color", &color, 3)?;
        args::fractions("color", &c)?;
        // Within ±1e6 (a figure beside another, not beyond f32's range).
        let at = match offset {
            Some(o) => args::numbers("offset", &o, 3)?,
            None => vec![0.0; 3],
        };
        for (k, v) in at.iter().enumerate() {
            args::in_range(&format!("offset[{k}]"), *v, -1e6, 1e6)?;
        }
        let scale = args::in_range("scale", scale.unwrap_or(1.0), f64::MIN_POSITIVE, 1e6)?;
        let mut out = std::mem::take(&mut self.scratch);
        self.inner.surface_f32(
            [c[0] as f32, c[1] as f32, c[2] as f32],
            scale as f32,
            [at[0] as f32, at[1] as f32, at[2] as f32],
            &mut out,
        );
        let result = out.clone();
        self.scratch = out;
        Ok(result)
    }

    /// Joint `joint`'s narrowest cross-section in the last pose (the rings of the bones into and out of it),
    /// as a share of its radius in the bind pose; `undefined` where no bone meets it.
    pub fn narrowest(&self, joint: JsValue) -> Result<Option<f64>, JsValue> {
        let j = index("joint", &joint, self.inner.posed_positions().len())?;
        Ok(self.inner.narrowest(j))
    }

    /// The volume the skin encloses in the last pose (the file's units cubed).
    pub fn volume(&self) -> f64 {
        self.inner.volume()
    }

    /// The volume it encloses in the bind pose.
    #[wasm_bindgen(js_name = restVolume)]
    pub fn rest_volume(&self) -> f64 {
        self.inner.rest_volume()
    }

    /// Joint `joint`'s skinning transform in the last pose as a screw (Chasles): `{ angle, pitch, axis,
    /// moment }` — a turn by `angle` (radians, 0 to π) about the line of direction `axis` and moment
    /// `moment` (`p × axis` for a point `p` on it) and a slide `pitch` along it. Given `from` (a joint), the
    /// transform from that joint's to this one's (`S_from⁻¹ · S_joint`: for the parent, what a vertex blended
    /// between the two averages).
    #[wasm_bindgen(unchecked_return_type = "{ angle: number; pitch: number; axis: number[]; moment: number[] }")]
    pub fn screw(&self, joint: JsValue, from: JsValue) -> Result<JsValue, JsValue> {
        let n = self.inner.posed_positions().len();
        let j = index("joint", &joint, n)?;
        let from = if from.is_undefined() || from.is_null() { None } else { Some(index("from", &from, n)?) };
        let Some(s) = self.inner.screw(j, from) else {
            return Err(args::fail("joint", "out-of-range", "no such joint", &[("value", ErrorParam::Count(j))]));
        };
        let o = js_sys::Object::new();
        args::set_field(&o, "angle", JsValue::from_f64(s.angle));
        args::set_field(&o, "pitch", JsValue::from_f64(s.pitch));
        args::set_field(&o, "axis", js_sys::Array::from_iter(s.axis.to_array().map(JsValue::from_f64)));
        args::set_field(&o, "moment", js_sys::Array::from_iter(s.moment.to_array().map(JsValue::from_f64)));
        Ok(o.into())
    }
}
