// The demos, in the lecture's order. Each module is loaded only when its demo is opened.

import type { DemoInfo } from './types';

export const DEMOS: readonly DemoInfo[] = [
  { id: 'hermite', title: 'demoHermite', card: 'demoHermiteCard', slides: '4–5', load: () => import('./hermite/index') },
  { id: 'follow', title: 'demoFollow', card: 'demoFollowCard', slides: '6–7', load: () => import('./follow/index') },
  { id: 'orientation', title: 'demoOrientation', card: 'demoOrientationCard', slides: '8–9', load: () => import('./orientation/index') },
  { id: 'ypr', title: 'demoYpr', card: 'demoYprCard', slides: '10–11', load: () => import('./ypr/index') },
  { id: 'euler-troubles', title: 'demoEuler', card: 'demoEulerCard', slides: '12', load: () => import('./euler-troubles/index') },
  { id: 'quaternions', title: 'demoQuat', card: 'demoQuatCard', slides: '13–16', load: () => import('./quaternions/index') },
  { id: 'quat-matrix', title: 'demoQuatMatrix', card: 'demoQuatMatrixCard', slides: '17', load: () => import('./quat-matrix/index') },
  { id: 'slerp', title: 'demoSlerp', card: 'demoSlerpCard', slides: '18', load: () => import('./slerp/index') },
  { id: 'convert', title: 'demoConvert', card: 'demoConvertCard', slides: '8–17', load: () => import('./convert/index') },
  { id: 'quaternion-sphere', title: 'demoSphere', card: 'demoSphereCard', slides: '13, 14, 16, 18', load: () => import('./quaternion-sphere/index') },
  { id: 'mocap', title: 'demoMocap', card: 'demoMocapCard', slides: '1, 12', load: () => import('./mocap/index') },
  { id: 'particles', title: 'demoParticles', card: 'demoParticlesCard', slides: '2', load: () => import('./particles/index') },
  { id: 'rigid-body', title: 'demoRigid', card: 'demoRigidCard', slides: '2, 13–18', load: () => import('./rigid-body/index') },
  { id: 'elastic', title: 'demoElastic', card: 'demoElasticCard', slides: '2', load: () => import('./elastic/index') },
  { id: 'dynamics', title: 'demoDynamics', card: 'demoDynamicsCard', slides: '3, 4', load: () => import('./dynamics/index') },
  { id: 'kinematics', title: 'demoKinematics', card: 'demoKinematicsCard', slides: '2–3', load: () => import('./kinematics/index') },
  { id: 'sky', title: 'demoSky', card: 'demoSkyCard', slides: '2, 4–5', load: () => import('./sky/index') },
  { id: 'keyframes', title: 'demoKeyframes', card: 'demoKeyframesCard', slides: '1, 4–5, 18', load: () => import('./keyframes/index') },
];

export function findDemo(id: string): DemoInfo | undefined {
  return DEMOS.find((d) => d.id === id);
}
