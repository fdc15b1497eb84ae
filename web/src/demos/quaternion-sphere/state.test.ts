import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('quaternion-sphere', state, {
  q1: [0.5, -0.5, 0.5, 0.5], q2: [-0.6, 0, 0.8, 0], t: 0.125, way: 'given', pole: '-1',
  ij: false, ik: true, jk: true, ijk: true, third: false, p: [0, 0, 0, 1], side: 'right', beta: 0.25,
}, [
  ['q1=1,2,x,0', 'q1'],
  ['q2=1,0,0', 'q2'],
  ['t=NaN', 't'],
  ['way=sideways', 'way'],
  ['pole=-w', 'pole'],
  ['ij=2', 'ij'],
  ['p=', 'p'],
  ['side=up', 'side'],
  ['beta=x', 'beta'],
]);
