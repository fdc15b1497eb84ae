//! `Skeleton`: a joint tree with forward and inverse kinematics (anim-core's `skeleton` and `ik`).

use crate::args::{self, NumberArray};
use anim_core::ik::{self, IkGoal, IkMethod, IkOptions, JointLimit};
use anim_core::skeleton::{self, Pose};
use anim_core::{DVec3, ErrorParam, quat};
use wasm_bindgen::prelude::*;

/// A joint index: an integer in `[0, count)`.
pub(crate) fn index(name: &str, v: &JsValue, count: usize) -> Result<usize, JsValue> {
    let Some(x) = v.as_f64() else {
        return Err(args::fail(name, "not-a-number", format!("{name} must be a joint index (a number)"), &[]));
    };
    if x.fract() != 0.0 || x < 0.0 || x >= count as f64 {
        return Err(args::fail(
            name,
            "out-of-range",
            format!("{name} = {} is not a joint index in [0, {count})", args::num(x)),
            &[("value", ErrorParam::Number(x)), ("range", ErrorParam::Text("[0, jointCount)"))],
        ));
    }
    Ok(x as usize)
}

/// `parents`: each joint's parent, `-1` for a root or an earlier joint's index (1 to `MAX_JOINTS` joints).
pub(crate) fn parent_list(parents: &JsValue) -> Result<Vec<Option<usize>>, JsValue> {
    let p = args::any_numbers("parents", parents)?;
    if p.is_empty() || p.len() > skeleton::MAX_JOINTS {
        return Err(args::fail(
            "parents",
            "out-of-range",
            format!("parents must list 1 to {} joints, got {}", skeleton::MAX_JOINTS, p.len()),
            &[],
        ));
    }
    let mut parents_idx = Vec::with_capacity(p.len());
    for (i, &x) in p.iter().enumerate() {
        if x == -1.0 {
            parents_idx.push(None);
        } else if x.fract() == 0.0 && x >= 0.0 && x < i as f64 {
            parents_idx.push(Some(x as usize));
        } else {
            return Err(args::fail(
                &format!("parents[{i}]"),
                "bad-skeleton",
                format!("parents[{i}] = {}: a parent must be -1 or an earlier joint's index", args::num(x)),
                &[("joint", ErrorParam::Count(i))],
            ));
        }
    }
    Ok(parents_idx)
}

pub(crate) fn vec3s(v: &[f64]) -> Vec<DVec3> {
    v.chunks_exact(3).map(|c| DVec3::new(c[0], c[1], c[2])).collect()
}

/// A tree of joints (each a rotation at an offset from its parent) with forward kinematics
/// (`worldPositions`, `worldRotations`) and inverse kinematics (`solveIk`: `"ccd"`, `"fabrik"`,
/// `"jacobian-transpose"`, `"dls"`), joints optionally limited (`setLimit`: a hinge or a ball joint).
///
/// `W_i = W_parent · local_i`, `P_i = P_parent + W_parent · offset_i`; parents come before their children.
#[wasm_bindgen]
pub struct Skeleton {
    inner: skeleton::Skeleton,
    pose: Pose,
}

#[wasm_bindgen]
impl Skeleton {
    /// From each joint's parent (`-1` for a root; a parent before its child) and offset (3 numbers per
    /// joint, in the parent's frame), with every local rotation the identity.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] parents: JsValue,
        offsets: NumberArray,
    ) -> Result<Skeleton, JsValue> {
        let parents_idx = parent_list(&parents)?;
        let o = args::numbers("offsets", &offsets, 3 * parents_idx.len())?;
        let inner = skeleton::Skeleton::new(&parents_idx, &vec3s(&o)).map_err(|e| args::core_error("offsets", e))?;
        let pose = inner.forward();
        Ok(Skeleton { inner, pose })
    }

    /// How many joints.
    #[wasm_bindgen(getter, js_name = jointCount)]
    pub fn joint_count(&self) -> usize {
        self.inner.joint_count()
    }

    /// Each joint's parent, `-1` for a root.
    pub fn parents(&self) -> Vec<i32> {
        self.inner.parents().iter().map(|p| p.map_or(-1, |p| p as i32)).collect()
    }

    /// Sets joint `i`'s local rotation `[w, x, y, z]` (non-zero; normalised, then clamped to its limit).
    #[wasm_bindgen(js_name = setLocalRotation)]
    pub fn set_local_rotation(&mut self, i: JsValue, q: NumberArray) -> Result<(), JsValue> {
        let i = index("i", &i, self.inner.joint_count())?;
        let q = args::unit_quaternion("q", &q)?;
        self.inner.set_local_rotation(i, q).map_err(|e| args::core_error("q", e))?;
        self.inner.forward_into(&mut self.pose);
        Ok(())
    }

    /// Every joint's local rotation, 4 numbers `w, x, y, z` per joint.
    #[wasm_bindgen(js_name = localRotations)]
    pub fn local_rotations(&self) -> Vec<f64> {
        self.inner.local_rotations().iter().flat_map(|q| quat::to_wxyz(*q)).collect()
    }

    /// Limits joint `i`: `kind` `"free"`; `"hinge"` with `options` `{ axis: [x, y, z], min, max }`
    /// (radians, within [−π, π]); `"ball"` with `{ axis, cone, twistMin, twistMax }` (the cone's
    /// half-angle in [0, π]). Axes are in the parent's frame. The joint's rotation is clamped at once.
    #[wasm_bindgen(js_name = setLimit)]
    pub fn set_limit(
        &mut self,
        i: JsValue,
        #[wasm_bindgen(unchecked_param_type = "'free' | 'hinge' | 'ball'")] kind: JsValue,
        #[wasm_bindgen(
            unchecked_param_type = "{ axis?: ArrayLike<number>; min?: number; max?: number; cone?: number; twistMin?: number; twistMax?: number }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let i = index("i", &i, self.inner.joint_count())?;
        let kind = args::choice("kind", &kind, &["free", "hinge", "ball"])?;
        let o = args::Options::new("options", &options)?;
        let axis = || args::vector(&o.field("axis"), &o.get("axis"));
        let num = |k: &str, default: f64| o.number(k).map(|v| v.unwrap_or(default));
        let pi = std::f64::consts::PI;
        let limit = match kind {
            "free" => JointLimit::Free,
            "hinge" => JointLimit::Hinge { axis: axis()?, min: num("min", -pi)?, max: num("max", pi)? },
            _ => JointLimit::Ball {
                axis: axis()?,
                cone: num("cone", pi)?,
                twist_min: num("twistMin", -pi)?,
                twist_max: num("twistMax", pi)?,
            },
        };
        self.inner.set_limit(i, limit).map_err(|e| args::core_error("options", e))?;
        self.inner.forward_into(&mut self.pose);
        Ok(())
    }

    /// Puts every joint back in the rest pose (identity rotations, limits permitting).
    pub fn reset(&mut self) {
        self.inner.reset();
        self.inner.forward_into(&mut self.pose);
    }

    /// World positions, 3 numbers per joint.
    #[wasm_bindgen(js_name = worldPositions)]
    pub fn world_positions(&self) -> Vec<f64> {
        self.pose.positions.iter().flat_map(|p| p.to_array()).collect()
    }

    /// World rotations, 4 numbers `w, x, y, z` per joint.
    #[wasm_bindgen(js_name = worldRotations)]
    pub fn world_rotations(&self) -> Vec<f64> {
        self.pose.rotations.iter().flat_map(|q| quat::to_wxyz(*q)).collect()
    }

    /// Solves inverse kinematics in place: `method` `"ccd"`, `"fabrik"`, `"jacobian-transpose"` or `"dls"`;
    /// `effector` a joint index, or an array of up to 4 (the Jacobian methods solve them as one system, CCD
    /// and FABRIK each chain in turn within every iteration); `target` 3 numbers per effector; `options` `{ maxIterations = 100, tolerance = 1e-4, damping = 0.1 }`. Returns
    /// `{ iterations, error, reached, reachable, history }`: `error` the largest effector–target distance,
    /// `reachable` whether the targets lie within the chains' reach by bone lengths alone, `history` the
    /// error before and after each iteration (`Float64Array`).
    #[wasm_bindgen(js_name = solveIk, unchecked_return_type = "{ iterations: number; error: number; reached: boolean; reachable: boolean; history: Float64Array }")]
    pub fn solve_ik(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "'ccd' | 'fabrik' | 'jacobian-transpose' | 'dls'")] method: JsValue,
        #[wasm_bindgen(unchecked_param_type = "number | ArrayLike<number>")] effector: JsValue,
        target: NumberArray,
        #[wasm_bindgen(unchecked_param_type = "{ maxIterations?: number; tolerance?: number; damping?: number }")]
        options: JsValue,
    ) -> Result<JsValue, JsValue> {
        let names: Vec<&'static str> = IkMethod::ALL.iter().map(|m| m.name()).collect();
        let method = IkMethod::from_name(args::choice("method", &method, &names)?).unwrap_or(IkMethod::Ccd);
        let n = self.inner.joint_count();
        let effectors: Vec<usize> = if effector.as_f64().is_some() {
            vec![index("effector", &effector, n)?]
        } else {
            let list = args::any_numbers("effector", &effector)?;
            let mut out = Vec::with_capacity(list.len());
            for (k, e) in list.iter().enumerate() {
                out.push(index(&format!("effector[{k}]"), &JsValue::from_f64(*e), n)?);
            }
            out
        };
        let t = args::numbers("target", &target, 3 * effectors.len())?;
        let goals: Vec<IkGoal> =
            effectors.iter().zip(vec3s(&t)).map(|(&e, target)| IkGoal { effector: e, target }).collect();
        let d = IkOptions::default();
        let o = args::Options::new("options", &options)?;
        let iterations = o.number("maxIterations")?.map_or(Ok(d.max_iterations as f64), |v| {
            args::in_range(&o.field("maxIterations"), v, 0.0, ik::MAX_ITERATIONS as f64)
        })?;
        let opts = IkOptions {
            max_iterations: iterations as usize,
            tolerance: o.number("tolerance")?.unwrap_or(d.tolerance),
            damping: o.number("damping")?.unwrap_or(d.damping),
        };
        let report = ik::solve(&mut self.inner, method, &goals, &opts).map_err(|e| match e {
            // The goals are the effectors (and their targets) given.
            anim_core::AnimError::OutOfRange { name: "goals", .. } => args::core_error("effector", e),
            e => args::core_error_in("options", &["effector", "target"], "effector", e),
        })?;
        self.inner.forward_into(&mut self.pose);
        let o = js_sys::Object::new();
        args::set_field(&o, "iterations", JsValue::from_f64(report.iterations as f64));
        args::set_field(&o, "error", JsValue::from_f64(report.error));
        args::set_field(&o, "reached", JsValue::from_bool(report.reached));
        args::set_field(&o, "reachable", JsValue::from_bool(report.reachable));
        args::set_field(&o, "history", js_sys::Float64Array::from(report.history.as_slice()));
        Ok(o.into())
    }

    /// A pole target: turns the chain from joint `root` down to `effector` about the line through both so
    /// that it bends towards `pole` (world `[x, y, z]`; the effector stays where it is); returns the angle
    /// turned, radians. 0 for a straight chain or a pole on the line. Call it after `solveIk`.
    #[wasm_bindgen(js_name = applyPole)]
    pub fn apply_pole(&mut self, root: JsValue, effector: JsValue, pole: NumberArray) -> Result<f64, JsValue> {
        let n = self.inner.joint_count();
        let (root, effector) = (index("root", &root, n)?, index("effector", &effector, n)?);
        let pole = args::vector("pole", &pole)?;
        let angle = ik::apply_pole(&mut self.inner, root, effector, pole).map_err(|e| {
            // The argument the error is about: root (not an ancestor of the effector), effector or pole.
            let name = if let anim_core::AnimError::OutOfRange { name, .. } = &e { *name } else { "root" };
            args::core_error(name, e)
        })?;
        self.inner.forward_into(&mut self.pose);
        Ok(angle)
    }
}

/// One answer of `twoLinkIk` as `{ angles, elbow, tip }` (`Float64Array`s of 2).
fn two_link_pose(p: &ik::TwoLinkPose) -> JsValue {
    let o = js_sys::Object::new();
    let set = |k: &str, v: &[f64]| {
        args::set_field(&o, k, js_sys::Float64Array::from(v));
    };
    set("angles", &p.angles);
    set("elbow", &p.elbow);
    set("tip", &p.tip);
    o.into()
}

/// The closed-form reference of the IK solvers, as a static function of `Skeleton`.
#[wasm_bindgen]
impl Skeleton {
    /// The two-link planar arm in closed form (the law of cosines; anim-core's `ik::two_link`): bones `l1`,
    /// `l2` (in `(0, 1e6]`) from a base at the origin reaching for `target` `[x, y]` in their plane →
    /// `{ reachable, elbowUp, elbowDown }`, each answer `{ angles: [θ₁, θ₂], elbow: [x, y], tip: [x, y] }`
    /// (`θ₁` from +x counter-clockwise, `θ₂` relative to bone 1; elbow up `θ₂ ≤ 0`, down `θ₂ ≥ 0`). Beyond the
    /// reach both are the arm stretched (or folded) towards the target, and `reachable` is false. The
    /// reference the iterative solvers of `solveIk` are compared with: given their `elbows` (`[x, y]` pairs,
    /// default none), `nearest` says for each which answer it is nearer (`"up"` or `"down"`) and how far.
    #[wasm_bindgen(
        js_name = twoLinkIk,
        unchecked_return_type = "{ reachable: boolean; elbowUp: { angles: Float64Array; elbow: Float64Array; tip: Float64Array }; elbowDown: { angles: Float64Array; elbow: Float64Array; tip: Float64Array }; nearest: { branch: 'up' | 'down'; distance: number }[] }"
    )]
    pub fn two_link_ik(l1: f64, l2: f64, target: NumberArray, elbows: Option<NumberArray>) -> Result<JsValue, JsValue> {
        let t = args::numbers("target", &target, 2)?;
        let r = ik::two_link(l1, l2, [t[0], t[1]]).map_err(|e| args::core_error_named("target", e))?;
        let e = elbows.map_or(Ok(Vec::new()), |e| args::any_numbers("elbows", &e))?;
        args::whole_items("elbows", e.len(), 2, "elbow")?;
        let nearest = js_sys::Array::new();
        for p in e.chunks_exact(2) {
            let (up, d) = r.nearest([p[0], p[1]]);
            let n = js_sys::Object::new();
            args::set_field(&n, "branch", JsValue::from_str(if up { "up" } else { "down" }));
            args::set_field(&n, "distance", JsValue::from_f64(d));
            nearest.push(&n);
        }
        let o = js_sys::Object::new();
        args::set_field(&o, "nearest", nearest);
        args::set_field(&o, "reachable", JsValue::from_bool(r.reachable));
        args::set_field(&o, "elbowUp", two_link_pose(&r.elbow_up));
        args::set_field(&o, "elbowDown", two_link_pose(&r.elbow_down));
        Ok(o.into())
    }
}
