// The scene shader: lit instanced meshes (bodies, axes) and unlit world-space lines (grid).
//
// Instance layout: anim-render's `Body` (body.rs), read as four vec4s: position.xyz, scale; the orientation
// quaternion as w, x, y, z (scalar first, as on the slides and in the JS API); tint rgb and amount; kind,
// opacity, axes length, up-arrow length (kind and the lengths are used on the CPU).

struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: unit direction towards the light, world space.
    light_dir: vec4<f32>,
    // rgb: the key light's colour times its intensity; the ambient light (linear).
    key: vec4<f32>,
    ambient: vec4<f32>,
    // x: 1.0 when the target is not an sRGB format and the shader must encode, 0.0 otherwise.
    params: vec4<f32>,
    // The camera's right and up directions, world space (the particles face the camera).
    right: vec4<f32>,
    up: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec3<f32>,
    @location(2) opacity: f32,
};

// Rotates v by the unit quaternion q = (w, u): v + 2w(u × v) + 2u × (u × v), which equals q·v·q⁻¹.
fn rotate(q: vec4<f32>, v: vec3<f32>) -> vec3<f32> {
    let u = q.yzw;
    let t = 2.0 * cross(u, v);
    return v + q.x * t + cross(u, t);
}

@vertex
fn vs_mesh(
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec3<f32>,
    @location(3) pos_scale: vec4<f32>,
    @location(4) rot_wxyz: vec4<f32>,
    @location(5) tint: vec4<f32>,
    @location(6) params: vec4<f32>,
) -> VertexOut {
    // Normalise here so that a slightly non-unit quaternion from the page never shears the body.
    let len = length(rot_wxyz);
    var q = vec4<f32>(1.0, 0.0, 0.0, 0.0);
    if (len > 0.0) {
        q = rot_wxyz / len;
    }
    let world = pos_scale.xyz + pos_scale.w * rotate(q, position);
    var out: VertexOut;
    out.clip = globals.view_proj * vec4<f32>(world, 1.0);
    out.normal = rotate(q, normal);
    out.color = mix(color, tint.rgb, clamp(tint.a, 0.0, 1.0));
    out.opacity = clamp(params.y, 0.0, 1.0);
    return out;
}

@vertex
fn vs_line(@location(0) position: vec3<f32>, @location(1) color: vec3<f32>) -> VertexOut {
    var out: VertexOut;
    out.clip = globals.view_proj * vec4<f32>(position, 1.0);
    out.normal = vec3<f32>(0.0);
    out.color = color;
    out.opacity = 1.0;
    return out;
}

// The light a unit normal n receives: the key light (Lambert), and the ambient as a sky/ground fill (more
// from above) and a constant. With key and ambient white this is the renderer's default look.
fn light(n: vec3<f32>) -> vec3<f32> {
    let key = max(dot(n, globals.light_dir.xyz), 0.0);
    let sky = 0.5 + 0.5 * n.y;
    return globals.ambient.rgb * (0.18 + 0.22 * sky) + globals.key.rgb * (0.72 * key);
}

fn srgb_encode(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    var rgb = in.color;
    let n_len = length(in.normal);
    // Zero normal: an unlit line. Otherwise lit.
    if (n_len > 0.0) {
        rgb = in.color * light(in.normal / n_len);
    }
    rgb = clamp(rgb, vec3<f32>(0.0), vec3<f32>(1.0));
    if (globals.params.x > 0.5) {
        rgb = srgb_encode(rgb);
    }
    return vec4<f32>(rgb, in.opacity);
}

// Particles: camera-facing squares, one instance each (centre xyz and diameter; linear RGBA), the corner
// from the vertex index (no vertex buffer). `corner` runs over [−1, 1]²; outside the unit disc is cut.
struct SpriteOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) corner: vec2<f32>,
    @location(1) color: vec4<f32>,
};

@vertex
fn vs_sprite(
    @builtin(vertex_index) vi: u32,
    @location(0) center_size: vec4<f32>,
    @location(1) rgba: vec4<f32>,
) -> SpriteOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
        vec2<f32>(-1.0, -1.0), vec2<f32>(1.0, 1.0), vec2<f32>(-1.0, 1.0),
    );
    let c = corners[vi % 6u];
    let half = 0.5 * center_size.w;
    let world = center_size.xyz + half * (c.x * globals.right.xyz + c.y * globals.up.xyz);
    var out: SpriteOut;
    out.clip = globals.view_proj * vec4<f32>(world, 1.0);
    out.corner = c;
    out.color = rgba;
    return out;
}

fn encode(rgb: vec3<f32>) -> vec3<f32> {
    let c = clamp(rgb, vec3<f32>(0.0), vec3<f32>(1.0));
    if (globals.params.x > 0.5) {
        return srgb_encode(c);
    }
    return c;
}

// Soft: a disc whose opacity falls off smoothly to its rim (smoke, blended over what is behind).
@fragment
fn fs_sprite_soft(in: SpriteOut) -> @location(0) vec4<f32> {
    let r2 = dot(in.corner, in.corner);
    if (r2 > 1.0) {
        discard;
    }
    let fall = (1.0 - r2) * (1.0 - r2);
    return vec4<f32>(encode(in.color.rgb), in.color.a * fall);
}

// Solid: a lit sphere's silhouette and normal (the fluid's drops), opaque, writing depth at the disc.
@fragment
fn fs_sprite_solid(in: SpriteOut) -> @location(0) vec4<f32> {
    let r2 = dot(in.corner, in.corner);
    if (r2 > 1.0) {
        discard;
    }
    let toward = cross(globals.right.xyz, globals.up.xyz);
    let n = in.corner.x * globals.right.xyz + in.corner.y * globals.up.xyz + sqrt(1.0 - r2) * toward;
    return vec4<f32>(encode(in.color.rgb * light(n)), 1.0);
}
