import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('elastic', state, { body: 'jelly', stiffness: 1250, damping: 0.025, dt: 0.5, hold: true, fling: [1.5, -2, 0.25] }, [
  ['body=rope', 'body'],
  ['k=soft', 'k'],
  ['damping=x', 'damping'],
  ['dt=3', 'dt'],
  ['fling=1,2', 'fling'],
  ['fling=0,up,0', 'fling'],
]);
