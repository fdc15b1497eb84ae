import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('convert', state, { from: 'matrix', text: '1 0 0; 0 1 0; 0 0 1', unit: 'rad', order: 'ZXZ', kind: 'extrinsic' }, [
  ['from=quaternion', 'from'],
  [`in=${'1'.repeat(401)}`, 'in'],
  ['unit=grad', 'unit'],
  ['order=XXY', 'order'],
  ['kind=both', 'kind'],
]);
