import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('dynamics', state, { mode: 'inverse', links: 1, start: [-45, 10], torque: [2.5, -1], from: [-120, 20], to: [10, -60], duration: 3.5, modelError: 10, feedback: 'computed-torque', time: 1.25 }, [
  ['mode=both', 'mode'],
  ['links=two', 'links'],
  ['s=a,b', 's'],
  ['tau=1,x', 'tau'],
  ['duration=abc', 'duration'],
  ['err=lots', 'err'],
  ['fb=pid', 'fb'],
]);
