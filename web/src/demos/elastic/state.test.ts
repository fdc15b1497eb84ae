import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('elastic', state, { body: 'jelly', stiffness: 1250, damping: 0.025, dt: 0.5 }, [
  ['body=rope', 'body'],
  ['k=soft', 'k'],
  ['damping=x', 'damping'],
  ['dt=3', 'dt'],
]);
