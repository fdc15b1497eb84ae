import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('quat-matrix', state, { dir: [-10, 60], angle: 90.5 }, [
  ['axis=1', 'axis'],
  ['angle=Infinity', 'angle'],
]);
