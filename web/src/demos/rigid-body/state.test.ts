import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('rigid-body', state, { axis: 'largest', spin: 7.5, tilt: 0.25, dt: 2, time: 13.37, ground: true, launch: [0.5, 2, -1, 3, 4.25, 0] }, [
  ['axis=w', 'axis'],
  ['spin=fast', 'spin'],
  ['tilt=NaN', 'tilt'],
  ['dt=3', 'dt'],
  ['t=-1e999', 't'],
  ['ground=maybe', 'ground'],
  ['throw=1,2,3', 'throw'],
]);
