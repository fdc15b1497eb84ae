// The mocap demo's state (slide 1): the time shown, the playback speed, how poses between frames are
// made, and the joint whose trail and slerp-versus-Euler difference are drawn. A loaded file is not in
// the URL (it is the student's); the link always opens the bundled clip.

import { choice, flag, int, num, numberChoice, readParams, writeParams, type Schema } from '../../app/params';

export type Interp = 'slerp' | 'euler' | 'step';
/** What is drawn: the bones, the skin by linear blend or dual quaternions, or both skins side by side. */
export type SkinView = 'bones' | 'linear' | 'dual-quaternion' | 'both';
export const SKIN_VIEWS: readonly SkinView[] = ['bones', 'linear', 'dual-quaternion', 'both'];
export const SPEEDS = [0.1, 0.25, 0.5, 1, 2] as const;

export interface MocapState {
  /** Seconds from the first frame (clamped to the clip's length). */
  time: number;
  speed: number;
  interp: Interp;
  /** The joint of the trail and the difference plot (an index into the clip's joints). */
  joint: number;
  trail: boolean;
  skin: SkinView;
  /** A twist of one joint about its bone (degrees), before skinning: the candy wrapper's test. */
  twist: number;
  /** The twisted joint (an index; −1: the first forearm of the clip, or its first joint with one bone). */
  twistJoint: number;
}

const SCHEMA: Schema<MocapState> = {
  time: num(1, 0, 36_000, 3).at('t'),
  speed: numberChoice(SPEEDS, 1),
  interp: choice<Interp>(['slerp', 'euler', 'step'], 'slerp'),
  joint: int(0, 0, 1023),
  trail: flag(true),
  skin: choice<SkinView>(SKIN_VIEWS, 'dual-quaternion'),
  twist: num(0, -180, 180, 1),
  twistJoint: int(-1, -1, 1023).at('tj'),
};

export const DEFAULT_STATE: MocapState = readParams(SCHEMA, new URLSearchParams(), []);
export const readState = (p: URLSearchParams, invalid: string[]): MocapState => readParams(SCHEMA, p, invalid);
export const writeState = (s: MocapState): Record<string, string> => writeParams(SCHEMA, s);
