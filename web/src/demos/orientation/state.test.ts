import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('orientation', state, { part: 'up', azimuth: -75.5, height: 2.25, upRoll: 30, loop: -90 }, [
  ['part=both', 'part'],
  ['az=east', 'az'],
  ['h=', 'h'],
]);
