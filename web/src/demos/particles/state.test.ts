import { stateTests } from '../../app/state.testkit';
import * as state from './state';

stateTests('particles', state, { preset: 'crowd', seed: 42, count: 30_000, wind: 1.25, turbulence: 0.8, restitution: 0.9, attractor: -2.5, viscosity: 1.5, stiffness: 120, agents: 1000, separation: 3, alignment: 4.5, cohesion: 0.5 }, [
  ['preset=rain', 'preset'],
  ['seed=abc', 'seed'],
  ['count=7', 'count'],
  ['wind=fast', 'wind'],
  ['agents=-1', 'agents'],
]);
