// The types of the wasm modules' APIs, apart from the loader (runtime.ts) so that the code that only uses
// them (fast-math.ts, the models) imports no loader, and no module imports one that imports it back.

export type Backend = 'webgpu' | 'webgl2';
export type RenderModule = typeof import('../wasm/webgpu/anim_render_webgpu.js');
export type MathModule = typeof import('../wasm/math/anim_math.js');
export type BodiesModule = typeof import('../wasm/bodies/anim_bodies.js');
/** The classes of the bodies module. */
export type Bodies = Pick<BodiesModule, 'Skeleton' | 'Bvh' | 'RigidBody' | 'PlanarArm' | 'MassSpring' | 'ParticleSystem' | 'Fluid' | 'Flock' | 'Sky' | 'Skin' | 'Retarget'>;
/** The batch paths: only in the math-only module (no page calls them; course authors' bulk work). */
export type BatchApi = Pick<MathModule, 'slerpBatch' | 'nlerpBatch' | 'quatMulBatch' | 'quatToMat3Batch' | 'QuatBuffer'>;
/**
 * The JS math API every page's module has. The classes of bodies (`Skeleton`, `Bvh`, `RigidBody`, `PlanarArm`,
 * `MassSpring`, `ParticleSystem`, `Fluid`, `Flock`, `Sky`) are only in the math-only module and the bodies one (see
 * `loadBodies`); the batch paths only in the math-only module.
 */
export type MathApi = Omit<MathModule, 'default' | 'initSync' | keyof Bodies | keyof BatchApi>;
/** The math API with the classes of bodies (`loadBodies`). */
export type BodiesApi = MathApi & Bodies;
export type CanvasRendererClass = RenderModule['CanvasRenderer'];
