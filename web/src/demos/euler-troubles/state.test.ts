import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('euler-troubles', state, { part: 'lock', t: 0.75, wrap: [120, -100], twin: [10, 80, 5], lockEnd: [45, -90, 0] }, [
  ['part=all', 'part'],
  ['wrap=1,2,3', 'wrap'],
  ['end=1,x,3', 'end'],
]);
