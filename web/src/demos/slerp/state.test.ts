import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('slerp', state, { a: [10, -20.5, 30], b: [-170, 89, 0], t: 0.125, way: 'slide' }, [
  ['q0=1,2,x', 'q0'],
  ['q1=1,2', 'q1'],
  ['t=NaN', 't'],
  ['way=sideways', 'way'],
]);
