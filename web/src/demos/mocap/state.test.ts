import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('mocap', state, { time: 2.571, speed: 0.25, interp: 'euler', joint: 12, trail: false, skin: 'both', twist: -135.5, twistJoint: 7, figure: 'cmu', inPlace: true, cam: 'predictive', tau: 0.75 }, [
  ['t=x', 't'],
  ['speed=3', 'speed'],
  ['interp=cubic', 'interp'],
  ['joint=NaN', 'joint'],
  ['trail=yes', 'trail'],
  ['skin=wax', 'skin'],
  ['twist=far', 'twist'],
  ['tj=left', 'tj'],
  ['cam=drone', 'cam'],
  ['figure=robot', 'figure'],
  ['inplace=maybe', 'inplace'],
  ['tau=slow', 'tau'],
]);
