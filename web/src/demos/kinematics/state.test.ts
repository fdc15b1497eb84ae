import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests(
  'kinematics',
  state,
  { mode: 'fk', rig: 'tree', joints: 7, angles: [1, 2, 3, 4, 5, 6, 7, -8.5], method: 'dls', limits: 'ball', start: 'straight', target: [1, -2, 3.5], target2: [0, 0, 9], damping: 0.25, iterations: 40, poleOn: true, pole: [1.5, -0.5, 2], skin: 'dual-quaternion', twist: 150, twistJoint: 3 },
  [
    ['mode=both', 'mode'],
    ['joints=x', 'joints'],
    ['a=1,2,3', 'a'],
    ['method=newton', 'method'],
    ['t1=1,2', 't1'],
    ['damping=NaN', 'damping'],
    ['bend=yes', 'bend'],
    ['pole=1,2', 'pole'],
    ['skin=fur', 'skin'],
    ['twist=lots', 'twist'],
    ['tj=x', 'tj'],
  ],
);
