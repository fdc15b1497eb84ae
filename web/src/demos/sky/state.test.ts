import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('sky', state, {
  hour: 19.25, interpolation: 'linear', rate: 2, threshold: -0.2, octaves: 3, gain: 0.65, lacunarity: 2.5,
  scale: 5.5, wind: 1.2, windDir: 200, evolution: 0.15, seed: 42,
}, [
  ['hour=noon', 'hour'],
  ['interp=cubic', 'interp'],
  ['octaves=many', 'octaves'],
  ['dir=north', 'dir'],
  ['seed=x', 'seed'],
]);
